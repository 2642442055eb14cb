"""Generate Smooth Surface and Compare with OpenSubdiv Limit on Blender's sphere and torus and
a CGAL mesh: the smooth object is closed, its curvature matches the analytic surface and
Gauss-Bonnet, re-runs replace it, bad selections leave the scene as it was, undo removes it;
the comparison writes one distance per point that follows an offset of the surface."""
import math
import unittest

import bpy
import numpy as np

import helpers
import test_panel
import test_parameterize
from manifold_uv import compare, native, operators, panels, smooth

# Blender's primitives, the analytic surfaces they sample.
SPHERE_RADIUS = 2.0
TORUS_R, TORUS_r = 1.5, 0.5


def reset():
    helpers.reset_scene()
    settings = bpy.context.scene.manifold_uv
    settings.smooth.clear()
    settings.smooth_method, settings.smooth_density = 'SPLINE', 3
    for material in list(bpy.data.materials):
        bpy.data.materials.remove(material)


def add_sphere():
    bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=3, radius=SPHERE_RADIUS)
    return bpy.context.active_object


def add_torus():
    bpy.ops.mesh.primitive_torus_add(major_segments=48, minor_segments=24,
                                     major_radius=TORUS_R, minor_radius=TORUS_r)
    return bpy.context.active_object


def run_smooth():
    status = bpy.ops.manifold_uv.smooth_surface()
    assert status == {'FINISHED'}, status


def surface_of(obj):
    """(positions (P,3), triangles (S,3), gaussian (P,), mean (P,)) of a smooth object."""
    mesh = obj.data
    triangles = np.empty(3 * len(mesh.polygons), dtype=np.int32)
    mesh.polygons.foreach_get("vertices", triangles)
    return (compare.smooth_points(mesh), triangles.reshape(-1, 3),
            compare.point_values(mesh, smooth.GAUSSIAN), compare.point_values(mesh, smooth.MEAN))


def edge_uses(triangles):
    edges = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]],
                                    triangles[:, [2, 0]]]), axis=1)
    unique, counts = np.unique(edges, axis=0, return_counts=True)
    return unique, counts


def point_areas(P, triangles):
    """A third of the area of the triangles around each point (a quadrature weight)."""
    a = 0.5 * np.linalg.norm(np.cross(P[triangles[:, 1]] - P[triangles[:, 0]],
                                      P[triangles[:, 2]] - P[triangles[:, 0]]), axis=1)
    w = np.zeros(len(P))
    for q in range(3):
        np.add.at(w, triangles[:, q], a / 3)
    return w


def relative_rms(value, exact):
    return float(np.sqrt(np.mean((value - exact) ** 2)) / np.sqrt(np.mean(exact ** 2)))


def scene_state():
    """Names of every object, mesh and material, and the stored smooth entries."""
    settings = bpy.context.scene.manifold_uv
    return (sorted(o.name for o in bpy.data.objects), sorted(m.name for m in bpy.data.meshes),
            sorted(m.name for m in bpy.data.materials),
            [(e.object_name, e.component, e.compared) for e in settings.smooth])


