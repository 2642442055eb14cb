"""Sidebar panels (3D View and UV Editor). Draw only: they never call the native code."""
import bpy

from . import export
from .operators import (MANIFOLD_UV_OT_analyze, MANIFOLD_UV_OT_bake_atlas,
                        MANIFOLD_UV_OT_compare_opensubdiv, MANIFOLD_UV_OT_export_game,
                        MANIFOLD_UV_OT_parameterize, MANIFOLD_UV_OT_preview_charts,
                        MANIFOLD_UV_OT_smooth_surface)
from .surface_ops import (MANIFOLD_UV_OT_curvature_lines, MANIFOLD_UV_OT_curvature_segments,
                          MANIFOLD_UV_OT_distribute_points, MANIFOLD_UV_OT_equal_area_regions)


def component_lines(entry):
    """The label texts of one stored component, as the panel shows them."""
    if entry.has_genus:
        head = f"{entry.component}: genus {entry.genus} {entry.manifold}"
    else:
        head = f"{entry.component}: non-orientable"
    return (head,
            f"loops {entry.boundary_loops}, capped {entry.holes_capped}, "
            f"orientable {'yes' if entry.orientable else 'no'}",
            f"{entry.faces} faces, {entry.triangles} triangles, {entry.vertices} vertices")


def map_lines(entry):
    """The label texts of one stored component map, as the panel shows them."""
    return (f"{entry.component}: {entry.manifold}, {entry.charts} charts, "
            f"bijective {'yes' if entry.bijective else 'no'}",
            f"area rms {entry.area_rms:.3g}, max {entry.area_max:.3g}",
            f"conformal mean {entry.conformal_mean:.3g}, max {entry.conformal_max:.3g}",
            f"{entry.islands} islands, utilisation {entry.utilisation:.0%}, "
            f"{entry.uv_charts} charts as UV maps")


def draw_maps(layout, settings):
    """Draws the Parameterize and Preview Charts options, buttons and stored maps."""
    column = layout.column(align=True)
    column.prop(settings, "texture_size")
    column.prop(settings, "padding")
    layout.operator(MANIFOLD_UV_OT_parameterize.bl_idname, icon='UV')
    layout.prop(settings, "preview_mode")
    preview = layout.operator(MANIFOLD_UV_OT_preview_charts.bl_idname, icon='MATERIAL')
    preview.mode = settings.preview_mode
    layout.operator(MANIFOLD_UV_OT_bake_atlas.bl_idname, icon='RENDER_STILL')
    row = layout.row(align=True)
    for format, label, _ in export.FORMATS:
        button = row.operator(MANIFOLD_UV_OT_export_game.bl_idname, text=f"Export {format}",
                              icon='EXPORT')
        button.format = format
    if not len(settings.maps):
        layout.label(text="No map yet")
        return
    for name in settings.objects_in_maps():
        box = layout.box()
        box.label(text=name, icon='UV')
        for entry in settings.maps:
            if entry.object_name != name:
                continue
            column = box.column(align=True)
            for text in map_lines(entry):
                column.label(text=text)


def smooth_lines(entry):
    """The label texts of one stored smooth surface, as the panel shows them."""
    lines = [f"{entry.component}: {entry.manifold}, {entry.method}, {entry.points} points, "
             f"{entry.triangles} triangles",
             f"vertex error max {entry.vertex_error_max:.3g}, rms {entry.vertex_error_rms:.3g}",
             f"area {entry.area:.4g}"]
    if not entry.compared:
        lines.append("OpenSubdiv: not compared yet")
    elif entry.has_opensubdiv:
        lines += [f"OpenSubdiv {entry.scheme}: distance rms {entry.distance_rms:.3g}, "
                  f"max {entry.distance_max:.3g}",
                  f"gaussian rms difference {entry.gaussian_rms_difference:.3g}",
                  f"per point distance rms {entry.point_distance_rms:.3g}, "
                  f"max {entry.point_distance_max:.3g}"]
    else:
        lines.append(f"per point distance rms {entry.point_distance_rms:.3g}, "
                     f"max {entry.point_distance_max:.3g}")
    return tuple(lines)


def draw_smooth(layout, settings):
    """Draws the smooth-surface options, the Generate and Compare buttons and the stored
    surfaces."""
    column = layout.column(align=True)
    column.prop(settings, "smooth_method")
    column.prop(settings, "smooth_density")
    layout.operator(MANIFOLD_UV_OT_smooth_surface.bl_idname, icon='MOD_SUBSURF')
    layout.operator(MANIFOLD_UV_OT_compare_opensubdiv.bl_idname, icon='DRIVER_DISTANCE')
    if not len(settings.smooth):
        layout.label(text="No smooth surface yet")
        return
    for name in settings.objects_in_smooth():
        box = layout.box()
        box.label(text=name, icon='MOD_SMOOTH')
        for entry in settings.smooth:
            if entry.object_name != name:
                continue
            column = box.column(align=True)
            for text in smooth_lines(entry):
                column.label(text=text)


