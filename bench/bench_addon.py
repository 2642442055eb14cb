"""The add-on on large closed meshes (issue 7 item 9): build, analyse, map and write into Blender.

    blender -b --factory-startup --python bench/bench_addon.py -- [--stages-only] [FACES...]

For each FACES (default 100000 and 1000000) a closed quad torus of about that many faces
(meshgen.quad_grid wrapped both ways, nu = 2.5 nv) is built into a Blender mesh from arrays,
then timed stage by stage as the operators run them: Analyze Topology (the operator), and
Parameterize split into reading the mesh (mesh_io.mesh_arrays), the native map
(core.parameterize), the per-corner layers (layers.corner_layers) and writing them onto the
mesh (MapPlan.write), then the undo step the operator pushes (bpy.ops.ed.undo_push), and the
Parameterize operator end to end with its undo step (which maps again; left out with
--stages-only), in wall-clock and CPU seconds. Prints a table and one JSON
line starting `BENCH ` per size. Peak memory is the process's resident high-water mark
(ru_maxrss), so sizes run smallest first; the high-water mark after each stage shows which
stage raised it. The target of the issue: about 3 s for 100k faces.
It prints figures and is not a test.
"""
import json
import os
import resource
import sys
import time

import bpy

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(REPO, "addon"))
sys.path.insert(0, os.path.join(REPO, "tests", "python"))

import manifold_uv  # noqa: E402
import meshgen  # noqa: E402


def peak_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


class Clock:
    """Wall-clock and CPU seconds of each stage. On a shared machine the wall clock includes
    waiting for a core; the process's CPU time does not (the map is single-threaded)."""

    def __init__(self):
        self.stages = {}
        self.cpu = {}
        self.peak = {}

    def time(self, name, function, *args, **kwargs):
        start, cpu = time.perf_counter(), time.process_time()
        value = function(*args, **kwargs)
        self.stages[name] = round(time.perf_counter() - start, 3)
        self.cpu[name] = round(time.process_time() - cpu, 3)
        # The high-water mark after each stage: the stage that raises it holds the memory.
        self.peak[name] = round(peak_mb(), 1)
        return value


def torus(faces):
    nv = max(int(round((faces / 2.5) ** 0.5)), 3)
    nu = max(int(round(faces / nv)), 3)
    return meshgen.quad_grid(nu, nv, wrap_u=True, wrap_v=True)


def clear():
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    for mesh in list(bpy.data.meshes):
        bpy.data.meshes.remove(mesh)


def bench(faces, operator=True):
    from manifold_uv import core, layers, mesh_io, operators
    clear()
    clock = Clock()
    V, (loops, sizes) = torus(faces)
    mesh = clock.time("build", mesh_io.new_mesh, "bench", V, loops, sizes)
    obj = bpy.data.objects.new("bench", mesh)
    bpy.context.scene.collection.objects.link(obj)
    bpy.context.view_layer.update()
    for other in bpy.context.view_layer.objects:
        other.select_set(other is obj)
    bpy.context.view_layer.objects.active = obj
    settings = bpy.context.scene.manifold_uv
    assert clock.time("analyze_operator", bpy.ops.manifold_uv.analyze) == {'FINISHED'}
    bpy.ops.ed.undo_push(message="bench: before")
    # The Parameterize operator's stages, one by one.
    arrays = clock.time("read_mesh", mesh_io.mesh_arrays, mesh)
    V64, loop_vertices, face_sizes = arrays
    result = clock.time("map", core.parameterize, V64, (loop_vertices, face_sizes),
                        cap_holes="auto", texture_size=int(settings.texture_size),
                        padding=int(settings.padding))
    corner = clock.time("layers", layers.corner_layers, result, V64, face_sizes, core.atlas)
    plan = operators.MapPlan(obj, mesh, result, corner,
                             operators.chart_uv_maps(0, corner.chart_count))
    clock.time("write", plan.write)
    # The step the operator's UNDO option pushes: a memfile step holding the written layers
    # (the step before it was pushed ahead of the stages, as an operator in the UI finds it).
    clock.time("undo_push", bpy.ops.ed.undo_push, message="bench: parameterize")
    component = result.components[0]
    fields = {"manifold": component.manifold, "bijective": bool(component.bijective),
              "native_map_seconds": result.seconds}
    # The operator's high-water mark is its own, not the stages' arrays held on top.
    del arrays, V64, loop_vertices, face_sizes, result, corner, plan, component
    if operator:
        # With undo=True, as from the UI: the operator pushes its undo step.
        assert clock.time("parameterize_operator", bpy.ops.manifold_uv.parameterize,
                          'EXEC_DEFAULT', True) == {'FINISHED'}
    record = {"faces": len(mesh.polygons), "vertices": len(mesh.vertices),
              "loops": len(mesh.loops), **fields,
              "stages": clock.stages, "cpu_stages": clock.cpu, "peak_rss_mb": round(peak_mb(), 1),
              "peak_rss_mb_after": clock.peak}
    clear()
    return record


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    operator = "--stages-only" not in argv
    sizes = sorted(int(a) for a in argv if a != "--stages-only") or [100_000, 1_000_000]
    manifold_uv.register()
    print(f"baseline peak RSS {peak_mb():.0f} MB (Blender itself)")
    header = ("faces", "build", "analyze", "read", "map", "layers", "write", "undo",
              "param op", "peak MB")
    print(" ".join(f"{h:>9}" for h in header))
    for faces in sizes:
        r = bench(faces, operator)
        s = r["stages"]
        row = (r["faces"], s["build"], s["analyze_operator"], s["read_mesh"], s["map"],
               s["layers"], s["write"], s["undo_push"], s.get("parameterize_operator", "-"),
               r["peak_rss_mb"])
        print(" ".join(f"{v:>9}" for v in row), flush=True)
        c = r["cpu_stages"]
        cpu = ("  cpu s", c["build"], c["analyze_operator"], c["read_mesh"], c["map"],
               c["layers"], c["write"], c["undo_push"], c.get("parameterize_operator", "-"), "")
        print(" ".join(f"{v:>9}" for v in cpu), flush=True)
        p = r["peak_rss_mb_after"]
        peak = ("  peak MB", p["build"], p["analyze_operator"], p["read_mesh"], p["map"],
                p["layers"], p["write"], p["undo_push"], p.get("parameterize_operator", "-"), "")
        print(" ".join(f"{v:>9}" for v in peak), flush=True)
        print("BENCH " + json.dumps(r, sort_keys=True), flush=True)


main()
