"""The add-on's scene settings: one PropertyGroup on bpy.types.Scene.manifold_uv.

It holds the options of the operators, the last analysis and the last map, one entry per
component of each analysed or mapped object, which the panels draw.
"""
import bpy
import numpy as np
from bpy.props import (BoolProperty, CollectionProperty, EnumProperty, FloatProperty,
                       IntProperty, PointerProperty, StringProperty)

CAP_HOLES_ITEMS = (
    ('AUTO', "Auto", "Genus 0 with one or two boundary loops stays a plane or a cylinder; "
     "everything else has its holes capped"),
    ('ALL', "All", "Cap every boundary loop"),
)

PREVIEW_MODES = (
    ('CHECKER', "Checker", "A checker per chart, weighted by the chart's blend weight and "
     "summed: seamless across chart overlaps"),
    ('PARTITION', "Partition", "One colour per partition chart"),
)

SMOOTH_METHODS = (
    ('SPLINE', "Spline", "Approximating spline chart embeddings (the paper's default)"),
    ('RBF', "RBF", "Interpolating radial basis functions on a reduced set of centres "
     "(scales to large charts)"),
    ('RBF_EXACT', "RBF Exact", "The dense RBF solve of eq. 54 through every vertex (refuses "
     "large charts)"),
)

DISTORTION_FIELDS = ("area_rms", "area_max", "conformal_mean", "conformal_max", "stretch_l2",
                     "stretch_linf")


class MANIFOLD_UV_PG_component(bpy.types.PropertyGroup):
    """Topology of one component of one analysed object (the CLI's `components` entry)."""
    object_name: StringProperty(name="Object")
    component: IntProperty(name="Component", min=0)
    # Blender has no optional int: has_genus is False for a non-orientable component.
    has_genus: BoolProperty(name="Has Genus")
    genus: IntProperty(name="Genus")
    manifold: StringProperty(name="Manifold", description="plane, cylinder, sphere, torus, "
                             "n_torus, or empty for a non-orientable component")
    boundary_loops: IntProperty(name="Boundary Loops", min=0)
    holes_capped: IntProperty(name="Holes Capped", min=0)
    orientable: BoolProperty(name="Orientable")
    euler_characteristic: IntProperty(name="Euler Characteristic")
    vertices: IntProperty(name="Vertices", min=0)
    faces: IntProperty(name="Faces", min=0)
    triangles: IntProperty(name="Triangles", min=0)
    edges: IntProperty(name="Edges", min=0)


class MANIFOLD_UV_PG_map(bpy.types.PropertyGroup):
    """The map of one component of one parameterized object (the CLI `map` fields) and the
    object's atlas figures, repeated on each of its components."""
    object_name: StringProperty(name="Object")
    component: IntProperty(name="Component", min=0)
    manifold: StringProperty(name="Manifold")
    genus: IntProperty(name="Genus", min=0)
    charts: IntProperty(name="Charts", min=0)
    bijective: BoolProperty(name="Bijective")
    flipped_faces: IntProperty(name="Flipped Faces", min=0)
    area_rms: FloatProperty(name="Area RMS", description="Area-weighted RMS of log area ratio")
    area_max: FloatProperty(name="Area Max")
    conformal_mean: FloatProperty(name="Conformal Mean", description="Mean of sigma1/sigma2")
    conformal_max: FloatProperty(name="Conformal Max")
    stretch_l2: FloatProperty(name="Stretch L2")
    stretch_linf: FloatProperty(name="Stretch Linf")
    islands: IntProperty(name="Islands", min=0)
    utilisation: FloatProperty(name="Utilisation", subtype='FACTOR', min=0.0, max=1.0)
    uv_charts: IntProperty(name="Charts as UV Maps", min=0)


