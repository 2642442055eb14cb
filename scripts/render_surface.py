"""Renders what the §7 operators of the add-on make (surface_ops.py) into docs/images/, for
docs/surface_algorithms.md: points on Blender's torus and on CGAL's eight.off (genus 2),
equal-area regions on the torus and on a sphere, curvature lines on the torus, curvature
segments on CGAL's knot.off.

Run from the repository root, after building the native module:

    blender -b --factory-startup --python-exit-code 1 --python scripts/render_surface.py -- [OUTDIR [PICTURE...]]

PICTURE is one of points_torus, points_eight, regions_torus, regions_sphere, lines_torus,
segments_knot (default: all), written as surface_<PICTURE>.png.

Workbench engine, no dithering, no stamps: the same input gives the same bytes. The CGAL
meshes need tests/data/cgal (tests/cgal_data.py extracts them). eight.off's points take a few
minutes (the genus-2 atlas has many charts); they are shown on its smooth surface, where they
lie.
"""
import os
import sys

import addon_utils
import bpy
import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
for folder in (os.path.join(REPO, "addon"), os.path.join(REPO, "tests"),
               os.path.join(REPO, "scripts")):
    sys.path.insert(0, folder)

import scene_camera  # noqa: E402  (from scripts/, just put on the path)

WIDTH, HEIGHT = 800, 600
SURFACE_GREY = (0.8, 0.8, 0.8, 1.0)
POINT_RED = (0.85, 0.1, 0.05, 1.0)
# Tableau 10 (sRGB) for ids, cycled by id; neighbouring ids usually differ in colour.
PALETTE_SRGB = np.array([
    (0x4E, 0x79, 0xA7), (0xF2, 0x8E, 0x2B), (0xE1, 0x57, 0x59), (0x76, 0xB7, 0xB2),
    (0x59, 0xA1, 0x4F), (0xED, 0xC9, 0x48), (0xB0, 0x7A, 0xA1), (0xFF, 0x9D, 0xA7),
    (0x9C, 0x75, 0x5F), (0xBA, 0xB0, 0xAC)]) / 255.0
PALETTE = np.where(PALETTE_SRGB <= 0.04045, PALETTE_SRGB / 12.92,
                   ((PALETTE_SRGB + 0.055) / 1.055) ** 2.4)


def clear():
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    for collection in (bpy.data.meshes, bpy.data.curves, bpy.data.materials,
                       bpy.data.cameras):
        for block in list(collection):
            collection.remove(block)
    bpy.context.scene.manifold_uv.surface.clear()


def setup(scene, colour_type):
    scene.render.engine = 'BLENDER_WORKBENCH'
    scene.render.resolution_x, scene.render.resolution_y = WIDTH, HEIGHT
    scene.render.resolution_percentage = 100
    scene.render.image_settings.file_format = 'PNG'
    scene.render.image_settings.color_mode = 'RGB'
    scene.render.image_settings.compression = 90
    scene.render.dither_intensity = 0.0
    for key in dir(scene.render):
        if key.startswith("use_stamp"):
            setattr(scene.render, key, False)
    scene.display.render_aa = '16'
    scene.display.shading.light = 'STUDIO'
    scene.display.shading.studio_light = "paint.sl"
    scene.display.shading.color_type = colour_type
    scene.display.shading.show_object_outline = True
    scene.display.shading.object_outline_color = (0.1, 0.1, 0.1)
    scene.view_settings.view_transform = 'Standard'
    scene.view_settings.look = 'None'
    if scene.world is None:
        scene.world = bpy.data.worlds.new("World")
    scene.world.color = (1.0, 1.0, 1.0)


def material(name, colour):
    m = bpy.data.materials.new(name)
    m.diffuse_color = colour
    return m


def select(obj):
    for other in bpy.context.view_layer.objects:
        other.select_set(False)
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj


