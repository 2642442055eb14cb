"""manifold_uv.core.parameterize and `manifold-uv map`: every CGAL disk, cylinder, genus-0
and genus-1 closed mesh (manifold, orientable) maps bijectively; the arrays keep their
promises; bad input is refused."""
import json
import os
import subprocess

import numpy as np
import pytest

import cgal_data
import meshgen
from manifold_uv import _native, core
from batch_outputs import without_seconds

CENSUS = cgal_data.census()
MAPPABLE = sorted(n for n, r in CENSUS.items()
                  if n.endswith(".off") and r["components"] == 1 and r["genus"] in (0, 1)
                  and not r["nonmanifold_edges"] and not r["nonmanifold_vertices"])


def load(name):
    V, loops, sizes = _native.read_mesh(cgal_data.mesh_path(name))
    return V, (loops, sizes)


def test_the_set_is_what_the_issue_names():
    rows = [CENSUS[n] for n in MAPPABLE]
    assert len(MAPPABLE) >= 100
    assert sum(r["boundary_loops"] == 1 for r in rows) >= 20       # disks
    assert sum(r["boundary_loops"] == 2 for r in rows) >= 3        # cylinders
    assert sum(r["genus"] == 1 for r in rows) >= 10                # tori
    assert sum(r["orientation_conflicts"] > 0 for r in rows) >= 4  # inconsistently wound


@pytest.mark.parametrize("name", MAPPABLE)
def test_cgal_mesh_maps_bijectively(name):
    V, F = load(name)
    r = core.parameterize(V, F)
    for c in r.components:
        assert c.bijective, c.to_dict().get("failure")
        assert c.flipped_faces == 0
    uv = r.corner_atlas_uv
    assert uv.shape == (len(F[0]), 2)
    assert uv.min() >= 0 and uv.max() <= 1


