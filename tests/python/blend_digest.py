"""Inside blender -b: prints one JSON line {file: digest} for the .blend files after "--".

A digest is, per mesh (by name), the SHA-256 of its vertex positions, loop vertices, polygon
sizes and of every attribute and UV map (by name, domain and type) read back through
foreach_get, plus the pixels of its images: what must agree between two batch runs whose
.blend files differ in their pointers and timestamps."""
import hashlib
import json
import sys

import bpy
import numpy as np


def _array(collection, key, dtype, width):
    out = np.empty(len(collection) * width, dtype=dtype)
    collection.foreach_get(key, out)
    return out.tobytes()


def digest_mesh(mesh):
    parts = {"vertices": _array(mesh.vertices, "co", np.float32, 3),
             "loops": _array(mesh.loops, "vertex_index", np.int32, 1),
             "polygons": _array(mesh.polygons, "loop_total", np.int32, 1)}
    for layer in mesh.uv_layers:
        parts["uv:" + layer.name] = _array(layer.data, "uv", np.float32, 2)
    for attribute in mesh.attributes:
        if attribute.data_type in ('FLOAT', 'INT'):
            key, width = "value", 1
        elif attribute.data_type in ('FLOAT2',):
            key, width = "vector", 2
        elif attribute.data_type in ('FLOAT_VECTOR',):
            key, width = "vector", 3
        else:
            continue
        dtype = np.int32 if attribute.data_type == 'INT' else np.float32
        parts[f"attribute:{attribute.name}:{attribute.domain}:{attribute.data_type}"] = \
            _array(attribute.data, key, dtype, width)
    return {name: hashlib.sha256(data).hexdigest() for name, data in sorted(parts.items())}


def digest(path):
    bpy.ops.wm.open_mainfile(filepath=path)
    out = {"meshes": {m.name: digest_mesh(m) for m in bpy.data.meshes}}
    images = {}
    for image in bpy.data.images:
        if image.packed_file is not None:
            pixels = np.empty(image.size[0] * image.size[1] * image.channels, np.float32)
            image.pixels.foreach_get(pixels)
            images[image.name] = [list(image.size), hashlib.sha256(pixels.tobytes()).hexdigest()]
    out["images"] = images
    return out


files = sys.argv[sys.argv.index("--") + 1:]
result = {path: digest(path) for path in files}
print("DIGEST " + json.dumps(result, sort_keys=True))
