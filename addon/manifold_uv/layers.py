"""The per-corner and per-face arrays that Parameterize writes on a mesh, from a
core.parameterize result. numpy only (no bpy), so the arrays are computed, and checked, before
the mesh is touched.

Layout: L loops (corners of the input polygons, Blender's mesh.loops) and F polygons.
- chart_uv (C, L, 2) float32: chart c's coordinates at each corner, 0 where chart c does not
  hold the corner's polygon. C is the largest chart count over the components.
- blend (C, L) float32: chart c's blend weight at each corner, renormalised over the charts
  holding the polygon, so each corner's weights sum to 1; 0 where chart c does not hold the
  polygon. A polygon no chart's window holds (see corner_layers) takes the charts in which all
  its corners have coordinates, the n-holed torus's extended frames included.
- partition (F,), area (F,), conformal (F,): muv_partition and the two distortion layers.
"""
import numpy as np

# Corners per block when gathering chart coordinates: bounds the float64 scratch.
CHUNK = 1 << 16


class CornerLayers:
    """The arrays above, and counts the log reports (fallback_corners, unheld_faces)."""

    def __init__(self, chart_uv, blend, partition, area, conformal, fallback_corners,
                 unheld_faces):
        self.chart_uv = chart_uv
        self.blend = blend
        self.partition = partition
        self.area = area
        self.conformal = conformal
        self.fallback_corners = fallback_corners
        self.unheld_faces = unheld_faces

    @property
    def chart_count(self):
        return self.chart_uv.shape[0]


def _triangle_areas(V, triangles):
    a, b, c = (V[triangles[:, k]] for k in range(3))
    u, v = b - a, c - a
    # The cross product's norm written out: numpy's cross and norm are several times slower.
    x = u[:, 1] * v[:, 2] - u[:, 2] * v[:, 1]
    y = u[:, 2] * v[:, 0] - u[:, 0] * v[:, 2]
    z = u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]
    return 0.5 * np.sqrt(x * x + y * y + z * z)


def _face_mean(values, weights, faces, face_count):
    """Per face, the weights-weighted mean of the values over its triangles, leaving NaN (not
    measured: zero-area mesh triangles) out; the plain mean where the weights add up to 0;
    1 (no distortion) where every value is NaN. An infinite value (a triangle whose image is
    degenerate) makes its face's mean infinite. Cost O(T)."""
    finite = ~np.isnan(values)
    v = np.where(finite, values, 0.0)
    w = np.where(finite, weights, 0.0)
    weighted = np.bincount(faces, np.where(w > 0, w * v, 0.0), face_count)
    total = np.bincount(faces, w, face_count)
    plain = np.bincount(faces, v, face_count)
    count = np.bincount(faces, finite.astype(np.float64), face_count)
    out = np.ones(face_count)
    use_weighted = total > 0
    out[use_weighted] = weighted[use_weighted] / total[use_weighted]
    use_plain = ~use_weighted & (count > 0)
    out[use_plain] = plain[use_plain] / count[use_plain]
    return out


def _all_finite(st):
    """(T, C) whether all three corners of each triangle have finite coordinates in chart c,
    from st (T, 3, C, 2)."""
    f = np.isfinite(st)
    # Slice by slice: numpy's all() over short axes is many times slower.
    return f[:, 0, :, 0] & f[:, 0, :, 1] & f[:, 1, :, 0] & f[:, 1, :, 1] & \
        f[:, 2, :, 0] & f[:, 2, :, 1]


def _corner_blend(component, atlas, corners):
    """(K, C) blend weights at the component's triangle corners `corners` (K,) (flat indices
    into its 3T corners, points corner_canonical). A corner whose canonical point is its
    vertex's vertex_canonical takes the weights computed once per vertex; the others (the
    n-holed torus's copies past the central polygon) are evaluated themselves. The same numbers
    as blend() at every corner, for about a sixth of the cost. Cost O(K·C) plus one blend() of
    the vertices the corners use."""
    corner_points = np.asarray(component.corner_canonical, dtype=np.float64).reshape(-1, 3)[corners]
    vertex_ids = np.asarray(component.vertex_ids, dtype=np.int64)
    vertex_points = np.asarray(component.vertex_canonical, dtype=np.float64).reshape(-1, 3)
    corner_vertices = np.asarray(component.triangles, dtype=np.int64).reshape(-1)[corners]
    if vertex_ids.size == 0 or corner_vertices.size == 0:
        return atlas.blend(corner_points)
    slot = np.full(max(int(vertex_ids.max()), int(corner_vertices.max())) + 1, -1, np.int64)
    slot[vertex_ids] = np.arange(vertex_ids.size)
    corner_slot = slot[corner_vertices]
    equal = vertex_points[np.maximum(corner_slot, 0)] == corner_points
    # Column by column: numpy's all() over a short axis is many times slower.
    same = (corner_slot >= 0) & equal[:, 0] & equal[:, 1] & equal[:, 2]
    used = np.zeros(vertex_ids.size, dtype=bool)
    used[corner_slot[same]] = True
    used = np.flatnonzero(used)
    per_vertex = np.zeros((vertex_ids.size, atlas.chart_count))
    if used.size:
        per_vertex[used] = atlas.blend(vertex_points[used])
    if same.all():
        return per_vertex[corner_slot]
    weights = np.empty((corners.size, atlas.chart_count))
    weights[same] = per_vertex[corner_slot[same]]
    weights[~same] = atlas.blend(corner_points[~same])
    return weights


