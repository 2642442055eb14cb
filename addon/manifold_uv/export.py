"""Export of parameterized meshes for game engines (glTF binary or FBX) with the packed atlas
`muv_atlas` as the first UV set.

Blender 3.4 cannot reorder UV maps, so each object is exported through a temporary copy whose
mesh keeps only the atlas; the copies, their meshes, materials and images are removed afterwards
and the selection, the active object and the original names are restored, whatever happened.

The baked atlas image MUV_Atlas_<object> is the copy's base colour (an Image Texture node on
the atlas UV into the Principled BSDF). The .glb embeds it as a PNG; the FBX embeds it too
(path_mode COPY with embed_textures), as the Video's Content, under the file name
<image>.png: its RelativeFilename is <stem>.fbm/<image>.png beside the exported file. The FBX
header stamps the creation time, so two exports of the same objects to the same path differ
only in CreationTimeStamp and CreationTime. The FBX writer derives object ids from Python's
string hashes, which change from one Blender session to the next.
"""
import os
import shutil

import bpy
import numpy as np

from . import mesh_io

ATLAS = mesh_io.PREFIX + "atlas"
FORMATS = (('GLB', "glTF Binary", "glTF 2.0 binary (.glb)"),
           ('FBX', "FBX", "Autodesk FBX (.fbx)"))
EXTENSIONS = {'GLB': ".glb", 'FBX': ".fbx"}


def atlas_image_name(obj_name):
    return f"MUV_Atlas_{obj_name}"


def _export_image(image, created):
    """A packed copy of `image` under its own name (the original is renamed meanwhile) and with
    the file name <name>.png, for the exporters to embed. A packed image keeps its packed bytes;
    one that is not (made by hand, never baked) is packed from its pixels."""
    name = image.name
    if image.packed_file is not None:
        copy = image.copy()
    else:
        width, height = image.size
        copy = bpy.data.images.new(f"muv_export_{name}", width, height, alpha=True,
                                   float_buffer=image.is_float)
        pixels = np.empty(width * height * 4, dtype=np.float32)
        image.pixels.foreach_get(pixels)
        copy.pixels.foreach_set(pixels)
    created["images"].append((copy, image, name))
    image.name = f"muv_export_original_{name}"
    copy.name = name
    if copy.packed_file is None:
        copy.pack()
    copy.filepath_raw = f"//{name}.png"
    return copy


def _atlas_material(obj_name, image):
    """A material showing `image` as base colour through the atlas UV map."""
    material = bpy.data.materials.new(f"MUV_Export_{obj_name}")
    material.use_nodes = True
    nodes, links = material.node_tree.nodes, material.node_tree.links
    bsdf = next(n for n in nodes if n.type == 'BSDF_PRINCIPLED')
    texture = nodes.new('ShaderNodeTexImage')
    texture.image = image
    uv = nodes.new('ShaderNodeUVMap')
    uv.uv_map = ATLAS
    links.new(uv.outputs['UV'], texture.inputs['Vector'])
    links.new(texture.outputs['Color'], bsdf.inputs['Base Color'])
    return material


def _export_mesh(obj, created):
    """A copy of obj's mesh with the atlas as its only UV map and without the muv_ layers."""
    mesh = obj.data.copy()
    created["meshes"].append(mesh)
    # By name: removing a UV map invalidates the Python references to the others.
    for name in [layer.name for layer in mesh.uv_layers if layer.name != ATLAS]:
        mesh.uv_layers.remove(mesh.uv_layers[name])
    for name in [a.name for a in mesh.attributes if a.name.startswith(mesh_io.PREFIX)
                 and a.name != ATLAS]:
        mesh.attributes.remove(mesh.attributes[name])
    mesh.uv_layers.active = mesh.uv_layers[ATLAS]
    image = bpy.data.images.get(atlas_image_name(obj.name))
    if image is not None:
        material = _atlas_material(obj.name, _export_image(image, created))
        created["materials"].append(material)
        mesh.materials.clear()
        mesh.materials.append(material)
    return mesh


def _write(format, path):
    """Runs Blender's exporter on the selected objects only; raises RuntimeError on failure."""
    if format == 'GLB':
        status = bpy.ops.export_scene.gltf(
            filepath=path, export_format='GLB', use_selection=True, export_texcoords=True,
            export_normals=True, export_materials='EXPORT', export_apply=False,
            export_animations=False, export_extras=False, export_cameras=False,
            export_lights=False, export_yup=True)
    else:
        status = bpy.ops.export_scene.fbx(
            filepath=path, use_selection=True, object_types={'MESH'},
            use_mesh_modifiers=False, bake_anim=False, path_mode='COPY', embed_textures=True)
    if status != {'FINISHED'}:
        raise RuntimeError(f"the {format} exporter returned {sorted(status)}")
    if not os.path.isfile(path) or os.path.getsize(path) == 0:
        raise RuntimeError(f"the {format} exporter wrote no file")


def export_objects(context, objects, filepath, format):
    """Writes `objects` (parameterized mesh objects) to `filepath` in `format` ('GLB' or 'FBX')
    through temporary copies. The file is written under its own name into the folder
    .<name>.muv_export next to `filepath` (a fixed name, so that the paths FBX records do not
    change from one export to the next) and moved into place only when complete. Raises
    RuntimeError or OSError on failure, leaving the scene and `filepath` as they were."""
    view_layer = context.view_layer
    selected = [o for o in view_layer.objects if o.select_get()]
    active = view_layer.objects.active
    names = {obj: obj.name for obj in objects}
    created = {"objects": [], "meshes": [], "materials": [], "images": []}
    target = os.path.abspath(filepath)
    scratch = os.path.join(os.path.dirname(target), f".{os.path.basename(target)}.muv_export")
    # Left over by an export that was killed.
    shutil.rmtree(scratch, ignore_errors=True)
    os.mkdir(scratch)
    try:
        for index, obj in enumerate(objects):
            mesh = _export_mesh(obj, created)
            # The copy takes the original's name so that the file names the objects as the
            # scene does; the original gets it back below.
            obj.name = f"muv_export_original_{index}"
            copy = bpy.data.objects.new(names[obj], mesh)
            created["objects"].append(copy)
            copy.name = names[obj]
            copy.matrix_world = obj.matrix_world.copy()
            context.scene.collection.objects.link(copy)
        for o in view_layer.objects:
            o.select_set(False)
        for copy in created["objects"]:
            copy.select_set(True)
        view_layer.objects.active = created["objects"][0]
        path = os.path.join(scratch, os.path.basename(target))
        _write(format, path)
        os.replace(path, target)
    finally:
        for copy in created["objects"]:
            bpy.data.objects.remove(copy)
        for mesh in created["meshes"]:
            bpy.data.meshes.remove(mesh)
        for material in created["materials"]:
            bpy.data.materials.remove(material)
        for copy, image, name in created["images"]:
            bpy.data.images.remove(copy)
            image.name = name
        for obj, name in names.items():
            obj.name = name
        for o in view_layer.objects:
            o.select_set(o in selected)
        view_layer.objects.active = active
        shutil.rmtree(scratch, ignore_errors=True)
