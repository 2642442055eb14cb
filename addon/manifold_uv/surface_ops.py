"""The §7 algorithms on the smooth surface of each selected mesh (core.points, regions, lines,
segment; README "Algorithms on the manifold"), as four operators:

- Distribute Points: the object `<name>_points`, a mesh of vertices only (a point cloud) on the
  smooth surface, with `muv_component` (INT), `muv_normal` (FLOAT_VECTOR), `muv_gaussian` and
  `muv_mean` (FLOAT) per point and the spacing d as custom properties;
- Equal-Area Regions: `muv_region` (INT, face) on the input mesh, the region of each polygon's
  first triangle's centroid on the smooth surface, and `muv_region_area` (FLOAT, face), the
  smooth-surface area of that region;
- Curvature Lines: the curve object `<name>_lines`, one poly spline per principal-curvature
  line, material slot 0 (MUV_MaxCurvature) for lines along the larger principal curvature and
  slot 1 (MUV_MinCurvature) for the smaller;
- Curvature Segments: `muv_segment` (INT, face) and `muv_segment_gaussian` (FLOAT, face: the
  smooth surface's K at the face) on the input mesh.

Every operator computes every selected object before it touches the scene, so one mesh that
cannot be embedded cancels the run and leaves everything as it was. Point clouds this add-on
made are never inputs (they have no faces) and are skipped when selected.
"""
import time

import bpy
import numpy as np

from . import mesh_io, operators, smooth

POINTS_SUFFIX = "_points"
LINES_SUFFIX = "_lines"
POINTS_TAG = "manifold_uv_points_of"  # custom property of a point cloud: its source object
LINES_TAG = "manifold_uv_lines_of"  # custom property of a curve object: its source object
COMPONENT = "muv_component"
NORMAL = "muv_normal"
GAUSSIAN = smooth.GAUSSIAN
MEAN = smooth.MEAN
REGION = "muv_region"
REGION_AREA = "muv_region_area"
SEGMENT = "muv_segment"
SEGMENT_GAUSSIAN = "muv_segment_gaussian"
# Material slot of each line family (core.lines: 1 along k1, the larger curvature; 2 along k2).
LINE_MATERIALS = ("MUV_MaxCurvature", "MUV_MinCurvature")
LINE_COLOURS = ((0.9, 0.15, 0.1, 1.0), (0.1, 0.3, 0.9, 1.0))
MATERIAL_TAG = "manifold_uv_line_family"  # custom property of a line material: 1 or 2


def mesh_input(obj):
    """(V, (loop_vertices, face_sizes)) of mesh object `obj`, with its edit-mode edits."""
    V, loops, sizes = mesh_io.mesh_arrays(mesh_io.object_mesh(obj))
    return V, (loops, sizes)


def spline_points(polyline):
    """(K, 4) float32 of a polyline (K,3): a poly spline's `co` (w = 1)."""
    out = np.ones((len(polyline), 4), dtype=np.float32)
    out[:, :3] = polyline
    return out


def region_face_areas(face_region, area):
    """(F,) the area of each face's region, NaN for a face without a region (-1)."""
    face_region = np.asarray(face_region)
    out = np.full(face_region.shape, np.nan, dtype=np.float64)
    held = face_region >= 0
    out[held] = np.asarray(area, dtype=np.float64)[face_region[held]]
    return out


class SurfacePlan:
    """What one operator writes for one source object, computed before the scene is touched:
    the source, the core result and the bounding diagonal (the unit of the spacings)."""

    def __init__(self, source, result, diagonal):
        self.source = source
        self.result = result
        self.diagonal = diagonal


def plan(core, obj, run):
    """SurfacePlan of `obj` for `run(core, V, F)` (one of the core calls); raises ValueError for
    a bad mesh or a component without a smooth surface."""
    V, F = mesh_input(obj)
    result = run(core, V, F)
    return SurfacePlan(obj, result, smooth.bounding_diagonal(V, F[0]))


# ---- Blender data ---------------------------------------------------------------------------

