"""The map panel: Parameterize and Preview Charts with their options, and the stored maps."""
import unittest

import bpy

import helpers
from manifold_uv import panels
import test_panel


class Layout(test_panel.Layout):
    """Also returns the operator's properties, as Blender's layout.operator() does."""

    def operator(self, idname, **kw):
        super().operator(idname, **kw)
        properties = type("Properties", (), {})()
        self.log.append(("properties", properties))
        return properties


def draw_maps():
    layout = Layout()
    panels.draw_maps(layout, bpy.context.scene.manifold_uv)
    return layout


class MapPanelTest(unittest.TestCase):
    def setUp(self):
        helpers.reset_scene()
        bpy.context.scene.manifold_uv.maps.clear()

    def test_buttons_and_options(self):
        layout = draw_maps()
        log = [entry for entry in layout.log if entry[0] != "properties"]
        self.assertEqual(log[:5], [("prop", "texture_size"), ("prop", "padding"),
                                   ("operator", "manifold_uv.parameterize"),
                                   ("prop", "preview_mode"),
                                   ("operator", "manifold_uv.preview_charts")])
        self.assertEqual(layout.labels(), ["No map yet"])

    def test_summary_of_a_map(self):
        bpy.ops.mesh.primitive_torus_add()
        bpy.ops.mesh.primitive_grid_add(location=(0, 5, 0))
        bpy.ops.object.select_all(action='SELECT')
        self.assertEqual(bpy.ops.manifold_uv.parameterize(), {'FINISHED'})
        settings = bpy.context.scene.manifold_uv
        self.assertEqual(settings.objects_in_maps(), ["Grid", "Torus"])
        torus = [e for e in settings.maps if e.object_name == "Torus"][0]
        labels = draw_maps().labels()
        self.assertEqual(labels[0], "Grid")
        self.assertEqual(labels[1], "0: plane, 1 charts, bijective yes")
        self.assertEqual(labels[5], "Torus")
        self.assertEqual(labels[6], "0: torus, 9 charts, bijective yes")
        self.assertEqual(labels[7], f"area rms {torus.area_rms:.3g}, max {torus.area_max:.3g}")
        self.assertEqual(labels[9], f"{torus.islands} islands, utilisation "
                         f"{torus.utilisation:.0%}, 6 charts as UV maps")
        self.assertGreater(torus.islands, 0)
        self.assertTrue(0 < torus.utilisation <= 1)

    def test_preview_button_takes_the_mode_from_the_settings(self):
        bpy.ops.mesh.primitive_torus_add(major_segments=24, minor_segments=8)
        bpy.ops.manifold_uv.parameterize()
        bpy.context.scene.manifold_uv.preview_mode = 'PARTITION'
        layout = draw_maps()
        index = layout.log.index(("operator", "manifold_uv.preview_charts"))
        mode = layout.log[index + 1][1].mode
        self.assertEqual(mode, 'PARTITION')
        self.assertEqual(bpy.ops.manifold_uv.preview_charts(mode=mode), {'FINISHED'})
        nodes = {n.bl_idname for n in bpy.context.active_object.active_material.node_tree.nodes}
        self.assertIn("ShaderNodeCombineColor", nodes)
        self.assertNotIn("ShaderNodeTexChecker", nodes)

    def test_map_panels_are_registered_in_both_editors(self):
        for name, space in (("MANIFOLD_UV_PT_view3d_map", 'VIEW_3D'),
                            ("MANIFOLD_UV_PT_image_editor_map", 'IMAGE_EDITOR')):
            panel = getattr(bpy.types, name)
            self.assertEqual((panel.bl_space_type, panel.bl_category), (space, "Manifold UV"))


if __name__ == "__main__":
    unittest.main()
