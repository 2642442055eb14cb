"""The add-on's scene settings: one PropertyGroup on bpy.types.Scene.manifold_uv.

It holds the options of the operators and the last analysis, one entry per component of each
analysed object, which the panels draw.
"""
import bpy
from bpy.props import (BoolProperty, CollectionProperty, EnumProperty, IntProperty,
                       PointerProperty, StringProperty)

CAP_HOLES_ITEMS = (
    ('AUTO', "Auto", "Genus 0 with one or two boundary loops stays a plane or a cylinder; "
     "everything else has its holes capped"),
    ('ALL', "All", "Cap every boundary loop"),
)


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


class MANIFOLD_UV_PG_settings(bpy.types.PropertyGroup):
    cap_holes: EnumProperty(name="Cap Holes", items=CAP_HOLES_ITEMS, default='AUTO',
                            description="Which boundary loops are capped before a manifold "
                            "is chosen")
    results: CollectionProperty(type=MANIFOLD_UV_PG_component, name="Results")

    def objects_in_results(self):
        """Names of the analysed objects, in the order they were stored."""
        names = []
        for entry in self.results:
            if entry.object_name not in names:
                names.append(entry.object_name)
        return names


CLASSES = (MANIFOLD_UV_PG_component, MANIFOLD_UV_PG_settings)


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