def add_torus(major_segments=48, minor_segments=24):
    bpy.ops.mesh.primitive_torus_add(major_segments=major_segments, minor_segments=minor_segments,
                                     major_radius=1.5, minor_radius=0.5)
    obj = bpy.context.active_object
    bpy.ops.object.shade_smooth()
    return obj


def add_cgal(name):
    import cgal_data
    from manifold_uv import mesh_io, native
    V, loops, sizes = native.load().read_mesh(cgal_data.mesh_path(name))
    mesh = mesh_io.new_mesh(name.replace(".off", ""), V, loops, sizes)
    obj = bpy.data.objects.new(mesh.name, mesh)
    bpy.context.scene.collection.objects.link(obj)
    select(obj)
    return obj


def write(scene, outdir, name):
    scene.render.filepath = os.path.join(outdir, name)
    bpy.ops.render.render(write_still=True)
    print("wrote " + scene.render.filepath)


def neighbour_colours(mesh, ids):
    """A palette index per id such that ids of faces sharing an edge differ where the palette
    allows (greedy, in id order, so the same ids give the same colours)."""
    sizes = np.empty(len(mesh.polygons), dtype=np.int32)
    mesh.polygons.foreach_get("loop_total", sizes)
    edges = np.empty(len(mesh.loops), dtype=np.int32)
    mesh.loops.foreach_get("edge_index", edges)
    loop_id = np.repeat(ids, sizes)
    order = np.argsort(edges, kind="stable")
    e, i = edges[order], loop_id[order]
    pair = e[1:] == e[:-1]  # the two loops of an interior edge, side by side
    a, b = i[:-1][pair], i[1:][pair]
    touching = {}
    for x, y in zip(a.tolist(), b.tolist()):
        if x != y:
            touching.setdefault(x, set()).add(y)
            touching.setdefault(y, set()).add(x)
    colour = {}
    for x in sorted(set(ids.tolist())):
        used = {colour[y] for y in touching.get(x, ()) if y in colour}
        free = [c for c in range(len(PALETTE)) if c not in used]
        colour[x] = free[0] if free else x % len(PALETTE)
    return np.array([colour[x] for x in ids.tolist()], dtype=np.int64)


def colour_faces(obj, attribute, neighbours_differ=False):
    """A corner colour attribute from the INT face attribute `attribute` (palette by id, or
    with neighbours_differ by a colouring in which touching ids differ)."""
    from manifold_uv import mesh_io
    mesh = obj.data
    ids = mesh_io.read_face_values(mesh, attribute, np.int32)
    sizes = np.empty(len(mesh.polygons), dtype=np.int32)
    mesh.polygons.foreach_get("loop_total", sizes)
    index = neighbour_colours(mesh, ids) if neighbours_differ else ids % len(PALETTE)
    rgba = np.ones((len(mesh.loops), 4), dtype=np.float32)
    rgba[:, :3] = PALETTE[np.repeat(index, sizes)]
    colours = mesh.color_attributes.new("id_colour", 'FLOAT_COLOR', 'CORNER')
    colours.data.foreach_set("color", rgba.ravel())
    mesh.color_attributes.active_color = colours


def points_picture(scene, outdir, source, spacing, name, direction, on_smooth=False):
    """The points over the source mesh, or with on_smooth over its smooth surface (where the
    points lie; it strays from the mesh where issue 6 is open)."""
    setup(scene, 'MATERIAL')
    source.data.materials.append(material("Surface", SURFACE_GREY))
    select(source)
    shown = source
    if on_smooth:
        scene.manifold_uv.smooth_density = 3
        assert bpy.ops.manifold_uv.smooth_surface() == {'FINISHED'}
        shown = bpy.data.objects[source.name + "_smooth"]
        shown.data.materials[0].diffuse_color = SURFACE_GREY
        source.hide_render = True
        select(source)
    scene.manifold_uv.points_spacing = spacing
    assert bpy.ops.manifold_uv.distribute_points() == {'FINISHED'}
    cloud = bpy.data.objects[source.name + "_points"]
    # A small sphere at every point: the cloud instances its child at its vertices.
    bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=2, radius=0.12 * cloud["spacing"])
    dot = bpy.context.active_object
    bpy.ops.object.shade_smooth()
    dot.data.materials.append(material("Point", POINT_RED))
    dot.parent = cloud
    cloud.instance_type = 'VERTS'
    scene_camera.look_at(scene, shown, direction)
    write(scene, outdir, name)


