"""The add-on registers its classes and scene settings, and unregisters without leftovers."""
import os
import unittest

import addon_utils
import bpy

import helpers
import manifold_uv

CLASS_NAMES = ("MANIFOLD_UV_OT_analyze", "MANIFOLD_UV_PT_view3d", "MANIFOLD_UV_PT_image_editor")


def property_groups():
    from manifold_uv import properties
    return properties.CLASSES


class RegisterTest(unittest.TestCase):
    def setUp(self):
        helpers.reset_scene()

    def assert_registered(self):
        for name in CLASS_NAMES:
            self.assertTrue(hasattr(bpy.types, name), name + " is not registered")
        for cls in property_groups():
            self.assertTrue(cls.is_registered, cls.__name__ + " is not registered")
        self.assertEqual(bpy.types.Scene.bl_rna.properties["manifold_uv"].fixed_type.identifier,
                         "MANIFOLD_UV_PG_settings")
        self.assertIn("manifold_uv", bpy.types.Scene.bl_rna.properties)
        self.assertEqual(bpy.ops.manifold_uv.analyze.get_rna_type().identifier,
                         "MANIFOLD_UV_OT_analyze")
        self.assertEqual(bpy.context.scene.manifold_uv.cap_holes, 'AUTO')

    def test_registered(self):
        self.assert_registered()
        operator = bpy.types.MANIFOLD_UV_OT_analyze
        self.assertEqual(operator.bl_label, "Analyze Topology")
        self.assertEqual(set(operator.bl_options), {'REGISTER', 'UNDO'})
        spaces = {bpy.types.MANIFOLD_UV_PT_view3d.bl_space_type,
                  bpy.types.MANIFOLD_UV_PT_image_editor.bl_space_type}
        self.assertEqual(spaces, {'VIEW_3D', 'IMAGE_EDITOR'})
        for panel in (bpy.types.MANIFOLD_UV_PT_view3d, bpy.types.MANIFOLD_UV_PT_image_editor):
            self.assertEqual(panel.bl_region_type, 'UI')
            self.assertEqual(panel.bl_category, "Manifold UV")

    def test_enabled_from_the_repository(self):
        root = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "addon")
        self.assertTrue(os.path.abspath(manifold_uv.__file__).startswith(root + os.sep))
        is_enabled, is_loaded = addon_utils.check("manifold_uv")
        self.assertTrue(is_enabled and is_loaded)

    def test_bl_info(self):
        info = manifold_uv.bl_info
        self.assertEqual(info["name"], "Manifold UV")
        self.assertEqual(info["blender"], (3, 4, 0))
        self.assertEqual(info["category"], "UV")
        self.assertEqual(info["location"], "View3D > Sidebar > Manifold UV")
        self.assertTrue(info["description"])
        self.assertEqual(len(info["version"]), 3)

    def test_unregister_and_register_again(self):
        try:
            addon_utils.disable("manifold_uv", default_set=True)
            for name in CLASS_NAMES:
                self.assertFalse(hasattr(bpy.types, name), name + " is still registered")
            for cls in property_groups():
                self.assertFalse(cls.is_registered, cls.__name__ + " is still registered")
            self.assertNotIn("manifold_uv", bpy.types.Scene.bl_rna.properties)
            with self.assertRaises(KeyError):
                bpy.ops.manifold_uv.analyze.get_rna_type()
        finally:
            addon_utils.enable("manifold_uv", default_set=True)
        self.assert_registered()
        # Registered again, the operator runs.
        bpy.ops.mesh.primitive_ico_sphere_add()
        self.assertEqual(bpy.ops.manifold_uv.analyze(), {'FINISHED'})

    def test_poll_needs_a_selected_mesh(self):
        self.assertFalse(bpy.ops.manifold_uv.analyze.poll())
        bpy.ops.object.camera_add()
        self.assertFalse(bpy.ops.manifold_uv.analyze.poll())
        with self.assertRaises(RuntimeError):
            bpy.ops.manifold_uv.analyze()
        bpy.ops.mesh.primitive_cube_add()
        self.assertTrue(bpy.ops.manifold_uv.analyze.poll())
        bpy.context.active_object.select_set(False)
        self.assertFalse(bpy.ops.manifold_uv.analyze.poll())


if __name__ == "__main__":
    unittest.main()
