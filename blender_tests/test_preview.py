"""Preview Charts: the MUV_Preview material's node graph, and that it renders headless with
Cycles (CPU, denoising off: Debian's Blender has no OpenImageDenoise) to a non-uniform PNG.

Set MANIFOLD_UV_PREVIEW_PNG to a path to also render a 512² checker-blended torus there."""
import math
import os
import tempfile
import unittest

import bpy
import numpy as np

import helpers
from manifold_uv import operators


def reset():
    helpers.reset_scene()
    bpy.context.scene.manifold_uv.maps.clear()
    for material in list(bpy.data.materials):
        bpy.data.materials.remove(material)
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    for data in list(bpy.data.cameras) + list(bpy.data.lights):
        (bpy.data.cameras if isinstance(data, bpy.types.Camera) else bpy.data.lights).remove(data)


def parameterized_torus(**options):
    bpy.ops.mesh.primitive_torus_add(**options)
    torus = bpy.context.active_object
    assert bpy.ops.manifold_uv.parameterize() == {'FINISHED'}
    return torus


def render(path, size, samples):
    """Renders the scene with Cycles on the CPU, denoising off, to the PNG `path`; returns
    the pixels (size, size, 4)."""
    scene = bpy.context.scene
    scene.render.engine = 'CYCLES'
    scene.cycles.device = 'CPU'
    scene.cycles.samples = samples
    scene.cycles.use_denoising = False
    scene.render.resolution_x = scene.render.resolution_y = size
    scene.render.resolution_percentage = 100
    scene.render.image_settings.file_format = 'PNG'
    scene.render.filepath = path
    camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    scene.collection.objects.link(camera)
    camera.location = (0.0, -4.2, 3.4)
    camera.rotation_euler = (math.radians(51), 0.0, 0.0)
    scene.camera = camera
    sun = bpy.data.objects.new("Sun", bpy.data.lights.new("Sun", 'SUN'))
    sun.data.energy = 3.0
    sun.rotation_euler = (math.radians(30), math.radians(20), 0.0)
    scene.collection.objects.link(sun)
    bpy.ops.render.render(write_still=True)
    image = bpy.data.images.load(path)
    pixels = np.array(image.pixels[:]).reshape(size, size, 4)
    bpy.data.images.remove(image)
    return pixels