def _unheld_coordinates(component, atlas, chart_st, triangle_held, faces, corners, face_of_loop,
                        loops, cc):
    """For the loops (K,) of polygons no chart holds, one {chart: st} per loop: the charts the
    polygon is given at that corner (see corner_layers) and its coordinates there; and one set
    per loop of those charts whose coordinates lie past the chart's window (an extended
    frame's). chart_st is (3T, C, 2), triangle_held (T, C), corners (3T,) the triangle corners'
    loops. In triangle order, so the same input gives the same choice. Cost O(triangles of
    those polygons · C)."""
    if loops.size == 0:
        return [], []
    triangle_chart = np.asarray(component.triangle_chart, dtype=np.int64)
    corner_st = np.asarray(component.corner_st, dtype=np.float64).reshape(-1, 2)
    # n-holed torus: a chart but no window, its corners in that chart's extended frame.
    extended = (triangle_chart >= 0) & ~triangle_held.any(axis=1)
    wanted = np.zeros(face_of_loop.size and int(face_of_loop.max()) + 1, dtype=bool)
    wanted[face_of_loop[loops]] = True
    known = {}  # loop -> {chart: st}
    for t in np.flatnonzero(wanted[faces]):
        for k in range(3):
            row = 3 * t + k
            have = known.setdefault(int(corners[row]), {})
            for c in np.flatnonzero(triangle_held[t]):
                have.setdefault(int(c), chart_st[row, c])
            if extended[t]:
                have.setdefault(int(triangle_chart[t]), corner_st[row])
    by_face = {}
    for loop in loops.tolist():
        by_face.setdefault(int(face_of_loop[loop]), []).append(loop)
    common = {}
    for f, face_loops in by_face.items():
        charts = set(range(cc))
        for loop in face_loops:
            charts &= set(known.get(loop, {}))
        common[f] = charts
    out, past = [], []
    for loop in loops.tolist():
        have = known.get(loop, {})
        charts = common[int(face_of_loop[loop])] or set(have)
        out.append({c: have[c] for c in sorted(charts)})
        past.append({c for c in charts
                     if np.isnan(atlas.chart_to_canonical(c, have[c][None])).any()})
    return out, past


