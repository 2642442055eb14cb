"""Inside Blender: the mesh data of .blend files, for comparing batch outputs (a .blend's bytes
hold memory addresses, so two equal saves differ; their meshes must not).

    blender -b --factory-startup --python blend_mesh_data.py -- OUT.json A.blend B.blend ...

writes {blend path: {object name: {field: SHA-256 of the array or a plain value}}} with the
object's matrix, vertex positions, face corners, UV layers and material names.
"""
import hashlib
import json
import sys

import bpy
import numpy as np


def digest(array):
    return hashlib.sha256(np.ascontiguousarray(array).tobytes()).hexdigest()


def read(collection, attribute, count, dtype, width=1):
    data = np.empty(count * width, dtype)
    collection.foreach_get(attribute, data)
    return data


def mesh_data(obj):
    me = obj.data
    entry = {"vertices": len(me.vertices), "faces": len(me.polygons),
             "matrix": digest(np.array(obj.matrix_world, np.float64)),
             "co": digest(read(me.vertices, "co", len(me.vertices), np.float32, 3)),
             "corners": digest(read(me.loops, "vertex_index", len(me.loops), np.int32)),
             "loop_start": digest(read(me.polygons, "loop_start", len(me.polygons), np.int32)),
             "materials": [m.name if m else None for m in me.materials]}
    for layer in me.uv_layers:
        entry["uv " + layer.name] = digest(read(layer.data, "uv", len(me.loops), np.float32, 2))
    return entry


args = sys.argv[sys.argv.index("--") + 1:]
result = {}
for path in args[1:]:
    bpy.ops.wm.open_mainfile(filepath=path)
    result[path] = {o.name: mesh_data(o) for o in sorted(bpy.data.objects, key=lambda o: o.name)
                    if o.type == "MESH"}
with open(args[0], "w") as f:
    json.dump(result, f, sort_keys=True)
