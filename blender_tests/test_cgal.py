"""Analyze Topology on CGAL's meshes, built in Blender from the native reader, against the
census (computed independently of this project)."""
import time
import unittest

import bpy
import numpy as np

import cgal_data
import helpers
from manifold_uv import mesh_io, native

# Closed, bounded and many-holed surfaces of genus 0 to 3, triangles, quads and polygons, one
# with inconsistent winding and one of several components.
SINGLE = ("sphere.off", "cube_quad.off", "cube_poly.off", "cube-shuffled.off", "torus_quad.off",
          "mpi.off", "elk.off", "eight.off", "3torus.off", "elephant-with-holes.off",
          "double-torus-3-holes.off", "head.off", "triangular_hole.off", "mesh_with_border.off",
          "pig.off", "cylinder.off")
SEVERAL = ("blobby_3cc.off", "horizons.off", "knot2.off")


def expected_manifold(genus, loops):
    """The manifold the 'auto' hole capping picks (INTERFACES.md, analyze)."""
    if genus == 0:
        return {0: "sphere", 1: "plane", 2: "cylinder"}.get(loops, "sphere")
    return "torus" if genus == 1 else "n_torus"


def load(name):
    V, loop_vertices, face_sizes = native.load().read_mesh(cgal_data.mesh_path(name))
    mesh = mesh_io.new_mesh(name.replace(".off", ""), V, loop_vertices, face_sizes)
    return helpers.add_object(mesh.name, mesh), (V, loop_vertices, face_sizes)


class CgalTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.census = cgal_data.census()

    def setUp(self):
        helpers.reset_scene()

    def test_single_component_meshes_match_the_census(self):
        timings = []
        for name in SINGLE:
            with self.subTest(mesh=name):
                helpers.reset_scene()
                row = self.census[name]
                obj, _ = load(name)
                helpers.select_only(obj)
                start = time.perf_counter()
                self.assertEqual(bpy.ops.manifold_uv.analyze(), {'FINISHED'})
                seconds = time.perf_counter() - start
                entries = helpers.results_of(obj.name)
                self.assertEqual(len(entries), 1)
                entry = entries[0]
                self.assertTrue(entry.orientable and entry.has_genus)
                self.assertEqual(entry.genus, row["genus"])
                self.assertEqual(entry.boundary_loops, row["boundary_loops"])
                self.assertEqual(entry.euler_characteristic, row["euler"])
                self.assertEqual(entry.vertices, row["vertices"])
                self.assertEqual(entry.triangles, row["triangles"])
                self.assertEqual(entry.manifold,
                                 expected_manifold(row["genus"], row["boundary_loops"]))
                capped = 0 if entry.manifold in ("plane", "cylinder") else row["boundary_loops"]
                self.assertEqual(entry.holes_capped, capped)
                timings.append(f"  {name}: {row['triangles']} triangles, genus {entry.genus} "
                               f"{entry.manifold}, {entry.boundary_loops} loops, analyze "
                               f"{seconds * 1e3:.1f} ms")
        print("\n" + "\n".join(timings))

    def test_several_components_match_the_census(self):
        for name in SEVERAL:
            with self.subTest(mesh=name):
                helpers.reset_scene()
                row = self.census[name]
                obj, _ = load(name)
                helpers.select_only(obj)
                self.assertEqual(bpy.ops.manifold_uv.analyze(), {'FINISHED'})
                entries = helpers.results_of(obj.name)
                self.assertEqual(len(entries), row["components"])
                self.assertEqual(sum(e.boundary_loops for e in entries), row["boundary_loops"])
                self.assertEqual(sum(e.euler_characteristic for e in entries), row["euler"])
                self.assertEqual(sum(e.triangles for e in entries), row["triangles"])
                self.assertEqual(sum(e.vertices for e in entries), row["vertices"])
                for e in entries:
                    self.assertEqual(e.euler_characteristic,
                                     2 - 2 * e.genus - e.boundary_loops)
                    self.assertEqual(e.manifold, expected_manifold(e.genus, e.boundary_loops))

    def test_blender_round_trip_keeps_the_analysis(self):
        """The operator on the Blender mesh agrees with core.analyze on the file's arrays."""
        from manifold_uv import core
        for name in ("elephant-with-holes.off", "cube_poly.off", "blobby_3cc.off"):
            with self.subTest(mesh=name):
                helpers.reset_scene()
                obj, (V, loop_vertices, face_sizes) = load(name)
                helpers.select_only(obj)
                self.assertEqual(bpy.ops.manifold_uv.analyze(), {'FINISHED'})
                direct = core.analyze(V, (loop_vertices, face_sizes)).to_dict()["components"]
                stored = [{key: getattr(e, key) for key in (
                    "vertices", "faces", "triangles", "edges", "euler_characteristic",
                    "boundary_loops", "genus", "orientable", "manifold", "holes_capped")}
                    for e in helpers.results_of(obj.name)]
                self.assertEqual(stored, [{key: c[key] for key in stored[0]} for c in direct])
                arrays = mesh_io.mesh_arrays(obj.data)
                np.testing.assert_array_equal(arrays[1], loop_vertices)
                np.testing.assert_array_equal(arrays[2], face_sizes)
                np.testing.assert_allclose(arrays[0], V, rtol=1e-6, atol=1e-6 * np.abs(V).max())


if __name__ == "__main__":
    unittest.main()
