"""Export for games as FBX: the baked atlas embedded (the Video's Content is the packed PNG),
read back by Blender's FBX importer into a scene of its own (first UV map = muv_atlas, the
material's base colour an image equal to the bake), the scene and the images left as they were,
and two exports equal but for the creation time FBX stamps."""
import hashlib
import os
import shutil
import tempfile
import unittest

import bpy
import numpy as np

import helpers
import test_bake
import test_export
import test_parameterize
from io_scene_fbx import parse_fbx
from manifold_uv import export, mesh_io

SIZE = 64
# Where the FBX writer stamps the time of the export (FBXHeaderExtension/CreationTimeStamp and
# the top-level CreationTime).
STAMPS = {(b"FBXHeaderExtension", b"CreationTimeStamp"), (b"CreationTime",)}


def image_state():
    """Every image's name, file path, packed bytes (digest) and size."""
    return sorted((i.name, i.filepath_raw, i.source, tuple(i.size),
                   hashlib.sha256(i.packed_file.data).hexdigest() if i.packed_file else None)
                  for i in bpy.data.images)


def state():
    return test_export.scene_state(), image_state(), sorted(s.name for s in bpy.data.scenes)


def tree(element, path=()):
    """An FBX element as nested tuples (id, properties, children), the STAMPS left out."""
    children = tuple(tree(child, path + (child.id,)) for child in element.elems
                     if path + (child.id,) not in STAMPS)
    return element.id, tuple(element.props), children


def objects_of(root):
    return next(e for e in root.elems if e.id == b"Objects").elems


def fbx_name(element):
    """The name of an FBX object: its second property is b"name\\x00\\x01Class"."""
    return element.props[1].split(b"\x00\x01")[0].decode()


def child(element, name):
    return next(e for e in element.elems if e.id == name)