def corner_layers(result, V, face_sizes, atlas_of):
    """The arrays of a core.parameterize `result` for a mesh with positions V (N,3) and
    polygons of face_sizes (F,); chart_uv and blend are float32, the precision of the mesh
    layers they are written to. atlas_of(kind, genus) returns the core.Atlas of a component
    (its blend() gives the partition of unity). Cost O(L·C + T·C) time; besides the outputs,
    O(L·C) float64 scratch for one component's weights.

    A polygon is held by chart c when all its triangles have finite chart_st in c. Each corner
    is read from one of the triangle corners it is (the last in triangle order; copies agree).
    A polygon held by no chart (possible for a large polygon over a chart border) is counted in
    unheld_faces. Its corners' coordinates are gathered from all its triangles: their finite
    chart_st, and for an n-holed torus triangle no window holds (chart_st NaN everywhere) its
    corner_st in triangle_chart's extended frame, which agree with the chart's own coordinates
    wherever the corner lies in that chart's window. The polygon takes the charts in which
    every corner has coordinates, or, where there is none, at each corner the charts in which
    it has. Where the blend weights of those charts vanish at a corner (its point lies where
    only other charts blend, or outside the window of an extended frame), the corner takes
    weight 1 in the first of them, counted in fallback_corners. So every corner of a mapped
    component has coordinates and weights summing to 1.
    """
    V = np.asarray(V, dtype=np.float64)
    face_sizes = np.asarray(face_sizes)
    F = face_sizes.size
    L = int(face_sizes.sum())
    C = max((int(c.charts) for c in result.components), default=0)
    face_of_loop = np.repeat(np.arange(F), face_sizes)
    chart_uv = np.zeros((C, L, 2), dtype=np.float32)
    blend = np.zeros((C, L), dtype=np.float32)
    area = np.ones(F)
    conformal = np.ones(F)
    fallback = 0
    unheld = 0
    # Scratch over all loops, shared by the components (their loops are disjoint).
    source = np.full(L, -1, dtype=np.int64)
    for component in result.components:
        cc = int(component.charts)
        T = len(component.triangles)
        if T == 0:
            continue
        faces = np.asarray(component.triangle_face, dtype=np.int64)
        corners = np.asarray(component.triangle_corner, dtype=np.int64).reshape(-1)
        chart_st = np.asarray(component.chart_st, dtype=np.float64).reshape(T * 3, cc, 2)
        triangle_held = _all_finite(chart_st.reshape(T, 3, cc, 2))
        # A polygon is held where none of its triangles is not: count those per (face, chart).
        triangle_count = np.bincount(faces, minlength=F)
        face_held = np.empty((F, cc), dtype=bool)
        for c in range(cc):
            face_held[:, c] = np.bincount(faces[~triangle_held[:, c]], minlength=F) == 0
        face_held &= (triangle_count > 0)[:, None]
        # Every corner of a polygon is a corner of one of its triangles: take the last one.
        order = np.arange(3 * T)
        source[corners] = order
        picked = np.flatnonzero(source[corners] == order)
        loops = corners[picked]
        # In loop order, so that the writes below are runs of consecutive loops (one run, a
        # slice, when the component's loops are consecutive, as in a one-component mesh).
        by_loop = np.argsort(loops, kind="stable")
        loops, picked = loops[by_loop], picked[by_loop]
        run = loops.size and int(loops[-1]) - int(loops[0]) + 1 == loops.size
        first_loop = int(loops[0]) if loops.size else 0
        held = face_held[face_of_loop[loops]]
        no_chart = ~held.any(axis=1)
        unheld += int(np.unique(face_of_loop[loops][no_chart]).size)
        atlas = atlas_of(component.manifold, component.genus)
        fallback_st, past_window = _unheld_coordinates(component, atlas, chart_st, triangle_held,
                                                       faces, corners, face_of_loop,
                                                       loops[no_chart], cc)
        rows_no_chart = np.flatnonzero(no_chart)
        for row, charts in zip(rows_no_chart, fallback_st):
            held[row] = False
            held[row, list(charts)] = True
        w = _corner_blend(component, atlas, picked)
        w[~held] = 0.0
        # An extended frame's corner past the window is another copy of the point than the
        # chart's own: no blend there (the proto-blend of its coordinates is 0).
        for row, charts in zip(rows_no_chart, past_window):
            w[row, list(charts)] = 0.0
        total = w.sum(axis=1)
        vanishing = total <= 1e-12
        fallback += int(np.count_nonzero(vanishing))
        if vanishing.any():
            first = np.argmax(held[vanishing], axis=1)
            w[vanishing] = 0.0
            w[np.flatnonzero(vanishing), first] = 1.0
            total = w.sum(axis=1)
        w /= total[:, None]
        # Cast, then transpose: numpy's casting copy across strides is several times slower.
        blend[:cc, slice(first_loop, first_loop + loops.size) if run else loops] = \
            w.astype(np.float32).T
        del w
        for start in range(0, loops.size, CHUNK):
            rows = slice(start, start + CHUNK)
            st = chart_st[picked[rows]]
            np.copyto(st, 0.0, where=~held[rows, :, None])
            np.copyto(st, 0.0, where=~np.isfinite(st))
            target = slice(first_loop + start, first_loop + start + len(st)) if run \
                else loops[rows]
            st = st.astype(np.float32)
            for c in range(cc):
                chart_uv[c, target] = st[:, c]
        for row, charts in zip(rows_no_chart, fallback_st):
            for c, value in charts.items():
                chart_uv[c, loops[row]] = value
        face_mask = np.zeros(F, dtype=bool)
        face_mask[faces] = True
        tri_area = _triangle_areas(V, np.asarray(component.triangles, dtype=np.int64))
        native = component._native
        area[face_mask] = _face_mean(np.asarray(native.area_ratio), tri_area, faces, F)[face_mask]
        conformal[face_mask] = _face_mean(np.asarray(native.conformal), tri_area, faces,
                                          F)[face_mask]
    partition = np.asarray(result.face_partition, dtype=np.int32)
    return CornerLayers(chart_uv, blend, partition, area, conformal, fallback, unheld)