def derived_object(source_name, suffix, tag):
    """The object `<source_name><suffix>` when this add-on made it from that source, else None."""
    obj = bpy.data.objects.get(source_name + suffix)
    return obj if obj is not None and obj.get(tag) == source_name else None


def check_name_free(source_name, suffix, tag, operator_label):
    """Raises ValueError when an object that is not this add-on's holds the derived name."""
    name = source_name + suffix
    other = bpy.data.objects.get(name)
    if other is not None and other.get(tag) != source_name:
        raise ValueError(f"an object named {name} exists and was not made by {operator_label}; "
                         "rename it to keep it")


def _remove_derived(source, suffix, tag):
    """Removes the object `<source><suffix>` this add-on made (and its data when nothing else
    uses it), so that the new data takes the name; returns the collections it was in."""
    old = derived_object(source.name, suffix, tag)
    if old is None:
        return []
    collections, old_data = list(old.users_collection), old.data
    bpy.data.objects.remove(old)
    if old_data is not None and old_data.users == 0:
        (bpy.data.meshes if isinstance(old_data, bpy.types.Mesh) else bpy.data.curves).remove(
            old_data)
    return collections


def _link(source, suffix, tag, data, collections):
    """Links a new object holding `data` as `<source><suffix>`, with the source's transform,
    in `collections` (else the source's); returns it."""
    obj = bpy.data.objects.new(source.name + suffix, data)
    obj[tag] = source.name
    obj.matrix_world = source.matrix_world.copy()
    for collection in collections or list(source.users_collection) or \
            [bpy.context.scene.collection]:
        collection.objects.link(obj)
    return obj


def write_points(plan, spacing):
    """The point cloud `<name>_points` of a core.points plan: one vertex per point, no edges or
    faces; per point `muv_component`, the surface's unit normal `muv_normal` (FLOAT_VECTOR) and
    its curvature `muv_gaussian`, `muv_mean`; custom properties `spacing` (d in the mesh's
    units) and `spacing_relative` (d / bounding diagonal)."""
    r = plan.result
    collections = _remove_derived(plan.source, POINTS_SUFFIX, POINTS_TAG)
    mesh = bpy.data.meshes.new(plan.source.name + POINTS_SUFFIX)
    mesh.vertices.add(len(r.positions))
    mesh.vertices.foreach_set("co", np.ascontiguousarray(r.positions, dtype=np.float32).ravel())
    mesh_io.write_attribute(mesh, COMPONENT, 'INT', 'POINT', r.component)
    normals = mesh.attributes.new(NORMAL, 'FLOAT_VECTOR', 'POINT')
    normals.data.foreach_set("vector", np.ascontiguousarray(r.normals, dtype=np.float32).ravel())
    mesh_io.write_attribute(mesh, GAUSSIAN, 'FLOAT', 'POINT', r.gaussian)
    mesh_io.write_attribute(mesh, MEAN, 'FLOAT', 'POINT', r.mean)
    mesh.update()
    obj = _link(plan.source, POINTS_SUFFIX, POINTS_TAG, mesh, collections)
    obj["spacing"] = spacing * plan.diagonal
    obj["spacing_relative"] = spacing
    return obj


def line_material(family):
    """The shared material of line family 1 or 2 (found by its tag, else made)."""
    material = next((m for m in bpy.data.materials if m.get(MATERIAL_TAG) == family), None)
    if material is None:
        material = bpy.data.materials.new(LINE_MATERIALS[family - 1])
        material[MATERIAL_TAG] = family
    material.diffuse_color = LINE_COLOURS[family - 1]
    return material


def write_lines(plan, spacing):
    """The curve object `<name>_lines` of a core.lines plan: one poly spline per line (cyclic
    when the line closed), material_index family - 1."""
    r = plan.result
    collections = _remove_derived(plan.source, LINES_SUFFIX, LINES_TAG)
    curve = bpy.data.curves.new(plan.source.name + LINES_SUFFIX, 'CURVE')
    curve.dimensions = '3D'
    for family in (1, 2):
        curve.materials.append(line_material(family))
    for polyline, family, closed in zip(r.polylines, r.family, r.closed):
        spline = curve.splines.new('POLY')
        spline.points.add(len(polyline) - 1)
        spline.points.foreach_set("co", spline_points(polyline).ravel())
        spline.use_cyclic_u = bool(closed)
        spline.material_index = int(family) - 1
    obj = _link(plan.source, LINES_SUFFIX, LINES_TAG, curve, collections)
    obj["spacing"] = spacing * plan.diagonal
    obj["spacing_relative"] = spacing
    return obj


