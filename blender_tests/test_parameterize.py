"""Parameterize on Blender's primitives and CGAL meshes: the layers it writes, their sizes and
ranges, the partition of unity, the 8-UV-map budget, re-runs, undo and atomicity."""
import os
import sys
import time
import unittest

import bpy
import numpy as np

import cgal_data
import helpers

sys.path.append(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "python"))
import meshgen  # noqa: E402  (the Python tests' generated meshes)
from manifold_uv import core, layers, mesh_io, native, operators

CGAL = ("elk.off", "head.off", "mesh_with_border.off")  # torus, sphere, plane
CHART_COUNTS = {"plane": 1, "cylinder": 3, "sphere": 6, "torus": 9}


def reset():
    helpers.reset_scene()
    settings = bpy.context.scene.manifold_uv
    settings.maps.clear()
    settings.texture_size, settings.padding = 1024, 4


def load_cgal(name):
    V, loop_vertices, face_sizes = native.load().read_mesh(cgal_data.mesh_path(name))
    mesh = mesh_io.new_mesh(name.replace(".off", ""), V, loop_vertices, face_sizes)
    return helpers.add_object(mesh.name, mesh)


def add_fan():
    """Three triangles on one edge: a non-manifold edge."""
    mesh = bpy.data.meshes.new("Fan")
    mesh.from_pydata([(0, 0, 0), (1, 0, 0), (0.5, 1, 0), (0.5, -1, 0), (0.5, 0, 1)], [],
                     [(0, 1, 2), (1, 0, 3), (0, 1, 4)])
    return helpers.add_object("Fan", mesh)


def layer_names(mesh):
    return ([layer.name for layer in mesh.uv_layers], sorted(a.name for a in mesh.attributes))


def full_snapshot(mesh):
    """Names of every UV map and attribute and the contents of the mesh arrays and UV maps."""
    uv = {layer.name: mesh_io.read_corner_floats(mesh, layer.name, 2) for layer in mesh.uv_layers}
    return layer_names(mesh), helpers.snapshot(mesh), uv


def parameterize():
    status = bpy.ops.manifold_uv.parameterize()
    assert status == {'FINISHED'}, status


def islands_of(uv, triangles_loops):
    """Island label per triangle: triangles are joined where they share an atlas point (the
    same uv to 1e-7), so an island is a connected piece of the atlas."""
    T = len(triangles_loops)
    parent = np.arange(T)

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    keys = np.round(uv[triangles_loops.ravel()] * 1e7).astype(np.int64)
    owner = {}
    for k, key in enumerate(map(tuple, keys)):
        t = k // 3
        if key in owner:
            a, b = find(owner[key]), find(t)
            if a != b:
                parent[a] = b
        else:
            owner[key] = t
    return np.array([find(t) for t in range(T)])


def overlapping_cells(uv, triangles_loops, labels, size=512):
    """Cells of a size² grid whose centre lies inside triangles of two different islands."""
    owner = np.full((size, size), -1, dtype=np.int64)
    clashes = 0
    for t, cx, cy in helpers.texels_inside(uv, triangles_loops, size, 1e-9):
        current = owner[cx, cy]
        clashes += int(np.count_nonzero((current >= 0) & (current != labels[t])))
        owner[cx, cy] = labels[t]
    return clashes


