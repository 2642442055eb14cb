"""Renders the Gaussian-curvature colours of Generate Smooth Surface (the paper's Fig. 7: blue
where the curvature is about 0, red positive, green negative) into docs/images/.

Run from the repository root, after building the native module:

    blender -b --factory-startup --python scripts/render_smooth.py -- [OUTDIR]

It makes Blender's torus and CGAL's knot.off (genus 1; needs tests/data/cgal, see
tests/cgal_data.py), runs bpy.ops.manifold_uv.smooth_surface on each and renders the smooth
object with Cycles on the CPU (denoising off: Debian's Blender has no OpenImageDenoise).
"""
import math
import os
import sys

import addon_utils
import bpy
from mathutils import Vector

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
for folder in (os.path.join(REPO, "addon"), os.path.join(REPO, "tests"),
               os.path.join(REPO, "scripts")):
    sys.path.insert(0, folder)

import scene_camera  # noqa: E402  (from scripts/, just put on the path)
from manifold_uv.batch import png  # noqa: E402

WIDTH, HEIGHT, SAMPLES = 640, 480, 32


def clear():
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    for mesh in list(bpy.data.meshes):
        bpy.data.meshes.remove(mesh)


def setup(scene):
    scene.render.engine = 'CYCLES'
    scene.cycles.device = 'CPU'
    scene.cycles.samples = SAMPLES
    scene.cycles.use_denoising = False
    scene.cycles.seed = 0
    scene.render.resolution_x, scene.render.resolution_y = WIDTH, HEIGHT
    scene.render.resolution_percentage = 100
    scene.render.image_settings.file_format = 'PNG'
    scene.render.image_settings.color_mode = 'RGB'
    if scene.world is None:
        scene.world = bpy.data.worlds.new("World")
    scene.world.use_nodes = True
    scene.world.node_tree.nodes["Background"].inputs["Color"].default_value = (1, 1, 1, 1)
    scene.world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.6
    scene.view_settings.view_transform = 'Standard'


def frame(scene, obj, direction):
    """A camera looking at the object's bounding box along -direction, and a sun behind it."""
    d = scene_camera.look_at(scene, obj, direction)
    sun = bpy.data.objects.new("Sun", bpy.data.lights.new("Sun", 'SUN'))
    sun.data.energy = 3.0
    sun.rotation_euler = (-d + Vector((0.3, 0.2, 0.4))).to_track_quat('-Z', 'Y').to_euler()
    scene.collection.objects.link(sun)


def render(scene, source, direction, path):
    for obj in bpy.context.view_layer.objects:
        obj.select_set(False)
    source.select_set(True)
    bpy.context.view_layer.objects.active = source
    assert bpy.ops.manifold_uv.smooth_surface() == {'FINISHED'}
    made = bpy.data.objects[source.name + "_smooth"]
    source.hide_render = True
    frame(scene, made, direction)
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)
    png.strip_text(path)  # no render date in the file: a re-run is byte-identical
    print("wrote " + path)


def main():
    args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    outdir = os.path.abspath(args[0]) if args else os.path.join(REPO, "docs", "images")
    os.makedirs(outdir, exist_ok=True)
    addon_utils.enable("manifold_uv", default_set=True)
    scene = bpy.context.scene
    setup(scene)
    clear()
    bpy.ops.mesh.primitive_torus_add(major_segments=48, minor_segments=24, major_radius=1.5,
                                     minor_radius=0.5)
    render(scene, bpy.context.active_object, (0.0, -1.0, 0.8),
           os.path.join(outdir, "smooth_torus_gaussian.png"))
    clear()
    import cgal_data
    from manifold_uv import mesh_io, native
    V, loops, sizes = native.load().read_mesh(cgal_data.mesh_path("knot.off"))
    mesh = mesh_io.new_mesh("knot", V, loops, sizes)
    knot = bpy.data.objects.new("knot", mesh)
    scene.collection.objects.link(knot)
    render(scene, knot, (1.0, -1.0, 0.4), os.path.join(outdir, "smooth_knot_gaussian.png"))


main()
