"""mesh_io: Blender mesh <-> numpy arrays, round trips and the validation of new_mesh."""
import time
import unittest

import bmesh
import bpy
import numpy as np

import helpers
from manifold_uv import mesh_io


class MeshArraysTest(unittest.TestCase):
    def setUp(self):
        helpers.reset_scene()

    def test_shapes_and_types(self):
        bpy.ops.mesh.primitive_cube_add(size=2)
        V, loop_vertices, face_sizes = mesh_io.mesh_arrays(bpy.context.active_object.data)
        self.assertEqual((V.shape, V.dtype), ((8, 3), np.float64))
        self.assertEqual((loop_vertices.shape, loop_vertices.dtype), ((24,), np.int32))
        self.assertEqual((face_sizes.shape, face_sizes.dtype), ((6,), np.int32))
        np.testing.assert_array_equal(np.abs(V), np.ones((8, 3)))
        np.testing.assert_array_equal(face_sizes, np.full(6, 4))
        # Each vertex of a cube is a corner of three faces.
        np.testing.assert_array_equal(np.bincount(loop_vertices), np.full(8, 3))

    def test_agrees_with_per_element_access(self):
        bpy.ops.mesh.primitive_cylinder_add(vertices=9, end_fill_type='NGON')
        mesh = bpy.context.active_object.data
        V, loop_vertices, face_sizes = mesh_io.mesh_arrays(mesh)
        np.testing.assert_allclose(V, [tuple(v.co) for v in mesh.vertices], rtol=0, atol=0)
        self.assertEqual([list(p.vertices) for p in mesh.polygons],
                         [list(loop_vertices[s:s + n]) for s, n in
                          zip(mesh_io.running_starts(face_sizes), face_sizes)])

    def round_trip(self, mesh):
        arrays = mesh_io.mesh_arrays(mesh)
        copy = mesh_io.new_mesh(mesh.name + "Copy", *arrays)
        for old, new in zip(arrays, mesh_io.mesh_arrays(copy)):
            np.testing.assert_array_equal(old, new)
        self.assertEqual(len(copy.edges), len(mesh.edges))
        # validate() returns True when it had to repair something.
        self.assertFalse(copy.validate(verbose=False))
        return copy

    def test_round_trip_of_primitives(self):
        bpy.ops.mesh.primitive_ico_sphere_add()
        bpy.ops.mesh.primitive_torus_add()
        bpy.ops.mesh.primitive_cylinder_add(end_fill_type='NGON')
        for obj in list(bpy.data.objects):
            self.round_trip(obj.data)

    def test_round_trip_of_a_large_grid(self):
        bpy.ops.mesh.primitive_grid_add(x_subdivisions=400, y_subdivisions=400)
        mesh = bpy.context.active_object.data
        start = time.perf_counter()
        V, loop_vertices, face_sizes = mesh_io.mesh_arrays(mesh)
        read = time.perf_counter() - start
        start = time.perf_counter()
        copy = mesh_io.new_mesh("GridCopy", V, loop_vertices, face_sizes)
        write = time.perf_counter() - start
        print(f"\n  mesh_arrays {len(mesh.loops)} loops: {read * 1e3:.1f} ms, "
              f"new_mesh: {write * 1e3:.1f} ms")
        self.assertEqual(len(loop_vertices), 4 * 400 * 400)
        np.testing.assert_array_equal(mesh_io.mesh_arrays(copy)[1], loop_vertices)

    def test_loop_start_must_be_the_running_sum(self):
        mesh = bpy.data.meshes.new("Shuffled")
        mesh.vertices.add(4)
        mesh.vertices.foreach_set("co", np.array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0], "f4"))
        mesh.loops.add(6)
        mesh.loops.foreach_set("vertex_index", np.array([0, 1, 2, 0, 2, 3], "i4"))
        mesh.polygons.add(2)
        # Polygon 0 owns the second three loops: valid for Blender, not the flat layout.
        mesh.polygons.foreach_set("loop_start", np.array([3, 0], "i4"))
        mesh.polygons.foreach_set("loop_total", np.array([3, 3], "i4"))
        mesh.update(calc_edges=True)
        with self.assertRaises(ValueError) as raised:
            mesh_io.mesh_arrays(mesh)
        self.assertIn("polygon 0 starts at loop 3, expected 0", str(raised.exception))

    def test_edit_mode_is_read_from_the_edit_mesh(self):
        bpy.ops.mesh.primitive_cube_add()
        cube = bpy.context.active_object
        bpy.ops.object.mode_set(mode='EDIT')
        bm = bmesh.from_edit_mesh(cube.data)
        bm.faces.ensure_lookup_table()
        bmesh.ops.delete(bm, geom=[bm.faces[0]], context='FACES_ONLY')
        bmesh.update_edit_mesh(cube.data)
        # The mesh data still has six polygons until it is synced from the edit mesh.
        self.assertEqual(len(cube.data.polygons), 6)
        _, _, face_sizes = mesh_io.mesh_arrays(mesh_io.object_mesh(cube))
        self.assertEqual(len(face_sizes), 5)
        self.assertEqual(cube.mode, 'EDIT')


class NewMeshValidationTest(unittest.TestCase):
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float64)
    LOOPS = np.array([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3])
    SIZES = np.array([3, 3, 3, 3])

    def setUp(self):
        helpers.reset_scene()

    def assert_rejected(self, words, V, loops, sizes):
        count = len(bpy.data.meshes)
        with self.assertRaises(ValueError) as raised:
            mesh_io.new_mesh("Bad", V, loops, sizes)
        self.assertIn(words, str(raised.exception))
        self.assertIn("'Bad'", str(raised.exception))
        self.assertEqual(len(bpy.data.meshes), count, "a rejected mesh left a datablock")

    def test_tetrahedron_is_accepted(self):
        mesh = mesh_io.new_mesh("Tetrahedron", self.V, self.LOOPS, self.SIZES)
        self.assertEqual((len(mesh.vertices), len(mesh.edges), len(mesh.polygons)), (4, 6, 4))

    def test_vertices_of_two_columns(self):
        self.assert_rejected("V should be an (N,3) array, got shape (4, 2)",
                             self.V[:, :2], self.LOOPS, self.SIZES)

    def test_two_dimensional_loops(self):
        self.assert_rejected("loop_vertices should be a 1-d integer array",
                             self.V, self.LOOPS.reshape(4, 3), self.SIZES)

    def test_float_face_sizes(self):
        self.assert_rejected("face_sizes should be a 1-d integer array",
                             self.V, self.LOOPS, self.SIZES.astype(float))

    def test_polygon_of_two_corners(self):
        self.assert_rejected("polygon 1 has 2 corners, expected at least 3",
                             self.V, self.LOOPS[:11], np.array([3, 2, 3, 3]))

    def test_sizes_that_do_not_add_up(self):
        self.assert_rejected("face_sizes add up to 12 but there are 11 loop_vertices",
                             self.V, self.LOOPS[:11], self.SIZES)

    def test_index_out_of_range(self):
        loops = self.LOOPS.copy()
        loops[5] = 4
        self.assert_rejected("loop 5 refers to vertex 4, expected an index in [0, 4)",
                             self.V, loops, self.SIZES)

    def test_negative_index(self):
        loops = self.LOOPS.copy()
        loops[7] = -1
        self.assert_rejected("loop 7 refers to vertex -1", self.V, loops, self.SIZES)


if __name__ == "__main__":
    unittest.main()
