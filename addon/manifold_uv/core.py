"""The validating front of the native core: numpy in, numpy out, no bpy.

Arrays are checked here, at the boundary, with ValueErrors that say what was expected; the
native module (manifold_uv._native, private) then checks the mesh itself and its errors
arrive as ValueErrors with the command line's message. Results carry the command line's
JSON field names as attributes, and ``to_dict()`` equals that JSON.
"""
import json

import numpy as np

from .native import load as _load_native

CAP_HOLES = ("auto", "all")
MANIFOLDS = ("plane", "cylinder", "sphere", "torus", "n_torus")


class Result:
    """A report: its JSON fields as attributes (nested objects become Results too)."""

    def __init__(self, fields):
        self._fields = fields
        for key, value in fields.items():
            if isinstance(value, dict):
                value = Result(value)
            elif isinstance(value, list) and value and isinstance(value[0], dict):
                value = [Result(v) for v in value]
            setattr(self, key, value)

    def to_dict(self):
        """The report as the command line prints it with --json."""
        return json.loads(json.dumps(self._fields))

    def __repr__(self):
        return f"{type(self).__name__}({self._fields!r})"


def _positions(V):
    V = np.asarray(V)
    if V.dtype == object or not (np.issubdtype(V.dtype, np.integer) or np.issubdtype(V.dtype, np.floating)):
        raise ValueError(f"V should be an (N, 3) array of real vertex positions; got dtype {V.dtype}")
    if V.ndim != 2 or V.shape[1] != 3:
        raise ValueError(f"V should be an (N, 3) array of vertex positions; got shape {V.shape}")
    return np.ascontiguousarray(V, dtype=np.float64)


def _index_array(a, name, ndim):
    a = np.asarray(a)
    if a.dtype == bool or not np.issubdtype(a.dtype, np.integer):
        raise ValueError(f"{name} should be an integer array; got dtype {a.dtype}")
    if a.ndim != ndim:
        shape = "(F, 3)" if ndim == 2 else "(n,)"
        raise ValueError(f"{name} should be a {shape} integer array; got shape {a.shape}")
    return a


def _faces(F, vertex_count):
    """(loop_vertices int32 (L,), face_sizes int32 (F,)) from either face layout."""
    if isinstance(F, tuple):
        if len(F) != 2:
            raise ValueError("F as a tuple should be (loop_vertices (L,), face_sizes (F,)); "
                             f"got a tuple of {len(F)} items")
        loops = _index_array(F[0], "loop_vertices", 1)
        sizes = _index_array(F[1], "face_sizes", 1)
        if sizes.size and sizes.min() < 3:
            f = int(np.argmax(sizes < 3))
            raise ValueError(f"face {f} has {int(sizes[f])} corners; a polygon needs at least 3")
        if int(sizes.sum()) != loops.size:
            raise ValueError(f"face_sizes add up to {int(sizes.sum())} corners but "
                             f"loop_vertices has {loops.size}")
    else:
        tris = _index_array(F, "F", 2)
        if tris.shape[1] != 3:
            raise ValueError(f"F should be an (F, 3) integer array or a tuple (loop_vertices, "
                             f"face_sizes); got shape {tris.shape}")
        loops = tris.reshape(-1)
        sizes = np.full(tris.shape[0], 3, dtype=np.int32)
    if loops.size:
        bad = np.flatnonzero((loops < 0) | (loops >= vertex_count))
        if bad.size:
            corner = int(bad[0])
            face = int(np.searchsorted(np.cumsum(sizes), corner, side="right"))
            raise ValueError(f"corner {corner} (face {face}) refers to vertex {int(loops[corner])}, "
                             f"but V has {vertex_count} vertices (expected 0 <= index < {vertex_count})")
    return (np.ascontiguousarray(loops, dtype=np.int32),
            np.ascontiguousarray(sizes, dtype=np.int32))


def _cap_holes(word):
    if word not in CAP_HOLES:
        raise ValueError(f"cap_holes should be one of {CAP_HOLES}; got {word!r}")
    return word


