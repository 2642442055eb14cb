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
