"""Paths of the operators the other Blender tests leave out: n-gons through their own corners,
polygons no single chart holds (a warning in the UI), the log lines under -b, Preview Charts
from edit mode, undo of Preview Charts and Bake Atlas Texture, and the missing native module
named by every operator that needs it."""
import contextlib
import io
import unittest

import bmesh
import bpy
import numpy as np

import helpers
import test_parameterize
from manifold_uv import core, native, operators


def torus_with_hexagons(pairs=40):
    """Blender's torus (576 quads) with `pairs` pairs of neighbouring quads merged into
    hexagons, chosen in edge order with no quad in two pairs."""
    bpy.ops.mesh.primitive_torus_add()
    obj = bpy.context.active_object
    bm = bmesh.new()
    bm.from_mesh(obj.data)
    used, chosen = set(), []
    for edge in bm.edges:
        faces = [f.index for f in edge.link_faces]
        if len(faces) == 2 and not used.intersection(faces):
            used.update(faces)
            chosen.append(edge)
            if len(chosen) == pairs:
                break
    bmesh.ops.dissolve_edges(bm, edges=chosen)
    bm.to_mesh(obj.data)
    bm.free()
    return obj


class OperatorPathTest(test_parameterize.LayerChecks, unittest.TestCase):
    def setUp(self):
        test_parameterize.reset()

    def test_hexagons_keep_their_corners(self):
        obj = torus_with_hexagons()
        sizes = np.array([p.loop_total for p in obj.data.polygons])
        self.assertEqual(np.count_nonzero(sizes == 6), 40)
        self.assertEqual(len(sizes), 576 - 40)
        helpers.select_only(obj)
        reports = helpers.Reports()
        status = operators.MANIFOLD_UV_OT_parameterize.execute(reports, bpy.context)
        self.assertEqual(status, {'FINISHED'})
        self.assertEqual([kind for kind, _ in reports.reports], [{'INFO'}])
        # Every layer, corner by corner, against the core's map of the hexagon mesh.
        self.check_layers(obj, "torus")

    def test_polygons_no_chart_holds_are_a_warning(self):
        # The 8-gon caps of a cylinder each span several sphere charts.
        bpy.ops.mesh.primitive_cylinder_add(vertices=8, end_fill_type='NGON')
        obj = bpy.context.active_object
        reports = helpers.Reports()
        status = operators.MANIFOLD_UV_OT_parameterize.execute(reports, bpy.context)
        self.assertEqual(status, {'FINISHED'})
        kinds = [kind for kind, _ in reports.reports]
        self.assertEqual(kinds, [{'INFO'}, {'WARNING'}])
        warning = reports.reports[1][1]
        print(f"\n  warning: {warning}")
        # The polygons no chart holds, counted from the core's chart_st of their triangles.
        mesh = obj.data
        V, loop_vertices, face_sizes = operators.mesh_io.mesh_arrays(mesh)
        component = core.parameterize(V, (loop_vertices, face_sizes)).components[0]
        finite = np.isfinite(component.chart_st).all(axis=(1, 3))
        held = np.ones((len(mesh.polygons), component.charts), dtype=bool)
        for t, f in enumerate(component.triangle_face):
            held[f] &= finite[t]
        unheld = np.flatnonzero(~held.any(axis=1))
        self.assertGreater(unheld.size, 0)
        self.assertTrue(np.all(face_sizes[unheld] == 8))
        noun = "polygon" if unheld.size == 1 else "polygons"
        self.assertTrue(warning.startswith(f"Cylinder: {unheld.size} {noun} held by no single "
                                           "chart, "), warning)
        # The corners still carry a partition of unity.
        C = 6
        blends = np.stack([operators.mesh_io.read_corner_floats(mesh, operators.blend_name(c), 1)
                           for c in range(C)])
        np.testing.assert_allclose(blends.sum(axis=0), 1.0, atol=1e-6)

    def test_a_mesh_every_chart_holds_gets_no_warning(self):
        bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=3)
        reports = helpers.Reports()
        self.assertEqual(operators.MANIFOLD_UV_OT_parameterize.execute(reports, bpy.context),
                         {'FINISHED'})
        self.assertEqual([kind for kind, _ in reports.reports], [{'INFO'}])

    def test_log_lines_under_background(self):
        self.assertTrue(bpy.app.background)
        bpy.ops.mesh.primitive_torus_add()
        bpy.ops.mesh.primitive_ico_sphere_add(location=(0, 5, 0))
        helpers.select_only(bpy.data.objects["Icosphere"], bpy.data.objects["Torus"])
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            self.assertEqual(bpy.ops.manifold_uv.analyze(), {'FINISHED'})
            self.assertEqual(bpy.ops.manifold_uv.parameterize(), {'FINISHED'})
        lines = out.getvalue().splitlines()
        analyzed = [line for line in lines if line.startswith("manifold_uv.analyze: ")]
        mapped = [line for line in lines if line.startswith("manifold_uv.parameterize: ")]
        self.assertEqual(len(analyzed), 2)
        # One line per object when it is mapped, one when its layers are written.
        self.assertEqual(len(mapped), 4)
        self.assertTrue(mapped[0].startswith("manifold_uv.parameterize: Icosphere: mapped in"))
        self.assertTrue(mapped[1].startswith("manifold_uv.parameterize: Torus: mapped in"))
        self.assertIn("Icosphere: sphere 6 charts", mapped[2])
        self.assertIn("Torus: torus 9 charts", mapped[3])

    def test_preview_from_edit_mode_stays_in_edit_mode(self):
        # Other tests' previews would take the name MUV_Preview.
        for material in list(bpy.data.materials):
            bpy.data.materials.remove(material)
        bpy.ops.mesh.primitive_torus_add()
        obj = bpy.context.active_object
        self.assertEqual(bpy.ops.manifold_uv.parameterize(), {'FINISHED'})
        bpy.ops.object.mode_set(mode='EDIT')
        try:
            self.assertEqual(bpy.ops.manifold_uv.preview_charts(mode='PARTITION'), {'FINISHED'})
            self.assertEqual(obj.mode, 'EDIT')
        finally:
            bpy.ops.object.mode_set(mode='OBJECT')
        # Leaving edit mode writes the edit mesh back: the material and the layers stay.
        self.assertEqual([m.name for m in obj.data.materials], ["MUV_Preview"])
        self.check_layers(obj, "torus")

    def test_undo_of_preview_and_bake(self):
        for image in list(bpy.data.images):
            bpy.data.images.remove(image)
        for material in list(bpy.data.materials):
            bpy.data.materials.remove(material)
        bpy.context.scene.manifold_uv.texture_size = 32
        bpy.ops.mesh.primitive_torus_add()
        self.assertEqual(bpy.ops.manifold_uv.parameterize(), {'FINISHED'})
        bpy.ops.ed.undo_push(message="parameterized")
        self.assertEqual(bpy.ops.manifold_uv.preview_charts('EXEC_DEFAULT', True), {'FINISHED'})
        self.assertEqual([m.name for m in bpy.data.materials], ["MUV_Preview"])
        self.assertEqual(bpy.ops.ed.undo(), {'FINISHED'})
        self.assertEqual([m.name for m in bpy.data.materials], [])
        self.assertEqual(len(bpy.data.objects["Torus"].data.materials), 0)
        bpy.ops.ed.undo_push(message="no preview")
        self.assertEqual(bpy.ops.manifold_uv.bake_atlas('EXEC_DEFAULT', True), {'FINISHED'})
        self.assertIn("MUV_Atlas_Torus", bpy.data.images)
        self.assertEqual(bpy.ops.ed.undo(), {'FINISHED'})
        self.assertNotIn("MUV_Atlas_Torus", bpy.data.images)
        self.assertIn("muv_atlas", bpy.data.objects["Torus"].data.uv_layers)

    def test_missing_native_module_is_named_by_every_operator(self):
        bpy.ops.mesh.primitive_torus_add()
        obj = bpy.context.active_object
        before = test_parameterize.full_snapshot(obj.data)
        saved = native.MODULE, native._module
        native.MODULE, native._module = "_native_not_built", None
        try:
            for cls in (operators.MANIFOLD_UV_OT_analyze, operators.MANIFOLD_UV_OT_parameterize,
                        operators.MANIFOLD_UV_OT_smooth_surface,
                        operators.MANIFOLD_UV_OT_compare_opensubdiv):
                with self.subTest(operator=cls.bl_idname):
                    reports = helpers.Reports()
                    self.assertEqual(cls.execute(reports, bpy.context), {'CANCELLED'})
                    self.assertEqual(len(reports.reports), 1)
                    kind, message = reports.reports[0]
                    self.assertEqual(kind, {'ERROR'})
                    self.assertIn("_native_not_built.cpython-311-x86_64-linux-gnu.so", message)
                    self.assertIn("cmake --build build", message)
        finally:
            native.MODULE, native._module = saved
        after = test_parameterize.full_snapshot(obj.data)
        self.assertEqual(before[0], after[0])
        self.assertEqual(sorted(o.name for o in bpy.data.objects), ["Torus"])
        self.assertEqual(bpy.ops.manifold_uv.parameterize(), {'FINISHED'})


if __name__ == "__main__":
    unittest.main()
