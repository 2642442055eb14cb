"""The add-on's smooth-surface tessellation (manifold_uv.smooth, no bpy): the same points and
triangles as ComponentEmbedding.tessellate(k), with the curvature of evaluate() at them."""
import numpy as np
import pytest

from manifold_uv import core, smooth
from test_embed import torus


@pytest.fixture(scope="module")
def torus_surface():
    V, F = torus()
    return core.embed(V, F).components[0]


@pytest.mark.parametrize("k", [1, 2, 3])
def test_equals_the_native_tessellation(torus_surface, k):
    mesh = smooth.tessellate_with_curvature(torus_surface, k)
    positions, normals, triangles = torus_surface.tessellate(k)
    np.testing.assert_array_equal(mesh.triangles, triangles)
    np.testing.assert_array_equal(mesh.positions, positions)
    np.testing.assert_allclose(mesh.normals, normals, atol=1e-12)
    T = len(torus_surface.triangles)
    assert len(mesh.triangles) == T * k * k
    assert mesh.gaussian.shape == mesh.mean.shape == (len(positions),)


def test_curvature_is_evaluate_at_the_points(torus_surface):
    mesh = smooth.tessellate_with_curvature(torus_surface, 2)
    # Point 0 is corner 0 of triangle 0; the midpoint of its edge 0-1 comes next.
    s = torus_surface.evaluate(np.array([0, 0]), np.array([[1.0, 0, 0], [0.5, 0.5, 0]]))
    np.testing.assert_array_equal(mesh.gaussian[:2], s.gaussian)
    np.testing.assert_array_equal(mesh.mean[:2], s.mean)


def test_shared_points_of_two_triangles():
    # Two triangles on the edge 1-2: at k = 2 they have 4 vertices, 5 edge midpoints, no
    # interior point.
    point, first = smooth.shared_points(np.array([[0, 1, 2], [2, 1, 3]]), 2)
    assert len(first) == 9 and point.max() == 8
    bary, local = smooth.grid(2)
    faces = point.reshape(2, -1)[:, local].reshape(-1, 3)
    edges = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    assert sorted(counts.tolist()) == [1] * 8 + [2] * 8  # 8 boundary, 8 inner edges


def test_grid_is_a_partition_of_the_triangle():
    for k in (1, 2, 5):
        bary, local = smooth.grid(k)
        assert len(bary) == (k + 1) * (k + 2) // 2 and np.all(bary.sum(axis=1) == k)
        p = bary[:, 1:] / k
        area = 0.5 * np.cross(p[local[:, 1]] - p[local[:, 0]], p[local[:, 2]] - p[local[:, 0]])
        assert np.all(area > 0) and abs(area.sum() - 0.5) < 1e-12


@pytest.mark.parametrize("k", [0, -1, 2.0, True])
def test_bad_density(torus_surface, k):
    with pytest.raises(ValueError, match="density should be an int >= 1"):
        smooth.tessellate_with_curvature(torus_surface, k)


def test_a_component_without_surface_is_named():
    class Failed:
        def to_dict(self):
            return {"failure": "the map is not bijective"}

    class Result:
        components = [Failed()]

    with pytest.raises(ValueError, match="component 0 has no smooth surface: the map is not"):
        smooth.smooth_mesh(Result(), 2)


def test_bounding_diagonal_of_the_referenced_vertices():
    V = np.array([(0, 0, 0), (3, 4, 0), (0, 0, 12), (100, 100, 100)], dtype=float)
    assert smooth.bounding_diagonal(V, np.array([0, 1, 2])) == 13.0