def regions_torus(scene, outdir):
    setup(scene, 'VERTEX')
    torus = add_torus(96, 48)  # faces take one region each: finer faces, rounder regions
    scene.manifold_uv.regions_spacing = 0.15
    assert bpy.ops.manifold_uv.equal_area_regions() == {'FINISHED'}
    colour_faces(torus, "muv_region", neighbours_differ=True)
    scene_camera.look_at(scene, torus, (0, -1, 0.9))
    write(scene, outdir, "surface_regions_torus.png")


def regions_sphere(scene, outdir):
    setup(scene, 'VERTEX')
    bpy.ops.mesh.primitive_uv_sphere_add(segments=128, ring_count=64, radius=1.0)
    sphere = bpy.context.active_object
    bpy.ops.object.shade_smooth()
    scene.manifold_uv.regions_spacing = 0.15
    assert bpy.ops.manifold_uv.equal_area_regions() == {'FINISHED'}
    colour_faces(sphere, "muv_region", neighbours_differ=True)
    scene_camera.look_at(scene, sphere, (0.6, -1, 0.5))
    write(scene, outdir, "surface_regions_sphere.png")


def lines_torus(scene, outdir):
    setup(scene, 'MATERIAL')
    torus = add_torus()
    torus.data.materials.append(material("Surface", SURFACE_GREY))
    scene.manifold_uv.lines_spacing = 0.04
    assert bpy.ops.manifold_uv.curvature_lines() == {'FINISHED'}
    lines = bpy.data.objects["Torus_lines"]
    lines.data.bevel_depth = 0.025 * lines["spacing"]
    lines.data.bevel_resolution = 2
    scene_camera.look_at(scene, torus, (0, -1, 0.9))
    write(scene, outdir, "surface_lines_torus.png")


def segments_knot(scene, outdir):
    setup(scene, 'VERTEX')
    knot = add_cgal("knot.off")
    bpy.ops.object.shade_smooth()
    assert bpy.ops.manifold_uv.curvature_segments() == {'FINISHED'}
    colour_faces(knot, "muv_segment")
    scene_camera.look_at(scene, knot, (1, -1, 0.4))
    write(scene, outdir, "surface_segments_knot.png")


PICTURES = {
    "points_torus": lambda scene, outdir: points_picture(
        scene, outdir, add_torus(), 0.05, "surface_points_torus.png", (0, -1, 0.9)),
    "points_eight": lambda scene, outdir: points_picture(
        scene, outdir, add_cgal("eight.off"), 0.1, "surface_points_eight.png", (0.25, -1, 0.35),
        on_smooth=True),
    "regions_torus": regions_torus,
    "regions_sphere": regions_sphere,
    "lines_torus": lines_torus,
    "segments_knot": segments_knot,
}


def main():
    args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    outdir = os.path.abspath(args[0]) if args else os.path.join(REPO, "docs", "images")
    names = args[1:] or list(PICTURES)
    unknown = [n for n in names if n not in PICTURES]
    if unknown:
        sys.exit(f"error: unknown picture {unknown[0]}; expected one of {', '.join(PICTURES)}")
    os.makedirs(outdir, exist_ok=True)
    addon_utils.enable("manifold_uv", default_set=True)
    scene = bpy.context.scene
    scene.manifold_uv.smooth_method = 'SPLINE'
    for name in names:
        clear()
        PICTURES[name](scene, outdir)


main()
