"""Blender's own unwrap of a triangle mesh, for bench/compare_map.py.

    blender -b --factory-startup --python bench/blender_unwrap.py -- MESH OUT [conformal|smart]

MESH is a triangle OFF or OBJ. The mesh is built from arrays (foreach_set, faces in file
order, so Blender loop 3f + k is corner k of face f), every face is selected in edit mode and
either bpy.ops.uv.unwrap(method='CONFORMAL') (default) or bpy.ops.uv.smart_project() with its
default angle limit runs; only that call is timed. OUT.npy gets the loop UVs (3F by 2,
float64), OUT.obj the mesh with one `vt` per corner. Prints one JSON line starting `BENCH `.
"""
import json
import os
import sys
import time

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import disk_meshes  # noqa: E402


def build_mesh(V, F):
    mesh = bpy.data.meshes.new("bench")
    mesh.vertices.add(len(V))
    mesh.vertices.foreach_set("co", V.astype(np.float32).ravel())
    mesh.loops.add(3 * len(F))
    mesh.loops.foreach_set("vertex_index", F.astype(np.int32).ravel())
    mesh.polygons.add(len(F))
    mesh.polygons.foreach_set("loop_start", np.arange(0, 3 * len(F), 3, dtype=np.int32))
    mesh.polygons.foreach_set("loop_total", np.full(len(F), 3, dtype=np.int32))
    mesh.update(calc_edges=True)
    return mesh


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) not in (2, 3) or (len(argv) == 3 and argv[2] not in ("conformal", "smart")):
        raise SystemExit("usage: blender -b --python blender_unwrap.py -- MESH OUT "
                         "[conformal|smart]")
    source, out = argv[0], argv[1]
    method = argv[2] if len(argv) == 3 else "conformal"
    start = time.perf_counter()
    if source.endswith(".off"):
        V, F = disk_meshes.read_off(source)
    else:
        V, F, _ = disk_meshes.read_obj(source)

    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    obj = bpy.data.objects.new("bench", build_mesh(V, F))
    bpy.context.scene.collection.objects.link(obj)
    bpy.context.view_layer.objects.active = obj
    obj.select_set(True)
    load_seconds = time.perf_counter() - start

    bpy.ops.object.mode_set(mode="EDIT")
    bpy.ops.mesh.select_all(action="SELECT")
    unwrap_start = time.perf_counter()
    if method == "conformal":
        result = bpy.ops.uv.unwrap(method="CONFORMAL")
    else:
        result = bpy.ops.uv.smart_project()
    seconds = time.perf_counter() - unwrap_start
    bpy.ops.object.mode_set(mode="OBJECT")

    layer = obj.data.uv_layers.active
    uv = np.empty(2 * len(obj.data.loops), dtype=np.float32)
    layer.data.foreach_get("uv", uv)
    uv = uv.reshape(-1, 2).astype(np.float64)
    if len(uv) != 3 * len(F):
        raise SystemExit(f"Blender has {len(uv)} loops, expected {3 * len(F)}")
    if out.endswith(".npy"):
        np.save(out, uv)
    else:
        with open(out, "w") as f:
            np.savetxt(f, V, fmt="v %.17g %.17g %.17g")
            np.savetxt(f, uv, fmt="vt %.17g %.17g")
            corners = np.arange(1, 3 * len(F) + 1).reshape(-1, 3)
            np.savetxt(f, np.stack([F + 1, corners], axis=2).reshape(-1, 6),
                       fmt="f %d/%d %d/%d %d/%d")
    print("BENCH " + json.dumps({"method": method, "seconds": seconds,
                                 "load_seconds": load_seconds, "result": sorted(result),
                                 "vertices": len(V), "faces": len(F)}), flush=True)


main()
