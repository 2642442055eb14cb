"""The batch inside Blender: blender_job's import of every format (OBJ, PLY, glTF, .blend, OFF
through the native reader), and the batch command over a folder with one bad file: exit 1,
the bad file in batch.json's failed, and the good file's .blend, read back, holding what
Parameterize writes on the same mesh in this session, its report holding the map fields."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest
import zipfile

import bpy
import numpy as np

import helpers
import test_parameterize
from manifold_uv import core, mesh_io
from manifold_uv.batch import blender_job, job

SEGMENTS = (24, 12)  # the test torus: 288 quads


def polygon_area(mesh):
    return sum(p.area for p in mesh.polygons)


def write_off(path, mesh):
    V, loop_vertices, face_sizes = mesh_io.mesh_arrays(mesh)
    faces = np.split(loop_vertices, np.cumsum(face_sizes)[:-1])
    with open(path, "w") as f:
        f.write(f"OFF\n{len(V)} {len(faces)} 0\n")
        f.writelines("%r %r %r\n" % tuple(float(x) for x in p) for p in V)
        f.writelines(f"{len(face)} " + " ".join(map(str, face)) + "\n" for face in faces)


def torus():
    bpy.ops.mesh.primitive_torus_add(major_segments=SEGMENTS[0], minor_segments=SEGMENTS[1])
    return bpy.context.active_object


class BatchInBlenderTest(unittest.TestCase):
    def setUp(self):
        test_parameterize.reset()
        self.folder = tempfile.mkdtemp(prefix="muv_batch_test_")

    def tearDown(self):
        shutil.rmtree(self.folder, ignore_errors=True)
        test_parameterize.reset()

    def write_every_format(self):
        obj = torus()
        helpers.select_only(obj)
        paths = {ext: os.path.join(self.folder, "torus" + ext)
                 for ext in (".obj", ".ply", ".glb", ".blend", ".off")}
        bpy.ops.wm.obj_export(filepath=paths[".obj"], export_selected_objects=True,
                              export_uv=False, export_normals=False, export_materials=False)
        bpy.ops.export_mesh.ply(filepath=paths[".ply"], use_selection=True, use_normals=False,
                                use_uv_coords=False, use_colors=False)
        bpy.ops.export_scene.gltf(filepath=paths[".glb"], export_format='GLB',
                                  use_selection=True)
        bpy.data.libraries.write(paths[".blend"], {obj})
        write_off(paths[".off"], obj.data)
        return paths, polygon_area(obj.data), len(obj.data.vertices)

    def test_imports_every_format(self):
        paths, area, vertices = self.write_every_format()
        package = blender_job.package()
        for ext, path in paths.items():
            with self.subTest(format=ext):
                test_parameterize.reset()
                objects = blender_job.import_file(package, path)
                self.assertEqual(len(objects), 1)
                mesh = objects[0].data
                print(f"batch import {ext}: {len(mesh.vertices)} vertices, "
                      f"{len(mesh.polygons)} polygons, area {polygon_area(mesh):.6f} "
                      f"(source {area:.6f})")
                self.assertEqual(len(mesh.vertices), vertices)
                # glTF holds triangles only: each quad comes back as two.
                quads = SEGMENTS[0] * SEGMENTS[1]
                self.assertEqual(len(mesh.polygons), 2 * quads if ext == ".glb" else quads)
                self.assertAlmostEqual(polygon_area(mesh), area, delta=1e-4 * area)
                # The same topology whatever the importer: the torus.
                V, loop_vertices, face_sizes = mesh_io.mesh_arrays(mesh)
                analysis = core.analyze(V, (loop_vertices, face_sizes))
                self.assertEqual([c.manifold for c in analysis.components], ["torus"])

    def test_blend_with_several_objects_gives_the_meshes_by_name(self):
        ring = torus().name
        bpy.ops.mesh.primitive_ico_sphere_add(location=(5, 0, 0))
        bpy.context.active_object.name = "Ball"
        bpy.ops.object.camera_add()
        path = os.path.join(self.folder, "scene.blend")
        bpy.data.libraries.write(path, set(bpy.data.objects))
        test_parameterize.reset()
        objects = blender_job.import_file(blender_job.package(), path)
        self.assertEqual([o.name for o in objects], ["Ball", ring])
        self.assertEqual([o.type for o in bpy.context.scene.objects], ['MESH', 'MESH'])

    def test_import_refuses_a_file_without_faces(self):
        path = os.path.join(self.folder, "points.obj")
        with open(path, "w") as f:
            f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\n")
        with self.assertRaises(blender_job.JobError) as caught:
            blender_job.import_file(blender_job.package(), path)
        self.assertIn("no mesh with faces", str(caught.exception))
        broken = os.path.join(self.folder, "broken.off")
        with open(broken, "w") as f:
            f.write("OFF\n3 1 0\n0 0 0\n1 0 0\n")
        with self.assertRaises(blender_job.JobError) as caught:
            blender_job.import_file(blender_job.package(), broken)
        self.assertIn("cannot read the file", str(caught.exception))

    def test_batch_over_a_folder_writes_what_parameterize_writes(self):
        obj = torus()
        inputs = os.path.join(self.folder, "in")
        os.mkdir(inputs)
        path = os.path.join(inputs, "ring.off")
        write_off(path, obj.data)
        bad = os.path.join(inputs, "fan.obj")  # three triangles on one edge: non-manifold
        with open(bad, "w") as f:
            f.write("v 0 0 0\nv 1 0 0\nv 0.5 1 0\nv 0.5 -1 0\nv 0.5 0 1\n"
                    "f 1 2 3\nf 2 1 4\nf 1 2 5\n")
        out = os.path.join(self.folder, "out")
        command = ["/usr/bin/python3", "-m", "manifold_uv.batch", "--out", out, "--blender",
                   bpy.app.binary_path, "--texture-size", "64", "--render-size", "48", inputs]
        addon = os.path.dirname(os.path.dirname(os.path.abspath(core.__file__)))
        batch = subprocess.run(command, capture_output=True, text=True, timeout=1200,
                               env=dict(os.environ, PYTHONPATH=addon))
        print(batch.stdout + batch.stderr)
        self.assertEqual(batch.returncode, 1, batch.stderr)
        with open(os.path.join(out, "batch.json")) as f:
            summary = json.load(f)
        self.assertEqual((summary["files"], summary["succeeded"]), (2, 1))
        self.assertEqual([f["file"] for f in summary["failed"]], [bad])
        self.assertIn("non-manifold", summary["failed"][0]["error"])
        self.assertEqual(sorted(os.listdir(out)),
                         sorted(["batch.json"] + ["ring" + e for e in job.OUTPUTS]))
        # The same mesh, parameterized here with the same settings.
        test_parameterize.reset()
        V, loop_vertices, face_sizes = core_mesh = mesh_io.mesh_arrays(
            blender_job.import_file(blender_job.package(), path)[0].data)
        local = helpers.add_object("local", mesh_io.new_mesh("local", *core_mesh))
        helpers.select_only(local)
        bpy.context.scene.manifold_uv.texture_size = 64
        self.assertEqual(bpy.ops.manifold_uv.parameterize(), {'FINISHED'})
        with bpy.data.libraries.load(os.path.join(out, "ring.blend")) as (source, target):
            target.meshes = ["ring"]
        saved = target.meshes[0]
        try:
            np.testing.assert_array_equal(mesh_io.mesh_arrays(saved)[1], loop_vertices)
            np.testing.assert_allclose(mesh_io.mesh_arrays(saved)[0], V, atol=0)
            names = sorted(a.name for a in saved.attributes if a.name.startswith("muv_"))
            self.assertEqual(names, sorted(a.name for a in local.data.attributes
                                           if a.name.startswith("muv_")))
            for layer in local.data.uv_layers:
                np.testing.assert_array_equal(
                    mesh_io.read_corner_floats(saved, layer.name, 2),
                    mesh_io.read_corner_floats(local.data, layer.name, 2))
            np.testing.assert_array_equal(mesh_io.read_face_values(saved, "muv_partition",
                                                                   np.int32),
                                          mesh_io.read_face_values(local.data, "muv_partition",
                                                                   np.int32))
        finally:
            bpy.data.meshes.remove(saved)
        with open(os.path.join(out, "ring.json")) as f:
            report = json.load(f)
        expected = core.parameterize(V, (loop_vertices, face_sizes), texture_size=64).to_dict()
        got = report["objects"][0]["map"]
        self.assertEqual(got["components"][0]["manifold"], "torus")
        for key in ("seconds",):
            expected.pop(key)
            got.pop(key)
        for a, b in zip(expected["components"], got["components"]):
            a.pop("seconds")
            b.pop("seconds")
        got.pop("uv_charts")
        self.assertEqual(got, expected)


class BatchPackagingTest(unittest.TestCase):
    def test_zip_holds_the_batch_package(self):
        archive = os.environ.get("MANIFOLD_UV_ZIP", "")
        self.assertTrue(os.path.isfile(archive), f"MANIFOLD_UV_ZIP={archive!r} is not a file: "
                        "build it with `cmake --build build --target addon_zip`")
        with zipfile.ZipFile(archive) as z:
            names = set(z.namelist())
        for name in ("__init__.py", "__main__.py", "job.py", "blender_job.py", "png.py",
                     "summary.py"):
            self.assertIn("manifold_uv/batch/" + name, names)
        self.assertIn("manifold_uv/bake.py", names)


if __name__ == "__main__":
    unittest.main()
