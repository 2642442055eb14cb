"""The §7 operators (surface_ops.py) on Blender's torus, where the smooth surface is the
analytic torus up to the fit's error, and on CGAL meshes: the point cloud keeps the spacing and
covers the surface, regions cover every face with the areas the core reports, curvature lines
lie on the surface along meridians and parallels, segments are connected and of one curvature
sign; a mesh that fails leaves the scene as it was, re-runs replace, undo takes a run back."""
import unittest

import bpy
import numpy as np

import helpers
import test_panel
import test_parameterize
from manifold_uv import mesh_io, panels, surface_ops

TORUS_R, TORUS_r = 1.5, 0.5
# Blender's torus: bounding box (±2, ±2, ±0.5).
TORUS_DIAGONAL = float(np.linalg.norm((4.0, 4.0, 1.0)))


def reset():
    helpers.reset_scene()
    settings = bpy.context.scene.manifold_uv
    settings.surface.clear()
    settings.smooth_method = 'SPLINE'
    settings.points_spacing, settings.regions_spacing, settings.lines_spacing = 0.1, 0.2, 0.1
    settings.segment_classes, settings.segment_min_area = 4, 0.01
    for curve in list(bpy.data.curves):
        bpy.data.curves.remove(curve)
    for material in list(bpy.data.materials):
        bpy.data.materials.remove(material)


def add_torus():
    bpy.ops.mesh.primitive_torus_add(major_segments=48, minor_segments=24,
                                     major_radius=TORUS_R, minor_radius=TORUS_r)
    return bpy.context.active_object


def tube_distance(P):
    """Distance of points P (K,3) from the analytic torus of Blender's primitive."""
    rho = np.hypot(P[:, 0], P[:, 1])
    return np.abs(np.hypot(rho - TORUS_R, P[:, 2]) - TORUS_r)


