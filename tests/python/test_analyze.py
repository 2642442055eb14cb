"""manifold_uv.core.analyze: generated meshes of known topology, both face layouts, and a
failing input for every validation."""
import numpy as np
import pytest

import meshgen
from manifold_uv import core


def only(r):
    assert len(r.components) == 1
    return r.components[0]


def test_icosphere_is_a_sphere():
    V, F = meshgen.icosphere(2)
    c = only(core.analyze(V, F))
    assert (c.genus, c.manifold, c.boundary_loops, c.euler_characteristic) == (0, "sphere", 0, 2)
    assert c.faces == c.triangles == len(F)


def test_torus_and_genus_n():
    c = only(core.analyze(*meshgen.quad_grid(10, 6, wrap_u=True, wrap_v=True)))
    assert (c.genus, c.manifold, c.euler_characteristic) == (1, "torus", 0)
    for n in range(2, 7):
        c = only(core.analyze(*meshgen.holed_slab(n)))
        assert (c.genus, c.manifold, c.euler_characteristic) == (n, "n_torus", 2 - 2 * n)


def test_disk_cylinder_and_capping_rule():
    c = only(core.analyze(*meshgen.quad_grid(4, 4)))
    assert (c.manifold, c.boundary_loops, c.holes_capped) == ("plane", 1, 0)
    c = only(core.analyze(*meshgen.quad_grid(8, 2, wrap_u=True)))
    assert (c.manifold, c.boundary_loops, c.holes_capped) == ("cylinder", 2, 0)
    c = only(core.analyze(*meshgen.quad_grid(8, 2, wrap_u=True), cap_holes="all"))
    assert (c.manifold, c.holes_capped) == ("sphere", 2)


def test_moebius_band_is_not_orientable():
    r = core.analyze(*meshgen.quad_grid(9, 3, wrap_u=True, twist=True))
    c = only(r)
    assert c.orientable is False and c.genus is None and c.manifold is None
    assert c.boundary_loops == 1


def test_both_face_layouts_agree():
    V, F = meshgen.icosphere(1)
    as_loops = (F.ravel(), np.full(len(F), 3))
    assert core.analyze(V, F).to_dict() == core.analyze(V, as_loops).to_dict()


def test_reoriented_faces_are_counted_and_reported_per_face():
    V, F = meshgen.icosphere(1)
    F = F.copy()
    F[:5] = F[:5, ::-1]
    r = core.analyze(V, F)
    assert r.reoriented_faces == 5
    assert r.reoriented.sum() == 5 and r.reoriented[:5].all()
    assert (r.face_component == 0).all()


def test_any_real_dtype_is_accepted():
    V, F = meshgen.icosphere(0)
    a = core.analyze(V.astype(np.float32), F.astype(np.uint16)).to_dict()
    assert a == core.analyze(V, F).to_dict()
    V_int = np.round(V * 10).astype(np.int64)
    assert only(core.analyze(V_int, F)).genus == 0


def test_unreferenced_vertices_and_zero_area_faces_are_reported():
    V = np.array([(0, 0, 0), (1, 0, 0), (2, 0, 0), (5, 5, 5)], float)
    r = core.analyze(V, np.array([(0, 1, 2)]))
    assert r.unreferenced_vertices == 1 and r.zero_area_faces == 1 and r.vertices == 3


# ---- Bad arrays: each validation with its own failing input.

@pytest.mark.parametrize("V, expected", [
    (np.zeros((4, 2)), r"\(N, 3\).*shape \(4, 2\)"),
    (np.zeros(12), r"\(N, 3\).*shape \(12,\)"),
    (np.zeros((4, 3), dtype=complex), "dtype complex"),
    (np.array([["a", "b", "c"]] * 4), "dtype <U1"),
])
def test_bad_positions(V, expected):
    with pytest.raises(ValueError, match=expected):
        core.analyze(V, np.array([(0, 1, 2)]))


@pytest.mark.parametrize("F, expected", [
    (np.array([(0, 1, 2, 3)]), r"\(F, 3\).*shape \(1, 4\)"),
    (np.array([0.0, 1.0, 2.0]).reshape(1, 3), "integer array; got dtype float64"),
    (np.array([(0, 1, 9)]), "corner 2 \\(face 0\\) refers to vertex 9, but V has 4 vertices"),
    (np.array([(0, -1, 2)]), "refers to vertex -1"),
    ((np.array([0, 1, 2, 3]), np.array([3])), "face_sizes add up to 3 corners but loop_vertices has 4"),
    ((np.array([0, 1, 2, 3]), np.array([2, 2])), "face 0 has 2 corners"),
    ((np.array([0, 1, 2]),), "tuple of 1 items"),
    ((np.array([[0, 1, 2]]), np.array([3])), r"loop_vertices should be a \(n,\)"),
    (np.array([(True, False, True)]), "integer array; got dtype bool"),
])
def test_bad_faces(F, expected):
    with pytest.raises(ValueError, match=expected):
        core.analyze(np.zeros((4, 3)), F)


def test_bad_cap_holes():
    V, F = meshgen.icosphere(0)
    with pytest.raises(ValueError, match="cap_holes should be one of"):
        core.analyze(V, F, cap_holes="some")


# ---- Bad meshes: the native checks, surfacing as ValueError with the CLI's message.

def test_non_manifold_edge():
    with pytest.raises(ValueError, match="edge between vertices 0 and 1, shared by 3 faces"):
        core.analyze(*meshgen.triangle_fan_on_edge())


def test_non_manifold_vertex():
    with pytest.raises(ValueError, match="vertex 0 joins 2 separate fans"):
        core.analyze(*meshgen.bow_tie())


def test_repeated_vertex_in_a_face():
    with pytest.raises(ValueError, match="face 1 uses vertex 2 twice"):
        core.analyze(np.eye(3), (np.array([0, 1, 2, 0, 2, 2]), np.array([3, 3])))


def test_nan_and_inf_coordinates():
    V, F = meshgen.icosphere(0)
    V = V.copy()
    V[[3, 7]] = np.nan
    with pytest.raises(ValueError, match=r"NaN or infinite coordinates: 2 \(first: 3, 7\)"):
        core.analyze(V, F)
    V[[3, 7]] = np.inf
    with pytest.raises(ValueError, match="NaN or infinite"):
        core.analyze(V, F)


def test_empty_mesh():
    with pytest.raises(ValueError, match="empty"):
        core.analyze(np.zeros((0, 3)), np.zeros((0, 3), dtype=int))