class FbxExportTest(unittest.TestCase):
    def setUp(self):
        test_parameterize.reset()
        for image in list(bpy.data.images):
            bpy.data.images.remove(image)
        settings = bpy.context.scene.manifold_uv
        settings.texture_size, settings.padding = SIZE, 2
        self.folder = tempfile.mkdtemp(prefix="muv_fbx_test_")

    def tearDown(self):
        shutil.rmtree(self.folder, ignore_errors=True)

    def baked(self):
        bpy.ops.mesh.primitive_torus_add()
        head = test_parameterize.load_cgal("head.off")
        objects = [bpy.data.objects["Torus"], head]
        helpers.select_only(*objects)
        self.assertEqual(bpy.ops.manifold_uv.parameterize(), {'FINISHED'})
        self.assertEqual(bpy.ops.manifold_uv.bake_atlas(), {'FINISHED'})
        return objects

    def imported(self, path):
        """Imports the FBX into a new scene and returns {object name: object} of what came in;
        all of it is removed at cleanup. The importer renames an image that has the name of an
        imported one (MUV_Atlas_Torus becomes MUV_Atlas_Torus.001): the names come back too."""
        before = {kind: {item: item.name for item in getattr(bpy.data, kind)}
                  for kind in ("objects", "meshes", "materials", "images")}
        scene = bpy.data.scenes.new("MUV_Import")
        with bpy.context.temp_override(scene=scene, view_layer=scene.view_layers[0]):
            self.assertEqual(bpy.ops.import_scene.fbx(filepath=path), {'FINISHED'})

        def remove():
            for kind in ("objects", "meshes", "materials", "images"):
                collection = getattr(bpy.data, kind)
                for item in [i for i in collection if i not in before[kind]]:
                    collection.remove(item)
            bpy.data.scenes.remove(scene)
            for names in before.values():
                for item, name in names.items():
                    item.name = name

        self.addCleanup(remove)
        return {o.name: o for o in scene.objects}

    def test_fbx_embeds_the_baked_atlas_and_reads_back(self):
        objects = self.baked()
        before = state()
        path = os.path.join(self.folder, "scene.fbx")
        self.assertEqual(test_export.export(path, 'FBX'), {'FINISHED'})
        self.assertEqual(state(), before)
        self.assertEqual(os.listdir(self.folder), ["scene.fbx"])
        root, version = parse_fbx.parse(path)
        videos = {fbx_name(e): e for e in objects_of(root) if e.id == b"Video"}
        self.assertEqual(sorted(videos), sorted(export.atlas_image_name(o.name) for o in objects))
        for obj in objects:
            image = bpy.data.images[export.atlas_image_name(obj.name)]
            video = videos[image.name]
            content = child(video, b"Content").props[0]
            self.assertEqual(content, image.packed_file.data)
            self.assertEqual(child(video, b"RelativeFilename").props[0].decode(),
                             f"scene.fbm/{image.name}.png")
            print(f"export: fbx {version}: {obj.name}: Video {image.name} embeds "
                  f"{len(content)} bytes, the packed PNG")
        # Blender's importer, in a scene of its own (the names come back with a suffix).
        bakes = {o.name: bpy.data.images[export.atlas_image_name(o.name)] for o in objects}
        found = self.imported(path)
        self.assertEqual(len(found), len(objects))
        for obj in objects:
            with self.subTest(obj=obj.name):
                copy = next(o for o in found.values() if o.name.startswith(obj.name + "."))
                mesh, original = copy.data, obj.data
                self.assertEqual(len(mesh.loops), len(original.loops))
                self.assertTrue(np.array_equal(mesh_io.mesh_arrays(mesh)[1],
                                               mesh_io.mesh_arrays(original)[1]))
                self.assertEqual(mesh.uv_layers[0].name, mesh_io.PREFIX + "atlas")
                uv = mesh_io.read_corner_floats(mesh, mesh.uv_layers[0].name, 2)
                atlas = mesh_io.read_corner_floats(original, mesh_io.PREFIX + "atlas", 2)
                uv_error = float(np.abs(uv - atlas).max())
                self.assertLess(uv_error, 1e-6)
                tree_nodes = mesh.materials[0].node_tree
                bsdf = next(n for n in tree_nodes.nodes if n.type == 'BSDF_PRINCIPLED')
                links = bsdf.inputs["Base Color"].links
                self.assertEqual(len(links), 1)
                self.assertEqual(links[0].from_node.type, 'TEX_IMAGE')
                image = links[0].from_node.image
                baked = bakes[obj.name]
                self.assertIsNot(image, baked)
                self.assertEqual(tuple(image.size), (SIZE, SIZE))
                pixel_error = float(np.abs(test_bake.pixels(image) -
                                           test_bake.pixels(baked)).max())
                print(f"export: fbx read back: {obj.name}: {len(mesh.loops)} loops, first UV "
                      f"map {mesh.uv_layers[0].name}, max uv difference {uv_error:.1e}; image "
                      f"{image.name} {SIZE}x{SIZE}, max pixel difference {pixel_error:.1e}")
                self.assertEqual(pixel_error, 0.0)
        self.doCleanups()
        self.assertEqual(state(), before)

    def test_fbx_of_an_image_never_baked_embeds_its_pixels(self):
        bpy.ops.mesh.primitive_torus_add()
        self.assertEqual(bpy.ops.manifold_uv.parameterize(), {'FINISHED'})
        image = bpy.data.images.new("MUV_Atlas_Torus", 8, 8)
        pixels = np.linspace(0.0, 1.0, 8 * 8 * 4, dtype=np.float32)
        image.pixels.foreach_set(pixels)
        before = state()
        path = os.path.join(self.folder, "torus.fbx")
        self.assertEqual(test_export.export(path, 'FBX'), {'FINISHED'})
        self.assertEqual(state(), before)
        self.assertIsNone(image.packed_file)
        root, _ = parse_fbx.parse(path)
        video = next(e for e in objects_of(root) if e.id == b"Video")
        self.assertEqual(child(video, b"Content").props[0][:8], b"\x89PNG\r\n\x1a\n")
        found = self.imported(path)
        self.assertEqual(image.name, "MUV_Atlas_Torus.001")  # the importer's doing, undone
        material = next(iter(found.values())).data.materials[0]
        node = next(n for n in material.node_tree.nodes if n.type == 'TEX_IMAGE')
        self.assertEqual(float(np.abs(test_bake.pixels(node.image) -
                                      test_bake.pixels(image)).max()), 0.0)

    def test_fbx_twice_differs_only_in_the_creation_time(self):
        self.baked()
        path = os.path.join(self.folder, "scene.fbx")
        first = os.path.join(self.folder, "first.fbx")
        self.assertEqual(test_export.export(path, 'FBX'), {'FINISHED'})
        os.replace(path, first)
        self.assertEqual(test_export.export(path, 'FBX'), {'FINISHED'})
        with open(first, "rb") as a, open(path, "rb") as b:
            one, two = a.read(), b.read()
        self.assertEqual(len(one), len(two))
        differing = sum(x != y for x, y in zip(one, two))
        root_one, root_two = parse_fbx.parse(first)[0], parse_fbx.parse(path)[0]
        self.assertEqual(tree(root_one), tree(root_two))
        stamp = child(child(root_two, b"FBXHeaderExtension"), b"CreationTimeStamp")
        self.assertEqual(sorted(e.id for e in stamp.elems),
                         sorted([b"Version", b"Year", b"Month", b"Day", b"Hour", b"Minute",
                                 b"Second", b"Millisecond"]))
        print(f"export: two fbx exports of {len(two)} bytes differ in {differing} bytes, all "
              "inside CreationTimeStamp and CreationTime")

    def test_fbx_left_over_scratch_folder_is_replaced(self):
        self.baked()
        path = os.path.join(self.folder, "scene.fbx")
        stale = os.path.join(self.folder, ".scene.fbx.muv_export")
        os.mkdir(stale)
        with open(os.path.join(stale, "scene.fbx"), "wb") as f:
            f.write(b"half written")
        self.assertEqual(test_export.export(path, 'FBX'), {'FINISHED'})
        self.assertEqual(os.listdir(self.folder), ["scene.fbx"])
        self.assertGreater(os.path.getsize(path), 1000)


if __name__ == "__main__":
    unittest.main()
