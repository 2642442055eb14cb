"""Operators of the add-on: poll, validate, call the core, store and report.

The core (and through it the native module) is imported when an operator runs, so that the
add-on registers, and says what is missing, even when the native module is not built.
"""
import os
import time

import bpy
import numpy as np

from . import bake, compare, export, layers, materials, mesh_io, smooth
from .properties import (PREVIEW_MODES, store_analysis, store_comparison, store_map,
                         store_smooth)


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


def core_or_report(operator):
    """The core module, or None after the operator reported why it cannot load."""
    try:
        return load_core()
    except (ImportError, RuntimeError) as error:
        operator.report({'ERROR'}, str(error))
        return None


class _OnSelectedMeshes:
    """The mesh operators run on the selected meshes."""

    @classmethod
    def poll(cls, context):
        return bool(selected_meshes(context))


class MANIFOLD_UV_OT_analyze(_OnSelectedMeshes, bpy.types.Operator):
    """Find the genus, boundary loops and fitting manifold of each selected mesh"""
    bl_idname = "manifold_uv.analyze"
    bl_label = "Analyze Topology"
    bl_options = {'REGISTER', 'UNDO'}

    def execute(self, context):
        core = core_or_report(self)
        if core is None:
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


def chart_name(c):
    return f"{mesh_io.PREFIX}chart_{c}"


def blend_name(c):
    return f"{mesh_io.PREFIX}blend_{c}"


ATLAS = mesh_io.PREFIX + "atlas"
PARTITION = mesh_io.PREFIX + "partition"
DISTORTION_AREA = mesh_io.PREFIX + "distortion_area"
DISTORTION_CONFORMAL = mesh_io.PREFIX + "distortion_conformal"


def chart_uv_maps(foreign_uv_maps, chart_count):
    """How many charts get a UV map: what is left of the 8-map budget after the UV maps
    already there and muv_atlas. Raises ValueError when muv_atlas itself finds no slot."""
    free = mesh_io.UV_MAP_LIMIT - foreign_uv_maps - 1
    if free < 0:
        raise ValueError(f"the mesh has {foreign_uv_maps} UV maps already, so there is no slot "
                         f"left for {ATLAS} (Blender keeps at most {mesh_io.UV_MAP_LIMIT})")
    return min(free, chart_count)


class MapPlan:
    """Everything Parameterize writes on one mesh, computed before the mesh is touched:
    `result` the map's report (a core.Result, as ``manifold-uv map --json``) with
    corner_atlas_uv (L,2), `arrays` the layers.CornerLayers, `uv_charts` how many charts get a
    UV map."""

    def __init__(self, obj, mesh, result, arrays, uv_charts):
        self.obj = obj
        self.mesh = mesh
        self.result = result
        self.arrays = arrays
        self.uv_charts = uv_charts

    def write(self):
        """Replaces the mesh's muv_ layers by the planned ones (numpy + foreach_set only)."""
        mesh, arrays = self.mesh, self.arrays
        mesh_io.remove_own_layers(mesh)
        atlas = mesh_io.write_uv_map(mesh, ATLAS, self.result.corner_atlas_uv)
        for c in range(arrays.chart_count):
            if c < self.uv_charts:
                mesh_io.write_uv_map(mesh, chart_name(c), arrays.chart_uv[c])
            else:
                mesh_io.write_attribute(mesh, chart_name(c), 'FLOAT2', 'CORNER',
                                        arrays.chart_uv[c])
            mesh_io.write_attribute(mesh, blend_name(c), 'FLOAT', 'CORNER', arrays.blend[c])
        mesh_io.write_attribute(mesh, PARTITION, 'INT', 'FACE', arrays.partition)
        mesh_io.write_attribute(mesh, DISTORTION_AREA, 'FLOAT', 'FACE', arrays.area)
        mesh_io.write_attribute(mesh, DISTORTION_CONFORMAL, 'FLOAT', 'FACE', arrays.conformal)
        mesh.uv_layers.active = atlas
        mesh.update()


