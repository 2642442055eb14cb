"""The panels draw the stored results from the scene settings, and never the native code."""
import ast
import os
import unittest

import bpy

import helpers
from manifold_uv import panels


class Layout:
    """Records what a panel draws; box() and column() return nested recorders."""

    def __init__(self, log=None):
        self.log = [] if log is None else log

    def prop(self, data, name, **_):
        self.log.append(("prop", name))

    def operator(self, idname, **_):
        self.log.append(("operator", idname))

    def label(self, text="", **_):
        self.log.append(("label", text))

    def box(self):
        return Layout(self.log)

    def column(self, **_):
        return Layout(self.log)

    def row(self, **_):
        return type(self)(self.log)

    def labels(self):
        return [text for kind, text in self.log if kind == "label"]


def draw():
    layout = Layout()
    panels.draw_settings(layout, bpy.context.scene.manifold_uv)
    return layout


class PanelTest(unittest.TestCase):
    def setUp(self):
        helpers.reset_scene()

    def test_empty_results(self):
        layout = draw()
        self.assertEqual(layout.log[:2], [("prop", "cap_holes"),
                                          ("operator", "manifold_uv.analyze")])
        self.assertEqual(layout.labels(), ["No analysis yet"])

    def test_results_of_an_analysis(self):
        bpy.ops.mesh.primitive_torus_add()
        bpy.ops.mesh.primitive_grid_add(location=(0, 5, 0))
        bpy.ops.object.select_all(action='SELECT')
        self.assertEqual(bpy.ops.manifold_uv.analyze(), {'FINISHED'})
        settings = bpy.context.scene.manifold_uv
        self.assertEqual(settings.objects_in_results(), ["Grid", "Torus"])
        self.assertEqual(len(settings.results), 2)
        grid = helpers.results_of("Grid")[0]
        self.assertEqual((grid.genus, grid.manifold, grid.boundary_loops, grid.holes_capped),
                         (0, "plane", 1, 0))
        self.assertEqual((grid.faces, grid.triangles, grid.vertices), (100, 200, 121))
        labels = draw().labels()
        self.assertEqual(labels, [
            "Grid", "0: genus 0 plane", "loops 1, capped 0, orientable yes",
            "100 faces, 200 triangles, 121 vertices",
            "Torus", "0: genus 1 torus", "loops 0, capped 0, orientable yes",
            "576 faces, 1152 triangles, 576 vertices"])

    def test_non_orientable_entry(self):
        # Stored by hand: a panel draws whatever the settings hold, without the core.
        entry = bpy.context.scene.manifold_uv.results.add()
        entry.object_name, entry.component, entry.has_genus = "Moebius", 0, False
        entry.orientable, entry.boundary_loops = False, 1
        self.assertEqual(draw().labels()[:3], ["Moebius", "0: non-orientable",
                                               "loops 1, capped 0, orientable no"])

    def test_panels_do_not_import_native_code(self):
        with open(os.path.abspath(panels.__file__)) as f:
            tree = ast.parse(f.read())
        imported = set()
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                imported.add(node.module or "")
                imported.update(alias.name for alias in node.names)
            elif isinstance(node, ast.Import):
                imported.update(alias.name for alias in node.names)
        self.assertFalse(imported & {"core", "native", "_native"}, imported)

    def test_panel_draw_uses_the_scene_settings(self):
        # draw() of both panel classes is the shared one, which takes the layout from self.
        class Holder:
            layout = Layout()
        panels.MANIFOLD_UV_PT_image_editor.draw(Holder, bpy.context)
        self.assertIn(("operator", "manifold_uv.analyze"), Holder.layout.log)
        self.assertIs(panels.MANIFOLD_UV_PT_view3d.draw, panels.MANIFOLD_UV_PT_image_editor.draw)


if __name__ == "__main__":
    unittest.main()
