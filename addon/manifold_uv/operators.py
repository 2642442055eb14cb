"""Operators of the add-on: poll, validate, call the core, store and report.

The core (and through it the native module) is imported when an operator runs, so that the
add-on registers, and says what is missing, even when the native module is not built.
"""
import bpy

from . import mesh_io
from .properties import store_analysis


def selected_meshes(context):
    """Selected mesh objects and those in edit mode, by name (a stable order)."""
    objects = {o.name: o for o in context.selected_objects if o.type == 'MESH'}
    for o in getattr(context, "objects_in_mode", None) or ():
        if o.type == 'MESH':
            objects[o.name] = o
    return [objects[name] for name in sorted(objects)]


def load_core():
    """manifold_uv.core, or raises ImportError naming the missing native module."""
    from . import native
    native.load()
    from . import core
    return core


def describe_component(component):
    """'genus 0 sphere', 'genus 0 plane, 1 loop', 'genus 3 n_torus, 106 holes capped'."""
    if not component.orientable or component.genus is None:
        return "non-orientable"
    words = f"genus {component.genus} {component.manifold}"
    if component.holes_capped:
        words += ", " + _count(component.holes_capped, "hole") + " capped"
    elif component.boundary_loops:
        words += ", " + _count(component.boundary_loops, "loop")
    return words


def _count(n, noun):
    return f"{n} {noun}" + ("s" if n != 1 else "")


def describe_analysis(name, analysis):
    """'Cube: 1 component: genus 0 sphere'."""
    parts = "; ".join(describe_component(c) for c in analysis.components)
    return f"{name}: {_count(len(analysis.components), 'component')}: {parts}"


class MANIFOLD_UV_OT_analyze(bpy.types.Operator):
    """Find the genus, boundary loops and fitting manifold of each selected mesh"""
    bl_idname = "manifold_uv.analyze"
    bl_label = "Analyze Topology"
    bl_options = {'REGISTER', 'UNDO'}

    @classmethod
    def poll(cls, context):
        return bool(selected_meshes(context))

    def execute(self, context):
        try:
            core = load_core()
        except (ImportError, RuntimeError) as error:
            self.report({'ERROR'}, str(error))
            return {'CANCELLED'}
        settings = context.scene.manifold_uv
        cap_holes = settings.cap_holes.lower()
        analyses = []
        # Every object is analysed before anything is stored: a bad mesh leaves the last
        # results as they were.
        for obj in selected_meshes(context):
            try:
                V, loop_vertices, face_sizes = mesh_io.mesh_arrays(mesh_io.object_mesh(obj))
                analysis = core.analyze(V, (loop_vertices, face_sizes), cap_holes=cap_holes)
            except ValueError as error:
                self.report({'ERROR'}, f"{obj.name}: {error}")
                return {'CANCELLED'}
            analyses.append((obj.name, analysis))
        settings.results.clear()
        lines = []
        for name, analysis in analyses:
            store_analysis(settings, name, analysis)
            lines.append(describe_analysis(name, analysis))
            # Without a UI the figures behind the summary go to the log.
            if bpy.app.background:
                for index, c in enumerate(analysis.components):
                    print(f"manifold_uv.analyze: {name} component {index}: {c.vertices} vertices, "
                          f"{c.faces} faces, {c.edges} edges, euler {c.euler_characteristic}, "
                          f"{c.boundary_loops} loops, genus {c.genus}, {c.manifold}, "
                          f"{c.holes_capped} capped")
        self.report({'INFO'}, " | ".join(lines))
        return {'FINISHED'}


CLASSES = (MANIFOLD_UV_OT_analyze,)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)


def unregister():
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