def replace_face_attribute(mesh, name, kind, values):
    if name in mesh.attributes:
        mesh.attributes.remove(mesh.attributes[name])
    mesh_io.write_attribute(mesh, name, kind, 'FACE', values)


def write_regions(plan):
    mesh = plan.source.data
    r = plan.result
    replace_face_attribute(mesh, REGION, 'INT', r.face_region)
    replace_face_attribute(mesh, REGION_AREA, 'FLOAT', region_face_areas(r.face_region, r.area))
    mesh.update()


def write_segments(plan):
    mesh = plan.source.data
    r = plan.result
    replace_face_attribute(mesh, SEGMENT, 'INT', r.face_segment)
    replace_face_attribute(mesh, SEGMENT_GAUSSIAN, 'FLOAT', r.face_gaussian)
    mesh.update()


# ---- operators ------------------------------------------------------------------------------

# Summaries take the whole time of the plan (the embedding included; the core's `seconds` is
# the algorithm's alone).
def _summary_points(name, r, seconds):
    return (f"{name}: {r.points} points, closest {r.closest:.3g} d, {r.iterations} iterations, "
            f"{seconds:.2f} s")


def _summary_regions(name, r, seconds):
    return (f"{name}: {r.regions} regions, area spread {r.area_spread:.3g}, cv "
            f"{r.area_cv:.3g}, roundness {r.roundness_median:.3g} (p90 {r.roundness_p90:.3g}), "
            f"{seconds:.2f} s")


def _summary_lines(name, r, seconds):
    # r.closed is the per-line array here (core.lines), the JSON's count is in to_dict().
    return (f"{name}: {r.lines} lines ({r.max_lines} max, {r.min_lines} min, "
            f"{int(np.count_nonzero(r.closed))} closed), {r.vertices} vertices, {seconds:.2f} s")


def _summary_segments(name, r, seconds):
    return f"{name}: {r.segments} segments, {seconds:.2f} s"


def run_surface_operator(operator, context, kind, label, run, write, summary, derived=None):
    """The shared body of the four operators: plan every selected mesh (cancelling on the first
    error, scene untouched), then write and store. `derived` is (suffix, tag) for operators
    that make an object, None for those that write face attributes on the input mesh; `label`
    names the operator in messages."""
    from .properties import store_surface
    core = operators.core_or_report(operator)
    if core is None:
        return {'CANCELLED'}
    settings = context.scene.manifold_uv
    objects = [o for o in operators.selected_meshes(context) if o.get(POINTS_TAG) is None]
    progress = operators.Progress(context, 2 * len(objects), "manifold_uv." + kind)
    plans, lines = [], []
    try:
        for obj in objects:
            start = time.perf_counter()
            try:
                if derived is not None:
                    check_name_free(obj.name, derived[0], derived[1], label)
                p = plan(core, obj, run)
            except ValueError as error:
                operator.report({'ERROR'}, f"{obj.name}: {error}")
                return {'CANCELLED'}
            plans.append(p)
            lines.append(summary(obj.name, p.result, time.perf_counter() - start))
            progress.advance(lines[-1])
        editing = derived is None and any(p.source.mode == 'EDIT' for p in plans)
        # Edit mode keeps its own copy of the mesh and would write it back over the attributes.
        if editing:
            bpy.ops.object.mode_set(mode='OBJECT')
        for p, line in zip(plans, lines):
            write(p)
            store_surface(settings, p.source.name, kind, line)
            progress.advance(f"{p.source.name} written")
        if editing:
            bpy.ops.object.mode_set(mode='EDIT')
    finally:
        progress.end()
    if not plans:
        operator.report({'ERROR'}, "no mesh selected")
        return {'CANCELLED'}
    operator.report({'INFO'}, " | ".join(lines))
    return {'FINISHED'}


