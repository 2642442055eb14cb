"""Blender mesh <-> numpy, through foreach_get / foreach_set (never per-loop Python loops).

The arrays are the Blender layout core.analyze takes: V (N,3), loop_vertices (L,) and
face_sizes (F,), polygon f owning loops [sum(face_sizes[:f]), ... + face_sizes[f]).
"""
import bpy
import numpy as np


def object_mesh(obj):
    """The base mesh data of a mesh object (not the evaluated one), with edit-mode edits."""
    if obj.mode == 'EDIT':
        obj.update_from_editmode()
    return obj.data


def mesh_arrays(mesh):
    """(V (N,3) float64, loop_vertices (L,) int32, face_sizes (F,) int32) of `mesh`.

    Raises ValueError when the polygons' loop_start is not the running sum of loop_total
    (Blender keeps it so; the flat layout depends on it). Cost O(N + L + F).
    """
    co = np.empty(3 * len(mesh.vertices), dtype=np.float32)
    mesh.vertices.foreach_get("co", co)
    loop_vertices = np.empty(len(mesh.loops), dtype=np.int32)
    mesh.loops.foreach_get("vertex_index", loop_vertices)
    face_sizes = np.empty(len(mesh.polygons), dtype=np.int32)
    mesh.polygons.foreach_get("loop_total", face_sizes)
    loop_start = np.empty(len(mesh.polygons), dtype=np.int32)
    mesh.polygons.foreach_get("loop_start", loop_start)
    expected = running_starts(face_sizes)
    wrong = np.flatnonzero(loop_start != expected)
    if wrong.size:
        f = int(wrong[0])
        raise ValueError(f"mesh '{mesh.name}': polygon {f} starts at loop {int(loop_start[f])}, "
                         f"expected {int(expected[f])} (the running sum of loop_total)")
    return co.reshape(-1, 3).astype(np.float64), loop_vertices, face_sizes


def running_starts(face_sizes):
    """(F,) first loop of each polygon when polygons own consecutive loops."""
    starts = np.zeros(len(face_sizes), dtype=np.int64)
    np.cumsum(face_sizes[:-1], out=starts[1:])
    return starts


def new_mesh(name, V, loop_vertices, face_sizes):
    """A new bpy mesh datablock named `name` from V (N,3), loop_vertices (L,), face_sizes (F,).

    Raises ValueError for arrays of the wrong shape, polygons of fewer than 3 corners, sizes
    that do not add up to L, or vertex indices outside [0, N). Cost O(N + L + F).
    """
    V = np.asarray(V)
    loop_vertices = np.asarray(loop_vertices)
    face_sizes = np.asarray(face_sizes)
    if V.ndim != 2 or V.shape[1] != 3:
        raise ValueError(f"new_mesh '{name}': V should be an (N,3) array, got shape {V.shape}")
    for label, array in (("loop_vertices", loop_vertices), ("face_sizes", face_sizes)):
        if array.ndim != 1 or (array.size and not np.issubdtype(array.dtype, np.integer)):
            raise ValueError(f"new_mesh '{name}': {label} should be a 1-d integer array, "
                             f"got shape {array.shape} of {array.dtype}")
    small = np.flatnonzero(face_sizes < 3)
    if small.size:
        f = int(small[0])
        raise ValueError(f"new_mesh '{name}': polygon {f} has {int(face_sizes[f])} corners, "
                         "expected at least 3")
    if int(face_sizes.sum()) != loop_vertices.size:
        raise ValueError(f"new_mesh '{name}': face_sizes add up to {int(face_sizes.sum())} but "
                         f"there are {loop_vertices.size} loop_vertices")
    bad = np.flatnonzero((loop_vertices < 0) | (loop_vertices >= len(V)))
    if bad.size:
        k = int(bad[0])
        raise ValueError(f"new_mesh '{name}': loop {k} refers to vertex {int(loop_vertices[k])}, "
                         f"expected an index in [0, {len(V)})")
    mesh = bpy.data.meshes.new(name)
    mesh.vertices.add(len(V))
    mesh.loops.add(loop_vertices.size)
    mesh.polygons.add(face_sizes.size)
    mesh.vertices.foreach_set("co", np.ascontiguousarray(V, dtype=np.float32).ravel())
    mesh.loops.foreach_set("vertex_index", loop_vertices.astype(np.int32))
    mesh.polygons.foreach_set("loop_start", running_starts(face_sizes).astype(np.int32))
    # From Blender 4.0 on, loop_total is read-only, derived from the loop starts.
    if bpy.app.version < (4, 0, 0):
        mesh.polygons.foreach_set("loop_total", face_sizes.astype(np.int32))
    mesh.update(calc_edges=True)
    return mesh


PREFIX = "muv_"
UV_MAP_LIMIT = 8  # Blender 3.x/4.x keep at most 8 UV maps per mesh.


def own_layer_names(mesh):
    """(UV maps, generic attributes) of `mesh` whose names start with muv_, sorted."""
    uv = sorted(layer.name for layer in mesh.uv_layers if layer.name.startswith(PREFIX))
    uv_names = set(uv)
    attributes = sorted(a.name for a in mesh.attributes
                        if a.name.startswith(PREFIX) and a.name not in uv_names)
    return uv, attributes


def foreign_uv_maps(mesh):
    """Names of the UV maps that Parameterize did not write (they keep their slots)."""
    return [layer.name for layer in mesh.uv_layers if not layer.name.startswith(PREFIX)]


def remove_own_layers(mesh):
    """Removes every muv_ UV map and attribute, so that a re-run replaces them."""
    for name in own_layer_names(mesh)[0]:
        mesh.uv_layers.remove(mesh.uv_layers[name])
    # From 3.5 on UV maps are attributes too, and gone by now; look the rest up afresh.
    for name in own_layer_names(mesh)[1]:
        if name in mesh.attributes:
            mesh.attributes.remove(mesh.attributes[name])


def write_uv_map(mesh, name, uv):
    """A new UV map `name` holding uv (L,2)."""
    layer = mesh.uv_layers.new(name=name, do_init=False)
    if layer is None:
        raise RuntimeError(f"mesh '{mesh.name}': Blender refused UV map {name} (the limit is "
                           f"{UV_MAP_LIMIT})")
    layer.data.foreach_set("uv", np.ascontiguousarray(uv, dtype=np.float32).ravel())
    return layer


def write_attribute(mesh, name, kind, domain, values):
    """A new generic attribute `name` of type kind ('FLOAT', 'FLOAT2', 'INT') on `domain`."""
    attribute = mesh.attributes.new(name, kind, domain)
    key = "vector" if kind == 'FLOAT2' else "value"
    dtype = np.int32 if kind == 'INT' else np.float32
    attribute.data.foreach_set(key, np.ascontiguousarray(values, dtype=dtype).ravel())
    return attribute


def read_corner_floats(mesh, name, width):
    """(L, width) float64 of the UV map or corner attribute `name` (for tests and previews)."""
    L = len(mesh.loops)
    if name in mesh.uv_layers:
        out = np.empty(2 * L, dtype=np.float32)
        mesh.uv_layers[name].data.foreach_get("uv", out)
    else:
        out = np.empty(width * L, dtype=np.float32)
        key = "vector" if width == 2 else "value"
        mesh.attributes[name].data.foreach_get(key, out)
    return out.reshape(L, width).astype(np.float64) if width > 1 else out.astype(np.float64)


def read_face_values(mesh, name, dtype=np.float32):
    """(F,) of the face attribute `name`."""
    out = np.empty(len(mesh.polygons), dtype=dtype)
    mesh.attributes[name].data.foreach_get("value", out)
    return out