class LayerChecks:
    """Checks every layer Parameterize wrote on `obj` against core.parameterize of its mesh."""

    def check_layers(self, obj, expected_manifold=None):
        mesh = obj.data
        V, loop_vertices, face_sizes = mesh_io.mesh_arrays(mesh)
        result = core.parameterize(V, (loop_vertices, face_sizes))
        L, F = len(mesh.loops), len(mesh.polygons)
        C = max(c.charts for c in result.components)
        if expected_manifold:
            self.assertEqual([c.manifold for c in result.components], [expected_manifold])
            self.assertEqual(C, CHART_COUNTS[expected_manifold])
        uv_names, attribute_names = layer_names(mesh)
        own = [n for n in uv_names + attribute_names if n.startswith("muv_")]
        expected = (["muv_atlas", "muv_partition", "muv_distortion_area",
                     "muv_distortion_conformal"] + [f"muv_chart_{c}" for c in range(C)] +
                    [f"muv_blend_{c}" for c in range(C)])
        self.assertEqual(sorted(own), sorted(expected))
        self.assertIn("muv_atlas", uv_names)
        self.assertLessEqual(len(uv_names), 8)
        charts = np.stack([mesh_io.read_corner_floats(mesh, f"muv_chart_{c}", 2)
                           for c in range(C)])
        blends = np.stack([mesh_io.read_corner_floats(mesh, f"muv_blend_{c}", 1)
                           for c in range(C)])
        self.assertEqual(charts.shape, (C, L, 2))
        self.assertEqual(blends.shape, (C, L))
        # The partition of unity, renormalised over the holding charts.
        np.testing.assert_allclose(blends.sum(axis=0), 1.0, atol=1e-6)
        self.assertGreaterEqual(blends.min(), 0.0)
        # Which charts hold each polygon, from chart_st: every triangle finite in the chart.
        face_of_loop = np.repeat(np.arange(F), face_sizes)
        held = np.ones((F, C), dtype=bool)
        st_of_loop = np.full((L, C, 2), np.nan)
        for comp in result.components:
            finite = np.isfinite(comp.chart_st).all(axis=(1, 3))  # (T, c)
            padded = np.zeros((len(finite), C), dtype=bool)
            padded[:, :comp.charts] = finite
            for t, f in enumerate(comp.triangle_face):
                held[f] &= padded[t]
            st = np.full((len(finite), 3, C, 2), np.nan)
            st[:, :, :comp.charts] = comp.chart_st
            st_of_loop[comp.triangle_corner.ravel()] = st.reshape(-1, C, 2)
        self.assertTrue(held.any(axis=1).all(), "a polygon held by no chart")
        corner_held = held[face_of_loop].T  # (C, L)
        self.assertTrue(np.all(blends[~corner_held] == 0.0))
        self.assertTrue(np.all(charts[~corner_held] == 0.0))
        # Held corners carry chart_st (float32 storage) inside the chart's unit square.
        expected_st = st_of_loop.transpose(1, 0, 2)[corner_held]
        np.testing.assert_allclose(charts[corner_held], expected_st, atol=1e-6)
        self.assertGreaterEqual(charts[corner_held].min(), -1e-6)
        self.assertLessEqual(charts[corner_held].max(), 1 + 1e-6)
        # The weights are the atlas's blend at the corner's canonical point, renormalised.
        for comp in result.components:
            raw = core.atlas(comp.manifold, comp.genus).blend(comp.corner_canonical.reshape(-1, 3))
            loops = comp.triangle_corner.ravel()
            mask = corner_held[:comp.charts, loops].T
            masked = np.where(mask, raw, 0.0)
            total = masked.sum(axis=1)
            good = total > 1e-6
            np.testing.assert_allclose(blends[:comp.charts, loops].T[good],
                                       masked[good] / total[good, None], atol=1e-5)
        # Face layers.
        partition = mesh_io.read_face_values(mesh, "muv_partition", np.int32)
        np.testing.assert_array_equal(partition, result.face_partition)
        self.assertTrue(np.all((partition >= 0) & (partition < C)))
        area = mesh_io.read_face_values(mesh, "muv_distortion_area")
        conformal = mesh_io.read_face_values(mesh, "muv_distortion_conformal")
        # Per polygon, the area-weighted mean over its triangles (zero-area ones left out).
        expected_area, expected_conformal = np.zeros(F), np.zeros(F)
        weight = np.zeros(F)
        for comp in result.components:
            a, b, c = (V[comp.triangles[:, k]] for k in range(3))
            w = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
            w[np.isnan(comp._native.area_ratio)] = 0
            for t, f in enumerate(comp.triangle_face):
                if w[t] > 0:
                    expected_area[f] += w[t] * comp._native.area_ratio[t]
                    expected_conformal[f] += w[t] * comp._native.conformal[t]
                    weight[f] += w[t]
        measured = weight > 0
        self.assertGreater(np.count_nonzero(measured), 0.9 * F)
        np.testing.assert_allclose(area[measured], expected_area[measured] / weight[measured],
                                   rtol=1e-5)
        np.testing.assert_allclose(conformal[measured],
                                   expected_conformal[measured] / weight[measured], rtol=1e-5)
        self.assertFalse(np.isnan(area).any() or np.isnan(conformal).any())
        self.assertTrue(np.all(area >= 0) and np.all(conformal >= 1 - 1e-5))
        # Atlas inside [0,1]², equal to the core's, islands without overlap.
        atlas = mesh_io.read_corner_floats(mesh, "muv_atlas", 2)
        np.testing.assert_allclose(atlas, result.corner_atlas_uv, atol=1e-6)
        self.assertGreaterEqual(atlas.min(), 0.0)
        self.assertLessEqual(atlas.max(), 1.0)
        triangles = np.concatenate([c.triangle_corner for c in result.components])
        labels = islands_of(atlas, triangles)
        self.assertEqual(overlapping_cells(atlas, triangles, labels), 0)
        entries = [e for e in bpy.context.scene.manifold_uv.maps if e.object_name == obj.name]
        self.assertEqual(len(entries), len(result.components))
        for entry, comp in zip(entries, result.components):
            self.assertEqual((entry.manifold, entry.charts, entry.bijective),
                             (comp.manifold, comp.charts, True))
            if comp.distortion.area_rms is None:
                self.assertTrue(np.isnan(entry.area_rms))
            else:
                self.assertAlmostEqual(entry.area_rms, comp.distortion.area_rms, places=5)
            self.assertEqual(entry.islands, result.atlas.islands)
        return result, len(np.unique(labels))