def plan_map(core, obj, settings):
    """The MapPlan of `obj`; raises ValueError for a bad mesh or a map that is not bijective."""
    mesh = mesh_io.object_mesh(obj)
    V, loop_vertices, face_sizes = mesh_io.mesh_arrays(mesh)
    result = core.parameterize(V, (loop_vertices, face_sizes),
                               cap_holes=settings.cap_holes.lower(),
                               texture_size=int(settings.texture_size),
                               padding=int(settings.padding))
    for index, component in enumerate(result.components):
        if not component.bijective:
            failure = component.to_dict().get("failure") or "the map could not be verified"
            raise ValueError(f"component {index} (genus {component.genus} "
                             f"{component.manifold}) has no bijective map: {failure}")
    arrays = layers.corner_layers(result, V, face_sizes, core.atlas)
    uv_charts = chart_uv_maps(len(mesh_io.foreign_uv_maps(mesh)), arrays.chart_count)
    # The plan keeps the report and the atlas; the map's per-triangle arrays (most of its
    # memory, chart_st above all: 48 bytes per triangle and chart) go before the next object.
    report = core.Result(result.to_dict())
    report.corner_atlas_uv = result.corner_atlas_uv
    return MapPlan(obj, mesh, report, arrays, uv_charts)


class Progress:
    """The window manager's progress bar when there is one, log lines under -b."""

    def __init__(self, context, steps, operator="manifold_uv.parameterize"):
        self.wm = getattr(context, "window_manager", None)
        if self.wm is not None:
            self.wm.progress_begin(0, max(steps, 1))
        self.step = 0
        self.operator = operator

    def advance(self, text):
        self.step += 1
        if self.wm is not None:
            self.wm.progress_update(self.step)
        if bpy.app.background:
            print(self.operator + ": " + text)

    def end(self):
        if self.wm is not None:
            self.wm.progress_end()


def _figure(value):
    """A distortion figure for the log; the core gives None where no face had area."""
    return "n/a" if value is None else f"{value:.3g}"


def describe_map(name, result, plan):
    """'Torus: torus 9 charts, area rms 0.782; 9 islands, utilisation 78%, 6 of 9 charts as
    UV maps'."""
    parts = "; ".join(f"{c.manifold} {c.charts} charts, area rms "
                      f"{_figure(c.distortion.area_rms)}" for c in result.components)
    return (f"{name}: {parts}; {result.atlas.islands} islands, utilisation "
            f"{result.atlas.utilisation:.0%}, {plan.uv_charts} of {plan.arrays.chart_count} "
            "charts as UV maps")


def describe_fallbacks(plan):
    """'Cylinder: 1 polygon held by no single chart, 1 corner with vanishing blend weights
    (subdivide large polygons for seamless charts)'."""
    return (f"{plan.obj.name}: {_count(plan.arrays.unheld_faces, 'polygon')} held by no "
            f"single chart, {_count(plan.arrays.fallback_corners, 'corner')} with vanishing "
            "blend weights (subdivide large polygons for seamless charts)")


class MANIFOLD_UV_OT_parameterize(_OnSelectedMeshes, bpy.types.Operator):
    """Map each selected mesh bijectively onto its manifold and write the charts, blend
    weights, partition, distortion and packed atlas on the mesh"""
    bl_idname = "manifold_uv.parameterize"
    bl_label = "Parameterize"
    bl_options = {'REGISTER', 'UNDO'}

    def execute(self, context):
        core = core_or_report(self)
        if core is None:
            return {'CANCELLED'}
        settings = context.scene.manifold_uv
        objects = selected_meshes(context)
        progress = Progress(context, 2 * len(objects))
        plans = []
        # Every object is mapped before anything is written: one bad mesh cancels the run and
        # leaves every mesh as it was.
        try:
            for obj in objects:
                try:
                    plan = plan_map(core, obj, settings)
                except ValueError as error:
                    self.report({'ERROR'}, f"{obj.name}: {error}")
                    return {'CANCELLED'}
                plans.append(plan)
                progress.advance(f"{obj.name}: mapped in {plan.result.seconds:.3f} s")
            summaries = [describe_map(p.obj.name, p.result, p) for p in plans]
            editing = [p.obj for p in plans if p.obj.mode == 'EDIT']
            # Edit mode keeps its own copy of the mesh and would write it back over the layers.
            if editing:
                bpy.ops.object.mode_set(mode='OBJECT')
            for plan, summary in zip(plans, summaries):
                plan.write()
                progress.advance(summary)
            if editing:
                bpy.ops.object.mode_set(mode='EDIT')
        finally:
            progress.end()
        settings.maps.clear()
        for plan in plans:
            store_map(settings, plan.obj.name, plan.result, plan.uv_charts)
        self.report({'INFO'}, " | ".join(summaries))
        # In the UI too: such polygons show the charts' seams (see layers.corner_layers).
        warnings = [describe_fallbacks(plan) for plan in plans
                    if plan.arrays.fallback_corners or plan.arrays.unheld_faces]
        if warnings:
            self.report({'WARNING'}, " | ".join(warnings))
        return {'FINISHED'}


