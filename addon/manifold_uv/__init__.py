"""Manifold UV: parameterizes meshes of any topology by manifolds (C. Grimm).

Only bl_info and register()/unregister() live here, and neither imports bpy at module
level, so the package (and its bpy-free core) also imports in plain Python.
"""

bl_info = {
    "name": "Manifold UV",
    "author": "manifold_uv developers",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > Manifold UV",
    "description": "Parameterize meshes of any topology with manifold atlases "
                   "(plane, cylinder, sphere, torus, n-holed torus)",
    "category": "UV",
}


def register():
    from . import operators, panels, properties, surface_ops

    properties.register()
    operators.register()
    surface_ops.register()
    panels.register()


def unregister():
    from . import operators, panels, properties, surface_ops

    panels.unregister()
    surface_ops.unregister()
    operators.unregister()
    properties.unregister()
