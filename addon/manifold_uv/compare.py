"""Compare with OpenSubdiv Limit: the distance of every point of a smooth object to the
subdivision limit surface of its source mesh (OpenSubdiv's Bfr, Loop for all-triangle meshes,
Catmull-Clark otherwise), relative to the source's bounding diagonal, as the point attribute
muv_limit_distance. The summary fields (`opensubdiv` of `manifold-uv embed`) come from the
embedding Generate Smooth Surface made. Only the functions that touch Blender data need bpy.
"""
import numpy as np

LIMIT_DISTANCE = "muv_limit_distance"  # mesh_io.PREFIX, which needs bpy to import


def limit_distances(native, V, loop_vertices, face_sizes, P, diagonal):
    """(scheme, distances (K,)) of the points P (K,3) to the limit surface of the mesh
    (V, loop_vertices, face_sizes), divided by `diagonal`. Raises ValueError for P of the wrong
    shape or not finite, a non-positive diagonal, or a mesh OpenSubdiv cannot take (the
    message names the problem). Cost: about 1 s per 100k faces to build, then 20k to 60k
    points per second."""
    P = np.asarray(P, dtype=np.float64)
    if P.ndim != 2 or P.shape[1] != 3:
        raise ValueError(f"the points should be a (K,3) array; got shape {P.shape}")
    bad = np.flatnonzero(~np.isfinite(P).all(axis=1))
    if bad.size:
        raise ValueError(f"point {int(bad[0])} is not finite")
    if not diagonal > 0:
        raise ValueError(f"the bounding diagonal should be > 0; got {diagonal}")
    limit = native.LimitSurface(np.ascontiguousarray(V, dtype=np.float64),
                                np.ascontiguousarray(loop_vertices, dtype=np.int32),
                                np.ascontiguousarray(face_sizes, dtype=np.int32))
    distance, _, _ = limit.closest_points(np.ascontiguousarray(P))
    return limit.scheme, distance / diagonal


def smooth_points(mesh):
    """(P,3) float64 vertex positions of the smooth object's mesh."""
    co = np.empty(3 * len(mesh.vertices), dtype=np.float32)
    mesh.vertices.foreach_get("co", co)
    return co.reshape(-1, 3).astype(np.float64)


def point_values(mesh, name, dtype=np.float32):
    """(P,) of the point attribute `name` of `mesh`."""
    out = np.empty(len(mesh.vertices), dtype=dtype)
    mesh.attributes[name].data.foreach_get("value", out)
    return out


def write_distances(mesh, distances):
    """Replaces the point attribute muv_limit_distance of `mesh` by distances (P,)."""
    from . import mesh_io
    if LIMIT_DISTANCE in mesh.attributes:
        mesh.attributes.remove(mesh.attributes[LIMIT_DISTANCE])
    mesh_io.write_attribute(mesh, LIMIT_DISTANCE, 'FLOAT', 'POINT', distances)
    mesh.update()
