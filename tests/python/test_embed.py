"""manifold_uv.core.embed and `manifold-uv embed`: the smooth surface's report, evaluate() at
mesh points against an analytic torus, the watertight tessellation, CGAL meshes, and the
refusals."""
import json
import os
import subprocess

import numpy as np
import pytest

import cgal_data
import meshgen
from manifold_uv import _native, core

FIELDS = {"method", "vertex_error_max", "vertex_error_rms", "area", "opensubdiv", "seconds"}
# mesh_distance_max: the limit surface's own distance from the mesh (beyond INTERFACES.md).
OSD_FIELDS = {"scheme", "distance_rms", "distance_max", "gaussian_rms_difference",
              "mesh_distance_max"}


def torus(R=3.0, r=1.0, nu=48, nv=24):
    """Quads of the torus of radii R, r, wound outward."""
    ph, th = np.meshgrid(2 * np.pi * np.arange(nu) / nu, 2 * np.pi * np.arange(nv) / nv)
    ph, th = ph.ravel(), th.ravel()
    V = np.stack([(R + r * np.cos(th)) * np.cos(ph), (R + r * np.cos(th)) * np.sin(ph), r * np.sin(th)], 1)
    i, j = np.meshgrid(np.arange(nu), np.arange(nv))
    i, j = i.ravel(), j.ravel()
    vid = lambda a, b: (b % nv) * nu + a % nu
    quads = np.stack([vid(i, j), vid(i + 1, j), vid(i + 1, j + 1), vid(i, j + 1)], 1)
    return V, (quads.ravel().astype(np.int32), np.full(len(quads), 4, np.int32))


def write_obj(path, V, F):
    loops, sizes = F
    with open(path, "w") as f:
        for v in V:
            f.write("v %.17g %.17g %.17g\n" % tuple(v))
        start = 0
        for n in sizes:
            f.write("f " + " ".join(str(k + 1) for k in loops[start:start + n]) + "\n")
            start += n


def read_obj(path):
    V, F = [], []
    for line in open(path):
        w = line.split()
        if w and w[0] == "v":
            V.append([float(x) for x in w[1:4]])
        elif w and w[0] == "f":
            F.append([int(x.split("/")[0]) - 1 for x in w[1:]])
    return np.array(V), np.array(F)


def run(cli, *args):
    return subprocess.run([cli, *args], capture_output=True, text=True)


@pytest.fixture(scope="module")
def torus_embedding():
    V, F = torus()
    return V, F, core.embed(V, F)


def test_report_has_the_interface_fields(torus_embedding):
    _, _, r = torus_embedding
    (c,) = r.components
    assert FIELDS <= set(c.to_dict())
    assert set(c.to_dict()["opensubdiv"]) == OSD_FIELDS
    assert c.method == "spline" and c.opensubdiv.scheme == "catmark"
    assert 0 <= c.vertex_error_rms <= c.vertex_error_max < 3e-2  # tangential: parameter corrections
    assert c.opensubdiv.distance_max < 1e-2
    assert abs(c.area - 4 * np.pi ** 2 * 3.0) / (4 * np.pi ** 2 * 3.0) < 1e-2
    d = c.to_dict()  # the fit's own time is part of the whole (map included)
    assert 0 < d["fit_seconds"] <= d["seconds"]


def test_cli_json_equals_core(torus_embedding, cli, tmp_path):
    V, F, r = torus_embedding
    path = str(tmp_path / "torus.obj")
    write_obj(path, V, F)
    p = run(cli, "embed", path, "--json")
    assert p.returncode == 0, p.stderr
    printed = json.loads(p.stdout)
    ours = r.to_dict()
    for a, b in zip(printed["components"], ours["components"]):
        for timing in ("seconds", "fit_seconds"):
            a.pop(timing), b.pop(timing)
        assert a.keys() == b.keys()
        for key in a:
            if isinstance(a[key], float):
                assert a[key] == pytest.approx(b[key], rel=1e-9, abs=1e-15), key
            else:
                assert a[key] == b[key], key


