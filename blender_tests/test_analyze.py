"""Analyze Topology on Blender's primitives: genus, manifold and loops known in closed form."""
import unittest

import bmesh
import bpy
import numpy as np

import helpers
from manifold_uv import native, operators


def analyze():
    """Runs the operator and returns {object name: [component entries]}."""
    result = bpy.ops.manifold_uv.analyze()
    assert result == {'FINISHED'}, result
    settings = bpy.context.scene.manifold_uv
    return {name: helpers.results_of(name) for name in settings.objects_in_results()}


def delete_faces(mesh, indices):
    bm = bmesh.new()
    bm.from_mesh(mesh)
    bm.faces.ensure_lookup_table()
    bmesh.ops.delete(bm, geom=[bm.faces[i] for i in indices], context='FACES_ONLY')
    bm.to_mesh(mesh)
    bm.free()
    mesh.update()


def add_fan():
    """An object 'Fan' of three triangles on the edge (0, 1): a non-manifold edge."""
    mesh = bpy.data.meshes.new("Fan")
    mesh.from_pydata([(0, 0, 0), (1, 0, 0), (0.5, 1, 0), (0.5, -1, 0), (0.5, 0, 1)], [],
                     [(0, 1, 2), (1, 0, 3), (0, 1, 4)])
    return helpers.add_object("Fan", mesh)


