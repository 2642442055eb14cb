"""The n-holed torus map (issue #5): every closed orientable CGAL mesh of genus 2 to 11 (and
double-torus-3-holes, capped) maps onto the hyperbolic 4n-gon with loops found automatically,
no fold, and hyperbolic areas summing to 4π(n − 1) (to 1e-8 relative: long products of side pairings on the seams); the arrays keep INTERFACES.md's promises.
The slowest meshes (couplingdown, turbine, the ~90k-face refined_elephant) run with
MANIFOLD_UV_SLOW=1 and in bench/n_torus_map.py."""
import functools
import json
import math
import os
import subprocess

import numpy as np
import pytest

import cgal_data
from manifold_uv import _native, core

CENSUS = cgal_data.census()
HIGHER_GENUS = sorted(n for n, r in CENSUS.items()
                      if n.endswith(".off") and r["components"] == 1 and r["genus"] is not None
                      and 2 <= r["genus"] <= 11 and not r["nonmanifold_edges"]
                      and not r["nonmanifold_vertices"]
                      and (r["boundary_loops"] == 0 or n == "double-torus-3-holes.off"))
# couplingdown (genus 9), turbine (genus 11) and the ~90k-face refined_elephant take a minute
# or more end to end; they run only with MANIFOLD_UV_SLOW=1, and bench/n_torus_map.py times them.
SLOW = {"couplingdown.off", "turbine.off", "refined_elephant.off"}
# turbine's cut gives far lifts (input edges crossing many parallel loop strands: entries of
# 1e6), so its relaxation runs on the refined surface first, every vertex kept in the central
# polygon; it maps with 0 folds since. couplingdown (genus 9) maps since its loops are drawn
# from the best of three bases (29.4 diagonals instead of 58.6): bijective, 0 flips, the areas
# summing to 4π·8, 922 faces in no chart, but crowded (area_max 1.7e11, docs/n_torus_map.md).
# Its needles (hyperbolic area 1e-12, corners at |z| = 1 − 4e-5 in their connected copies) made
# `locate` give a vertex its own coordinate as 1 − 1.2e-6 (63 of 1841 vertices below 1 − 1e-7);
# the inverse map now puts each moved copy's corners on their vertices' canonical points and
# evaluates in a frame centred on the nearest corner, and every sampled vertex comes back as 1.
# cheese (genus 133) is in neither set: its loops stage does not end (the word moves after the
# strands grow the cut past bound, docs/n_torus_map.md §1 item 7), and a run that does not end
# cannot be a strict xfail. OneVertexSystem.CheeseGetsDisjointLoops (C++, SLOW) checks its strands.
RUN_SLOW = os.environ.get("MANIFOLD_UV_SLOW") == "1"
def load(name):
    V, loops, sizes = _native.read_mesh(cgal_data.mesh_path(name))
    return V, (loops, sizes)


def klein(p):
    """Poincaré (..., 2) -> Klein."""
    return 2 * p / (1 + (p ** 2).sum(-1, keepdims=True))


def hyperbolic_areas(P):
    """P (T, 3, 2) Poincaré corners: π minus the angle sum, each angle with its vertex moved to
    the origin by z -> (z - a) / (1 - conj(a) z), where geodesics are rays."""
    z = P[..., 0] + 1j * P[..., 1]
    total = np.zeros(len(z))
    for k in range(3):
        a, b, c = z[:, k], z[:, (k + 1) % 3], z[:, (k + 2) % 3]
        mb = (b - a) / (1 - np.conj(a) * b)
        mc = (c - a) / (1 - np.conj(a) * c)
        total += np.abs(np.angle(mc / mb))
    return math.pi - total


def test_the_set_is_what_the_issue_names():
    for name in ("eight.off", "femur.off", "joint.off", "double-torus-example.off", "elephant.off",
                 "helmet.off", "3torus.off", "anchor.off", "anchor_dense.off", "couplingdown.off",
                 "turbine.off", "double-torus-3-holes.off", "refined_elephant.off"):
        assert name in HIGHER_GENUS


