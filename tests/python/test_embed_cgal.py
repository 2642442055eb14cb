"""`manifold-uv embed --json` on CGAL's real meshes (issue #6, item 4): every component of every
mesh here reports all the fields of INTERFACES.md as finite numbers, and the manifold surface's
distance from OpenSubdiv's limit surface stays within what the triangle inequality allows.

One mesh per topology class, the former failures (the tetrahedra, anchor's 27.7 s), a mesh of
several components and a quad mesh, all under a few thousand triangles (about a minute of CPU
in all, measured 2026-12-15), and in the SLOW tier b9_mesh (47 components, once refused).
"""
import json
import math
import os
import subprocess

import numpy as np
import pytest

import cgal_data
from manifold_uv import _native, core

# (mesh, manifold of its components): plane, cylinder, sphere, torus, n_torus of genus 2, 3
# (through a refinement) and 4 (anchor: 104 faces without a chart, refined twice), the three
# tetrahedra (refined; judged against their limit surface), three components (a disk and two
# cylinders), quads, and a polygon mesh (mpi.off).
MESHES = [
    ("nefertiti.off", {"plane"}),
    ("triangular_hole.off", {"cylinder"}),
    ("blob-closed.off", {"sphere"}),
    ("rotor.off", {"torus"}),
    ("eight.off", {"n_torus"}),
    ("3torus.off", {"n_torus"}),
    ("anchor.off", {"n_torus"}),
    ("tetrahedron.off", {"sphere"}),
    ("tet-shuffled.off", {"sphere"}),
    ("reference_tetrahedron.off", {"sphere"}),
    ("blobby_3cc.off", {"plane", "cylinder"}),
    ("cross_quad.off", {"sphere"}),
    # 52 polygons of up to 10 sides, ear-clipped into needles: a distorted torus map (area_max
    # 1.4e4) with 10 faces in no chart, embedded through one refinement level by the
    # uneven-grid fit (vertex error 0.020; 0.27 with the refined copy's plain fits). ~30 s CPU.
    ("mpi.off", {"torus"}),
]

SLOW = pytest.mark.skipif(not os.environ.get("MANIFOLD_UV_SLOW"),
                          reason="about 40 s of CPU, twice (CLI and core.embed): set MANIFOLD_UV_SLOW=1")

# 47 components (10,174 triangles). Its component 0 (4,793 triangles, 16 holes capped, a torus
# whose handle is one edge between two stretches of the same capped loop) was refused until its
# torus map went through the crowded relax (area_max 3.8e8 -> 5.6e4, 2 faces in no chart -> 0):
# it now fits without refinement (vertex error 0.14 of the diagonal). About 40 s of CPU.
MESHES.append(pytest.param("b9_mesh.off", {"plane", "cylinder", "sphere", "torus", "n_torus"},
                           marks=SLOW))

# Gauss-Bonnet's verdict per closed mesh. Immersions on which the theorem holds within the
# quadrature's bound: the tetrahedra and cross_quad.off folded until their fits were refitted
# stiffer (embed_unfolded: thin-plate weights 1e-2, 3e-2 and 1e-1). Still folding (the report's
# "immersion": false, measured area ratios at the fold): 3torus.off (4.1e-4), anchor.off
# (1.2e-4) and mpi.off, whose charts' own fits turn over (bench_embed_folds: 94-100% of the
# flipped points lie where a chart with weight flips) and no weight up to 1e-1 unfolds (the
# ladder now runs on spheres only). A strict list: a mesh that changes verdict fails.
IMMERSED = {"blob-closed.off", "eight.off", "tetrahedron.off", "tet-shuffled.off",
            "reference_tetrahedron.off", "cross_quad.off"}
FOLDED = {"3torus.off", "anchor.off", "mpi.off"}

FIELDS = ("vertex_error_max", "vertex_error_rms", "area")
LIMIT_FIELDS = ("distance_rms", "distance_max", "gaussian_rms_difference", "mesh_distance_max")


def embed_json(cli, name):
    p = subprocess.run([cli, "embed", cgal_data.mesh_path(name), "--json"], capture_output=True,
                       text=True)
    return p.returncode, json.loads(p.stdout), p.stderr


