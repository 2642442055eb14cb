"""Shared fixtures of the Blender tests: an empty scene, objects from arrays, results."""
import bpy
import numpy as np

from manifold_uv import mesh_io


def reset_scene():
    """Deletes every object and mesh, clears the stored results and leaves object mode."""
    if bpy.context.object is not None and bpy.context.object.mode != 'OBJECT':
        bpy.ops.object.mode_set(mode='OBJECT')
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    for mesh in list(bpy.data.meshes):
        bpy.data.meshes.remove(mesh)
    settings = bpy.context.scene.manifold_uv
    settings.results.clear()
    settings.cap_holes = 'AUTO'


def add_object(name, mesh):
    """Links a new object holding `mesh` to the scene, selected and active."""
    obj = bpy.data.objects.new(name, mesh)
    bpy.context.scene.collection.objects.link(obj)
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj
    return obj


def select_only(*objects):
    for obj in bpy.context.view_layer.objects:
        obj.select_set(obj in objects)
    bpy.context.view_layer.objects.active = objects[-1] if objects else None


def results_of(name):
    """The stored components of object `name`, in component order."""
    entries = [e for e in bpy.context.scene.manifold_uv.results if e.object_name == name]
    return sorted(entries, key=lambda e: e.component)


def snapshot(mesh):
    """Copies of the mesh arrays, to check that an operator left the mesh as it was."""
    return tuple(np.copy(a) for a in mesh_io.mesh_arrays(mesh))


class Reports:
    """Stands in for an operator's `self` so that execute() can be called directly and its
    return value and reports observed (bpy.ops turns an ERROR report into RuntimeError)."""

    def __init__(self):
        self.reports = []

    def report(self, kind, message):
        self.reports.append((set(kind), message))


def texels_inside(uv, triangles_loops, size, margin, edge_distance=0.0):
    """For each triangle t (its loops' uv), the texels (x, y) of a size² grid whose centre lies
    inside it by more than `margin` in barycentric terms and more than `edge_distance` texels
    from every edge: yields (t, x, y)."""
    for t, loops in enumerate(triangles_loops):
        p = uv[loops] * size - 0.5  # texel (i, j) has its centre at (i, j) in these units
        lo = np.maximum(np.floor(p.min(axis=0)).astype(int), 0)
        hi = np.minimum(np.ceil(p.max(axis=0)).astype(int), size - 1)
        if np.any(hi < lo):
            continue
        x, y = np.meshgrid(np.arange(lo[0], hi[0] + 1), np.arange(lo[1], hi[1] + 1),
                           indexing="ij")
        (x0, y0), (x1, y1), (x2, y2) = p
        det = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
        if abs(det) < 1e-18:
            continue
        b1 = ((x - x0) * (y2 - y0) - (x2 - x0) * (y - y0)) / det
        b2 = ((x1 - x0) * (y - y0) - (x - x0) * (y1 - y0)) / det
        b0 = 1 - b1 - b2
        inside = (b1 > margin) & (b2 > margin) & (b0 > margin)
        if edge_distance > 0:
            # The distance to the edge opposite a corner is its barycentric times that height.
            h0, h1, h2 = (abs(det) / np.hypot(*(b - a)) for a, b in
                          ((p[1], p[2]), (p[0], p[2]), (p[0], p[1])))
            inside &= (b0 * h0 > edge_distance) & (b1 * h1 > edge_distance) & \
                (b2 * h2 > edge_distance)
        yield t, x[inside], y[inside]
