"""Sidebar panels (3D View and UV Editor). Draw only: they never call the native code."""
import bpy

from .operators import MANIFOLD_UV_OT_analyze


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


CLASSES = (MANIFOLD_UV_PT_view3d, MANIFOLD_UV_PT_image_editor)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)


def unregister():
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
