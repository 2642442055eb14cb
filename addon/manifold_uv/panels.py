"""Sidebar panels (3D View and UV Editor). Draw only: they never call the native code."""
import bpy

from . import export
from .operators import (MANIFOLD_UV_OT_analyze, MANIFOLD_UV_OT_bake_atlas,
                        MANIFOLD_UV_OT_export_game, MANIFOLD_UV_OT_parameterize,
                        MANIFOLD_UV_OT_preview_charts)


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


CLASSES = (MANIFOLD_UV_PT_view3d, MANIFOLD_UV_PT_image_editor, MANIFOLD_UV_PT_view3d_map,
           MANIFOLD_UV_PT_image_editor_map)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)


def unregister():
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