class SmoothSurfaceTest(unittest.TestCase):
    def setUp(self):
        reset()

    def check_closed(self, obj, euler):
        P, T, K, H = surface_of(obj)
        edges, counts = edge_uses(T)
        self.assertTrue(np.all(counts == 2), "every edge of the smooth object in two faces")
        self.assertEqual(len(P) - len(edges) + len(T), euler)
        self.assertTrue(np.all(np.isfinite(K)) and np.all(np.isfinite(H)))
        return P, T, K, H

    def test_sphere(self):
        source = add_sphere()
        source_faces = len(source.data.polygons)
        run_smooth()
        obj = bpy.data.objects["Icosphere_smooth"]
        self.assertEqual(obj.get(smooth.TAG), "Icosphere")
        P, T, K, H = self.check_closed(obj, 2)
        self.assertEqual(len(T), 9 * source_faces)
        for name in (smooth.GAUSSIAN, smooth.MEAN):
            attribute = obj.data.attributes[name]
            self.assertEqual((attribute.data_type, attribute.domain), ('FLOAT', 'POINT'))
        entry = bpy.context.scene.manifold_uv.smooth[0]
        self.assertEqual((entry.object_name, entry.method, entry.points), ("Icosphere", "spline",
                                                                            len(P)))

    # The coarse 320-face icosphere (162 vertices): through the builders' map alone its surface
    # strayed 0.055 from the sphere with K 134% off; small sphere components are now fitted
    # through a smoothed map (sphere_map_smoothing.h). The same mesh in C++
    # (CoarseEmbedding.CoarseIcosphereCurvature) and Python (test_embed_coarse.py): K 2.1%,
    # H 1.0% RMS off at inner points, radius within 0.0012, Gauss-Bonnet 0.9997.
    def test_sphere_curvature(self):
        add_sphere()
        run_smooth()
        P, T, K, H = surface_of(bpy.data.objects["Icosphere_smooth"])
        # The sphere of radius 2: K = 1/4, H = 1/2 with outward normals.
        radius = np.linalg.norm(P, axis=1)
        self.assertLess(np.abs(radius - SPHERE_RADIUS).max(), 0.02 * SPHERE_RADIUS)
        self.assertLess(relative_rms(K, np.full_like(K, 0.25)), 0.05)
        self.assertLess(relative_rms(H, np.full_like(H, 0.5)), 0.03)
        # Gauss-Bonnet: the integral of K is 2 pi chi = 4 pi.
        self.assertAlmostEqual(np.dot(point_areas(P, T), K) / (4 * math.pi), 1.0, delta=0.02)

    def test_torus(self):
        add_torus()
        run_smooth()
        P, T, K, H = self.check_closed(bpy.data.objects["Torus_smooth"], 0)
        rho = np.hypot(P[:, 0], P[:, 1])
        tube = np.hypot(rho - TORUS_R, P[:, 2])
        self.assertLess(np.abs(tube - TORUS_r).max(), 0.01 * TORUS_r)
        cos = (rho - TORUS_R) / tube
        K_exact = cos / (TORUS_r * (TORUS_R + TORUS_r * cos))
        H_exact = (TORUS_R + 2 * TORUS_r * cos) / (2 * TORUS_r * (TORUS_R + TORUS_r * cos))
        # Measured: 1.2% and 0.9%; max |K - K_exact| 0.09 where K spans [-2, 0.67].
        self.assertLess(relative_rms(K, K_exact), 0.03)
        self.assertLess(relative_rms(H, H_exact), 0.02)
        self.assertLess(np.abs(K - K_exact).max(), 0.25)
        # Gauss-Bonnet: the integral of K vanishes on a torus (against the integral of |K|).
        w = point_areas(P, T)
        self.assertLess(abs(np.dot(w, K)), 0.01 * np.dot(w, np.abs(K)))

    def test_cgal_mesh(self):
        source = test_parameterize.load_cgal("knot.off")  # genus 1
        run_smooth()
        P, T, K, H = self.check_closed(bpy.data.objects["knot_smooth"], 0)
        self.assertEqual(len(T), 9 * len(source.data.polygons))
        w = point_areas(P, T)
        self.assertLess(abs(np.dot(w, K)), 0.05 * np.dot(w, np.abs(K)))

    def test_density_and_method(self):
        source = add_torus()
        settings = bpy.context.scene.manifold_uv
        settings.smooth_density, settings.smooth_method = 2, 'RBF'
        run_smooth()
        P, T, _, _ = self.check_closed(bpy.data.objects["Torus_smooth"], 0)
        self.assertEqual(len(T), 4 * 2 * len(source.data.polygons))  # quads: 2 triangles each
        self.assertEqual(settings.smooth[0].method, "rbf")

    def test_rerun_replaces_the_object(self):
        add_torus()
        run_smooth()
        first = scene_state()
        bpy.context.scene.manifold_uv.smooth_density = 2
        run_smooth()
        self.assertEqual(scene_state(), first)
        self.assertEqual(len(bpy.data.objects["Torus_smooth"].data.polygons), 48 * 24 * 2 * 4)
        self.assertEqual(len(bpy.context.scene.manifold_uv.smooth), 1)

    def test_material_colours_gaussian_curvature(self):
        add_torus()
        run_smooth()
        obj = bpy.data.objects["Torus_smooth"]
        (material,) = obj.data.materials
        self.assertEqual(material.get(smooth.MATERIAL_TAG), obj.name)
        names = [n.attribute_name for n in material.node_tree.nodes if n.type == 'ATTRIBUTE']
        self.assertEqual(names, [smooth.GAUSSIAN])
        diagonal = math.dist(*[np.array(c) for c in ((-2, -2, -0.5), (2, 2, 0.5))])
        self.assertAlmostEqual(material["unit"], 24 / diagonal ** 2, places=4)

    def test_edit_mode(self):
        torus = add_torus()
        bpy.ops.object.mode_set(mode='EDIT')
        run_smooth()
        self.assertEqual(torus.mode, 'EDIT')
        bpy.ops.object.mode_set(mode='OBJECT')
        self.check_closed(bpy.data.objects["Torus_smooth"], 0)

    def test_a_failing_mesh_leaves_the_scene(self):
        add_torus()
        run_smooth()
        fan = test_parameterize.add_fan()
        bpy.data.objects["Torus"].select_set(True)
        before = scene_state()
        with self.assertRaises(RuntimeError) as raised:
            bpy.ops.manifold_uv.smooth_surface()
        self.assertIn("Fan", str(raised.exception))
        self.assertEqual(scene_state(), before)
        self.assertNotIn("Fan_smooth", bpy.data.objects)
        self.assertTrue(fan.select_get())

    def test_only_a_non_mesh_selected(self):
        bpy.ops.object.empty_add()
        before = scene_state()
        self.assertFalse(bpy.ops.manifold_uv.smooth_surface.poll())
        with self.assertRaises(RuntimeError):
            bpy.ops.manifold_uv.smooth_surface()
        self.assertEqual(scene_state(), before)

    def test_a_foreign_object_of_the_name_is_kept(self):
        add_torus()
        mesh = bpy.data.meshes.new("Mine")
        mine = bpy.data.objects.new("Torus_smooth", mesh)
        bpy.context.scene.collection.objects.link(mine)
        helpers.select_only(bpy.data.objects["Torus"])
        before = scene_state()
        fake = helpers.Reports()
        self.assertEqual(operators.MANIFOLD_UV_OT_smooth_surface.execute(fake, bpy.context),
                         {'CANCELLED'})
        self.assertIn("was not made by Generate Smooth Surface", fake.reports[0][1])
        self.assertEqual(scene_state(), before)
        self.assertIs(bpy.data.objects["Torus_smooth"].data, mesh)

    def test_undo_removes_the_object(self):
        add_torus()
        bpy.ops.ed.undo_push(message="torus")
        self.assertEqual(bpy.ops.manifold_uv.smooth_surface('EXEC_DEFAULT', True), {'FINISHED'})
        self.assertIn("Torus_smooth", bpy.data.objects)
        self.assertEqual(bpy.ops.ed.undo(), {'FINISHED'})
        self.assertNotIn("Torus_smooth", bpy.data.objects)
        self.assertEqual(bpy.ops.ed.redo(), {'FINISHED'})
        self.assertIn("Torus_smooth", bpy.data.objects)