def parameterized(obj):
    return obj.type == 'MESH' and ATLAS in obj.data.uv_layers


class MANIFOLD_UV_OT_preview_charts(bpy.types.Operator):
    """Show the charts on each selected parameterized mesh with the material MUV_Preview:
    blended checkers (seamless) or the partition"""
    bl_idname = "manifold_uv.preview_charts"
    bl_label = "Preview Charts"
    bl_options = {'REGISTER', 'UNDO'}

    mode: bpy.props.EnumProperty(name="Mode", items=PREVIEW_MODES, default='CHECKER')

    @classmethod
    def poll(cls, context):
        return any(parameterized(o) for o in selected_meshes(context))

    def execute(self, context):
        objects = [o for o in selected_meshes(context) if parameterized(o)]
        if not objects:
            self.report({'ERROR'}, "no selected mesh has been parameterized (run Parameterize)")
            return {'CANCELLED'}
        names = []
        for obj in objects:
            material = materials.build_preview(obj, self.mode)
            names.append(f"{obj.name}: {material.name}")
        self.report({'INFO'}, f"{self.mode.lower()} preview: " + ", ".join(names))
        return {'FINISHED'}


class MANIFOLD_UV_OT_bake_atlas(bpy.types.Operator):
    """Bake the blended chart preview of each selected parameterized mesh into one image on
    muv_atlas (Cycles on the CPU), with a margin so that no seam bleeds"""
    bl_idname = "manifold_uv.bake_atlas"
    bl_label = "Bake Atlas Texture"
    bl_options = {'REGISTER', 'UNDO'}

    @classmethod
    def poll(cls, context):
        return any(parameterized(o) for o in selected_meshes(context))

    def execute(self, context):
        objects = selected_meshes(context)
        missing = [o.name for o in objects if not parameterized(o)]
        if not objects or missing:
            self.report({'ERROR'}, "not parameterized (no UV map " + ATLAS + ", run "
                        "Parameterize): " + (", ".join(missing) or "no mesh selected"))
            return {'CANCELLED'}
        settings = context.scene.manifold_uv
        size = int(settings.texture_size)
        margin = bake.margin_pixels(settings.padding)
        log = (lambda text: print("manifold_uv.bake_atlas: " + text)) if bpy.app.background \
            else None
        editing = [o for o in objects if o.mode == 'EDIT']
        # Edit mode keeps its own copy of the mesh; the bake copies the object-mode mesh.
        if editing:
            bpy.ops.object.mode_set(mode='OBJECT')
        try:
            images = bake.bake_objects(context, objects, size, margin, log)
        except RuntimeError as error:
            self.report({'ERROR'}, f"bake failed: {error}")
            return {'CANCELLED'}
        finally:
            if editing:
                bpy.ops.object.mode_set(mode='EDIT')
        self.report({'INFO'}, f"baked {size}x{size}, margin {margin} px: " +
                    ", ".join(f"{name}: {image.name}" for name, image in images.items()))
        return {'FINISHED'}


