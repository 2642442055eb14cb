"""Export of parameterized meshes for game engines (glTF binary or FBX) with the packed atlas
`muv_atlas` as the first UV set.

Blender 3.4 cannot reorder UV maps, so each object is exported through a temporary copy whose
mesh keeps only the atlas; the copies, their meshes and materials are removed afterwards and
the selection, the active object and the original names are restored, whatever happened.
"""
import os
import shutil
import tempfile

import bpy

from . import mesh_io

ATLAS = mesh_io.PREFIX + "atlas"
FORMATS = (('GLB', "glTF Binary", "glTF 2.0 binary (.glb)"),
           ('FBX', "FBX", "Autodesk FBX (.fbx)"))
EXTENSIONS = {'GLB': ".glb", 'FBX': ".fbx"}


def atlas_image_name(obj_name):
    return f"MUV_Atlas_{obj_name}"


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
        material = _atlas_material(obj.name, image)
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
            use_mesh_modifiers=False, bake_anim=False, path_mode='AUTO')
    if status != {'FINISHED'}:
        raise RuntimeError(f"the {format} exporter returned {sorted(status)}")
    if not os.path.isfile(path) or os.path.getsize(path) == 0:
        raise RuntimeError(f"the {format} exporter wrote no file")


def export_objects(context, objects, filepath, format):
    """Writes `objects` (parameterized mesh objects) to `filepath` in `format` ('GLB' or 'FBX')
    through temporary copies. The file is written next to `filepath` under a temporary name and
    renamed into place only when complete. Raises RuntimeError or OSError on failure, leaving
    the scene and `filepath` as they were."""
    view_layer = context.view_layer
    selected = [o for o in view_layer.objects if o.select_get()]
    active = view_layer.objects.active
    names = {obj: obj.name for obj in objects}
    created = {"objects": [], "meshes": [], "materials": []}
    folder = os.path.dirname(os.path.abspath(filepath))
    scratch = tempfile.mkdtemp(prefix=".muv_export_", dir=folder)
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
        path = os.path.join(scratch, "export" + EXTENSIONS[format])
        _write(format, path)
        os.replace(path, os.path.abspath(filepath))
    finally:
        for copy in created["objects"]:
            bpy.data.objects.remove(copy)
        for mesh in created["meshes"]:
            bpy.data.meshes.remove(mesh)
        for material in created["materials"]:
            bpy.data.materials.remove(material)
        for obj, name in names.items():
            obj.name = name
        for o in view_layer.objects:
            o.select_set(o in selected)
        view_layer.objects.active = active
        shutil.rmtree(scratch, ignore_errors=True)
