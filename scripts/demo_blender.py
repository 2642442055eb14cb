"""Inside blender -b: enable the add-on, build example meshes, run Analyze Topology on them
and print each object's report, then map each object onto its manifold (the native map, until
the Parameterize operator lands) and print the map's verification and distortion. Extra
arguments after "--" are mesh files (OBJ, OFF, PLY)."""
import os
import sys

import bpy

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(REPO, "addon"))
sys.path.insert(0, os.path.join(REPO, "tests"))

import manifold_uv  # noqa: E402
from manifold_uv import _native, core, mesh_io  # noqa: E402


def examples():
    bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=3)
    bpy.context.object.name = "IcoSphere"
    bpy.ops.mesh.primitive_torus_add()
    bpy.context.object.name = "Torus"
    bpy.ops.mesh.primitive_grid_add(x_subdivisions=8, y_subdivisions=8)
    bpy.context.object.name = "Grid"
    bpy.ops.mesh.primitive_cylinder_add(end_fill_type="NOTHING")
    bpy.context.object.name = "Tube"
    files = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if not files:
        import cgal_data
        files = [cgal_data.mesh_path(n) for n in ("elephant.off", "double-torus-example.off",
                                                  "mushroom.off", "blade.off", "holes.off")]
    for path in files:
        V, loops, sizes = _native.read_mesh(path)
        mesh = mesh_io.new_mesh(os.path.basename(path), V, loops, sizes)
        obj = bpy.data.objects.new(mesh.name, mesh)
        bpy.context.scene.collection.objects.link(obj)


def main():
    manifold_uv.register()
    bpy.ops.object.select_all(action="DESELECT")
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    examples()
    for obj in bpy.data.objects:
        obj.select_set(True)
    bpy.context.view_layer.objects.active = bpy.data.objects[0]
    result = bpy.ops.manifold_uv.analyze()
    print(f"\nAnalyze Topology: {result}")
    props = bpy.context.scene.manifold_uv
    print(f"{'object':28} {'comp':>4} {'genus':>5} {'manifold':9} {'loops':>5} {'capped':>6}")
    for entry in props.results:
        print(f"{entry.object_name:28} {entry.component:>4} {entry.genus:>5} {entry.manifold:9} "
              f"{entry.boundary_loops:>5} {entry.holes_capped:>6}")
    if "FINISHED" not in result:
        sys.exit(1)

    print(f"\n{'object':28} {'comp':>4} {'manifold':9} {'charts':>6} {'bijective':>9} {'flipped':>7} "
          f"{'area_rms':>8} {'conformal':>9} {'islands':>7} {'seconds':>7}")
    failed = False
    for obj in sorted(bpy.data.objects, key=lambda o: o.name):
        V, loops, sizes = mesh_io.mesh_arrays(obj.data)
        r = core.parameterize(V, (loops, sizes))
        for i, c in enumerate(r.components):
            d = c.distortion
            print(f"{obj.name:28} {i:>4} {c.manifold:9} {c.charts:>6} {str(c.bijective):>9} "
                  f"{c.flipped_faces:>7} {d.area_rms:>8.3f} {d.conformal_mean:>9.3f} "
                  f"{r.atlas.islands:>7} {c.seconds:>7.3f}")
            failed = failed or not c.bijective
    if failed:
        print("some map could not be verified bijective (genus >= 2 maps land with issue 5)")


main()