class CompareTest(unittest.TestCase):
    def setUp(self):
        reset()

    def compare(self):
        status = bpy.ops.manifold_uv.compare_opensubdiv()
        assert status == {'FINISHED'}, status

    def distances(self, obj):
        attribute = obj.data.attributes[compare.LIMIT_DISTANCE]
        self.assertEqual((attribute.data_type, attribute.domain), ('FLOAT', 'POINT'))
        return compare.point_values(obj.data, compare.LIMIT_DISTANCE).astype(np.float64)

    def test_torus_distances_and_panel(self):
        add_torus()
        run_smooth()
        made = bpy.data.objects["Torus_smooth"]
        self.compare()
        d = self.distances(made)
        self.assertEqual(len(d), len(made.data.vertices))
        self.assertTrue(np.all(d >= 0) and np.all(np.isfinite(d)))
        (entry,) = bpy.context.scene.manifold_uv.smooth
        self.assertTrue(entry.compared and entry.has_opensubdiv)
        self.assertEqual(entry.scheme, "catmark")  # Blender's torus is made of quads
        self.assertAlmostEqual(entry.point_distance_max, float(d.max()), places=6)
        # The samples of the embedding (triangle centroids) and the tessellation's points
        # measure the same gap, a few thousandths of the diagonal.
        self.assertLess(entry.point_distance_max, 0.02)
        self.assertLess(entry.distance_max, 0.02)
        self.assertLess(entry.point_distance_rms, 3 * entry.distance_rms + 1e-4)
        layout = test_panel.Layout()
        panels.draw_smooth(layout, bpy.context.scene.manifold_uv)
        self.assertIn(("operator", "manifold_uv.compare_opensubdiv"), layout.log)
        labels = layout.labels()
        self.assertEqual(labels[0], "Torus")
        self.assertTrue(any(t.startswith("OpenSubdiv catmark: distance rms") for t in labels))

    def test_cgal_mesh(self):
        test_parameterize.load_cgal("knot.off")
        run_smooth()
        made = bpy.data.objects["knot_smooth"]
        self.compare()
        d = self.distances(made)
        self.assertEqual(len(d), len(made.data.vertices))
        self.assertTrue(np.all(d >= 0) and np.all(np.isfinite(d)))
        (entry,) = bpy.context.scene.manifold_uv.smooth
        self.assertEqual(entry.scheme, "loop")
        # Measured: per point max 0.0068 of the diagonal, as the embedding's own distance_max.
        self.assertLess(entry.point_distance_max, 0.02)
        self.assertLess(entry.point_distance_rms, 3 * entry.distance_rms + 1e-4)

    def test_an_offset_surface_is_as_far_as_the_offset(self):
        # Moving every point by 5% of the diagonal along its normal puts it 5% (give or take
        # the surface's own gap) from the limit surface: the distances are real distances.
        add_torus()
        run_smooth()
        made = bpy.data.objects["Torus_smooth"]
        self.compare()
        gap = self.distances(made)
        diagonal = math.dist((-2, -2, -0.5), (2, 2, 0.5))
        P = compare.smooth_points(made.data)
        N = np.empty(3 * len(P), dtype=np.float32)
        made.data.vertices.foreach_get("normal", N)
        moved = P + 0.05 * diagonal * N.reshape(-1, 3)
        made.data.vertices.foreach_set("co", moved.astype(np.float32).ravel())
        made.data.update()
        self.compare()
        d = self.distances(made)
        self.assertLess(np.abs(d - 0.05).max(), gap.max() + 1e-3)

    def test_selecting_the_smooth_object_compares_its_source(self):
        add_torus()
        run_smooth()
        helpers.select_only(bpy.data.objects["Torus_smooth"])
        self.compare()
        self.assertTrue(bpy.context.scene.manifold_uv.smooth[0].compared)

    def test_a_mesh_without_smooth_surface_is_refused(self):
        add_torus()
        run_smooth()
        bpy.ops.mesh.primitive_cube_add(location=(5, 0, 0))
        cube = bpy.context.active_object
        bpy.data.objects["Torus"].select_set(True)
        before = scene_state()
        fake = helpers.Reports()
        self.assertEqual(operators.MANIFOLD_UV_OT_compare_opensubdiv.execute(fake, bpy.context),
                         {'CANCELLED'})
        self.assertIn("Cube: no smooth surface", fake.reports[0][1])
        self.assertEqual(scene_state(), before)
        self.assertNotIn(compare.LIMIT_DISTANCE, bpy.data.objects["Torus_smooth"].data.attributes)
        helpers.select_only(cube)
        self.assertFalse(bpy.ops.manifold_uv.compare_opensubdiv.poll())

    def test_a_smooth_object_without_its_source_is_refused(self):
        add_torus()
        run_smooth()
        bpy.data.objects.remove(bpy.data.objects["Torus"])
        made = bpy.data.objects["Torus_smooth"]
        made.select_set(True)
        bpy.context.view_layer.objects.active = made
        fake = helpers.Reports()
        self.assertEqual(operators.MANIFOLD_UV_OT_compare_opensubdiv.execute(fake, bpy.context),
                         {'CANCELLED'})
        self.assertIn("its source object Torus is gone", fake.reports[0][1])

    def test_limit_distances_refuse_bad_points(self):
        module = native.load()
        V = np.array([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)], dtype=np.float64)
        loops = np.array([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3], dtype=np.int32)
        sizes = np.full(4, 3, dtype=np.int32)
        for P, words in ((np.zeros((2, 2)), "(K,3)"), (np.array([[0, 0, np.nan]]), "point 0"),
                         (np.zeros((1, 3)), None)):
            with self.subTest(words=words):
                if words is None:
                    scheme, d = compare.limit_distances(module, V, loops, sizes, P, 1.0)
                    self.assertEqual(scheme, "loop")
                    self.assertTrue(d.shape == (1,) and 0 <= d[0] < 0.5)
                    continue
                with self.assertRaises(ValueError) as raised:
                    compare.limit_distances(module, V, loops, sizes, P, 1.0)
                self.assertIn(words, str(raised.exception))
        with self.assertRaises(ValueError) as raised:
            compare.limit_distances(module, V, loops, sizes, np.zeros((1, 3)), 0.0)
        self.assertIn("diagonal", str(raised.exception))


if __name__ == "__main__":
    unittest.main()