def test_evaluate_against_the_analytic_torus(torus_embedding):
    _, _, r = torus_embedding
    (c,) = r.components
    T = len(c.triangles)
    rng = np.random.default_rng(3)
    tri = rng.integers(0, T, 2000)
    bary = rng.dirichlet([2, 2, 2], 2000)
    s = c.evaluate(tri, bary)
    p = s.position
    ring = 3.0 * np.stack([p[:, 0], p[:, 1], 0 * p[:, 0]], 1) / np.hypot(p[:, 0], p[:, 1])[:, None]
    outward = (p - ring) / np.linalg.norm(p - ring, axis=1)[:, None]
    assert np.all(np.einsum("ij,ij->i", s.normal, outward) > 0.95)
    cos = outward[:, 2] * 0 + (np.hypot(p[:, 0], p[:, 1]) - 3.0) / np.linalg.norm(p - ring, axis=1)
    H = (3.0 + 2 * cos) / (2 * (3.0 + cos))
    K = cos / (3.0 + cos)
    assert np.sqrt(np.mean((s.mean - H) ** 2)) / np.sqrt(np.mean(H ** 2)) < 0.02
    assert np.sqrt(np.mean((s.gaussian - K) ** 2)) / np.sqrt(np.mean(K ** 2)) < 0.05
    assert np.all(s.k1 >= s.k2)
    np.testing.assert_allclose(s.mean, (s.k1 + s.k2) / 2, atol=1e-9)
    np.testing.assert_allclose(s.gaussian, s.k1 * s.k2, atol=1e-8)
    for a, b in ((s.d1, s.d2), (s.d1, s.normal), (s.d2, s.normal)):
        np.testing.assert_allclose(np.einsum("ij,ij->i", a, b), 0, atol=1e-9)
    # A mesh vertex through its triangle: the surface passes near it.
    V, _, _ = torus_embedding
    corner = c.evaluate(np.array([0]), np.array([[1.0, 0, 0]]))
    assert np.linalg.norm(corner.position[0] - V[c.triangles[0, 0]]) < 0.05


