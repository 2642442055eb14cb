"""Bake Atlas Texture: the blended multi-chart preview colour rendered into one image on the
packed atlas `muv_atlas`, by a Cycles EMIT bake on the CPU.

Each object is baked through a temporary copy (its mesh copied, modifiers dropped, one
emission material computing the preview colour of materials.colour), so the object, its
materials and the scene settings are left as they were; only the image
MUV_Atlas_<object> (export.atlas_image_name) is new or overwritten. Texels no triangle covers
stay BACKGROUND, except for the bake margin, which extends each island's border texels
outward by `margin` pixels so that filtering and mip-mapping near a seam read the island's
own colour rather than its neighbour's or the background. The image is packed into the .blend,
and Export for Game Engine embeds it in the .glb as the base colour on TEXCOORD_0.
"""
import bpy
import numpy as np

from . import export, materials, mesh_io

ATLAS = mesh_io.PREFIX + "atlas"
BACKGROUND = (0.0, 0.0, 0.0, 1.0)
# A few samples anti-alias the checker edges; fixed samples and seed make re-bakes identical.
SAMPLES = 4
SEED = 0


def margin_pixels(padding):
    """The bake margin for islands `padding` pixels apart: each island fills the whole gap
    (neighbouring fills meet half-way, each texel taking its nearest island's colour)."""
    return max(int(padding), 1)


def atlas_image(obj_name, size):
    """The object's atlas image, `size` by `size`, cleared to BACKGROUND (created if absent;
    an existing image is reused, so materials that show it keep showing it)."""
    name = export.atlas_image_name(obj_name)
    image = bpy.data.images.get(name)
    if image is None:
        image = bpy.data.images.new(name, size, size, alpha=False)
    else:
        if image.packed_file is not None:
            image.unpack(method='REMOVE')
        image.source = 'GENERATED'
        image.generated_width, image.generated_height = size, size
    image.generated_color = BACKGROUND
    # Nothing in the scene shows the atlas yet; without a fake user a saved .blend drops it.
    image.use_fake_user = True
    image.pixels.foreach_set(np.tile(np.asarray(BACKGROUND, np.float32), size * size))
    return image


def _bake_material(mesh, image):
    """Emission of the blended preview colour, with `image` as the active (bake target) node."""
    material = bpy.data.materials.new("MUV_Bake")
    material.use_nodes = True
    tree = material.node_tree
    tree.nodes.clear()
    output = tree.nodes.new("ShaderNodeOutputMaterial")
    emission = tree.nodes.new("ShaderNodeEmission")
    tree.links.new(emission.outputs["Emission"], output.inputs["Surface"])
    socket = materials.colour(tree, mesh, 'CHECKER')
    if socket is not None:
        tree.links.new(socket, emission.inputs["Color"])
    target = tree.nodes.new("ShaderNodeTexImage")
    target.image = image
    uv = tree.nodes.new("ShaderNodeUVMap")
    uv.uv_map = ATLAS
    tree.links.new(uv.outputs["UV"], target.inputs["Vector"])
    tree.nodes.active = target
    return material


class _SceneSettings:
    """Saves and restores the render and bake settings the bake changes."""

    FIELDS = (("render", "engine"), ("cycles", "device"), ("cycles", "samples"),
              ("cycles", "seed"), ("cycles", "use_denoising"),
              ("cycles", "use_adaptive_sampling"), ("cycles", "bake_type"),
              ("render.bake", "margin"), ("render.bake", "margin_type"),
              ("render.bake", "use_clear"), ("render.bake", "target"))

    def __init__(self, scene):
        self.scene = scene
        self.saved = [(owner, name, getattr(self._owner(owner), name))
                      for owner, name in self.FIELDS]

    def _owner(self, path):
        owner = self.scene
        for part in path.split("."):
            owner = getattr(owner, part)
        return owner

    def restore(self):
        for owner, name, value in self.saved:
            setattr(self._owner(owner), name, value)


def bake_objects(context, objects, size, margin, log=None):
    """Bakes each of `objects` (parameterized mesh objects in object mode) into its atlas image
    of `size` pixels a side with a margin of `margin` pixels, and packs the images.

    Returns {object name: image}. Raises RuntimeError when Cycles refuses the bake, leaving
    the scene's objects, selection and settings as they were. Cost: one Cycles bake of
    size² texels × SAMPLES per object.
    """
    scene = context.scene
    view_layer = context.view_layer
    selected = [o for o in view_layer.objects if o.select_get()]
    active = view_layer.objects.active
    settings = _SceneSettings(scene)
    created = {"objects": [], "meshes": [], "materials": []}
    images = {}
    try:
        scene.render.engine = 'CYCLES'
        scene.cycles.device = 'CPU'
        scene.cycles.samples = SAMPLES
        scene.cycles.seed = SEED
        scene.cycles.use_denoising = False
        scene.cycles.use_adaptive_sampling = False
        scene.cycles.bake_type = 'EMIT'
        scene.render.bake.margin = margin
        scene.render.bake.margin_type = 'EXTEND'
        scene.render.bake.use_clear = False
        scene.render.bake.target = 'IMAGE_TEXTURES'
        for obj in objects:
            image = atlas_image(obj.name, size)
            mesh = obj.data.copy()
            created["meshes"].append(mesh)
            mesh.uv_layers.active = mesh.uv_layers[ATLAS]
            material = _bake_material(mesh, image)
            created["materials"].append(material)
            mesh.materials.clear()
            mesh.materials.append(material)
            copy = bpy.data.objects.new(f"MUV_Bake_{obj.name}", mesh)
            created["objects"].append(copy)
            copy.matrix_world = obj.matrix_world.copy()
            scene.collection.objects.link(copy)
            for o in view_layer.objects:
                o.select_set(False)
            copy.select_set(True)
            view_layer.objects.active = copy
            status = bpy.ops.object.bake(type='EMIT', margin=margin, margin_type='EXTEND',
                                         use_clear=False, target='IMAGE_TEXTURES',
                                         uv_layer=ATLAS)
            if status != {'FINISHED'}:
                raise RuntimeError(f"{obj.name}: the Cycles bake returned {sorted(status)}")
            image.pack()
            images[obj.name] = image
            if log is not None:
                log(f"{obj.name}: baked {size}x{size} with a {margin} px margin into "
                    f"{image.name}")
    finally:
        for copy in created["objects"]:
            bpy.data.objects.remove(copy)
        for mesh in created["meshes"]:
            bpy.data.meshes.remove(mesh)
        for material in created["materials"]:
            bpy.data.materials.remove(material)
        settings.restore()
        for o in view_layer.objects:
            o.select_set(o in selected)
        view_layer.objects.active = active
    return images