class AnalyzeTest(unittest.TestCase):
    def setUp(self):
        helpers.reset_scene()

    def assert_component(self, entry, genus, manifold, loops, capped=0):
        self.assertTrue(entry.orientable)
        self.assertTrue(entry.has_genus)
        self.assertEqual((entry.genus, entry.manifold, entry.boundary_loops, entry.holes_capped),
                         (genus, manifold, loops, capped))
        # Euler's formula for an orientable surface with boundary.
        self.assertEqual(entry.euler_characteristic, 2 - 2 * genus - loops)
        self.assertEqual(entry.vertices - entry.edges + entry.faces, entry.euler_characteristic)

    def assert_counts_match(self, obj):
        """The components together hold every polygon, edge and vertex of the mesh."""
        entries = helpers.results_of(obj.name)
        mesh = obj.data
        self.assertEqual(sum(e.faces for e in entries), len(mesh.polygons))
        self.assertEqual(sum(e.edges for e in entries), len(mesh.edges))
        self.assertEqual(sum(e.vertices for e in entries), len(mesh.vertices))
        sizes = np.empty(len(mesh.polygons), dtype=np.int32)
        mesh.polygons.foreach_get("loop_total", sizes)
        self.assertEqual(sum(e.triangles for e in entries), int(np.sum(sizes - 2)))

    def only(self, results, name):
        self.assertEqual(list(results), [name])
        self.assertEqual(len(results[name]), 1)
        return results[name][0]

    def test_ico_sphere_is_a_genus_0_sphere(self):
        bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=3)
        entry = self.only(analyze(), "Icosphere")
        self.assert_component(entry, 0, "sphere", 0)
        # subdivisions s gives 10 * 4^(s-1) + 2 vertices and 20 * 4^(s-1) faces.
        self.assertEqual((entry.vertices, entry.faces), (162, 320))
        self.assert_counts_match(bpy.data.objects["Icosphere"])

    def test_torus_is_a_genus_1_torus(self):
        bpy.ops.mesh.primitive_torus_add(major_segments=40, minor_segments=10)
        entry = self.only(analyze(), "Torus")
        self.assert_component(entry, 1, "torus", 0)
        self.assertEqual(entry.faces, 400)
        self.assert_counts_match(bpy.data.objects["Torus"])

    def test_grid_is_a_plane_with_one_loop(self):
        bpy.ops.mesh.primitive_grid_add(x_subdivisions=7, y_subdivisions=5)
        entry = self.only(analyze(), "Grid")
        self.assert_component(entry, 0, "plane", 1)
        self.assert_counts_match(bpy.data.objects["Grid"])

    def test_grid_with_all_holes_capped_is_a_sphere(self):
        bpy.context.scene.manifold_uv.cap_holes = 'ALL'
        bpy.ops.mesh.primitive_grid_add()
        self.assert_component(self.only(analyze(), "Grid"), 0, "sphere", 1, capped=1)

    def test_open_cylinder_is_a_cylinder_with_two_loops(self):
        bpy.ops.mesh.primitive_cylinder_add(vertices=24, end_fill_type='NOTHING')
        entry = self.only(analyze(), "Cylinder")
        self.assert_component(entry, 0, "cylinder", 2)
        self.assertEqual(entry.faces, 24)
        self.assert_counts_match(bpy.data.objects["Cylinder"])

    def test_capped_cylinder_with_ngons_is_a_sphere(self):
        bpy.ops.mesh.primitive_cylinder_add(vertices=32, end_fill_type='NGON')
        entry = self.only(analyze(), "Cylinder")
        self.assert_component(entry, 0, "sphere", 0)
        self.assertEqual((entry.faces, entry.triangles), (34, 32 * 2 + 2 * 30))
        self.assert_counts_match(bpy.data.objects["Cylinder"])

    def test_cube_without_a_face_is_a_plane(self):
        bpy.ops.mesh.primitive_cube_add()
        cube = bpy.context.active_object
        delete_faces(cube.data, [0])
        self.assertEqual(len(cube.data.polygons), 5)
        self.assert_component(self.only(analyze(), "Cube"), 0, "plane", 1)
        self.assert_counts_match(cube)

    def test_several_selected_objects(self):
        bpy.ops.mesh.primitive_ico_sphere_add(location=(-4, 0, 0))
        bpy.ops.mesh.primitive_torus_add(location=(4, 0, 0))
        bpy.ops.mesh.primitive_grid_add(location=(0, 4, 0))
        bpy.ops.object.camera_add()
        bpy.ops.object.select_all(action='SELECT')
        results = analyze()
        self.assertEqual(list(results), ["Grid", "Icosphere", "Torus"])
        self.assert_component(results["Grid"][0], 0, "plane", 1)
        self.assert_component(results["Icosphere"][0], 0, "sphere", 0)
        self.assert_component(results["Torus"][0], 1, "torus", 0)
        # A second run on fewer objects replaces the results.
        helpers.select_only(bpy.data.objects["Torus"])
        self.assertEqual(list(analyze()), ["Torus"])

    def test_two_components_in_one_object(self):
        bpy.ops.mesh.primitive_ico_sphere_add(location=(-4, 0, 0))
        bpy.ops.mesh.primitive_torus_add(location=(4, 0, 0))
        bpy.ops.object.select_all(action='SELECT')
        bpy.ops.object.join()
        obj = bpy.context.active_object
        entries = analyze()[obj.name]
        self.assertEqual(len(entries), 2)
        self.assertEqual(sorted((e.genus, e.manifold) for e in entries),
                         [(0, "sphere"), (1, "torus")])
        self.assertEqual([e.component for e in entries], [0, 1])
        self.assert_counts_match(obj)

    def test_edit_mode_edits_are_analysed(self):
        bpy.ops.mesh.primitive_torus_add(major_segments=24, minor_segments=8)
        torus = bpy.context.active_object
        bpy.ops.object.mode_set(mode='EDIT')
        bm = bmesh.from_edit_mesh(torus.data)
        bm.faces.ensure_lookup_table()
        bmesh.ops.delete(bm, geom=[bm.faces[0], bm.faces[100]], context='FACES_ONLY')
        bmesh.update_edit_mesh(torus.data)
        self.assertTrue(bpy.ops.manifold_uv.analyze.poll())
        entry = self.only(analyze(), "Torus")
        self.assertEqual(torus.mode, 'EDIT')
        # Genus 1 with two holes: both are capped, the manifold is the torus.
        self.assert_component(entry, 1, "torus", 2, capped=2)
        self.assertEqual(entry.faces, 24 * 8 - 2)

    def test_several_objects_in_edit_mode(self):
        bpy.ops.mesh.primitive_grid_add(location=(0, 5, 0))
        bpy.ops.mesh.primitive_torus_add()
        bpy.ops.object.select_all(action='SELECT')
        bpy.ops.object.mode_set(mode='EDIT')
        grid = bpy.data.objects["Grid"]
        self.assertEqual(grid.mode, 'EDIT')
        bm = bmesh.from_edit_mesh(grid.data)
        bm.faces.ensure_lookup_table()
        # A hole inside the grid: genus 0 with two loops, a cylinder.
        bmesh.ops.delete(bm, geom=[bm.faces[55]], context='FACES_ONLY')
        bmesh.update_edit_mesh(grid.data)
        results = analyze()
        self.assertEqual(list(results), ["Grid", "Torus"])
        self.assert_component(results["Grid"][0], 0, "cylinder", 2)
        self.assert_component(results["Torus"][0], 1, "torus", 0)

    def test_non_manifold_fan_is_rejected_and_the_mesh_left_alone(self):
        bpy.ops.mesh.primitive_ico_sphere_add()
        analyze()
        before = [(e.object_name, e.genus, e.manifold) for e in
                  bpy.context.scene.manifold_uv.results]
        fan = add_fan()
        mesh = fan.data
        helpers.select_only(fan)
        arrays = helpers.snapshot(mesh)
        with self.assertRaises(RuntimeError) as raised:
            bpy.ops.manifold_uv.analyze()
        self.assertIn("Fan", str(raised.exception))
        for old, new in zip(arrays, helpers.snapshot(mesh)):
            np.testing.assert_array_equal(old, new)
        self.assertEqual(len(mesh.edges), 7)
        after = [(e.object_name, e.genus, e.manifold) for e in
                 bpy.context.scene.manifold_uv.results]
        self.assertEqual(after, before)
        # Called directly, execute() returns CANCELLED with one ERROR report naming the object.
        fake = helpers.Reports()
        status = operators.MANIFOLD_UV_OT_analyze.execute(fake, bpy.context)
        self.assertEqual(status, {'CANCELLED'})
        self.assertEqual(len(fake.reports), 1)
        kind, message = fake.reports[0]
        self.assertEqual(kind, {'ERROR'})
        self.assertTrue(message.startswith("Fan: "), message)

    def test_a_bad_object_among_good_ones_cancels_all(self):
        bpy.ops.mesh.primitive_torus_add()
        add_fan()
        bpy.ops.object.select_all(action='SELECT')
        with self.assertRaises(RuntimeError):
            bpy.ops.manifold_uv.analyze()
        self.assertEqual(len(bpy.context.scene.manifold_uv.results), 0)

    def test_object_without_polygons_is_rejected(self):
        mesh = bpy.data.meshes.new("Empty")
        helpers.add_object("Empty", mesh)
        with self.assertRaises(RuntimeError) as raised:
            bpy.ops.manifold_uv.analyze()
        self.assertIn("Empty", str(raised.exception))

    def test_summary_report(self):
        bpy.ops.mesh.primitive_ico_sphere_add()
        bpy.ops.mesh.primitive_cylinder_add(end_fill_type='NOTHING', location=(3, 0, 0))
        bpy.ops.object.select_all(action='SELECT')
        fake = helpers.Reports()
        self.assertEqual(operators.MANIFOLD_UV_OT_analyze.execute(fake, bpy.context),
                         {'FINISHED'})
        self.assertEqual(fake.reports, [({'INFO'}, "Cylinder: 1 component: genus 0 cylinder, "
                                         "2 loops | Icosphere: 1 component: genus 0 sphere")])

    def test_summary_names_capped_holes_and_components(self):
        bpy.ops.mesh.primitive_torus_add()
        delete_faces(bpy.context.active_object.data, [3])
        bpy.ops.mesh.primitive_ico_sphere_add(location=(5, 0, 0))
        bpy.ops.mesh.primitive_grid_add(location=(0, 5, 0))
        bpy.ops.object.select_all(action='SELECT')
        bpy.ops.object.join()
        fake = helpers.Reports()
        self.assertEqual(operators.MANIFOLD_UV_OT_analyze.execute(fake, bpy.context),
                         {'FINISHED'})
        self.assertEqual(len(fake.reports), 1)
        kind, message = fake.reports[0]
        name = bpy.context.active_object.name
        self.assertEqual(kind, {'INFO'})
        self.assertTrue(message.startswith(name + ": 3 components: "), message)
        parts = sorted(message.split(": ", 2)[2].split("; "))
        self.assertEqual(parts, ["genus 0 plane, 1 loop", "genus 0 sphere",
                                 "genus 1 torus, 1 hole capped"])

    def test_missing_native_module_is_named(self):
        bpy.ops.mesh.primitive_ico_sphere_add()
        saved = native.MODULE, native._module
        native.MODULE, native._module = "_native_not_built", None
        try:
            with self.assertRaises(RuntimeError) as raised:
                bpy.ops.manifold_uv.analyze()
        finally:
            native.MODULE, native._module = saved
        message = str(raised.exception)
        self.assertIn("native module is not available", message)
        self.assertIn("_native_not_built.cpython-311-x86_64-linux-gnu.so", message)
        self.assertIn("cmake --build build", message)
        self.assertEqual(len(bpy.context.scene.manifold_uv.results), 0)
        self.assertEqual(bpy.ops.manifold_uv.analyze(), {'FINISHED'})


if __name__ == "__main__":
    unittest.main()