def test_tessellation_is_closed_and_matches_the_area(torus_embedding, cli, tmp_path):
    V, F, r = torus_embedding
    path = str(tmp_path / "torus.obj")
    write_obj(path, V, F)
    p = run(cli, "embed", path, "--json", "--out", str(tmp_path / "smooth"), "--density", "4")
    assert p.returncode == 0, p.stderr
    P, T = read_obj(str(tmp_path / "smooth.obj"))
    edges = np.sort(np.concatenate([T[:, [0, 1]], T[:, [1, 2]], T[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    assert np.all(counts == 2)
    area = 0.5 * np.linalg.norm(np.cross(P[T[:, 1]] - P[T[:, 0]], P[T[:, 2]] - P[T[:, 0]]), axis=1).sum()
    assert abs(area - json.loads(p.stdout)["components"][0]["area"]) / area < 1e-3
    positions, normals, tris = r.components[0].tessellate(2)
    assert tris.shape == (len(r.components[0].triangles) * 4, 3)
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1, atol=1e-12)


CGAL = ["elephant.off", "mushroom.off", "rotor.off", "cube.off", "pipe.off", "triceratops.off"]


@pytest.mark.parametrize("name", CGAL)
def test_cgal_meshes_report_finite_fields(name):
    if not os.path.exists(cgal_data.mesh_path(name)):
        pytest.skip(f"{name} is not among CGAL's meshes here")
    V, loops, sizes = _native.read_mesh(cgal_data.mesh_path(name))
    r = core.embed(V, (loops, sizes))
    for c in r.components:
        d = c.to_dict()
        assert FIELDS <= set(d)
        if d.get("failure"):
            continue
        assert np.isfinite([d["area"], d["vertex_error_max"], d["vertex_error_rms"]]).all()
        assert d["opensubdiv"]["scheme"] in ("loop", "catmark")
        assert np.isfinite([d["opensubdiv"][k] for k in OSD_FIELDS - {"scheme"}]).all()


def test_faces_in_no_chart_exit_3(cli):
    # CGAL's 3torus (46 triangles for genus 3) maps bijectively, but 16 of its faces lie in no
    # single chart of the n-torus atlas even after the map's chart fit (test_map_n_torus.py),
    # so no smooth surface can be evaluated on them (without the coarse-mesh refinement,
    # test_embed_coarse.py). The coarse genus-2 slab that showed this before fits now.
    path = cgal_data.mesh_path("3torus.off")
    mapped = json.loads(run(cli, "map", path, "--json").stdout)["components"][0]
    assert mapped["bijective"] and mapped["faces_without_chart"] > 0
    p = run(cli, "embed", path, "--json", "--refine-levels", "0")
    c = json.loads(p.stdout)["components"][0]
    assert p.returncode == 3 and "no single chart" in c["failure"] and c["area"] is None


def mesh_area(V, loops, sizes):
    total = 0.0
    for face in np.split(loops, np.cumsum(sizes)[:-1]):
        a, b, c = V[face[0]], V[face[1:-1]], V[face[2:]]
        total += 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1).sum()
    return total


def test_n_torus_components_embed(cli):
    path = cgal_data.mesh_path("eight.off")
    p = run(cli, "embed", path, "--json")
    (c,) = json.loads(p.stdout)["components"]
    assert p.returncode == 0 and c["manifold"] == "n_torus" and c["genus"] == 2
    assert np.isfinite([c["area"], c["vertex_error_max"]]).all() and c["area"] > 0
    assert c["opensubdiv"]["scheme"] == "loop"


# Was a strict xfail (29% larger, vertex error 0.1): passes since main's canonical-schema
# change of the n-torus loops (#5), with vertex error 0.030 of the diagonal.
def test_n_torus_surface_area_is_the_meshs():
    V, loops, sizes = _native.read_mesh(cgal_data.mesh_path("eight.off"))
    (c,) = core.embed(V, (loops, sizes)).components
    assert abs(c.area / mesh_area(V, loops, sizes) - 1) < 0.05


def test_a_component_without_surface_refuses_evaluation(cli):
    # CGAL's 12-triangle cube: its triangles are too large for the sphere's charts (without
    # the coarse-mesh refinement, test_embed_coarse.py).
    V, loops, sizes = _native.read_mesh(cgal_data.mesh_path("cube.off"))
    (c,) = core.embed(V, (loops, sizes), refine_levels=0).components
    assert c.failure and c.area is None and c.opensubdiv is None
    with pytest.raises(ValueError, match="no smooth surface"):
        c.evaluate([0], [[1, 0, 0]])
    with pytest.raises(ValueError, match="no smooth surface"):
        c.tessellate(2)
    assert run(cli, "embed", cgal_data.mesh_path("cube.off"), "--json",
               "--refine-levels", "0").returncode == 3


def test_rbf_exact_refuses_large_charts(cli, tmp_path):
    V, F = meshgen.icosphere(5)
    with pytest.raises(ValueError, match="at most 3000"):
        core.embed(V, F, method="rbf-exact")
    path = str(tmp_path / "sphere.obj")
    write_obj(path, V, (F.ravel().astype(np.int32), np.full(len(F), 3, np.int32)))
    p = run(cli, "embed", path, "--json", "--method", "rbf-exact")
    assert p.returncode == 2 and p.stderr.startswith("error:") and "at most 3000" in p.stderr


def test_rbf_variants_interpolate_small_meshes():
    V, F = meshgen.icosphere(2)
    for method, bound in (("rbf-exact", 1e-6), ("rbf", 1e-6)):  # 162 vertices: rbf keeps all
        (c,) = core.embed(V, F, method=method).components
        assert c.method == method and c.vertex_error_max < bound


def test_bad_arguments(torus_embedding, cli, tmp_path):
    V, F, r = torus_embedding
    c = r.components[0]
    with pytest.raises(ValueError, match="method should be one of"):
        core.embed(V, F, method="nurbs")
    with pytest.raises(ValueError, match="cap_holes"):
        core.embed(V, F, cap_holes="some")
    with pytest.raises(ValueError, match="out of range"):
        c.evaluate([len(c.triangles)], [[1, 0, 0]])
    with pytest.raises(ValueError, match="out of range"):
        c.evaluate([-1], [[1, 0, 0]])
    with pytest.raises(ValueError, match=r"\(N, 3\)"):
        c.evaluate([0], [[1, 0]])
    with pytest.raises(ValueError, match="rows"):
        c.evaluate([0, 1], [[1, 0, 0]])
    with pytest.raises(ValueError, match="not finite"):
        c.evaluate([0], [[np.nan, 0, 0]])
    with pytest.raises(ValueError, match="integer"):
        c.evaluate([0.5], [[1, 0, 0]])
    with pytest.raises(ValueError, match="k should be"):
        c.tessellate(0)
    path = str(tmp_path / "t.obj")
    write_obj(path, V, F)
    p = run(cli, "embed", path, "--method", "nurbs")
    assert p.returncode == 2 and p.stderr.startswith("error:")
    p = run(cli, "embed", path, "--density", "0")
    assert p.returncode == 2 and p.stderr.startswith("error:")
    p = run(cli, "embed", str(tmp_path / "missing.obj"), "--json")
    assert p.returncode == 2 and p.stderr.startswith("error:")