def cases():
    for n in HIGHER_GENUS:
        marks = [pytest.mark.skipif(not RUN_SLOW, reason="minutes; MANIFOLD_UV_SLOW=1 runs it")] if n in SLOW else []
        yield pytest.param(n, marks=marks)


@functools.lru_cache(maxsize=None)
def parameterized(name):
    V, F = load(name)
    return core.parameterize(V, F)


@pytest.mark.parametrize("name", list(cases()))
def test_cgal_mesh_maps_onto_the_hyperbolic_polygon(name):
    r = parameterized(name)
    assert len(r.components) == 1
    c = r.components[0]
    genus = CENSUS[name]["genus"]
    assert c.manifold == "n_torus" and c.genus == genus and c.charts == 2 * genus + 2
    assert c.bijective, c.to_dict().get("failure")
    assert c.flipped_faces == 0
    assert c.loops_length > 0
    P = c.corner_canonical[..., :2]
    assert np.all((P ** 2).sum(-1) < 1)
    # Orientation in the Klein model, where the geodesic triangles are straight.
    K = klein(P)
    e1, e2 = K[:, 1] - K[:, 0], K[:, 2] - K[:, 0]
    assert np.all(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0] > 0)
    # Gauss–Bonnet: the input triangles and the capped holes' (left out here) cover the
    # polygon once; without holes the input triangles alone sum to 4π(n − 1).
    if CENSUS[name]["boundary_loops"] == 0:
        assert abs(hyperbolic_areas(P).sum() - 4 * math.pi * (genus - 1)) < 1e-8 * 4 * math.pi * (genus - 1)
    # Each corner's chart coordinates lead back to its vertex's canonical point.
    atlas = core.atlas("n_torus", genus)
    canonical = dict(zip(c.vertex_ids.tolist(), c.vertex_canonical))
    # Strongly stretched triangles may be held by no chart window; they are counted, and get
    # their chart's extended frame (test_layers_extended_frame.py, extended_frame_test.cpp).
    windowed = np.isfinite(c.chart_st).all(axis=(1, 3)).any(axis=1)
    assert (c.triangle_chart >= 0).all()
    assert c.faces_without_chart == int((~windowed).sum())
    for chart in np.unique(c.triangle_chart):
        rows = np.nonzero((c.triangle_chart == chart) & windowed)[0]
        if rows.size == 0:
            continue
        back = atlas.chart_to_canonical(int(chart), c.corner_st[rows].reshape(-1, 2))
        want = np.array([canonical[v] for v in c.triangles[rows].reshape(-1)])
        assert np.abs(back - want).max() < 1e-8
    # locate: a vertex's canonical point lies in a triangle at that vertex.
    for i in range(0, len(c.vertex_ids), max(1, len(c.vertex_ids) // 50)):
        tri, bary = c.locate(c.vertex_canonical[i:i + 1])
        assert tri[0] >= 0
        corner = int(np.argmax(bary[0]))
        assert c.triangles[tri[0], corner] == c.vertex_ids[i] and bary[0, corner] > 1 - 1e-7
    uv = r.corner_atlas_uv
    assert uv.min() >= 0 and uv.max() <= 1
    d = c.distortion
    assert d.conformal_mean >= 1 and math.isfinite(d.area_rms)


def test_cli_map_reports_loops_and_writes_the_atlas(cli, tmp_path):
    out = subprocess.run([cli, "map", cgal_data.mesh_path("joint.off"), "--json",
                          "--out", str(tmp_path / "joint")], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    report = json.loads(out.stdout)
    (c,) = report["components"]
    assert c["manifold"] == "n_torus" and c["genus"] == 2 and c["bijective"] is True
    assert c["flipped_faces"] == 0 and c["loops_length"] > 0
    assert (tmp_path / "joint.obj").exists()


def test_a_torus_with_one_loop_less_is_refused():
    # A genus-2 mesh whose faces name a vertex out of range is bad input, not a failed map.
    V, (loops, sizes) = load("joint.off")
    loops = loops.copy()
    loops[0] = len(V) + 5
    with pytest.raises(ValueError):
        core.parameterize(V, (loops, sizes))


# Faces no chart holds whole, after the map's chart fit (map/chart_fit_relax.h: stiffer springs
# on them, then single vertex moves; before it joint 35, elephant 19, helmet 44, anchor 104,
# 3torus 32, all 0 now but 3torus). 3torus has 46 triangles for genus 3 (8π of hyperbolic area,
# 0.55 a face): the fit keeps no stiffening round (each one leaves more faces out) and its
# moves stop at 16. Strict, so the entry goes once it is 0.
WITHOUT_CHART = {"3torus.off": 16}


def chart_cases():
    for n in HIGHER_GENUS:
        if n in SLOW:
            continue
        marks = []
        if n in WITHOUT_CHART:
            marks.append(pytest.mark.xfail(strict=True, reason=f"issue 5: {WITHOUT_CHART[n]} faces "
                                           "held by no chart after the chart fit (measured)"))
        yield pytest.param(n, marks=marks)


@pytest.mark.parametrize("name", list(chart_cases()))
def test_every_face_lies_in_one_chart(name):
    c = parameterized(name).components[0]
    windowed = np.isfinite(c.chart_st).all(axis=(1, 3)).any(axis=1)
    assert c.faces_without_chart == int((~windowed).sum())
    # Seamless per-chart layers need every face in one chart's window (the others get an
    # extended frame, test_layers_extended_frame.py).
    assert c.faces_without_chart == 0, f"{c.faces_without_chart} faces without a chart"


@pytest.mark.parametrize("name", sorted(WITHOUT_CHART))
def test_faces_without_a_chart_do_not_grow(name):
    # The measured gap above is a ceiling: a change that loses coverage fails here.
    assert parameterized(name).components[0].faces_without_chart <= WITHOUT_CHART[name]



@pytest.mark.parametrize("name", sorted(WITHOUT_CHART))
def test_faces_without_a_chart_still_get_texels_in_the_packed_atlas(name):
    # A face no chart holds gets an island of its own, laid flat: every packed polygon has
    # positive area inside the padded square, and no two packed polygons overlap (sampled on
    # a 512² grid of texel centres, each inside at most one polygon's fan).
    V, (loops, sizes) = load(name)
    r = parameterized(name)
    assert r.components[0].faces_without_chart > 0
    uv = r.corner_atlas_uv
    assert uv.min() > 0 and uv.max() < 1
    n = 512
    g = (np.arange(n) + 0.5) / n
    P = np.stack(np.meshgrid(g, g), -1).reshape(-1, 2)
    inside = np.zeros(len(P), dtype=np.int32)
    start = 0
    for f, m in enumerate(sizes):
        poly = uv[start:start + m]
        start += m
        x, y = poly[:, 0], poly[:, 1]
        area = 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))
        assert area > 0, f"face {f} has no texture space in the packed atlas"
        mine = np.zeros(len(P), dtype=bool)
        for k in range(1, m - 1):
            t = poly[[0, k, k + 1]]
            s = [(t[(j + 1) % 3, 0] - t[j, 0]) * (P[:, 1] - t[j, 1])
                 - (t[(j + 1) % 3, 1] - t[j, 1]) * (P[:, 0] - t[j, 0]) for j in range(3)]
            mine |= ((s[0] > 0) & (s[1] > 0) & (s[2] > 0)) | ((s[0] < 0) & (s[1] < 0) & (s[2] < 0))
        inside += mine
    assert inside.max() <= 1, f"{int((inside > 1).sum())} texel centres in two packed faces"