def torus_samples(n=200):
    """n × n/2 points of the analytic torus, evenly in its two angles."""
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, n, endpoint=False),
                       np.linspace(0, 2 * np.pi, n // 2, endpoint=False), indexing="ij")
    ring = TORUS_R + TORUS_r * np.cos(v)
    return np.stack([ring * np.cos(u), ring * np.sin(u), TORUS_r * np.sin(v)], -1).reshape(-1, 3)


def vertices(mesh):
    co = np.empty(3 * len(mesh.vertices), dtype=np.float32)
    mesh.vertices.foreach_get("co", co)
    return co.reshape(-1, 3).astype(np.float64)


def face_areas(mesh):
    area = np.empty(len(mesh.polygons), dtype=np.float32)
    mesh.polygons.foreach_get("area", area)
    return area.astype(np.float64)


def face_neighbours(mesh):
    """(E,2) pairs of polygons that share an edge."""
    _, loops, sizes = mesh_io.mesh_arrays(mesh)
    starts = mesh_io.running_starts(sizes)
    face = np.repeat(np.arange(len(sizes)), sizes)
    nxt = np.arange(len(loops)) + 1
    last = starts + sizes - 1
    nxt[last] = starts
    edges = np.sort(np.stack([loops, loops[nxt]], 1), axis=1)
    order = np.lexsort((edges[:, 1], edges[:, 0]))
    e, f = edges[order], face[order]
    same = np.all(e[1:] == e[:-1], axis=1)
    return np.stack([f[:-1][same], f[1:][same]], 1)


def connected_parts(count, pairs):
    """Component label (count,) of the graph on `count` nodes with edges `pairs`."""
    parent = np.arange(count)

    def root(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a
    for a, b in pairs:
        ra, rb = root(a), root(b)
        if ra != rb:
            parent[max(ra, rb)] = min(ra, rb)
    return np.array([root(a) for a in range(count)])


def scene_state():
    """Every object, mesh, curve and material by name, each mesh's attribute names, and the
    stored summaries."""
    return (sorted(o.name for o in bpy.data.objects), sorted(m.name for m in bpy.data.meshes),
            sorted(c.name for c in bpy.data.curves), sorted(m.name for m in bpy.data.materials),
            {m.name: sorted(a.name for a in m.attributes) for m in bpy.data.meshes},
            [(e.object_name, e.kind, e.summary) for e in bpy.context.scene.manifold_uv.surface])


def run(name):
    status = getattr(bpy.ops.manifold_uv, name)()
    assert status == {'FINISHED'}, status


def summary(kind, name):
    (entry,) = [e for e in bpy.context.scene.manifold_uv.surface
                if e.kind == kind and e.object_name == name]
    return entry.summary


class PointsTest(unittest.TestCase):
    def setUp(self):
        reset()

    def test_torus_point_cloud(self):
        add_torus()
        run("distribute_points")
        cloud = bpy.data.objects["Torus_points"]
        mesh = cloud.data
        self.assertEqual(cloud.get(surface_ops.POINTS_TAG), "Torus")
        self.assertEqual((len(mesh.edges), len(mesh.polygons)), (0, 0))
        P = vertices(mesh)
        d = 0.1 * TORUS_DIAGONAL
        self.assertAlmostEqual(cloud["spacing"], d, places=5)
        self.assertAlmostEqual(cloud["spacing_relative"], 0.1, places=6)
        self.assertIn(f"{len(P)} points", summary("distribute_points", "Torus"))
        component = np.empty(len(P), dtype=np.int32)
        mesh.attributes[surface_ops.COMPONENT].data.foreach_get("value", component)
        self.assertTrue(np.all(component == 0))
        # On the surface: the spline fit strays from the analytic torus by under 1% of r.
        self.assertLess(tube_distance(P).max(), 0.01 * TORUS_r)
        # The surface's normal and curvature there, against the analytic torus's: the outward
        # tube direction, K = cos v / (r (R + r cos v)), H = (R + 2 r cos v) / (2 r (R + r cos v)).
        N = np.empty(3 * len(P), dtype=np.float32)
        mesh.attributes[surface_ops.NORMAL].data.foreach_get("vector", N)
        K, H = (np.empty(len(P), dtype=np.float32) for _ in range(2))
        mesh.attributes[surface_ops.GAUSSIAN].data.foreach_get("value", K)
        mesh.attributes[surface_ops.MEAN].data.foreach_get("value", H)
        rho = np.hypot(P[:, 0], P[:, 1])
        tube = np.stack([P[:, 0] / rho * (rho - TORUS_R), P[:, 1] / rho * (rho - TORUS_R),
                         P[:, 2]], 1)
        tube /= np.linalg.norm(tube, axis=1)[:, None]
        angle = np.arccos(np.clip(np.sum(N.reshape(-1, 3) * tube, axis=1), -1, 1))
        cos = (rho - TORUS_R) / np.hypot(rho - TORUS_R, P[:, 2])
        K_exact = cos / (TORUS_r * (TORUS_R + TORUS_r * cos))
        H_exact = (TORUS_R + 2 * TORUS_r * cos) / (2 * TORUS_r * (TORUS_R + TORUS_r * cos))
        # The bounds of test_smooth_surface's torus: 0.25 on K, which spans [-2, 0.67].
        self.assertLess(angle.max(), 0.05)
        self.assertLess(np.abs(K - K_exact).max(), 0.25)
        self.assertLess(np.abs(H - H_exact).max(), 0.25)
        # The native tests' tolerances, in chords (no longer than surface distances): no two
        # points closer than 0.8 d, every point of the torus within 1.1 d of one.
        chords = np.linalg.norm(P[:, None] - P[None], axis=2)
        np.fill_diagonal(chords, np.inf)
        self.assertGreater(chords.min(), 0.8 * d)
        S = torus_samples()
        nearest = np.min(np.linalg.norm(S[:, None] - P[None], axis=2), axis=1)
        self.assertLess(nearest.max(), 1.1 * d)
        print(f"\n  torus points: {len(P)}, closest chord {chords.min() / d:.3f} d, "
              f"coverage {nearest.max() / d:.3f} d, normal angle {angle.max():.2g} rad, K error "
              f"{np.abs(K - K_exact).max():.2g}, H error {np.abs(H - H_exact).max():.2g}", end=" ")

    def test_rerun_replaces_the_cloud(self):
        add_torus()
        run("distribute_points")
        first = scene_state()
        bpy.context.scene.manifold_uv.points_spacing = 0.2
        run("distribute_points")
        self.assertEqual(scene_state()[:3], first[:3])
        self.assertAlmostEqual(bpy.data.objects["Torus_points"]["spacing_relative"], 0.2,
                               places=6)
        self.assertEqual(len(bpy.context.scene.manifold_uv.surface), 1)

    def test_a_foreign_object_of_the_name_is_kept(self):
        add_torus()
        mine = bpy.data.objects.new("Torus_points", bpy.data.meshes.new("Mine"))
        bpy.context.scene.collection.objects.link(mine)
        helpers.select_only(bpy.data.objects["Torus"])
        before = scene_state()
        fake = helpers.Reports()
        self.assertEqual(surface_ops.MANIFOLD_UV_OT_distribute_points.execute(fake, bpy.context),
                         {'CANCELLED'})
        self.assertIn("was not made by Distribute Points", fake.reports[0][1])
        self.assertEqual(scene_state(), before)

    def test_a_selected_cloud_is_not_an_input(self):
        add_torus()
        run("distribute_points")
        bpy.data.objects["Torus_points"].select_set(True)
        run("distribute_points")
        self.assertNotIn("Torus_points_points", bpy.data.objects)

    def test_undo_removes_the_cloud(self):
        add_torus()
        bpy.ops.ed.undo_push(message="torus")
        self.assertEqual(bpy.ops.manifold_uv.distribute_points('EXEC_DEFAULT', True),
                         {'FINISHED'})
        self.assertIn("Torus_points", bpy.data.objects)
        self.assertEqual(bpy.ops.ed.undo(), {'FINISHED'})
        self.assertNotIn("Torus_points", bpy.data.objects)
        self.assertEqual(bpy.ops.ed.redo(), {'FINISHED'})
        self.assertIn("Torus_points", bpy.data.objects)


class RegionsTest(unittest.TestCase):
    def setUp(self):
        reset()

    def check_regions(self, obj, roundness_bound):
        mesh = obj.data
        attribute = mesh.attributes[surface_ops.REGION]
        self.assertEqual((attribute.data_type, attribute.domain), ('INT', 'FACE'))
        region = mesh_io.read_face_values(mesh, surface_ops.REGION, np.int32)
        area = mesh_io.read_face_values(mesh, surface_ops.REGION_AREA).astype(np.float64)
        text = summary("equal_area_regions", obj.name)
        count = int(text.split(": ")[1].split(" regions")[0])
        spread = float(text.split("area spread ")[1].split(",")[0])
        # Roughly circular: the summary's median roundness (farthest over nearest boundary
        # distance from the centre; 1.155 for a hexagon, over 3 for the old grid's strips).
        roundness = float(text.split("roundness ")[1].split(" ")[0])
        self.assertGreaterEqual(roundness, 1.0)
        self.assertLess(roundness, roundness_bound)
        # Every face has a region, and every region holds faces.
        self.assertTrue(np.all((region >= 0) & (region < count)))
        self.assertEqual(len(np.unique(region)), count)
        # One area per region, as reported: its spread is the summary's.
        areas = np.array([area[region == r][0] for r in range(count)])
        for r in range(count):
            self.assertTrue(np.all(area[region == r] == areas[r]))
        self.assertAlmostEqual(np.ptp(areas) / areas.mean(), spread, delta=0.005)
        on_mesh = np.bincount(region, weights=face_areas(mesh), minlength=count)
        return areas, on_mesh

    def test_torus_regions(self):
        add_torus()
        run("equal_area_regions")
        # Measured: 30 regions, roundness median 1.39.
        areas, on_mesh = self.check_regions(bpy.data.objects["Torus"], 1.55)
        # The regions tile the smooth surface, the analytic torus (area 4π²Rr) up to the fit.
        self.assertAlmostEqual(areas.sum() / (4 * np.pi ** 2 * TORUS_R * TORUS_r), 1.0,
                               delta=0.01)
        # Faces go whole to the region of their centroid, so a region's faces hold its area
        # up to a ring of faces along its border.
        error = np.abs(on_mesh - areas) / areas
        self.assertLess(np.median(error), 0.25)
        print(f"\n  torus regions: {len(areas)}, area spread {np.ptp(areas) / areas.mean():.3f}, "
              f"face-sum error median {np.median(error):.3f} max {error.max():.3f}", end=" ")

    def test_cgal_mesh(self):
        test_parameterize.load_cgal("knot.off")
        run("equal_area_regions")
        # Measured: 29 regions, roundness median 1.65: a diameter of 0.2 of the diagonal (0.30)
        # spans most of the way round the knot's thin tube (area 2.08), so regions wrap around it.
        areas, _ = self.check_regions(bpy.data.objects["knot"], 1.85)
        print(f"\n  knot regions: {len(areas)}, spread {np.ptp(areas) / areas.mean():.3f}",
              end=" ")

    def test_edit_mode(self):
        torus = add_torus()
        bpy.ops.object.mode_set(mode='EDIT')
        run("equal_area_regions")
        self.assertEqual(torus.mode, 'EDIT')
        bpy.ops.object.mode_set(mode='OBJECT')
        self.assertIn(surface_ops.REGION, torus.data.attributes)

    def test_undo_removes_the_ids(self):
        torus = add_torus()
        bpy.ops.ed.undo_push(message="torus")
        self.assertEqual(bpy.ops.manifold_uv.equal_area_regions('EXEC_DEFAULT', True),
                         {'FINISHED'})
        self.assertIn(surface_ops.REGION, torus.data.attributes)
        self.assertEqual(bpy.ops.ed.undo(), {'FINISHED'})
        self.assertNotIn(surface_ops.REGION, bpy.data.objects["Torus"].data.attributes)


class LinesTest(unittest.TestCase):
    def setUp(self):
        reset()

    def test_torus_lines(self):
        add_torus()
        run("curvature_lines")
        obj = bpy.data.objects["Torus_lines"]
        self.assertEqual(obj.type, 'CURVE')
        self.assertEqual(obj.get(surface_ops.LINES_TAG), "Torus")
        curve = obj.data
        self.assertEqual([m.get(surface_ops.MATERIAL_TAG) for m in curve.materials], [1, 2])
        text = summary("curvature_lines", "Torus")
        self.assertIn(f"{len(curve.splines)} lines", text)
        families = [0, 0]
        d = 0.1 * TORUS_DIAGONAL
        for spline in curve.splines:
            co = np.empty(4 * len(spline.points), dtype=np.float32)
            spline.points.foreach_get("co", co)
            P = co.reshape(-1, 4)[:, :3].astype(np.float64)
            self.assertEqual(spline.type, 'POLY')
            # On the smooth surface, which is the torus to under 1% of r.
            self.assertLess(tube_distance(P).max(), 0.01 * TORUS_r)
            families[spline.material_index] += 1
            phi = np.unwrap(np.arctan2(P[:, 1], P[:, 0]))
            if spline.material_index == 0:
                # Along k1 = 1/r: a meridian, one axis angle.
                self.assertLess(np.ptp(phi), 0.05)
            else:
                # Along k2: a parallel, one height and one distance from the axis.
                self.assertLess(np.ptp(P[:, 2]), 0.02 * TORUS_r)
            if spline.use_cyclic_u:
                # A closed line ends near where it starts (within a step, 0.1 spacing).
                self.assertLess(np.linalg.norm(P[-1] - P[0]), 0.15 * d)
        self.assertIn(f"({families[0]} max, {families[1]} min", text)
        self.assertGreater(min(families), 0)
        print(f"\n  torus lines: {families[0]} max, {families[1]} min", end=" ")

    def test_cgal_mesh(self):
        test_parameterize.load_cgal("knot.off")
        run("curvature_lines")
        curve = bpy.data.objects["knot_lines"].data
        self.assertGreater(len(curve.splines), 0)
        self.assertEqual({s.material_index for s in curve.splines}, {0, 1})


class SegmentsTest(unittest.TestCase):
    def setUp(self):
        reset()

    def check_segments(self, obj, pure=True):
        mesh = obj.data
        attribute = mesh.attributes[surface_ops.SEGMENT]
        self.assertEqual((attribute.data_type, attribute.domain), ('INT', 'FACE'))
        segment = mesh_io.read_face_values(mesh, surface_ops.SEGMENT, np.int32)
        K = mesh_io.read_face_values(mesh, surface_ops.SEGMENT_GAUSSIAN).astype(np.float64)
        count = int(summary("curvature_segments", obj.name).split(": ")[1].split(" ")[0])
        self.assertEqual(sorted(np.unique(segment)), list(range(count)))
        pairs = face_neighbours(mesh)
        same = segment[pairs[:, 0]] == segment[pairs[:, 1]]
        parts = connected_parts(len(segment), pairs[same])
        area = face_areas(mesh)
        # Pieces of one sign within one segment.
        same_sign = same & ((K[pairs[:, 0]] > 0) == (K[pairs[:, 1]] > 0))
        signed = connected_parts(len(segment), pairs[same_sign])
        minority, largest = 0.0, 0.0
        for s in range(count):
            inside = segment == s
            # One connected piece, of one curvature sign unless small pieces were merged.
            self.assertEqual(len(np.unique(parts[inside])), 1, f"segment {s} is in pieces")
            if pure:
                self.assertTrue(np.all(K[inside] > 0) or np.all(K[inside] <= 0),
                                f"segment {s} mixes curvature signs")
            mean_positive = np.dot(area[inside], K[inside]) > 0
            other = inside & ((K > 0) != mean_positive)
            minority += area[other].sum()
            for piece in np.unique(signed[other]):
                largest = max(largest, area[signed == piece].sum())
        return segment, K, minority / area.sum(), largest / area.sum()

    def test_torus_segments(self):
        torus = add_torus()
        run("curvature_segments")
        segment, K, _, _ = self.check_segments(torus)
        # The outer equator (K > 0) and the inner one (K < 0) are in different segments.
        centres = np.array([p.center[:] for p in torus.data.polygons])
        rho = np.hypot(centres[:, 0], centres[:, 1])
        outer, inner = np.argmax(rho), np.argmin(rho)
        self.assertGreater(K[outer], 0)
        self.assertLess(K[inner], 0)
        self.assertNotEqual(segment[outer], segment[inner])

    def test_cgal_mesh(self):
        knot = test_parameterize.load_cgal("knot.off")
        # Without merging, every segment is a connected piece of one sign.
        bpy.context.scene.manifold_uv.segment_min_area = 0.0
        run("curvature_segments")
        pure, _, _, _ = self.check_segments(knot)
        # Merging pieces under 1% of the area crosses K = 0 only for a piece that has no
        # neighbour of its sign (curvature_segmentation.h): every piece of the other sign
        # inside a segment is such a piece, under 1% of the area.
        bpy.context.scene.manifold_uv.segment_min_area = 0.01
        run("curvature_segments")
        merged, _, minority, largest = self.check_segments(knot, pure=False)
        self.assertLess(merged.max(), pure.max())
        self.assertLess(largest, 0.01)
        print(f"\n  knot segments: {pure.max() + 1} unmerged, {merged.max() + 1} merged; "
              f"{minority:.2%} of the area in segments of the other sign, in pieces of at most "
              f"{largest:.2%}", end=" ")


class FailureTest(unittest.TestCase):
    def setUp(self):
        reset()

    def test_a_failing_mesh_leaves_the_scene(self):
        add_torus()
        run("equal_area_regions")
        fan = test_parameterize.add_fan()
        bpy.data.objects["Torus"].select_set(True)
        for name in ("distribute_points", "equal_area_regions", "curvature_lines",
                     "curvature_segments"):
            with self.subTest(operator=name):
                before = scene_state()
                region = mesh_io.read_face_values(bpy.data.objects["Torus"].data,
                                                  surface_ops.REGION, np.int32)
                with self.assertRaises(RuntimeError) as raised:
                    getattr(bpy.ops.manifold_uv, name)()
                self.assertIn("Fan", str(raised.exception))
                self.assertEqual(scene_state(), before)
                self.assertTrue(np.array_equal(region, mesh_io.read_face_values(
                    bpy.data.objects["Torus"].data, surface_ops.REGION, np.int32)))
        self.assertTrue(fan.select_get())

    def test_only_a_non_mesh_selected(self):
        bpy.ops.object.empty_add()
        for name in ("distribute_points", "equal_area_regions", "curvature_lines",
                     "curvature_segments"):
            self.assertFalse(getattr(bpy.ops.manifold_uv, name).poll())

    def test_only_a_cloud_selected(self):
        add_torus()
        run("distribute_points")
        helpers.select_only(bpy.data.objects["Torus_points"])
        fake = helpers.Reports()
        self.assertEqual(surface_ops.MANIFOLD_UV_OT_curvature_segments.execute(fake, bpy.context),
                         {'CANCELLED'})
        self.assertEqual(fake.reports, [({'ERROR'}, "no mesh selected")])


class HelpersTest(unittest.TestCase):
    def test_region_face_areas(self):
        # A face without a region (-1, no chart held it) gets NaN, not a wrapped-around area.
        out = surface_ops.region_face_areas(np.array([1, -1, 0]), np.array([2.0, 3.0]))
        self.assertEqual(out[[0, 2]].tolist(), [3.0, 2.0])
        self.assertTrue(np.isnan(out[1]))

    def test_spline_points(self):
        co = surface_ops.spline_points(np.array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]))
        self.assertEqual(co.dtype, np.float32)
        self.assertEqual(co.tolist(), [[1, 2, 3, 1], [4, 5, 6, 1]])


