"""Coarse meshes through `manifold-uv embed` and core.embed (issue #6): components too coarse
for their charts are embedded through a midpoint refinement and reported on the input's
triangles; with --refine-levels 0 they are refused, naming a triangle and the remedy."""
import json
import subprocess

import numpy as np
import pytest

import cgal_data
import meshgen
from manifold_uv import _native, core

# (mesh, tessellation segments per edge). The tetrahedra are refused again since the
# area-weighted fit of uneven charts (their refined fits miss a vertex by 0.14 of the diagonal;
# tests/cpp/embed/coarse_embedding_test.cpp lists them).
COARSE = [("cube.off", 12), ("hedra.off", 12), ("octahedron.off", 12), ("icosahedron.off", 12),
          ("beam.off", 12), ("horizons-domain.off", 12)]


def run(cli, *args):
    return subprocess.run([cli, *args], capture_output=True, text=True)


def read_obj(path):
    V, F = [], []
    for line in open(path):
        w = line.split()
        if w and w[0] == "v":
            V.append([float(x) for x in w[1:4]])
        elif w and w[0] == "f":
            F.append([int(x.split("/")[0]) - 1 for x in w[1:]])
    return np.array(V), np.array(F)


@pytest.mark.parametrize("name, k", COARSE)
def test_coarse_mesh_embeds_with_a_closed_tessellation(cli, tmp_path, name, k):
    path = cgal_data.mesh_path(name)
    p = run(cli, "embed", path, "--json", "--out", str(tmp_path / "smooth"), "--density", str(k))
    assert p.returncode == 0, p.stdout + p.stderr
    (c,) = json.loads(p.stdout)["components"]
    assert c["refinement_levels"] >= 1 and np.isfinite([c["area"], c["vertex_error_max"]]).all()
    P, T = read_obj(str(tmp_path / "smooth.obj"))
    V, loops, sizes = _native.read_mesh(path)
    assert len(T) == k * k * int(np.sum(np.asarray(sizes) - 2))  # k² per input triangle
    # Closed: every directed edge once, and its reverse once.
    edges = np.concatenate([T[:, [0, 1]], T[:, [1, 2]], T[:, [2, 0]]])
    keys = set(map(tuple, edges))
    assert len(keys) == len(edges) and all((b, a) in keys for a, b in keys)
    area = 0.5 * np.linalg.norm(np.cross(P[T[:, 1]] - P[T[:, 0]], P[T[:, 2]] - P[T[:, 0]]), axis=1).sum()
    # The flat tessellation's area tends to the quadrature area (O(1/k²)).
    assert abs(area / c["area"] - 1) < 0.03


def test_refusal_without_refinement_names_the_triangle(cli):
    p = run(cli, "embed", cgal_data.mesh_path("cube.off"), "--json", "--refine-levels", "0")
    (c,) = json.loads(p.stdout)["components"]
    assert p.returncode == 3 and c["area"] is None and c["refinement_levels"] == 0
    assert "triangle" in c["failure"], c["failure"]
    p = run(cli, "embed", cgal_data.mesh_path("cube.off"), "--refine-levels", "-1")
    assert p.returncode != 0


def test_core_evaluates_a_refined_cube_on_the_input_triangles():
    V, loops, sizes = _native.read_mesh(cgal_data.mesh_path("cube.off"))
    (c,) = core.embed(V, (loops, sizes)).components
    T = np.asarray(c.triangles)
    assert len(T) == 12 and "failure" not in c.to_dict() and c.refinement_levels >= 1
    # Each input vertex from every triangle holding it: one point of the surface.
    for v in range(len(V)):
        holders = [(t, list(T[t]).index(v)) for t in range(len(T)) if v in T[t]]
        bary = np.eye(3)[[k for _, k in holders]]
        q = c.evaluate([t for t, _ in holders], bary)
        assert np.ptp(q.position, axis=0).max() < 1e-9
    with pytest.raises(ValueError, match="refine_levels"):
        core.embed(V, (loops, sizes), refine_levels=-1)


def sub_triangles(k):
    """Barycentric corners (k², 3, 3) of the k² triangles of a triangle split k times."""
    out = []
    for j in range(k):
        for i in range(k - j):
            a, b, c = (k - i - j, i, j), (k - i - j - 1, i + 1, j), (k - i - j - 1, i, j + 1)
            out.append([a, b, c])
            if i + j + 1 < k:
                out.append([b, (k - i - j - 2, i + 1, j + 1), c])
    return np.array(out, dtype=float) / k


def test_core_embeds_the_coarse_icosphere_with_its_curvature():
    # Blender's 320-face icosphere of radius 2 (blender_tests/test_smooth_surface.py): the
    # same bounds, through core.embed, on the points of a 3-segment split of every triangle.
    V, F = meshgen.icosphere(2)
    assert len(V) == 162 and len(F) == 320
    (c,) = core.embed(2.0 * V, F).components
    assert "failure" not in c.to_dict()
    S = sub_triangles(3)
    T = np.repeat(np.arange(len(c.triangles)), len(S) * 3)
    corners = c.evaluate(T, np.tile(S.reshape(-1, 3), (len(c.triangles), 1)))
    P = corners.position.reshape(-1, 3, 3)
    centre = c.evaluate(np.repeat(np.arange(len(c.triangles)), len(S)),
                        np.tile(S.mean(axis=1), (len(c.triangles), 1)))
    K, H = corners.gaussian, corners.mean
    assert np.abs(np.linalg.norm(corners.position, axis=1) - 2.0).max() < 0.02 * 2.0
    assert np.sqrt(np.mean((K - 0.25) ** 2)) / 0.25 < 0.05
    assert np.sqrt(np.mean((H - 0.5) ** 2)) / 0.5 < 0.03
    area = 0.5 * np.linalg.norm(np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]), axis=1)
    assert abs(np.dot(area, centre.gaussian) / (4 * np.pi) - 1) < 0.02