class ParameterizeTest(LayerChecks, unittest.TestCase):
    def setUp(self):
        reset()

    def run_on(self, obj, manifold):
        helpers.select_only(obj)
        start = time.perf_counter()
        parameterize()
        seconds = time.perf_counter() - start
        result, islands = self.check_layers(obj, manifold)
        d = result.components[0].distortion
        print(f"\n  {obj.name}: {len(obj.data.polygons)} faces, {manifold}, {islands} islands, "
              f"utilisation {result.atlas.utilisation:.2f}, area_rms {d.area_rms}, "
              f"conformal_mean {d.conformal_mean}, operator {seconds:.2f} s")

    def test_ico_sphere(self):
        bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=3)
        self.run_on(bpy.context.active_object, "sphere")

    def test_torus(self):
        bpy.ops.mesh.primitive_torus_add()
        self.run_on(bpy.context.active_object, "torus")

    def test_grid(self):
        bpy.ops.mesh.primitive_grid_add(x_subdivisions=9, y_subdivisions=7)
        self.run_on(bpy.context.active_object, "plane")

    def test_open_cylinder(self):
        bpy.ops.mesh.primitive_cylinder_add(vertices=24, end_fill_type='NOTHING')
        self.run_on(bpy.context.active_object, "cylinder")

    def test_cgal_meshes(self):
        for name, manifold in zip(CGAL, ("torus", "sphere", "plane")):
            with self.subTest(mesh=name):
                reset()
                self.run_on(load_cgal(name), manifold)

    def test_faces_no_chart_window_holds_get_extended_coordinates(self):
        # CGAL's 3torus: 11 of its 23 quads lie in no chart window; they get their chart's
        # extended frame (INTERFACES.md's corner_st), so no corner is left without coordinates
        # (tests/python/test_layers_extended_frame.py checks the arrays themselves).
        obj = load_cgal("3torus.off")
        helpers.select_only(obj)
        parameterize()
        mesh = obj.data
        V, loop_vertices, face_sizes = mesh_io.mesh_arrays(mesh)
        result = core.parameterize(V, (loop_vertices, face_sizes))
        arrays = layers.corner_layers(result, V, face_sizes, core.atlas)
        self.assertGreater(arrays.unheld_faces, 0)
        C = arrays.chart_count
        charts = np.stack([mesh_io.read_corner_floats(mesh, f"muv_chart_{c}", 2)
                           for c in range(C)])
        blends = np.stack([mesh_io.read_corner_floats(mesh, f"muv_blend_{c}", 1)
                           for c in range(C)])
        np.testing.assert_allclose(charts, arrays.chart_uv, atol=1e-6)
        np.testing.assert_allclose(blends, arrays.blend, atol=1e-6)
        np.testing.assert_allclose(blends.sum(axis=0), 1.0, atol=1e-6)
        # A weighted corner at (0, 0) was the old texture hole's placeholder.
        self.assertFalse(((blends > 0) & (charts == 0).all(axis=2)).any())

    def test_edit_mode(self):
        bpy.ops.mesh.primitive_torus_add(major_segments=24, minor_segments=8)
        torus = bpy.context.active_object
        bpy.ops.object.mode_set(mode='EDIT')
        parameterize()
        self.assertEqual(torus.mode, 'EDIT')
        bpy.ops.object.mode_set(mode='OBJECT')
        self.check_layers(torus, "torus")

    def test_uv_budget_with_three_uv_maps(self):
        bpy.ops.mesh.primitive_torus_add()
        torus = bpy.context.active_object
        mesh = torus.data
        while len(mesh.uv_layers) < 3:
            mesh.uv_layers.new(name=f"Mine{len(mesh.uv_layers)}")
        mine = [layer.name for layer in mesh.uv_layers]
        before = {n: mesh_io.read_corner_floats(mesh, n, 2) for n in mine}
        parameterize()
        uv_names, attribute_names = layer_names(mesh)
        self.assertEqual(len(uv_names), 8)
        self.assertEqual(uv_names[:3], mine)
        self.assertEqual(uv_names[3:], ["muv_atlas"] + [f"muv_chart_{c}" for c in range(4)])
        for c in range(4, 9):
            self.assertIn(f"muv_chart_{c}", attribute_names)
            attribute = mesh.attributes[f"muv_chart_{c}"]
            self.assertEqual((attribute.data_type, attribute.domain), ('FLOAT2', 'CORNER'))
        for n in mine:
            np.testing.assert_array_equal(mesh_io.read_corner_floats(mesh, n, 2), before[n])
        self.check_layers(torus, "torus")
        self.assertEqual(bpy.context.scene.manifold_uv.maps[0].uv_charts, 4)

    def test_eight_uv_maps_leave_no_slot_for_the_atlas(self):
        bpy.ops.mesh.primitive_ico_sphere_add()
        obj = bpy.context.active_object
        while len(obj.data.uv_layers) < 8:
            obj.data.uv_layers.new(name=f"Mine{len(obj.data.uv_layers)}")
        before = full_snapshot(obj.data)
        fake = helpers.Reports()
        self.assertEqual(operators.MANIFOLD_UV_OT_parameterize.execute(fake, bpy.context),
                         {'CANCELLED'})
        self.assertEqual(len(fake.reports), 1)
        self.assertIn("no slot left for muv_atlas", fake.reports[0][1])
        self.assert_same(before, full_snapshot(obj.data))

    def test_rerun_replaces_the_layers(self):
        bpy.ops.mesh.primitive_torus_add(major_segments=24, minor_segments=8)
        torus = bpy.context.active_object
        parameterize()
        first = full_snapshot(torus.data)
        parameterize()
        self.assertEqual(len(bpy.context.scene.manifold_uv.maps), 1)
        self.assert_same(first, full_snapshot(torus.data))
        # From a different packing the atlas changes, and still nothing is duplicated.
        bpy.context.scene.manifold_uv.padding = 16
        parameterize()
        self.assertEqual(layer_names(torus.data), first[0])
        self.check_layers_names_unique(torus.data)

    def check_layers_names_unique(self, mesh):
        uv_names, attribute_names = layer_names(mesh)
        names = uv_names + attribute_names
        self.assertEqual(len(names), len(set(names)))

    def test_undo_restores_the_mesh(self):
        bpy.ops.mesh.primitive_torus_add(major_segments=24, minor_segments=8)
        before = full_snapshot(bpy.data.objects["Torus"].data)
        # Under -b the undo stack exists once a step is pushed; a script's operator call pushes
        # its own step (the operator's UNDO option) when called with undo=True.
        bpy.ops.ed.undo_push(message="torus")
        self.assertEqual(bpy.ops.manifold_uv.parameterize('EXEC_DEFAULT', True), {'FINISHED'})
        self.assertIn("muv_atlas", bpy.data.objects["Torus"].data.uv_layers)
        self.assertTrue(bpy.ops.ed.undo.poll())
        self.assertEqual(bpy.ops.ed.undo(), {'FINISHED'})
        self.assert_same(before, full_snapshot(bpy.data.objects["Torus"].data))
        self.assertEqual(bpy.ops.ed.redo(), {'FINISHED'})
        self.assertIn("muv_atlas", bpy.data.objects["Torus"].data.uv_layers)

    def assert_same(self, before, after):
        self.assertEqual(before[0], after[0])
        for old, new in zip(before[1], after[1]):
            np.testing.assert_array_equal(old, new)
        self.assertEqual(sorted(before[2]), sorted(after[2]))
        for name in before[2]:
            np.testing.assert_array_equal(before[2][name], after[2][name])

    def test_non_manifold_fan_is_left_untouched(self):
        fan = add_fan()
        fan.data.uv_layers.new(name="Mine")
        before = full_snapshot(fan.data)
        with self.assertRaises(RuntimeError) as raised:
            bpy.ops.manifold_uv.parameterize()
        self.assertIn("Fan", str(raised.exception))
        self.assert_same(before, full_snapshot(fan.data))
        self.assertEqual(len(bpy.context.scene.manifold_uv.maps), 0)

    def test_unverified_map_leaves_the_mesh_untouched(self):
        # A real map that does not verify: a capsule 100 times longer than wide, whose sphere
        # map crushes the ends past what doubles resolve (`manifold-uv map` exits 3 on it in
        # tests/python/test_map.py). The operator cancels, says why, and writes nothing.
        V, F = meshgen.capsule(100)
        mesh = bpy.data.meshes.new("Capsule")
        mesh.from_pydata(V.tolist(), [], F.tolist())
        capsule = helpers.add_object("Capsule", mesh)
        capsule.data.uv_layers.new(name="Mine")
        before = full_snapshot(capsule.data)
        helpers.select_only(capsule)
        with self.assertRaises(RuntimeError) as raised:
            bpy.ops.manifold_uv.parameterize()
        message = str(raised.exception)
        self.assertIn("Capsule: component 0 (genus 0 sphere) has no bijective map", message)
        self.assertIn("fold", message)
        self.assert_same(before, full_snapshot(capsule.data))
        self.assertEqual(len(bpy.context.scene.manifold_uv.maps), 0)

    def test_a_bad_object_cancels_the_good_ones(self):
        bpy.ops.mesh.primitive_torus_add(major_segments=24, minor_segments=8)
        torus = bpy.context.active_object
        parameterize()
        earlier = full_snapshot(torus.data)
        bpy.context.scene.manifold_uv.padding = 20
        fan = add_fan()
        helpers.select_only(torus, fan)
        fan_before = full_snapshot(fan.data)
        with self.assertRaises(RuntimeError):
            bpy.ops.manifold_uv.parameterize()
        self.assert_same(earlier, full_snapshot(torus.data))
        self.assert_same(fan_before, full_snapshot(fan.data))
        # The stored maps of the earlier run stay.
        self.assertEqual(helpers_map_objects(), ["Torus"])

    def test_operator_options(self):
        cls = operators.MANIFOLD_UV_OT_parameterize
        self.assertEqual((cls.bl_label, cls.bl_options), ("Parameterize", {'REGISTER', 'UNDO'}))

    def test_two_components_share_the_chart_layers(self):
        bpy.ops.mesh.primitive_ico_sphere_add(location=(-4, 0, 0), subdivisions=2)
        bpy.ops.mesh.primitive_torus_add(location=(4, 0, 0), major_segments=24,
                                         minor_segments=8)
        bpy.ops.object.select_all(action='SELECT')
        bpy.ops.object.join()
        obj = bpy.context.active_object
        parameterize()
        result, _ = self.check_layers(obj)
        self.assertEqual(sorted(c.manifold for c in result.components), ["sphere", "torus"])
        self.assertEqual(len(bpy.context.scene.manifold_uv.maps), 2)