@pytest.mark.parametrize("name, construction", [
    ("bear.off", "paper"), ("fandisk.off", "paper"), ("blobby.off", "paper"),
    # Twelve faces: too few for a cap of 1/6 of the area, so the convex construction.
    ("cube.off", "convex"),
])
def test_sphere_report_names_its_construction(name, construction, cli):
    V, F = load(name)
    c = core.parameterize(V, F).components[0].to_dict()
    assert c["manifold"] == "sphere" and c["bijective"] and c["flipped_faces"] == 0
    assert c["construction"] == construction
    p = subprocess.run([cli, "map", cgal_data.mesh_path(name), "--json"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert json.loads(p.stdout)["components"][0]["construction"] == construction


def test_only_sphere_components_name_a_construction():
    for V, F in (meshgen.quad_grid(24, 12, wrap_u=True, wrap_v=True), meshgen.quad_grid(6, 6)):
        assert "construction" not in core.parameterize(V, F).components[0].to_dict()


def test_arrays_and_inverse_map_on_a_torus():
    V, F = meshgen.quad_grid(24, 12, wrap_u=True, wrap_v=True)
    r = core.parameterize(V, F)
    c = r.components[0]
    T = len(c.triangles)
    assert c.manifold == "torus" and c.charts == 9
    assert c.triangles.shape == (T, 3) and c.triangle_corner.shape == (T, 3)
    assert c.corner_st.shape == (T, 3, 2) and c.chart_st.shape == (T, 3, 9, 2)
    assert c.corner_canonical.shape == (T, 3, 3)
    # corner_st is chart_st in triangle_chart; every triangle is held by its chart.
    picked = c.chart_st[np.arange(T), :, c.triangle_chart]
    assert np.array_equal(picked, c.corner_st)
    # Seams agree under the transitions: for every chart holding a triangle, the atlas maps
    # its coordinates to the same canonical point.
    atlas = core.atlas("torus")
    for ch in range(9):
        held = ~np.isnan(c.chart_st[:, 0, ch, 0])
        P = atlas.chart_to_canonical(ch, c.chart_st[held, :, ch].reshape(-1, 2))
        assert np.abs(P - c.corner_canonical[held].reshape(-1, 3)).max() < 1e-9
    # Vertices go back to where they are: locate each vertex's canonical point.
    tri, bary = c.locate(c.vertex_canonical)
    assert (tri >= 0).all()
    back = np.einsum("kj,kjd->kd", bary, V[c.triangles[tri]])
    assert np.abs(back - V[c.vertex_ids]).max() < 1e-9
    # Polygon corners: the (loops, sizes) layout's corners are Blender loops.
    assert r.face_partition.shape == (len(F[1]),) and (r.face_partition >= 0).all()


def test_mesh_to_manifold_to_mesh_round_trip_on_a_sphere():
    V, F = meshgen.icosphere(3)
    c = core.parameterize(V, F).components[0]
    rng = np.random.default_rng(3)
    t = rng.integers(0, len(c.triangles), 500)
    b = rng.dirichlet([2, 2, 2], 500)
    P = np.einsum("kj,kjd->kd", b, c.corner_canonical[t])
    P /= np.linalg.norm(P, axis=1)[:, None]  # the Gnomonic triangle's point
    tri, bary = c.locate(P)
    assert np.array_equal(tri, t)
    assert np.abs(bary - b).max() < 1e-9


def test_cli_map_json_and_obj(cli, tmp_path):
    path = cgal_data.mesh_path("mushroom.off")
    p = subprocess.run([cli, "map", path, "--json", "--out", str(tmp_path / "m")], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    report = json.loads(p.stdout)
    assert report["components"][0]["bijective"] is True
    assert set(report["atlas"]) == {"utilisation", "islands"}
    V, F = load("mushroom.off")
    py = core.parameterize(V, F).to_dict()
    for key in ("manifold", "genus", "charts", "bijective", "flipped_faces", "distortion"):
        assert py["components"][0][key] == report["components"][0][key]
    text = (tmp_path / "m.obj").read_text()
    assert text.count("\nvt ") == len(F[0])  # one vt per corner


@pytest.mark.xfail(strict=True, reason="issue 5: couplingdown maps bijectively since its loops "
                   "come from its third base (0 flips, exit 0); this test needs another "
                   "unverified mesh")
def test_cli_map_exits_3_when_no_map_is_verified(cli):
    # couplingdown (genus 9): its harmonic map was crowded past the doubles and 115 faces stayed
    # not positive. The generated genus-6 holed slab used here before maps bijectively since
    # far lifts are relaxed on the refined surface first; couplingdown maps too since the
    # canonical schema tries more bases for a twisted marking, so this needs another
    # unverified mesh.
    p = subprocess.run([cli, "map", cgal_data.mesh_path("couplingdown.off"), "--json"],
                       capture_output=True, text=True)
    assert p.returncode == 3
    component = json.loads(p.stdout)["components"][0]
    assert component["bijective"] is False and component["flipped_faces"] > 0


def test_non_orientable_is_refused():
    with pytest.raises(ValueError, match="not orientable"):
        core.parameterize(*meshgen.quad_grid(9, 3, wrap_u=True, twist=True))


@pytest.mark.parametrize("kwargs, message", [
    ({"texture_size": 0}, "texture_size should be >= 1"),
    ({"padding": -1}, "padding >= 0"),
    ({"texture_size": 1.5}, "texture_size should be an int"),
    ({"padding": 600, "texture_size": 1024}, "do not fit"),
    ({"cap_holes": "none"}, "cap_holes should be one of"),
])
def test_bad_map_arguments(kwargs, message):
    V, F = meshgen.icosphere(1)
    with pytest.raises(ValueError, match=message):
        core.parameterize(V, F, **kwargs)


def test_atlas_front_validates():
    with pytest.raises(ValueError, match="kind should be one of"):
        core.atlas("klein_bottle")
    with pytest.raises(ValueError, match="genus >= 2"):
        core.atlas("n_torus", 1)
    a = core.atlas("sphere")
    with pytest.raises(ValueError, match="chart 6 is out of range"):
        a.chart_to_canonical(6, np.zeros((1, 2)))
    with pytest.raises(ValueError, match=r"\(N, 2\)"):
        a.chart_to_canonical(0, np.zeros((1, 3)))
    with pytest.raises(ValueError, match=r"\(N, 3\)"):
        a.blend(np.zeros(3))


def test_atlas_front_round_trip_and_partition_of_unity():
    for kind, genus in (("plane", None), ("cylinder", None), ("sphere", None), ("torus", None), ("n_torus", 2)):
        a = core.atlas(kind, genus)
        st = np.random.default_rng(1).uniform(0.2, 0.8, (200, 2))
        if a.chart_shape(0) == "disk":
            st = (st - 0.5) * 0.5
        P = a.chart_to_canonical(0, st)
        assert np.abs(a.canonical_to_charts(P)[:, 0] - st).max() < 1e-9
        B = a.blend(P)
        assert np.abs(B.sum(axis=1) - 1).max() < 1e-12 and B.min() >= 0
        assert ((a.partition_chart(P) >= 0) & (a.partition_chart(P) < a.chart_count)).all()


def test_map_outputs_are_reproduced_bit_for_bit(cli, tmp_path):
    import os
    path = cgal_data.mesh_path("elk.off")
    runs = []
    for n, env in enumerate([{}, {}, {"MANIFOLD_UV_NO_HUGE_PAGES": "1"}]):
        p = subprocess.run([cli, "map", path, "--json", "--out", str(tmp_path / f"r{n}")],
                           capture_output=True, text=True, env={**os.environ, **env})
        assert p.returncode == 0, p.stderr
        runs.append((without_seconds(json.loads(p.stdout)), (tmp_path / f"r{n}.obj").read_bytes()))
    assert runs[0] == runs[1] == runs[2]
