"""The main job, inside blender -b (scripts/demo.sh starts it):

1. writes example meshes into build/demo/examples/: Blender primitives in each format Blender
   reads (an icosphere as .blend, a torus as .glb, a grid as .obj, an open tube as .ply) and
   CGAL meshes as .off (a knot, a cow, a mushroom, a blade, a box with seven holes), plus any
   mesh files given after "--";
2. runs the background batch over them (`python3 -m manifold_uv.batch`, one Blender per file:
   parameterize, bake the atlas, export .glb, render a preview, save .blend, report JSON);
3. prints a line per file from its report and where the outputs are.
Exits with the batch's status (0 when every file succeeded).
"""
import json
import os
import shutil
import subprocess
import sys

import bpy

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(REPO, "build", "demo")
EXAMPLES = os.path.join(OUT, "examples")
CGAL = ("knot1.off", "cow.off", "mushroom.off", "blade.off", "holes.off")
sys.path.insert(0, os.path.join(REPO, "tests"))


def only(obj):
    for other in bpy.context.view_layer.objects:
        other.select_set(other is obj)
    bpy.context.view_layer.objects.active = obj


def write_examples():
    """The example files, sorted by name."""
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=3)
    icosphere = bpy.context.object
    icosphere.name = "icosphere"
    bpy.data.libraries.write(os.path.join(EXAMPLES, "icosphere.blend"), {icosphere})
    bpy.ops.mesh.primitive_torus_add(major_segments=48, minor_segments=16)
    only(bpy.context.object)
    bpy.ops.export_scene.gltf(filepath=os.path.join(EXAMPLES, "torus.glb"), export_format='GLB',
                              use_selection=True)
    bpy.ops.mesh.primitive_grid_add(x_subdivisions=16, y_subdivisions=16)
    only(bpy.context.object)
    bpy.ops.wm.obj_export(filepath=os.path.join(EXAMPLES, "grid.obj"),
                          export_selected_objects=True, export_materials=False)
    bpy.ops.mesh.primitive_cylinder_add(vertices=48, end_fill_type='NOTHING')
    tube = bpy.context.object
    only(tube)
    bpy.ops.object.mode_set(mode='EDIT')
    bpy.ops.mesh.subdivide(number_cuts=6)  # rings along the tube, so its quads are not slivers
    bpy.ops.object.mode_set(mode='OBJECT')
    bpy.ops.export_mesh.ply(filepath=os.path.join(EXAMPLES, "tube.ply"), use_selection=True,
                            use_uv_coords=False, use_colors=False)
    import cgal_data
    for name in CGAL:
        shutil.copy(cgal_data.mesh_path(name), os.path.join(EXAMPLES, name))
    for path in sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []:
        shutil.copy(path, os.path.join(EXAMPLES, os.path.basename(path)))
    return sorted(os.listdir(EXAMPLES))


def describe(report):
    """'torus 9 charts bijective, area rms 0.78; 12 islands; atlas 1024² 61% filled'."""
    parts = []
    for entry in report["objects"]:
        components = entry["map"]["components"]
        maps = ", ".join(f"{c['manifold']} {c['charts']} charts"
                         f"{' bijective' if c['bijective'] else ' NOT bijective'}, area rms "
                         f"{c['distortion']['area_rms']:.2f}" for c in components)
        bake = entry["bake"]
        parts.append(f"{entry['faces']} faces: {maps}; {entry['map']['atlas']['islands']} "
                     f"islands; atlas {bake['size'][0]}px {bake['texels_filled']:.0%} filled")
    return " | ".join(parts)


def main():
    shutil.rmtree(OUT, ignore_errors=True)
    os.makedirs(EXAMPLES)
    files = write_examples()
    print(f"\nexamples in {EXAMPLES}: {', '.join(files)}\n", flush=True)
    command = ["/usr/bin/python3", "-m", "manifold_uv.batch", "--out", OUT,
               "--blender", bpy.app.binary_path, EXAMPLES]
    print("$ PYTHONPATH=addon " + " ".join(command), flush=True)
    status = subprocess.run(command, env=dict(os.environ, PYTHONPATH=os.path.join(REPO, "addon")),
                            cwd=REPO).returncode
    print()
    if not os.path.isfile(os.path.join(OUT, "batch.json")):
        sys.exit(status)  # the batch refused its arguments and said why
    for name in files:
        stem = os.path.splitext(name)[0]
        path = os.path.join(OUT, stem + ".json")
        if os.path.isfile(path):
            with open(path) as f:
                print(f"{name:18} {describe(json.load(f))}")
    with open(os.path.join(OUT, "batch.json")) as f:
        summary = json.load(f)
    for failure in summary["failed"]:
        print(f"{os.path.basename(failure['file']):18} FAILED: {failure['error']}")
    print(f"\n{summary['succeeded']} of {summary['files']} files in {summary['seconds']:.0f} s. "
          f"Outputs in {OUT}/: <name>.blend (parameterized, with the baked atlas packed), "
          f"<name>.glb (atlas as TEXCOORD_0, baked texture), <name>.png (preview render), "
          f"<name>.json (report); batch.json (summary).")
    sys.exit(status)


main()