def centroid_gap(V, F, name):
    """Per component, the largest |E(centroid) - flat centroid| over its triangles, relative to
    the mesh's bounding diagonal (core.embed evaluates the CLI's surface)."""
    diagonal = np.linalg.norm(V.max(axis=0) - V.min(axis=0))
    gaps = []
    for c in core.embed(V, F).components:
        T = np.asarray(c.triangles)
        q = c.evaluate(np.arange(len(T)), np.full((len(T), 3), 1.0 / 3))
        flat = V[T].mean(axis=1)
        gaps.append(np.linalg.norm(q.position - flat, axis=1).max() / diagonal)
    return gaps


@pytest.mark.parametrize("name, manifolds", MESHES)
def test_every_field_is_a_finite_number(cli, name, manifolds):
    rc, out, err = embed_json(cli, name)
    assert rc == 0, json.dumps(out)[:2000] + err
    V, loops, sizes = _native.read_mesh(cgal_data.mesh_path(name))
    V = np.asarray(V, dtype=float)
    triangles_only = bool(np.all(np.asarray(sizes) == 3))
    assert {c["manifold"] for c in out["components"]} <= manifolds
    for c in out["components"]:
        assert "failure" not in c and c["method"] == "spline"
        values = [c[k] for k in FIELDS] + [c["opensubdiv"][k] for k in LIMIT_FIELDS]
        assert all(isinstance(x, float) and math.isfinite(x) for x in values), c
        assert c["area"] > 0 and 0 <= c["vertex_error_rms"] <= c["vertex_error_max"]
        o = c["opensubdiv"]
        assert o["scheme"] == ("loop" if triangles_only else "catmark")
        assert 0 <= o["distance_rms"] <= o["distance_max"]
        assert c["seconds"] >= 0
        # Gauss-Bonnet on every closed component: ∫K dA = 2πχ within the quadrature's own bound
        # wherever the surface is an immersion; otherwise the fold is named.
        g = c["gauss_bonnet"]
        if c["manifold"] in ("plane", "cylinder"):
            assert g is None, c
            continue
        if g is None:  # holes capped virtually: the surface has a boundary
            continue
        assert g["euler_characteristic"] == 2 - 2 * c["genus"]
        assert g["expected"] == pytest.approx(2 * math.pi * g["euler_characteristic"])
        assert math.isfinite(g["total_curvature"]) and g["quadrature_error"] >= 0
        print(f"{name}: ∫K dA / 4π {g['total_curvature'] / (4 * math.pi):.5f}, bound "
              f"{g['quadrature_error'] / (4 * math.pi):.2e}, immersion {g['immersion']}")
        assert g["resolved"] == (g["quadrature_error"] <= 0.05 * 4 * math.pi)
        if name in IMMERSED:
            assert g["immersion"] is True and g["holds"], g
        if name in FOLDED:
            assert g["immersion"] is False, g
        if g["immersion"] is True and g["resolved"]:
            assert g["holds"] and g["fold"] is None, g
            assert abs(g["total_curvature"] - g["expected"]) <= g["quadrature_error"] + 1e-8
        elif g["immersion"] is True:  # the cells ran out first (rotor): no verdict
            assert not g["holds"] and g["fold"] is None, g
        else:
            assert not g["holds"] and len(g["fold"]["position"]) == 3, g
    if not triangles_only:
        return
    # Each sample E(c_t) lies within |E(c_t) - c_t| of the flat centroid c_t, and c_t within
    # mesh_distance_max of the limit point at the triangle's centre, so
    # distance_max <= max_t |E(c_t) - c_t| + mesh_distance_max (closest points can only be
    # nearer). A closest-point search stuck in a far local minimum would break it.
    if len(sizes) == 0:
        return
    F = (np.asarray(loops), np.asarray(sizes))
    for c, gap in zip(out["components"], centroid_gap(V, F, name)):
        o = c["opensubdiv"]
        print(f"{name}: {c['manifold']}, distance_max {o['distance_max']:.3e} <= surface's "
              f"centroid gap {gap:.3e} + limit's mesh distance {o['mesh_distance_max']:.3e}")
        assert o["distance_max"] <= gap + o["mesh_distance_max"] + 1e-9