class MANIFOLD_UV_OT_export_game(_OnSelectedMeshes, bpy.types.Operator):
    """Export the selected parameterized meshes (glTF binary or FBX) with the packed atlas
    muv_atlas as their first UV set"""
    bl_idname = "manifold_uv.export_game"
    bl_label = "Export for Games"
    bl_options = {'REGISTER'}

    filepath: bpy.props.StringProperty(name="File Path", subtype='FILE_PATH')
    format: bpy.props.EnumProperty(name="Format", items=export.FORMATS, default='GLB')

    def invoke(self, context, event):
        if not self.filepath:
            stem = bpy.path.display_name_from_filepath(bpy.data.filepath) or "untitled"
            self.filepath = stem + export.EXTENSIONS[self.format]
        context.window_manager.fileselect_add(self)
        return {'RUNNING_MODAL'}

    def execute(self, context):
        objects = selected_meshes(context)
        missing = [o.name for o in objects if not parameterized(o)]
        if missing:
            self.report({'ERROR'}, "not parameterized (no UV map " + ATLAS + ", run "
                        "Parameterize): " + ", ".join(missing))
            return {'CANCELLED'}
        if not self.filepath:
            self.report({'ERROR'}, "no file path given")
            return {'CANCELLED'}
        filepath = bpy.path.abspath(self.filepath)
        if not os.path.isdir(os.path.dirname(os.path.abspath(filepath))):
            self.report({'ERROR'}, f"the folder of {filepath} does not exist")
            return {'CANCELLED'}
        editing = [o for o in objects if o.mode == 'EDIT']
        # Edit mode keeps its own copy of the mesh; the export copies the object-mode mesh.
        if editing:
            bpy.ops.object.mode_set(mode='OBJECT')
        try:
            export.export_objects(context, objects, filepath, self.format)
        except (RuntimeError, OSError) as error:
            self.report({'ERROR'}, f"export to {filepath} failed: {error}")
            return {'CANCELLED'}
        finally:
            if editing:
                bpy.ops.object.mode_set(mode='EDIT')
        self.report({'INFO'}, f"{self.format}: {len(objects)} objects to {filepath} ("
                    f"{os.path.getsize(filepath)} bytes): " + ", ".join(o.name for o in objects))
        return {'FINISHED'}


def describe_smooth(plan, seconds):
    """'Torus: spline, 1 component, 10368 points, 20736 triangles, vertex error max 0.0123,
    2.1 s'."""
    components = plan.result.components
    worst = max((c.vertex_error_max or 0.0) for c in components)
    return (f"{plan.source.name}: {components[0].method}, {_count(len(components), 'component')}, "
            f"{len(plan.surface.positions)} points, {len(plan.surface.triangles)} triangles, "
            f"vertex error max {worst:.3g}, {seconds:.2f} s")


class MANIFOLD_UV_OT_smooth_surface(_OnSelectedMeshes, bpy.types.Operator):
    """Fit the smooth surface of each selected mesh (its manifold embedded by splines or RBFs)
    and create <name>_smooth: the surface tessellated, with Gaussian and mean curvature per
    point, coloured as the paper's Fig. 7 (blue flat, red positive, green negative)"""
    bl_idname = "manifold_uv.smooth_surface"
    bl_label = "Generate Smooth Surface"
    bl_options = {'REGISTER', 'UNDO'}

    def execute(self, context):
        core = core_or_report(self)
        if core is None:
            return {'CANCELLED'}
        settings = context.scene.manifold_uv
        method = smooth.method_word(settings.smooth_method)
        density = int(settings.smooth_density)
        objects = selected_meshes(context)
        progress = Progress(context, 2 * len(objects), "manifold_uv.smooth_surface")
        plans, summaries = [], []
        # Every surface is fitted before anything is created: one failure leaves the scene
        # as it was.
        try:
            for obj in objects:
                start = time.perf_counter()
                try:
                    plan = smooth.plan_smooth(core, obj, method, density,
                                              settings.cap_holes.lower())
                    smooth.check_name_free(plan)
                except ValueError as error:
                    self.report({'ERROR'}, f"{obj.name}: {error}")
                    return {'CANCELLED'}
                plans.append(plan)
                summaries.append(describe_smooth(plan, time.perf_counter() - start))
                progress.advance(summaries[-1])
            for plan in plans:
                smooth.write_object(plan)
                store_smooth(settings, plan.source.name, plan.result, plan.surface)
                progress.advance(f"{plan.name} written")
        finally:
            progress.end()
        self.report({'INFO'}, " | ".join(summaries))
        return {'FINISHED'}