def analyze(V, F, cap_holes="auto"):
    """Topology of a mesh: components, boundary loops, Euler characteristic, orientability,
    genus and manifold, as ``manifold-uv analyze --json`` reports it.

    V  (N, 3) real array of positions.
    F  (F, 3) integer array of triangles, or (loop_vertices (L,), face_sizes (F,)) as Blender
       stores polygons.
    The result also carries ``face_component`` (F,) and ``reoriented`` (F,) bool arrays.
    """
    V = _positions(V)
    loops, sizes = _faces(F, V.shape[0])
    text, face_component, flipped = _load_native().analyze(V, loops, sizes, _cap_holes(cap_holes))
    result = Result(json.loads(text))
    result.face_component = face_component
    result.reoriented = flipped.astype(bool)
    return result


def _points(P, name, width):
    P = np.asarray(P)
    if P.dtype == object or not (np.issubdtype(P.dtype, np.integer) or np.issubdtype(P.dtype, np.floating)):
        raise ValueError(f"{name} should be a real (N, {width}) array; got dtype {P.dtype}")
    if P.ndim != 2 or P.shape[1] != width:
        raise ValueError(f"{name} should be an (N, {width}) array; got shape {P.shape}")
    return np.ascontiguousarray(P, dtype=np.float64)


class Atlas:
    """The atlas of one canonical manifold (§4): charts, transitions, partition, blends.
    Built by ``atlas(kind, genus)``; see INTERFACES.md for the chart numbering."""

    def __init__(self, native):
        self._native = native
        self.kind = native.kind
        self.genus = native.genus
        self.chart_count = native.chart_count

    def _chart(self, c, name="chart"):
        if isinstance(c, bool) or not isinstance(c, (int, np.integer)):
            raise ValueError(f"{name} should be an int; got {type(c).__name__}")
        if not 0 <= c < self.chart_count:
            raise ValueError(f"{name} {c} is out of range: the {self.kind} atlas has charts 0 to {self.chart_count - 1}")
        return int(c)

    def chart_shape(self, c):
        """"square" or "disk"."""
        return self._native.chart_shape(self._chart(c))

    def chart_to_canonical(self, c, st):
        """st (N,2) in chart c → canonical points (N,3); NaN rows outside the chart."""
        return self._native.chart_to_canonical(self._chart(c), _points(st, "st", 2))

    def canonical_to_charts(self, P):
        """P (N,3) → (N, chart_count, 2), NaN in charts that do not hold the point."""
        return self._native.canonical_to_charts(_points(P, "P", 3))

    def transition(self, i, j, st):
        """ψ_ij: st (N,2) in chart i → chart j; NaN outside the overlap."""
        return self._native.transition(self._chart(i, "i"), self._chart(j, "j"), _points(st, "st", 2))

    def partition_chart(self, P):
        """The partition chart (N,) of canonical points P (N,3)."""
        return self._native.partition_chart(_points(P, "P", 3))

    def blend(self, P):
        """The partition of unity (N, chart_count) at canonical points P (N,3)."""
        return self._native.blend(_points(P, "P", 3))


def atlas(kind, genus=None):
    """The atlas of manifold `kind` (plane, cylinder, sphere, torus, n_torus); genus n >= 2
    is required for n_torus and ignored otherwise."""
    if kind not in MANIFOLDS:
        raise ValueError(f"kind should be one of {MANIFOLDS}; got {kind!r}")
    if kind == "n_torus":
        if isinstance(genus, bool) or not isinstance(genus, (int, np.integer)) or genus < 2:
            raise ValueError(f"the n_torus atlas needs an integer genus >= 2; got {genus!r}")
    else:
        genus = {"torus": 1}.get(kind, 0)
    return Atlas(_load_native().Atlas(kind, int(genus)))


class ComponentMap(Result):
    """One component's map: the CLI `map` fields, the arrays of INTERFACES.md, and locate()."""

    def __init__(self, native):
        super().__init__(json.loads(native.report_json))
        self._native = native
        for name in ("triangles", "triangle_face", "triangle_corner", "triangle_chart", "corner_st",
                     "chart_st", "corner_canonical", "vertex_ids", "vertex_canonical"):
            setattr(self, name, getattr(native, name))

    def locate(self, P):
        """Canonical points P (K,3) → (triangle (K,), bary (K,3)): indices into `triangles`
        (-1 where no triangle holds the point) and barycentric coordinates."""
        return self._native.locate(_points(P, "P", 3))


