"""Export for games: the .glb read back by hand (container, JSON, TEXCOORD_0 against muv_atlas),
the scene left as it was, FBX, refusal of unparameterized meshes, determinism."""
import json
import os
import shutil
import struct
import tempfile
import time
import unittest

import bpy
import numpy as np

import helpers
import test_parameterize
from manifold_uv import mesh_io

GLB_MAGIC, JSON_CHUNK, BIN_CHUNK = 0x46546C67, 0x4E4F534A, 0x004E4942
COMPONENTS = {5126: np.float32, 5125: np.uint32, 5123: np.uint16, 5121: np.uint8}
WIDTHS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}


def read_glb(path):
    """(document, binary chunk) of a glTF binary file, checking the container."""
    with open(path, "rb") as f:
        data = f.read()
    magic, version, length = struct.unpack_from("<III", data, 0)
    assert magic == GLB_MAGIC and version == 2 and length == len(data), (magic, version, length)
    offset, document, binary = 12, None, None
    while offset < length:
        chunk_length, chunk_type = struct.unpack_from("<II", data, offset)
        chunk = data[offset + 8:offset + 8 + chunk_length]
        if chunk_type == JSON_CHUNK:
            document = json.loads(chunk.decode("utf-8"))
        elif chunk_type == BIN_CHUNK:
            binary = chunk
        offset += 8 + chunk_length
    assert document is not None and binary is not None
    return document, binary


def accessor(document, binary, index):
    """The accessor's elements as a (count, width) array."""
    acc = document["accessors"][index]
    view = document["bufferViews"][acc["bufferView"]]
    dtype = np.dtype(COMPONENTS[acc["componentType"]])
    width = WIDTHS[acc["type"]]
    stride = view.get("byteStride", dtype.itemsize * width)
    start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    rows = [np.frombuffer(binary, dtype, width, start + i * stride) for i in range(acc["count"])]
    return np.array(rows).reshape(acc["count"], width)


def mesh_primitives(document, node_name):
    node = next(n for n in document["nodes"] if n.get("name") == node_name)
    return document["meshes"][node["mesh"]]["primitives"]


def max_nearest(a, b):
    """Largest distance from a row of `a` to its nearest row of `b`."""
    worst = 0.0
    for start in range(0, len(a), 512):
        d = np.linalg.norm(a[start:start + 512, None, :] - b[None, :, :], axis=2)
        worst = max(worst, float(d.min(axis=1).max()))
    return worst


def scene_state():
    return (sorted(o.name for o in bpy.data.objects), sorted(m.name for m in bpy.data.meshes),
            sorted(m.name for m in bpy.data.materials),
            sorted(o.name for o in bpy.context.view_layer.objects if o.select_get()),
            getattr(bpy.context.view_layer.objects.active, "name", None))


def export(path, format='GLB'):
    return bpy.ops.manifold_uv.export_game('EXEC_DEFAULT', filepath=path, format=format)


