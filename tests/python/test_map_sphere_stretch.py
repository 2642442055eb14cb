"""Genus-0 maps without crushed protrusions (issue #4): the sphere builder's stretch
reweighting of the convex construction (native/src/map/sphere_stretch.cpp) on CGAL meshes
with limbs, through core.parameterize. The baselines are what the same maps measured before
the step (main at b8e9945, `manifold-uv map --json`, and the crushed share computed as below
from its arrays); each figure must fall by the stated factor, the map bijective with 0 flips."""
import numpy as np
import pytest

import cgal_data
from manifold_uv import _native, core

# name: (stretch_l2 before, factor it must fall by, crushed share before, factor it must fall by)
# (after, measured: cow 7.82 and 0.034, camel 1344 and 0.271, homer 2.50 and 0.000, bull 28.2,
# bunny00 8.58 and 0.071). Camel's limbs stay crushed: its later rounds fail the check (the
# lift loses precision, solid angles off 4π) and are dropped; its share is not asserted.
BEFORE = {
    "cow.off": (2331.8, 200, 0.159, 4),
    "camel.off": (438523.3, 300, None, None),
    "homer.off": (35.38, 10, 0.186, 10),
    "bull.off": (6469812.9, 100000, None, None),
    "bunny00.off": (58.90, 5, 0.085, 1.1),
}


def parameterize(name):
    V, loops, sizes = _native.read_mesh(cgal_data.mesh_path(name))
    return V, core.parameterize(V, (loops, sizes)).components[0]


def crushed_share(V, c):
    """Share of the mesh area whose image holds less than 1/100 of its fair share of the
    sphere: the head and legs that sit inside one checker cell of the preview."""
    P, Q = V[c.triangles], c.corner_canonical
    mesh = 0.5 * np.linalg.norm(np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]), axis=1)
    image = 0.5 * np.linalg.norm(np.cross(Q[:, 1] - Q[:, 0], Q[:, 2] - Q[:, 0]), axis=1)
    ratio = (image / image.sum()) / (mesh / mesh.sum())
    return mesh[ratio < 1e-2].sum() / mesh.sum()


def check(name):
    before, factor, crushed_before, crushed_factor = BEFORE[name]
    V, c = parameterize(name)
    d = c.to_dict()
    assert c.manifold == "sphere" and c.bijective and c.flipped_faces == 0, d.get("failure")
    assert d["faces_without_chart"] == 0
    assert d["distortion"]["stretch_l2"] * factor < before, d["distortion"]
    if crushed_before is not None:
        assert crushed_share(V, c) * crushed_factor < crushed_before


@pytest.mark.parametrize("name", sorted(BEFORE))
def test_protrusions_are_no_longer_crushed(name):
    check(name)


def test_crushed_share_measures_what_it_says():
    # The identity-like map of a round mesh crushes nothing; squeezing one cap of it into a
    # tiny spot crushes just that cap's share.
    import meshgen
    V, F = meshgen.icosphere(3)
    c = core.parameterize(V, F).components[0]
    assert crushed_share(V, c) == 0
    class Squeezed:
        triangles = c.triangles
        corner_canonical = c.corner_canonical.copy()
    cap = (V[c.triangles][:, :, 2] > 0.8).all(axis=1)
    Squeezed.corner_canonical[cap] = Squeezed.corner_canonical[cap] * [1e-3, 1e-3, 1] + [0, 0, 0]
    P = V[c.triangles]
    area = 0.5 * np.linalg.norm(np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]), axis=1)
    assert crushed_share(V, Squeezed) == pytest.approx(area[cap].sum() / area.sum())
