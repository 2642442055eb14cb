"""The per-chart layers Blender gets (addon/manifold_uv/layers.py) on CGAL's 3torus, whose map
leaves 16 of its 46 triangles (11 of its 23 quads) in no chart window: those faces still get
coordinates, in their chart's extended frame (INTERFACES.md's triangle_chart, corner_st), so no
face is a texture hole, and where a chart has weight the coordinates are that chart's own."""
import numpy as np
import pytest

import cgal_data
from manifold_uv import _native, core, layers


@pytest.fixture(scope="module")
def three_torus():
    V, loops, sizes = _native.read_mesh(cgal_data.mesh_path("3torus.off"))
    result = core.parameterize(V, (loops, sizes))
    return V, loops, sizes, result, layers.corner_layers(result, V, sizes, core.atlas)


def unheld_polygons(component, face_count):
    finite = np.isfinite(component.chart_st).all(axis=(1, 3))
    held = np.ones((face_count, component.charts), dtype=bool)
    for t, f in enumerate(component.triangle_face):
        held[f] &= finite[t]
    return np.flatnonzero(~held.any(axis=1))


def test_faces_in_no_window_have_an_extended_chart(three_torus):
    V, loops, sizes, result, arrays = three_torus
    (c,) = result.components
    assert (c.triangle_chart >= 0).all()
    extended = ~np.isfinite(c.chart_st).all(axis=(1, 3)).any(axis=1)
    # Still counted: the report says how many faces no window holds.
    assert c.faces_without_chart == int(extended.sum()) > 0
    assert arrays.unheld_faces == unheld_polygons(c, len(sizes)).size > 0
    # Their corners lead back to their vertices through the chart's extended frame... (the
    # atlas's chart_to_canonical is the window's: the frame is checked natively, here the
    # coordinates must simply be finite and lie past the window somewhere).
    st = c.corner_st[extended]
    assert np.isfinite(st).all()
    atlas = core.atlas("n_torus", c.genus)
    back = np.stack([atlas.chart_to_canonical(int(ch), s) for ch, s in
                     zip(c.triangle_chart[extended], st)])
    assert np.isnan(back).any(axis=(1, 2)).all(), "a face held by a window was called unheld"


def test_every_corner_has_weights_summing_to_one_and_real_coordinates(three_torus):
    V, loops, sizes, result, arrays = three_torus
    (c,) = result.components
    atlas = core.atlas("n_torus", c.genus)
    np.testing.assert_allclose(arrays.blend.sum(axis=0), 1.0, atol=1e-6)
    assert (arrays.blend >= 0).all()
    # Every polygon has a chart with weight at one of its corners at least.
    face_of_loop = np.repeat(np.arange(len(sizes)), sizes)
    weighted = np.zeros((len(sizes), arrays.chart_count), dtype=bool)
    np.logical_or.at(weighted, face_of_loop, (arrays.blend > 0).T)
    assert weighted.any(axis=1).all()
    # Where a chart has weight at a corner, the corner's coordinates there are that chart's own
    # coordinates of its vertex (so the texture is continuous across the corner), except at
    # the fallback corners, whose coordinates are the extended frame's (checked below).
    canonical = dict(zip(c.vertex_ids.tolist(), c.vertex_canonical))
    truth = atlas.canonical_to_charts(np.array([canonical[v] for v in loops.tolist()]))
    positive = arrays.blend.T > 0  # (L, C)
    uv = np.transpose(arrays.chart_uv, (1, 0, 2))  # (L, C, 2)
    has_truth = np.isfinite(truth).all(axis=2)
    in_window = np.stack([np.isfinite(atlas.chart_to_canonical(ch, uv[:, ch])).all(axis=1)
                          for ch in range(arrays.chart_count)], axis=1)
    both = positive & in_window
    assert both.sum() > loops.size // 2
    assert has_truth[both].all()
    np.testing.assert_allclose(uv[both], truth[both], atol=1e-5)
    # Weight past a window (another copy of the point) only where the corner had no weight.
    assert int((positive & ~in_window).sum()) <= arrays.fallback_corners
    # The unheld polygons' corners in their triangles' extended frames: the map's corner_st.
    extended = ~np.isfinite(c.chart_st).all(axis=(1, 3)).any(axis=1)
    checked = 0
    for t in np.flatnonzero(extended):
        ch = int(c.triangle_chart[t])
        for k in range(3):
            loop = int(c.triangle_corner[t, k])
            if arrays.blend[ch, loop] > 0 and not in_window[loop, ch]:
                np.testing.assert_allclose(arrays.chart_uv[ch, loop], c.corner_st[t, k],
                                           atol=1e-6)
                checked += 1
    assert checked > 0


def test_no_corner_is_left_at_the_placeholder(three_torus):
    # Before the extended frames a face no window held got weight 1 in chart 0 at (0, 0), a
    # texture hole; now no weighted coordinate is a placeholder.
    V, loops, sizes, result, arrays = three_torus
    positive = arrays.blend > 0
    zero = (arrays.chart_uv == 0).all(axis=2)
    assert not (positive & zero).any()