def _method(settings):
    return smooth.method_word(settings.smooth_method)


def _settings_run(context, call, **options):
    """A run(core, V, F) for `call` (a core function's name) with the scene's method and Cap
    Holes."""
    s = context.scene.manifold_uv

    def run(core, V, F):
        return getattr(core, call)(V, F, method=_method(s), cap_holes=s.cap_holes.lower(),
                                   **options)
    return run


class MANIFOLD_UV_OT_distribute_points(operators._OnSelectedMeshes, bpy.types.Operator):
    """Spread points over the smooth surface of each selected mesh, about d apart measured on
    the surface (§7.2), as the point cloud <name>_points"""
    bl_idname = "manifold_uv.distribute_points"
    bl_label = "Distribute Points"
    bl_options = {'REGISTER', 'UNDO'}

    def execute(self, context):
        spacing = float(context.scene.manifold_uv.points_spacing)
        return run_surface_operator(self, context, "distribute_points",
                                    MANIFOLD_UV_OT_distribute_points.bl_label,
                                    _settings_run(context, "points", spacing=spacing),
                                    lambda p: write_points(p, spacing), _summary_points,
                                    (POINTS_SUFFIX, POINTS_TAG))


class MANIFOLD_UV_OT_equal_area_regions(operators._OnSelectedMeshes, bpy.types.Operator):
    """Divide the smooth surface of each selected mesh into roughly circular regions of similar
    area (§7.3) and write each polygon's region as the face attribute muv_region"""
    bl_idname = "manifold_uv.equal_area_regions"
    bl_label = "Equal-Area Regions"
    bl_options = {'REGISTER', 'UNDO'}

    def execute(self, context):
        spacing = float(context.scene.manifold_uv.regions_spacing)
        return run_surface_operator(self, context, "equal_area_regions",
                                    MANIFOLD_UV_OT_equal_area_regions.bl_label,
                                    _settings_run(context, "regions", spacing=spacing),
                                    write_regions, _summary_regions)


class MANIFOLD_UV_OT_curvature_lines(operators._OnSelectedMeshes, bpy.types.Operator):
    """Trace lines along the principal curvature directions of the smooth surface of each
    selected mesh (§7.4) into the curve object <name>_lines (material slot 0: the larger
    principal curvature, slot 1: the smaller)"""
    bl_idname = "manifold_uv.curvature_lines"
    bl_label = "Curvature Lines"
    bl_options = {'REGISTER', 'UNDO'}

    def execute(self, context):
        spacing = float(context.scene.manifold_uv.lines_spacing)
        return run_surface_operator(self, context, "curvature_lines",
                                    MANIFOLD_UV_OT_curvature_lines.bl_label,
                                    _settings_run(context, "lines", spacing=spacing),
                                    lambda p: write_lines(p, spacing), _summary_lines,
                                    (LINES_SUFFIX, LINES_TAG))


class MANIFOLD_UV_OT_curvature_segments(operators._OnSelectedMeshes, bpy.types.Operator):
    """Segment each selected mesh into connected regions of similar Gaussian curvature of its
    smooth surface and write them as the face attribute muv_segment"""
    bl_idname = "manifold_uv.curvature_segments"
    bl_label = "Curvature Segments"
    bl_options = {'REGISTER', 'UNDO'}

    def execute(self, context):
        s = context.scene.manifold_uv
        return run_surface_operator(self, context, "curvature_segments",
                                    MANIFOLD_UV_OT_curvature_segments.bl_label,
                                    _settings_run(context, "segment",
                                                  classes=int(s.segment_classes),
                                                  min_area=float(s.segment_min_area)),
                                    write_segments, _summary_segments)


CLASSES = (MANIFOLD_UV_OT_distribute_points, MANIFOLD_UV_OT_equal_area_regions,
           MANIFOLD_UV_OT_curvature_lines, MANIFOLD_UV_OT_curvature_segments)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)


def unregister():
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
