"""One batch job inside Blender (job.run_file starts it; not imported by the package):

    blender -b --factory-startup --python-exit-code 1 --python blender_job.py -- \
        --input FILE --out FOLDER --stem STEM [--texture-size N] [--render-size N]

imports the mesh (OBJ, PLY, glTF by Blender's importers, .blend by appending its mesh
objects, OFF through manifold_uv's native reader since Blender has no OFF importer),
parameterizes every mesh object, bakes the atlas textures, exports FOLDER/STEM.glb, renders
the blended checker preview to FOLDER/STEM.png, saves FOLDER/STEM.blend and writes the report
FOLDER/STEM.json (sorted keys). On failure it writes the reason to FOLDER/error.txt and exits 1.

Everything is fixed for reproducibility: a factory scene emptied of its objects, objects
handled by name, Cycles on the CPU with fixed samples and seed and no denoising or adaptive
sampling, no stamps, the render-time text chunks removed from the PNG. The fields named
"seconds" in the report are the only ones that vary between runs.
"""
import argparse
import importlib
import json
import math
import os
import sys
import time

import bpy
from mathutils import Vector

PACKAGE_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ERROR_FILE = "error.txt"
RENDER_SAMPLES = 16
RENDER_SEED = 0
DEFAULT_RENDER_SIZE = 512
DEFAULT_TEXTURE_SIZE = 1024
# Looking from the front right, somewhat above (Blender's z up).
VIEW_DIRECTION = Vector((1.0, -1.3, 0.9)).normalized()


class JobError(Exception):
    """A reason the file cannot be processed, worded for the batch report."""


def log(text):
    print("manifold_uv.batch: " + text, flush=True)


def package():
    """The add-on package this script belongs to, imported and registered."""
    sys.path.insert(0, os.path.dirname(PACKAGE_DIR))
    name = os.path.basename(PACKAGE_DIR)
    module = importlib.import_module(name)
    if not hasattr(bpy.types.Scene, "manifold_uv"):
        module.register()
    return name


def submodule(package_name, name):
    return importlib.import_module(f"{package_name}.{name}")


def empty_scene():
    """The factory scene without its cube, camera and light."""
    for collection in (bpy.data.objects, bpy.data.meshes, bpy.data.materials,
                       bpy.data.cameras, bpy.data.lights):
        for item in list(collection):
            collection.remove(item)


def _operator_error(error):
    """The report text of an operator's RuntimeError ('Error: ...' lines)."""
    lines = [line.strip() for line in str(error).splitlines() if line.strip()]
    return "; ".join(line[len("Error: "):] if line.startswith("Error: ") else line
                     for line in lines) or type(error).__name__


def import_file(package_name, path):
    """Brings the meshes of `path` into the scene; returns the mesh objects sorted by name."""
    ext = os.path.splitext(path)[1].lower()
    try:
        if ext == ".off":
            mesh_io = submodule(package_name, "mesh_io")
            native = submodule(package_name, "native")
            V, loop_vertices, face_sizes = native.load().read_mesh(path)
            name = os.path.splitext(os.path.basename(path))[0]
            mesh = mesh_io.new_mesh(name, V, loop_vertices, face_sizes)
            bpy.context.scene.collection.objects.link(bpy.data.objects.new(name, mesh))
        elif ext == ".obj":
            status = bpy.ops.wm.obj_import(filepath=path)
        elif ext == ".ply":
            status = bpy.ops.import_mesh.ply(filepath=path)
        elif ext in (".gltf", ".glb"):
            # glTF stores a vertex per distinct normal and UV; the map needs them welded.
            status = bpy.ops.import_scene.gltf(filepath=path, merge_vertices=True,
                                               import_shading='SMOOTH')
        elif ext == ".blend":
            with bpy.data.libraries.load(path, link=False) as (source, target):
                target.objects = list(source.objects)
            for obj in target.objects:
                if obj is not None and obj.type == 'MESH':
                    bpy.context.scene.collection.objects.link(obj)
        else:
            raise JobError(f"unsupported file type '{ext}'")
    except (RuntimeError, ValueError, OSError) as error:
        raise JobError(f"cannot read the file: {_operator_error(error)}") from error
    if ext in (".obj", ".ply", ".gltf", ".glb") and status != {'FINISHED'}:
        raise JobError(f"Blender's importer returned {sorted(status)}")
    # Objects linked from Python reach the view layer (and the selection) on its next update.
    bpy.context.view_layer.update()
    objects = sorted((o for o in bpy.context.scene.objects if o.type == 'MESH'),
                     key=lambda o: o.name)
    objects = [o for o in objects if len(o.data.polygons)]
    if not objects:
        raise JobError("the file holds no mesh with faces")
    return objects