def smooth_pairs(context):
    """(source, smooth object) of every selected mesh that is a smooth object or has one, by
    source name; raises ValueError naming a selected mesh that is neither."""
    pairs = {}
    for obj in selected_meshes(context):
        if obj.get(smooth.TAG) is not None:
            source = smooth.source_of(obj)
            if source is None:
                raise ValueError(f"{obj.name}: its source object {obj.get(smooth.TAG)} is gone")
            pairs[source.name] = (source, obj)
        elif obj.name not in pairs:
            made = smooth.smooth_object_of(obj.name)
            if made is None:
                raise ValueError(f"{obj.name}: no smooth surface (run Generate Smooth Surface)")
            pairs[obj.name] = (obj, made)
    return [pairs[name] for name in sorted(pairs)]


def describe_comparison(name, entries):
    """'Torus: loop, distance rms 0.000312, max 0.00121, gaussian rms difference 0.52; per
    point max 0.00125'."""
    parts = []
    for e in entries:
        head = f"{e.scheme}, distance rms {e.distance_rms:.3g}, max {e.distance_max:.3g}, " \
               f"gaussian rms difference {e.gaussian_rms_difference:.3g}" \
            if e.has_opensubdiv else "no OpenSubdiv fields"
        parts.append(f"{head}; per point max {e.point_distance_max:.3g}")
    return f"{name}: " + "; ".join(parts)


class MANIFOLD_UV_OT_compare_opensubdiv(bpy.types.Operator):
    """Compare each selected smooth surface with the OpenSubdiv limit surface of its source
    mesh: the embedding's distance and curvature figures in the panel, and each point's
    distance to the limit (relative to the diagonal) as the attribute muv_limit_distance"""
    bl_idname = "manifold_uv.compare_opensubdiv"
    bl_label = "Compare with OpenSubdiv Limit"
    bl_options = {'REGISTER', 'UNDO'}

    @classmethod
    def poll(cls, context):
        return any(o.get(smooth.TAG) is not None or smooth.smooth_object_of(o.name) is not None
                   for o in selected_meshes(context))

    def execute(self, context):
        if core_or_report(self) is None:
            return {'CANCELLED'}
        from . import native
        module = native.load()
        settings = context.scene.manifold_uv
        try:
            pairs = smooth_pairs(context)
        except ValueError as error:
            self.report({'ERROR'}, str(error))
            return {'CANCELLED'}
        if not pairs:
            self.report({'ERROR'}, "no mesh selected")
            return {'CANCELLED'}
        progress = Progress(context, len(pairs), "manifold_uv.compare_opensubdiv")
        measured = []
        try:
            for source, made in pairs:
                if not any(e.object_name == source.name for e in settings.smooth):
                    self.report({'ERROR'}, f"{source.name}: no stored smooth surface figures "
                                "(run Generate Smooth Surface again)")
                    return {'CANCELLED'}
                try:
                    V, loop_vertices, face_sizes = mesh_io.mesh_arrays(mesh_io.object_mesh(source))
                    _, distances = compare.limit_distances(
                        module, V, loop_vertices, face_sizes, compare.smooth_points(made.data),
                        smooth.bounding_diagonal(V, loop_vertices))
                except ValueError as error:
                    self.report({'ERROR'}, f"{source.name}: {error}")
                    return {'CANCELLED'}
                measured.append((source, made, distances))
                progress.advance(f"{made.name}: {len(distances)} points, distance max "
                                 f"{distances.max():.3g}")
        finally:
            progress.end()
        lines = []
        for source, made, distances in measured:
            compare.write_distances(made.data, distances)
            component = compare.point_values(made.data, smooth.COMPONENT, np.int32)
            entries = store_comparison(settings, source.name, component, distances)
            lines.append(describe_comparison(source.name, entries))
        self.report({'INFO'}, " | ".join(lines))
        return {'FINISHED'}


CLASSES = (MANIFOLD_UV_OT_analyze, MANIFOLD_UV_OT_parameterize, MANIFOLD_UV_OT_preview_charts,
           MANIFOLD_UV_OT_smooth_surface, MANIFOLD_UV_OT_compare_opensubdiv,
           MANIFOLD_UV_OT_bake_atlas, MANIFOLD_UV_OT_export_game)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)


def unregister():
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