class ExportTest(unittest.TestCase):
    def setUp(self):
        test_parameterize.reset()
        self.folder = tempfile.mkdtemp(prefix="muv_export_test_")

    def tearDown(self):
        shutil.rmtree(self.folder, ignore_errors=True)

    def add_parameterized(self):
        bpy.ops.mesh.primitive_torus_add()
        bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=3, location=(0, 5, 0))
        head = test_parameterize.load_cgal("head.off")
        objects = [bpy.data.objects["Torus"], bpy.data.objects["Icosphere"], head]
        helpers.select_only(*objects)
        self.assertEqual(bpy.ops.manifold_uv.parameterize(), {'FINISHED'})
        return objects

    def check_texcoords(self, document, binary, obj):
        uv = mesh_io.read_corner_floats(obj.data, "muv_atlas", 2).astype(np.float64)
        expected = np.unique(np.column_stack([uv[:, 0], 1.0 - uv[:, 1]]), axis=0)
        found = []
        for primitive in mesh_primitives(document, obj.name):
            attributes = primitive["attributes"]
            self.assertIn("TEXCOORD_0", attributes)
            self.assertNotIn("TEXCOORD_1", attributes)
            found.append(accessor(document, binary, attributes["TEXCOORD_0"]))
        found = np.unique(np.concatenate(found).astype(np.float64), axis=0)
        there, back = max_nearest(found, expected), max_nearest(expected, found)
        print(f"export: {obj.name}: {len(found)} texcoords in the glb, {len(expected)} distinct "
              f"atlas uvs, max distance {there:.2e} / {back:.2e}")
        self.assertLess(there, 1e-6)
        self.assertLess(back, 1e-6)

    def test_glb_has_the_atlas_as_texcoord_0(self):
        objects = self.add_parameterized()
        for obj in objects:
            self.assertGreater(len(obj.data.uv_layers), 1)  # muv_chart_* besides the atlas
        before = scene_state()
        path = os.path.join(self.folder, "scene.glb")
        start = time.perf_counter()
        self.assertEqual(export(path), {'FINISHED'})
        print(f"export: glb of {len(objects)} objects, {os.path.getsize(path)} bytes in "
              f"{time.perf_counter() - start:.3f} s")
        self.assertEqual(scene_state(), before)
        self.assertEqual(os.listdir(self.folder), ["scene.glb"])
        document, binary = read_glb(path)
        self.assertEqual(sorted(n["name"] for n in document["nodes"]),
                         sorted(o.name for o in objects))
        for obj in objects:
            with self.subTest(obj=obj.name):
                self.check_texcoords(document, binary, obj)

    def test_glb_uses_the_atlas_image_as_base_colour(self):
        bpy.ops.mesh.primitive_torus_add()
        self.assertEqual(bpy.ops.manifold_uv.parameterize(), {'FINISHED'})
        image = bpy.data.images.new("MUV_Atlas_Torus", 8, 8)
        image.pixels = [0.5] * (8 * 8 * 4)
        before = scene_state()
        path = os.path.join(self.folder, "torus.glb")
        self.assertEqual(export(path), {'FINISHED'})
        self.assertEqual(scene_state(), before)
        document, binary = read_glb(path)
        primitive = mesh_primitives(document, "Torus")[0]
        material = document["materials"][primitive["material"]]
        texture = material["pbrMetallicRoughness"]["baseColorTexture"]
        self.assertEqual(texture.get("texCoord", 0), 0)
        self.assertEqual(len(document["images"]), 1)
        self.check_texcoords(document, binary, bpy.data.objects["Torus"])

    def test_export_twice_is_byte_identical(self):
        self.add_parameterized()
        first, second = (os.path.join(self.folder, n) for n in ("a.glb", "b.glb"))
        self.assertEqual(export(first), {'FINISHED'})
        self.assertEqual(export(second), {'FINISHED'})
        with open(first, "rb") as a, open(second, "rb") as b:
            self.assertEqual(a.read(), b.read())

    def test_fbx_writes_a_file(self):
        objects = self.add_parameterized()
        before = scene_state()
        path = os.path.join(self.folder, "scene.fbx")
        self.assertEqual(export(path, 'FBX'), {'FINISHED'})
        self.assertEqual(scene_state(), before)
        self.assertGreater(os.path.getsize(path), 0)
        print(f"export: fbx of {len(objects)} objects, {os.path.getsize(path)} bytes")
        self.assertEqual(os.listdir(self.folder), ["scene.fbx"])

    def test_unparameterized_mesh_is_refused(self):
        objects = self.add_parameterized()
        bpy.ops.mesh.primitive_cube_add(location=(0, -5, 0))
        helpers.select_only(*objects, bpy.data.objects["Cube"])
        before = scene_state()
        path = os.path.join(self.folder, "refused.glb")
        reports = helpers.Reports()
        from manifold_uv import operators
        operator = type("Op", (), {"filepath": path, "format": 'GLB',
                                   "report": reports.report})()
        status = operators.MANIFOLD_UV_OT_export_game.execute(operator, bpy.context)
        self.assertEqual(status, {'CANCELLED'})
        self.assertIn("Cube", reports.reports[0][1])
        self.assertNotIn("Torus", reports.reports[0][1])
        with self.assertRaises(RuntimeError):
            export(path)
        self.assertEqual(scene_state(), before)
        self.assertEqual(os.listdir(self.folder), [])

    def test_missing_folder_is_refused(self):
        self.add_parameterized()
        before = scene_state()
        with self.assertRaises(RuntimeError):
            export(os.path.join(self.folder, "no", "such", "scene.glb"))
        self.assertEqual(scene_state(), before)
        self.assertEqual(os.listdir(self.folder), [])

    def test_export_from_edit_mode_returns_to_edit_mode(self):
        bpy.ops.mesh.primitive_torus_add()
        self.assertEqual(bpy.ops.manifold_uv.parameterize(), {'FINISHED'})
        bpy.ops.object.mode_set(mode='EDIT')
        path = os.path.join(self.folder, "edit.glb")
        try:
            self.assertEqual(export(path), {'FINISHED'})
            self.assertEqual(bpy.data.objects["Torus"].mode, 'EDIT')
        finally:
            bpy.ops.object.mode_set(mode='OBJECT')
        document, binary = read_glb(path)
        self.check_texcoords(document, binary, bpy.data.objects["Torus"])

    def test_panel_has_an_export_button_per_format(self):
        import test_map_panel
        layout = test_map_panel.draw_maps()
        buttons = [layout.log[i + 1][1] for i, entry in enumerate(layout.log)
                   if entry == ("operator", "manifold_uv.export_game")]
        self.assertEqual([b.format for b in buttons], ["GLB", "FBX"])

    def test_failing_exporter_leaves_nothing(self):
        from manifold_uv import export as export_module
        self.add_parameterized()
        before = scene_state()
        path = os.path.join(self.folder, "half.glb")
        seen = []

        def half_written(format, scratch_path):
            seen.append(scene_state())
            with open(scratch_path, "wb") as f:
                f.write(b"glTF")
            raise RuntimeError("disk full")

        original = export_module._write
        export_module._write = half_written
        try:
            with self.assertRaises(RuntimeError):
                export(path)
        finally:
            export_module._write = original
        # While exporting only the copies were selected, under the objects' own names.
        self.assertEqual(seen[0][3], before[3])
        self.assertEqual(len(seen[0][0]), len(before[0]) + 3)
        self.assertEqual(scene_state(), before)
        self.assertEqual(os.listdir(self.folder), [])


if __name__ == "__main__":
    unittest.main()