class PreviewTest(unittest.TestCase):
    def setUp(self):
        reset()

    def test_checker_graph_blends_every_chart(self):
        bpy.ops.mesh.primitive_torus_add()
        torus = bpy.context.active_object
        torus.data.uv_layers.new(name="Mine1")
        torus.data.uv_layers.new(name="Mine2")
        self.assertEqual(bpy.ops.manifold_uv.parameterize(), {'FINISHED'})
        self.assertEqual(bpy.ops.manifold_uv.preview_charts(mode='CHECKER'), {'FINISHED'})
        material = torus.active_material
        self.assertEqual(material.name, "MUV_Preview")
        nodes = material.node_tree.nodes
        checkers = [n for n in nodes if n.bl_idname == "ShaderNodeTexChecker"]
        self.assertEqual(len(checkers), 9)
        uv_nodes = sorted(n.uv_map for n in nodes if n.bl_idname == "ShaderNodeUVMap")
        attributes = sorted(n.attribute_name for n in nodes if n.bl_idname == "ShaderNodeAttribute")
        # 8 - 3 - 1 = 4 charts are UV maps (the torus brings UVMap), 5 are FLOAT2 attributes.
        self.assertEqual(uv_nodes, [f"muv_chart_{c}" for c in range(4)])
        self.assertEqual(attributes, sorted([f"muv_blend_{c}" for c in range(9)] +
                                            [f"muv_chart_{c}" for c in range(4, 9)]))
        # Each checker reaches the shader through a multiply by its chart's weight.
        links = material.node_tree.links
        for checker in checkers:
            (link,) = [lk for lk in links if lk.from_node == checker]
            self.assertEqual(link.to_node.blend_type, 'MULTIPLY')
            (weight,) = [lk.from_node for lk in links
                         if lk.to_node == link.to_node and lk.to_socket.name == "Color2"]
            self.assertTrue(weight.attribute_name.startswith("muv_blend_"))
        adds = [n for n in nodes if n.bl_idname == "ShaderNodeMixRGB" and n.blend_type == 'ADD']
        self.assertEqual(len(adds), 8)

    def test_rebuild_replaces_the_material(self):
        torus = parameterized_torus(major_segments=24, minor_segments=8)
        bpy.ops.manifold_uv.preview_charts(mode='CHECKER')
        bpy.ops.manifold_uv.preview_charts(mode='PARTITION')
        self.assertEqual([m.name for m in bpy.data.materials], ["MUV_Preview"])
        self.assertEqual(len(torus.material_slots), 1)
        names = {n.bl_idname for n in torus.active_material.node_tree.nodes}
        self.assertNotIn("ShaderNodeTexChecker", names)
        self.assertIn("ShaderNodeCombineColor", names)
        attribute = [n for n in torus.active_material.node_tree.nodes
                     if n.bl_idname == "ShaderNodeAttribute"]
        self.assertEqual([n.attribute_name for n in attribute], ["muv_partition"])

    def test_own_materials_stay_on_the_mesh(self):
        bpy.ops.mesh.primitive_torus_add(major_segments=24, minor_segments=8)
        torus = bpy.context.active_object
        mine = bpy.data.materials.new("Mine")
        torus.data.materials.append(mine)
        bpy.ops.manifold_uv.parameterize()
        bpy.ops.manifold_uv.preview_charts(mode='CHECKER')
        self.assertEqual(list(torus.data.materials), [mine])
        self.assertEqual(torus.material_slots[0].link, 'OBJECT')
        self.assertEqual(torus.material_slots[0].material.name, "MUV_Preview")

    def test_unparameterized_mesh_is_refused(self):
        bpy.ops.mesh.primitive_torus_add(major_segments=24, minor_segments=8)
        self.assertFalse(bpy.ops.manifold_uv.preview_charts.poll())
        fake = helpers.Reports()
        fake.mode = 'CHECKER'
        self.assertEqual(operators.MANIFOLD_UV_OT_preview_charts.execute(fake, bpy.context),
                         {'CANCELLED'})
        self.assertIn("Parameterize", fake.reports[0][1])
        self.assertEqual(len(bpy.data.materials), 0)

    def test_renders_are_not_uniform(self):
        bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=3, location=(-1.2, 0, 0), radius=0.8)
        bpy.ops.manifold_uv.parameterize()
        bpy.ops.manifold_uv.preview_charts(mode='CHECKER')
        sphere = bpy.context.active_object
        torus = parameterized_torus(major_segments=32, minor_segments=12, location=(1.2, 0, 0),
                                    major_radius=0.8, minor_radius=0.3)
        for mode in ('CHECKER', 'PARTITION'):
            with self.subTest(mode=mode):
                helpers.select_only(sphere, torus)
                self.assertEqual(bpy.ops.manifold_uv.preview_charts(mode=mode), {'FINISHED'})
                with tempfile.TemporaryDirectory() as folder:
                    path = os.path.join(folder, f"preview_{mode.lower()}.png")
                    pixels = render(path, 64, 8)
                    self.assertTrue(os.path.getsize(path) > 0)
                for obj in ("Camera", "Sun"):
                    bpy.data.objects.remove(bpy.data.objects[obj])
                rgb = pixels[:, :, :3]
                # Not uniform: the objects differ from the background, and inside them the
                # colours vary (checkers or partition hues), beyond the shading.
                self.assertGreater(rgb.std(), 0.02)
                saturation = rgb.max(axis=2) - rgb.min(axis=2)
                self.assertGreater(np.count_nonzero(saturation > 0.1), 30)
                print(f"\n  {mode}: colour std {rgb.std():.3f}, saturated pixels "
                      f"{np.count_nonzero(saturation > 0.1)} of {64 * 64}")

    @unittest.skipUnless(os.environ.get("MANIFOLD_UV_PREVIEW_PNG"), "no preview path asked for")
    def test_render_torus_preview(self):
        parameterized_torus(major_segments=64, minor_segments=24, major_radius=1.0,
                            minor_radius=0.4)
        self.assertEqual(bpy.ops.manifold_uv.preview_charts(mode='CHECKER'), {'FINISHED'})
        path = os.environ["MANIFOLD_UV_PREVIEW_PNG"]
        pixels = render(path, 512, 32)
        self.assertTrue(os.path.exists(path))
        self.assertGreater(pixels[:, :, :3].std(), 0.02)


if __name__ == "__main__":
    unittest.main()