def select(objects):
    view_layer = bpy.context.view_layer
    for obj in view_layer.objects:
        obj.select_set(obj in objects)
    view_layer.objects.active = objects[0] if objects else None


def parameterize(package_name, objects):
    """Maps every object (all or none written, as the Parameterize operator does); returns
    {object name: the map's report fields}."""
    operators = submodule(package_name, "operators")
    properties = submodule(package_name, "properties")
    core = operators.load_core()
    settings = bpy.context.scene.manifold_uv
    plans = []
    for obj in objects:
        try:
            plans.append(operators.plan_map(core, obj, settings))
        except ValueError as error:
            raise JobError(f"{obj.name}: {error}") from error
    settings.maps.clear()
    reports = {}
    for plan in plans:
        plan.write()
        properties.store_map(settings, plan.obj.name, plan.result, plan.uv_charts)
        fields = plan.result.to_dict()
        fields["uv_charts"] = plan.uv_charts
        reports[plan.obj.name] = fields
        log(operators.describe_map(plan.obj.name, plan.result, plan))
    return reports


def bake(package_name, objects):
    """Runs Bake Atlas Texture; returns {object name: what was baked}."""
    import numpy as np
    bake_module = submodule(package_name, "bake")
    select(objects)
    try:
        bpy.ops.manifold_uv.bake_atlas()
    except RuntimeError as error:
        raise JobError(_operator_error(error)) from error
    settings = bpy.context.scene.manifold_uv
    export = submodule(package_name, "export")
    reports = {}
    for obj in objects:
        image = bpy.data.images[export.atlas_image_name(obj.name)]
        width, height = image.size
        pixels = np.empty(width * height * 4, dtype=np.float32)
        image.pixels.foreach_get(pixels)
        rgb = pixels.reshape(-1, 4)[:, :3]
        background = np.asarray(bake_module.BACKGROUND[:3], dtype=np.float32)
        covered = np.any(rgb != background, axis=1).mean()
        reports[obj.name] = {"image": image.name, "size": [width, height],
                             "margin": bake_module.margin_pixels(settings.padding),
                             "samples": bake_module.SAMPLES, "packed": image.packed_file
                             is not None, "texels_filled": round(float(covered), 6)}
    return reports


def export_glb(objects, path):
    select(objects)
    try:
        bpy.ops.manifold_uv.export_game('EXEC_DEFAULT', filepath=path, format='GLB')
    except RuntimeError as error:
        raise JobError(_operator_error(error)) from error
    return {"file": os.path.basename(path), "format": "GLB", "bytes": os.path.getsize(path),
            "texcoord_0": "muv_atlas", "objects": [o.name for o in objects]}


def world_points(objects):
    """All vertices of `objects` in world space, (N, 3) float64."""
    import numpy
    blocks = []
    for o in objects:
        points = numpy.empty(len(o.data.vertices) * 3)
        o.data.vertices.foreach_get("co", points)
        matrix = numpy.array(o.matrix_world)
        blocks.append(points.reshape(-1, 3) @ matrix[:3, :3].T + matrix[:3, 3])
    return numpy.concatenate(blocks)


def frame(points, rotation, fov):
    """(centre, distance) of a camera with `rotation` (looking down its -Z) and field of view
    `fov` that just fits `points` (N, 3), with a 5% margin. Fitting the projected points
    instead of the bounding sphere keeps long, thin meshes from filling a corner of the frame."""
    import numpy
    axes = numpy.array(rotation.to_matrix())  # columns: camera x, y, z in world space
    local = points @ axes
    middle = (local.min(axis=0) + local.max(axis=0)) / 2
    centre = Vector(axes @ middle)
    local -= middle
    slope = math.tan(fov / 2) / 1.05
    # The camera sits at +z (it looks down -z); a point at depth z is (distance - z) away.
    distance = (numpy.maximum(abs(local[:, 0]), abs(local[:, 1])) / slope + local[:, 2]).max()
    return centre, max(float(distance), 1e-6), float(numpy.linalg.norm(local, axis=1).max())