def draw_surface(layout, settings):
    """Draws the options and buttons of the §7 operators (surface_ops.py) and their stored
    summaries; the method and Cap Holes are the smooth surface's and the analysis'."""
    layout.prop(settings, "smooth_method")
    for operator, icon, options in (
            (MANIFOLD_UV_OT_distribute_points, 'OUTLINER_DATA_POINTCLOUD', ("points_spacing",)),
            (MANIFOLD_UV_OT_equal_area_regions, 'MOD_TRIANGULATE', ("regions_spacing",)),
            (MANIFOLD_UV_OT_curvature_lines, 'CURVE_DATA', ("lines_spacing",)),
            (MANIFOLD_UV_OT_curvature_segments, 'MOD_EXPLODE',
             ("segment_classes", "segment_min_area"))):
        column = layout.column(align=True)
        for name in options:
            column.prop(settings, name)
        column.operator(operator.bl_idname, icon=icon)
    if not len(settings.surface):
        layout.label(text="No surface algorithm run yet")
        return
    for name in settings.objects_in_surface():
        box = layout.box()
        box.label(text=name, icon='OBJECT_DATA')
        column = box.column(align=True)
        for entry in settings.surface:
            if entry.object_name == name:
                column.label(text=entry.summary.split(": ", 1)[-1])


def draw_settings(layout, settings):
    """Draws the options, the Analyze button and the stored results into `layout`."""
    layout.prop(settings, "cap_holes")
    layout.operator(MANIFOLD_UV_OT_analyze.bl_idname, icon='MESH_DATA')
    if not len(settings.results):
        layout.label(text="No analysis yet")
        return
    for name in settings.objects_in_results():
        box = layout.box()
        box.label(text=name, icon='OBJECT_DATA')
        for entry in settings.results:
            if entry.object_name != name:
                continue
            column = box.column(align=True)
            for text in component_lines(entry):
                column.label(text=text)


class ManifoldUVPanel:
    bl_label = "Manifold UV"
    bl_region_type = 'UI'
    bl_category = "Manifold UV"

    def draw(self, context):
        draw_settings(self.layout, context.scene.manifold_uv)


class MANIFOLD_UV_PT_view3d(ManifoldUVPanel, bpy.types.Panel):
    bl_idname = "MANIFOLD_UV_PT_view3d"
    bl_space_type = 'VIEW_3D'


class MANIFOLD_UV_PT_image_editor(ManifoldUVPanel, bpy.types.Panel):
    bl_idname = "MANIFOLD_UV_PT_image_editor"
    bl_space_type = 'IMAGE_EDITOR'


class ManifoldUVMapPanel:
    bl_label = "Manifold UV Map"
    bl_region_type = 'UI'
    bl_category = "Manifold UV"

    def draw(self, context):
        draw_maps(self.layout, context.scene.manifold_uv)


class MANIFOLD_UV_PT_view3d_map(ManifoldUVMapPanel, bpy.types.Panel):
    bl_idname = "MANIFOLD_UV_PT_view3d_map"
    bl_space_type = 'VIEW_3D'


class MANIFOLD_UV_PT_image_editor_map(ManifoldUVMapPanel, bpy.types.Panel):
    bl_idname = "MANIFOLD_UV_PT_image_editor_map"
    bl_space_type = 'IMAGE_EDITOR'


class MANIFOLD_UV_PT_view3d_smooth(bpy.types.Panel):
    bl_idname = "MANIFOLD_UV_PT_view3d_smooth"
    bl_label = "Manifold UV Smooth Surface"
    bl_space_type = 'VIEW_3D'
    bl_region_type = 'UI'
    bl_category = "Manifold UV"

    def draw(self, context):
        draw_smooth(self.layout, context.scene.manifold_uv)


class MANIFOLD_UV_PT_view3d_surface(bpy.types.Panel):
    bl_idname = "MANIFOLD_UV_PT_view3d_surface"
    bl_label = "Manifold UV Surface Algorithms"
    bl_space_type = 'VIEW_3D'
    bl_region_type = 'UI'
    bl_category = "Manifold UV"

    def draw(self, context):
        draw_surface(self.layout, context.scene.manifold_uv)


CLASSES = (MANIFOLD_UV_PT_view3d, MANIFOLD_UV_PT_image_editor, MANIFOLD_UV_PT_view3d_map,
           MANIFOLD_UV_PT_image_editor_map, MANIFOLD_UV_PT_view3d_smooth,
           MANIFOLD_UV_PT_view3d_surface)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)


def unregister():
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