def parameterize(V, F, cap_holes="auto", texture_size=1024, padding=4):
    """Bijective map of every component onto its manifold (§5) and the packed atlas, as
    ``manifold-uv map --json`` reports them, with the arrays of INTERFACES.md."""
    V = _positions(V)
    loops, sizes = _faces(F, V.shape[0])
    for name, value in (("texture_size", texture_size), ("padding", padding)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            raise ValueError(f"{name} should be an int; got {value!r}")
    if texture_size < 1 or padding < 0:
        raise ValueError(f"texture_size should be >= 1 and padding >= 0; got {texture_size}, {padding}")
    text, components, arrays = _load_native().parameterize(V, loops, sizes, _cap_holes(cap_holes),
                                                           int(texture_size), int(padding))
    fields = json.loads(text)
    maps = [ComponentMap(c) for c in components]
    fields["components"] = [m.to_dict() for m in maps]
    result = Result(fields)
    result.components = maps
    for name, value in arrays.items():
        setattr(result, name, value)
    return result


METHODS = ("spline", "rbf", "rbf-exact")


class SurfacePoints:
    """The smooth surface at K mesh points: position, normal (K,3), gaussian, mean, k1, k2 (K,),
    d1, d2 (K,3) and area_element (K,) (in the evaluating chart)."""

    def __init__(self, arrays):
        for name, value in arrays.items():
            setattr(self, name, value)


class ComponentEmbedding(Result):
    """One component's smooth surface (§6): the CLI `embed` fields, evaluate() and tessellate()."""

    def __init__(self, native):
        super().__init__(json.loads(native.report_json))
        self._native = native
        self.triangles = native.triangles

    def evaluate(self, triangles, bary):
        """The surface at barycentric coordinates bary (K,3) of triangles (K,) (indices into
        this component's `triangles`, numbered as parameterize() numbers them)."""
        if not self._native.has_surface:
            raise ValueError(f"this component has no smooth surface: {self.failure}")
        t = _index_array(triangles, "triangles", 1)
        b = _points(bary, "bary", 3)
        if b.shape[0] != t.shape[0]:
            raise ValueError(f"triangles has {t.shape[0]} entries but bary has {b.shape[0]} rows")
        count = self._native.triangle_count
        bad = np.flatnonzero((t < 0) | (t >= count))
        if bad.size:
            raise ValueError(f"triangles[{int(bad[0])}] = {int(t[bad[0]])} is out of range: the component "
                             f"has {count} triangles (expected 0 <= index < {count})")
        if not np.all(np.isfinite(b)):
            raise ValueError(f"bary row {int(np.flatnonzero(~np.isfinite(b).all(1))[0])} is not finite")
        return SurfacePoints(self._native.evaluate(np.ascontiguousarray(t, dtype=np.int32), b))

    def tessellate(self, k=3):
        """A watertight mesh of the smooth surface, every triangle split into k² triangles:
        (positions (P,3), normals (P,3), triangles (T·k², 3))."""
        if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or k < 1:
            raise ValueError(f"k should be an int >= 1; got {k!r}")
        if not self._native.has_surface:
            raise ValueError(f"this component has no smooth surface: {self.failure}")
        return self._native.tessellate(int(k))


def embed(V, F, method="spline", cap_holes="auto", refine_levels=3):
    """Smooth embedding of every component (§6): chart embeddings (`spline`, `rbf`, or the dense
    `rbf-exact`) blended into one surface, as ``manifold-uv embed --json`` reports it; each
    component also has evaluate(triangles, bary) and tessellate(k). Components too coarse for
    their charts are embedded through a copy with each triangle split into 4^L, L = 1 up to
    `refine_levels` (0: never), and reported on the input's triangles."""
    V = _positions(V)
    loops, sizes = _faces(F, V.shape[0])
    if method not in METHODS:
        raise ValueError(f"method should be one of {METHODS}; got {method!r}")
    text, components = _load_native().embed(V, loops, sizes, method, _cap_holes(cap_holes),
                                            int(refine_levels))
    fields = json.loads(text)
    embeddings = [ComponentEmbedding(c) for c in components]
    fields["components"] = [e.to_dict() for e in embeddings]
    result = Result(fields)
    result.components = embeddings
    return result


# ---- §7: algorithms on the embedded manifold (README "Algorithms on the manifold").

def _surface_args(V, F, method, cap_holes):
    if method not in METHODS:
        raise ValueError(f"method should be one of {METHODS}; got {method!r}")
    V = _positions(V)
    loops, sizes = _faces(F, V.shape[0])
    return V, loops, sizes, _cap_holes(cap_holes)


def _spacing(spacing, name="spacing"):
    if isinstance(spacing, bool) or not isinstance(spacing, (int, float, np.integer, np.floating)):
        raise ValueError(f"{name} should be a number; got {spacing!r}")
    if not np.isfinite(spacing) or spacing <= 0:
        raise ValueError(f"{name} should be positive (relative to the bounding-box diagonal); got {spacing!r}")
    return float(spacing)


def points(V, F, spacing=0.05, method="spline", cap_holes="auto"):
    """§7.2: points spread over the smooth surface, ``spacing`` apart (relative to the
    bounding-box diagonal), as ``manifold-uv points --json`` reports them.

    The result carries ``positions`` (N, 3) float64 and ``component`` (N,) int arrays, and the
    surface's unit ``normals`` (N, 3) (with the mesh's winding), ``gaussian`` and ``mean`` (N,)
    curvature at each point.
    """
    V, loops, sizes, cap = _surface_args(V, F, method, cap_holes)
    text, positions, component, normals, gaussian, mean = _load_native().points(
        V, loops, sizes, _spacing(spacing), method, cap)
    result = Result(json.loads(text))
    result.positions, result.component = positions, component
    result.normals, result.gaussian, result.mean = normals, gaussian, mean
    return result


def regions(V, F, spacing=0.1, method="spline", cap_holes="auto"):
    """§7.3: roughly circular regions of similar area, ``spacing`` across (relative to the
    bounding-box diagonal), as ``manifold-uv regions --json`` reports them.

    The result carries ``face_region`` (F,) int (one id per input polygon) and ``area`` (R,).
    """
    V, loops, sizes, cap = _surface_args(V, F, method, cap_holes)
    text, face_region, area = _load_native().regions(V, loops, sizes, _spacing(spacing), method, cap)
    result = Result(json.loads(text))
    result.face_region, result.area = face_region, area
    return result


def lines(V, F, spacing=0.05, method="spline", cap_holes="auto"):
    """§7.4: lines along the principal curvature directions, lines of one family ``spacing``
    apart (relative to the bounding-box diagonal), as ``manifold-uv lines --json`` reports them.

    The result carries ``polylines`` (a list of (K, 3) float64 arrays), ``family`` (L,) int
    (1: along the larger principal curvature, 2: the smaller) and ``closed`` (L,) bool.
    """
    V, loops, sizes, cap = _surface_args(V, F, method, cap_holes)
    text, polylines, family, closed = _load_native().lines(V, loops, sizes, _spacing(spacing), method, cap)
    result = Result(json.loads(text))
    result.polylines, result.family, result.closed = list(polylines), family, closed.astype(bool)
    return result


def segment(V, F, classes=4, min_area=0.01, method="spline", cap_holes="auto"):
    """Segmentation by Gaussian curvature: connected regions of similar K, as
    ``manifold-uv segment --json`` reports them.

    The result carries ``face_segment`` (F,) int and ``face_gaussian`` (F,) float64.
    """
    if isinstance(classes, bool) or not isinstance(classes, (int, np.integer)) or classes < 1:
        raise ValueError(f"classes should be an int >= 1; got {classes!r}")
    if isinstance(min_area, bool) or not isinstance(min_area, (int, float, np.integer, np.floating)) \
            or not 0 <= min_area < 1:
        raise ValueError(f"min_area should be a fraction in [0, 1); got {min_area!r}")
    V, loops, sizes, cap = _surface_args(V, F, method, cap_holes)
    text, face_segment, face_gaussian = _load_native().segment(V, loops, sizes, int(classes), float(min_area),
                                                               method, cap)
    result = Result(json.loads(text))
    result.face_segment, result.face_gaussian = face_segment, face_gaussian
    return result