class MANIFOLD_UV_PG_smooth(bpy.types.PropertyGroup):
    """The smooth surface of one component of one object (the CLI `embed` fields), and what
    Compare with OpenSubdiv Limit measured on its tessellation."""
    object_name: StringProperty(name="Object")
    component: IntProperty(name="Component", min=0)
    manifold: StringProperty(name="Manifold")
    method: StringProperty(name="Method", description="spline, rbf or rbf-exact")
    vertex_error_max: FloatProperty(name="Vertex Error Max", description="Largest distance "
                                    "of a mesh vertex from the surface, relative to the diagonal")
    vertex_error_rms: FloatProperty(name="Vertex Error RMS")
    area: FloatProperty(name="Area")
    points: IntProperty(name="Points", min=0, description="Points of the tessellation")
    triangles: IntProperty(name="Triangles", min=0, description="Triangles of the tessellation")
    has_opensubdiv: BoolProperty(name="Has OpenSubdiv Fields")
    scheme: StringProperty(name="Scheme", description="loop or catmark")
    distance_rms: FloatProperty(name="Distance RMS", description="Distance of the surface's "
                                "samples to the limit surface, relative to the diagonal")
    distance_max: FloatProperty(name="Distance Max")
    gaussian_rms_difference: FloatProperty(name="Gaussian RMS Difference",
                                           description="RMS of the Gaussian curvature's "
                                           "difference, times the diagonal squared")
    compared: BoolProperty(name="Compared", description="Compare with OpenSubdiv Limit ran")
    point_distance_rms: FloatProperty(name="Point Distance RMS", description="RMS of "
                                      "muv_limit_distance over the component's points")
    point_distance_max: FloatProperty(name="Point Distance Max")


class MANIFOLD_UV_PG_surface(bpy.types.PropertyGroup):
    """What one §7 operator (surface_ops.py) reported for one object: its summary line."""
    object_name: StringProperty(name="Object")
    kind: StringProperty(name="Operator", description="distribute_points, equal_area_regions, "
                         "curvature_lines or curvature_segments")
    summary: StringProperty(name="Summary")


SMOOTH_FIELDS = ("vertex_error_max", "vertex_error_rms", "area")
OPENSUBDIV_FIELDS = ("distance_rms", "distance_max", "gaussian_rms_difference")


class MANIFOLD_UV_PG_settings(bpy.types.PropertyGroup):
    cap_holes: EnumProperty(name="Cap Holes", items=CAP_HOLES_ITEMS, default='AUTO',
                            description="Which boundary loops are capped before a manifold "
                            "is chosen")
    results: CollectionProperty(type=MANIFOLD_UV_PG_component, name="Results")
    texture_size: IntProperty(name="Texture Size", default=1024, min=1, soft_max=8192,
                              description="Pixels per side of the texture the atlas is packed for")
    padding: IntProperty(name="Padding", default=4, min=0, soft_max=64,
                         description="Pixels between atlas islands")
    preview_mode: EnumProperty(name="Preview", items=PREVIEW_MODES, default='CHECKER',
                               description="What Preview Charts shows")
    maps: CollectionProperty(type=MANIFOLD_UV_PG_map, name="Maps")
    smooth_method: EnumProperty(name="Method", items=SMOOTH_METHODS, default='SPLINE',
                                description="The chart embeddings of the smooth surface")
    smooth_density: IntProperty(name="Density", default=3, min=1, soft_max=8, max=32,
                                description="Segments per mesh edge of the smooth surface's "
                                "tessellation (each mesh triangle becomes density² triangles)")
    smooth: CollectionProperty(type=MANIFOLD_UV_PG_smooth, name="Smooth Surfaces")
    # The §7 operators (surface_ops.py); spacings are relative to the bounding diagonal.
    points_spacing: FloatProperty(name="Spacing", default=0.05, min=0.005, max=1.0,
                                  soft_min=0.01, soft_max=0.2, precision=3,
                                  description="Distance d between points, measured on the "
                                  "smooth surface, relative to the bounding-box diagonal")
    regions_spacing: FloatProperty(name="Diameter", default=0.1, min=0.01, max=1.0,
                                   soft_max=0.3, precision=3,
                                   description="Diameter of the regions, relative to the "
                                   "bounding-box diagonal")
    lines_spacing: FloatProperty(name="Spacing", default=0.05, min=0.005, max=1.0,
                                 soft_min=0.01, soft_max=0.2, precision=3,
                                 description="Distance between lines of one family, relative "
                                 "to the bounding-box diagonal")
    segment_classes: IntProperty(name="Classes", default=4, min=1, soft_max=8, max=32,
                                 description="Most curvature classes the segments are cut into")
    segment_min_area: FloatProperty(name="Min Area", default=0.01, min=0.0, max=0.99,
                                    subtype='FACTOR', precision=3,
                                    description="Segments under this fraction of the area are "
                                    "merged into a neighbour")
    surface: CollectionProperty(type=MANIFOLD_UV_PG_surface, name="Surface Algorithms")

    def objects_in_results(self):
        """Names of the analysed objects, in the order they were stored."""
        return _object_names(self.results)

    def objects_in_surface(self):
        """Names of the objects a §7 operator ran on, in the order they were stored."""
        return _object_names(self.surface)

    def objects_in_smooth(self):
        """Names of the objects with a smooth surface, in the order they were stored."""
        return _object_names(self.smooth)

    def objects_in_maps(self):
        """Names of the parameterized objects, in the order they were stored."""
        return _object_names(self.maps)