def helpers_map_objects():
    return bpy.context.scene.manifold_uv.objects_in_maps()


def blend_jump(mesh):
    """The largest difference between the blend weights of one chart at two corners of the
    same vertex: the seam the per-polygon renormalisation leaves in the blended texture."""
    loop_vertices = mesh_io.mesh_arrays(mesh)[1]
    jump = 0.0
    c = 0
    while f"muv_blend_{c}" in mesh.attributes:
        w = mesh_io.read_corner_floats(mesh, f"muv_blend_{c}", 1)
        hi = np.full(len(mesh.vertices), -np.inf)
        lo = np.full(len(mesh.vertices), np.inf)
        np.maximum.at(hi, loop_vertices, w)
        np.minimum.at(lo, loop_vertices, w)
        jump = max(jump, float((hi - lo).max()))
        c += 1
    return jump


class BlendSeamTest(unittest.TestCase):
    def test_blend_jump_at_vertices_shrinks_under_refinement(self):
        jumps = []
        for major, minor in ((48, 12), (96, 24), (192, 48)):
            reset()
            bpy.ops.mesh.primitive_torus_add(major_segments=major, minor_segments=minor)
            parameterize()
            jumps.append(blend_jump(bpy.context.active_object.data))
        print("\n  torus blend jump at a vertex, 48x12 / 96x24 / 192x48: "
              + " / ".join(f"{j:.2e}" for j in jumps))
        self.assertGreater(jumps[0], 0.0)
        self.assertLess(jumps[1], 0.5 * jumps[0])
        self.assertLess(jumps[2], 0.5 * jumps[1])


if __name__ == "__main__":
    unittest.main()
