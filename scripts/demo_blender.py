"""Inside blender -b: enable the add-on, build example meshes, run Analyze Topology on them
and print each object's report, then Parameterize each object (charts, blend weights,
partition, distortion and the packed atlas written on the mesh), print the map's verification
and distortion, and put the blended checker preview on them. Extra
arguments after "--" are mesh files (OBJ, OFF, PLY)."""
import os
import sys

import bpy

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(REPO, "addon"))
sys.path.insert(0, os.path.join(REPO, "tests"))

import manifold_uv  # noqa: E402
from manifold_uv import _native, mesh_io  # noqa: E402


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

    # Parameterize each object on its own: the operator leaves a whole selection untouched
    # when one object cannot be mapped (genus >= 2 maps land with issue 5).
    print(f"\n{'object':28} {'comp':>4} {'manifold':9} {'charts':>6} {'bijective':>9} {'flipped':>7} "
          f"{'area_rms':>8} {'conformal':>9} {'islands':>7} {'layers':>6}")
    for obj in sorted(bpy.data.objects, key=lambda o: o.name):
        bpy.ops.object.select_all(action="DESELECT")
        obj.select_set(True)
        bpy.context.view_layer.objects.active = obj
        try:
            result = bpy.ops.manifold_uv.parameterize()
        except RuntimeError:  # the operator's error report, printed above
            result = {"CANCELLED"}
        layers = sum(1 for a in obj.data.attributes if a.name.startswith("muv_"))
        layers += sum(1 for u in obj.data.uv_layers if u.name.startswith("muv_"))
        if "FINISHED" not in result:
            print(f"{obj.name:28} {'-':>4} not mapped: see the error above")
            continue
        for m in (m for m in props.maps if m.object_name == obj.name):
            print(f"{obj.name:28} {m.component:>4} {m.manifold:9} {m.charts:>6} {str(m.bijective):>9} "
                  f"{m.flipped_faces:>7} {m.area_rms:>8.3f} {m.conformal_mean:>9.3f} {m.islands:>7} "
                  f"{layers:>6}")
    bpy.ops.object.select_all(action="SELECT")
    bpy.ops.manifold_uv.preview_charts(mode="CHECKER")
    print("Preview Charts: material MUV_Preview on the mapped objects")


main()