def _object_names(entries):
    names = []
    for entry in entries:
        if entry.object_name not in names:
            names.append(entry.object_name)
    return names


CLASSES = (MANIFOLD_UV_PG_component, MANIFOLD_UV_PG_map, MANIFOLD_UV_PG_smooth,
           MANIFOLD_UV_PG_surface, MANIFOLD_UV_PG_settings)


def _finite(value):
    return float(value) if value is not None else float("nan")


def store_smooth(settings, object_name, result, surface):
    """Replaces the smooth entries of `object_name` by one per component of `result` (a
    core.embed result) and `surface` (its smooth.SmoothMesh)."""
    for index in reversed(range(len(settings.smooth))):
        if settings.smooth[index].object_name == object_name:
            settings.smooth.remove(index)
    for index, component in enumerate(result.components):
        entry = settings.smooth.add()
        entry.object_name = object_name
        entry.component = index
        entry.manifold = component.manifold
        entry.method = component.method
        for field in SMOOTH_FIELDS:
            setattr(entry, field, _finite(getattr(component, field)))
        entry.points = int((surface.component == index).sum())
        entry.triangles = int((surface.component[surface.triangles[:, 0]] == index).sum())
        fields = component.opensubdiv
        entry.has_opensubdiv = fields is not None
        if fields is not None:
            entry.scheme = fields.scheme
            for field in OPENSUBDIV_FIELDS:
                setattr(entry, field, _finite(getattr(fields, field)))


def store_surface(settings, object_name, kind, summary):
    """Replaces the entry of operator `kind` on `object_name` by one holding `summary`."""
    for index in reversed(range(len(settings.surface))):
        entry = settings.surface[index]
        if entry.object_name == object_name and entry.kind == kind:
            settings.surface.remove(index)
    entry = settings.surface.add()
    entry.object_name, entry.kind, entry.summary = object_name, kind, summary
    return entry


def store_comparison(settings, object_name, component, distances):
    """Marks the smooth entries of `object_name` compared, with the RMS and max of the
    per-point distances (P,) of each component (component (P,) per point). Returns the
    entries, in component order."""
    entries = sorted((e for e in settings.smooth if e.object_name == object_name),
                     key=lambda e: e.component)
    for entry in entries:
        d = distances[component == entry.component]
        entry.compared = True
        entry.point_distance_rms = float(np.sqrt(np.mean(d ** 2))) if d.size else float("nan")
        entry.point_distance_max = float(d.max()) if d.size else float("nan")
    return entries


def store_map(settings, object_name, result, uv_charts):
    """Appends one entry per component of `result` (a core.parameterize result) to the maps."""
    for index, component in enumerate(result.components):
        entry = settings.maps.add()
        entry.object_name = object_name
        entry.component = index
        entry.manifold = component.manifold
        entry.genus = int(component.genus)
        entry.charts = int(component.charts)
        entry.bijective = bool(component.bijective)
        entry.flipped_faces = int(component.flipped_faces)
        for field in DISTORTION_FIELDS:
            value = getattr(component.distortion, field)
            setattr(entry, field, float(value) if value is not None else float("nan"))
        entry.islands = int(result.atlas.islands)
        entry.utilisation = float(result.atlas.utilisation)
        entry.uv_charts = int(uv_charts)


def store_analysis(settings, object_name, analysis):
    """Appends one entry per component of `analysis` (a core.analyze result) to the results."""
    for index, component in enumerate(analysis.components):
        entry = settings.results.add()
        entry.object_name = object_name
        entry.component = index
        entry.has_genus = component.genus is not None
        entry.genus = int(component.genus) if component.genus is not None else 0
        entry.manifold = component.manifold or ""
        entry.boundary_loops = int(component.boundary_loops)
        entry.holes_capped = int(component.holes_capped)
        entry.orientable = bool(component.orientable)
        entry.euler_characteristic = int(component.euler_characteristic)
        entry.vertices = int(component.vertices)
        entry.faces = int(component.faces)
        entry.triangles = int(component.triangles)
        entry.edges = int(component.edges)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.Scene.manifold_uv = PointerProperty(type=MANIFOLD_UV_PG_settings)


def unregister():
    del bpy.types.Scene.manifold_uv
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