class PanelTest(unittest.TestCase):
    def setUp(self):
        reset()

    def test_registered(self):
        for cls in surface_ops.CLASSES:
            self.assertTrue(cls.is_registered, cls.__name__)
            self.assertEqual(set(cls.bl_options), {'REGISTER', 'UNDO'})
            self.assertTrue(cls.__doc__ and cls.bl_label)
        self.assertEqual(sorted(c.bl_idname for c in surface_ops.CLASSES),
                         ["manifold_uv.curvature_lines", "manifold_uv.curvature_segments",
                          "manifold_uv.distribute_points", "manifold_uv.equal_area_regions"])

    def test_panel(self):
        layout = test_panel.Layout()
        panels.draw_surface(layout, bpy.context.scene.manifold_uv)
        for name in ("distribute_points", "equal_area_regions", "curvature_lines",
                     "curvature_segments"):
            self.assertIn(("operator", "manifold_uv." + name), layout.log)
        for name in ("points_spacing", "regions_spacing", "lines_spacing", "segment_classes",
                     "segment_min_area"):
            self.assertIn(("prop", name), layout.log)
        self.assertEqual(layout.labels(), ["No surface algorithm run yet"])
        add_torus()
        run("curvature_segments")
        layout = test_panel.Layout()
        panels.draw_surface(layout, bpy.context.scene.manifold_uv)
        labels = layout.labels()
        self.assertEqual(labels[0], "Torus")
        self.assertTrue(labels[1].endswith(" s") and "segments" in labels[1])
        self.assertIn("MANIFOLD_UV_PT_view3d_surface", dir(bpy.types))


if __name__ == "__main__":
    unittest.main()