def render_preview(package_name, objects, path, size):
    """Cycles render of the blended checker preview, framed on all objects."""
    png = submodule(package_name, "batch.png")
    select(objects)
    bpy.ops.manifold_uv.preview_charts(mode='CHECKER')
    scene = bpy.context.scene
    camera_data = bpy.data.cameras.new("MUV_Camera")
    camera = bpy.data.objects.new("MUV_Camera", camera_data)
    scene.collection.objects.link(camera)
    rotation = (-VIEW_DIRECTION).to_track_quat('-Z', 'Y')
    centre, distance, radius = frame(world_points(objects), rotation, camera_data.angle)
    camera.location = centre + VIEW_DIRECTION * distance
    camera.rotation_euler = rotation.to_euler()
    camera_data.clip_start = max(distance - 2 * radius, distance * 1e-3)
    camera_data.clip_end = distance + 2 * radius
    scene.camera = camera
    sun_data = bpy.data.lights.new("MUV_Sun", 'SUN')
    sun_data.energy = 3.0
    sun = bpy.data.objects.new("MUV_Sun", sun_data)
    sun.rotation_euler = (-Vector((0.5, -0.8, 1.0)).normalized()).to_track_quat(
        '-Z', 'Y').to_euler()
    scene.collection.objects.link(sun)
    if scene.world is None:
        scene.world = bpy.data.worlds.new("World")
    scene.world.use_nodes = False
    scene.world.color = (0.05, 0.05, 0.05)
    render = scene.render
    render.engine = 'CYCLES'
    scene.cycles.device = 'CPU'
    scene.cycles.samples = RENDER_SAMPLES
    scene.cycles.seed = RENDER_SEED
    scene.cycles.use_animated_seed = False
    scene.cycles.use_denoising = False
    scene.cycles.use_adaptive_sampling = False
    render.resolution_x = render.resolution_y = size
    render.resolution_percentage = 100
    render.film_transparent = False
    render.use_stamp = False
    for name in dir(render):
        if name.startswith("use_stamp_"):
            setattr(render, name, False)
    render.image_settings.file_format = 'PNG'
    render.image_settings.color_mode = 'RGB'
    render.image_settings.color_depth = '8'
    render.image_settings.compression = 90
    scene.view_settings.view_transform = 'Standard'
    render.filepath = path
    bpy.ops.render.render(write_still=True)
    if not os.path.isfile(path):
        raise JobError("the preview render wrote no PNG")
    png.strip_text(path)
    return {"file": os.path.basename(path), "engine": "CYCLES", "device": "CPU",
            "samples": RENDER_SAMPLES, "seed": RENDER_SEED, "size": [size, size],
            "material": "MUV_Preview (blended checkers)"}


def arguments(argv):
    parser = argparse.ArgumentParser(prog="blender_job.py")
    parser.add_argument("--input", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--stem", required=True)
    parser.add_argument("--texture-size", type=int, default=DEFAULT_TEXTURE_SIZE)
    parser.add_argument("--render-size", type=int, default=DEFAULT_RENDER_SIZE)
    return parser.parse_args(argv[argv.index("--") + 1:] if "--" in argv else [])


def run(args):
    start = time.perf_counter()
    package_name = package()
    empty_scene()
    settings = bpy.context.scene.manifold_uv
    settings.texture_size = args.texture_size
    objects = import_file(package_name, args.input)
    log(f"{args.input}: {len(objects)} mesh objects: " + ", ".join(o.name for o in objects))
    maps = parameterize(package_name, objects)
    baked = bake(package_name, objects)
    out = os.path.join(args.out, args.stem)
    exported = export_glb(objects, out + ".glb")
    log(f"exported {exported['bytes']} bytes to {out}.glb")
    rendered = render_preview(package_name, objects, out + ".png", args.render_size)
    log(f"rendered {out}.png")
    report = {
        "file": args.input,
        "objects": [{"name": o.name, "vertices": len(o.data.vertices),
                     "faces": len(o.data.polygons), "map": maps[o.name], "bake": baked[o.name]}
                    for o in objects],
        "export": exported,
        "render": rendered,
        "blend": os.path.basename(out + ".blend"),
    }
    select(objects)
    bpy.ops.wm.save_as_mainfile(filepath=out + ".blend", check_existing=False, compress=False)
    log(f"saved {out}.blend")
    report["seconds"] = round(time.perf_counter() - start, 3)
    with open(out + ".json", "w", encoding="utf-8") as f:
        json.dump(report, f, indent=2, sort_keys=True, allow_nan=False)
        f.write("\n")


def main():
    args = arguments(sys.argv)
    try:
        run(args)
    except Exception as error:  # every failure becomes the file's error in batch.json
        text = str(error) if isinstance(error, JobError) else f"{type(error).__name__}: {error}"
        with open(os.path.join(args.out, ERROR_FILE), "w", encoding="utf-8") as f:
            f.write(text + "\n")
        print("manifold_uv.batch: error: " + text, file=sys.stderr, flush=True)
        sys.exit(1)


if __name__ == "__main__":
    main()
