"""Bake Atlas Texture: the image filled inside every island, the margin filling the padding
texels around them (and no farther), the scene left as it was, re-bakes identical, refusals,
and the .glb carrying the baked image and the atlas UVs."""
import os
import shutil
import tempfile
import time
import unittest

import bpy
import numpy as np

import helpers
import test_export
import test_parameterize
from manifold_uv import bake, export, mesh_io, operators

SIZE, PADDING = 128, 4


def rasterize(uv, triangles_loops, size, labels=None):
    """(size, size) int map, row = v: the label (default 0) of the triangle whose inside holds
    the texel centre, -1 where none does. Texel centres within 0.01 texel of an edge count for
    no triangle: Blender's bake rasterizer decides those its own way (elk's relaxed atlas has a
    sliver whose one texel centre lies 0.002 texel inside and is left to the margin)."""
    owner = np.full((size, size), -1, dtype=np.int64)
    labels = np.zeros(len(triangles_loops), np.int64) if labels is None else labels
    for t, x, y in helpers.texels_inside(uv, triangles_loops, size, 1e-6, edge_distance=0.01):
        owner[y, x] = labels[t]
    return owner


def dilate(mask, steps, diagonal):
    """`mask` grown by `steps` texels, through 4 neighbours or (diagonal) 8."""
    out = mask.copy()
    for _ in range(steps):
        grown = out.copy()
        grown[1:, :] |= out[:-1, :]
        grown[:-1, :] |= out[1:, :]
        grown[:, 1:] |= out[:, :-1]
        grown[:, :-1] |= out[:, 1:]
        if diagonal:
            grown[1:, 1:] |= out[:-1, :-1]
            grown[:-1, :-1] |= out[1:, 1:]
            grown[1:, :-1] |= out[:-1, 1:]
            grown[:-1, 1:] |= out[1:, :-1]
        out = grown
    return out


def pixels(image):
    """(height, width, 4) float32 of `image`, row 0 at v = 0."""
    width, height = image.size
    out = np.empty(width * height * 4, dtype=np.float32)
    image.pixels.foreach_get(out)
    return out.reshape(height, width, 4)


def atlas_triangles(mesh):
    """(uv (L,2), triangles as loop indices (T,3)) of the mesh's muv_atlas."""
    mesh.calc_loop_triangles()
    loops = np.empty(3 * len(mesh.loop_triangles), dtype=np.int32)
    mesh.loop_triangles.foreach_get("loops", loops)
    return mesh_io.read_corner_floats(mesh, "muv_atlas", 2), loops.reshape(-1, 3)


def bake_state():
    scene = bpy.context.scene
    return (test_export.scene_state(), scene.render.engine, scene.cycles.samples,
            scene.render.bake.margin, sorted(i.name for i in bpy.data.images))


class BakeTest(unittest.TestCase):
    def setUp(self):
        test_parameterize.reset()
        for image in list(bpy.data.images):
            bpy.data.images.remove(image)
        settings = bpy.context.scene.manifold_uv
        settings.texture_size, settings.padding = SIZE, PADDING
        self.folder = tempfile.mkdtemp(prefix="muv_bake_test_")

    def tearDown(self):
        shutil.rmtree(self.folder, ignore_errors=True)

    def parameterized(self, *names):
        objects = [test_parameterize.load_cgal(name) for name in names]
        helpers.select_only(*objects)
        self.assertEqual(bpy.ops.manifold_uv.parameterize(), {'FINISHED'})
        return objects

    def baked(self, objects):
        start = time.perf_counter()
        self.assertEqual(bpy.ops.manifold_uv.bake_atlas(), {'FINISHED'})
        print(f"bake: {len(objects)} objects at {SIZE}x{SIZE} in "
              f"{time.perf_counter() - start:.2f} s")
        return [bpy.data.images[export.atlas_image_name(o.name)] for o in objects]

    def test_islands_filled_and_margin_covers_the_padding(self):
        objects = self.parameterized("elk.off", "head.off")  # torus, sphere
        for obj, image in zip(objects, self.baked(objects)):
            with self.subTest(obj=obj.name):
                self.assertEqual(tuple(image.size), (SIZE, SIZE))
                self.assertIsNotNone(image.packed_file)
                uv, triangles = atlas_triangles(obj.data)
                labels = test_parameterize.islands_of(uv, triangles)
                owner = rasterize(uv, triangles, SIZE, labels)
                filled = np.any(pixels(image)[:, :, :3] != 0.0, axis=2)  # background is black
                islands = np.unique(labels)
                covered = np.unique(owner[owner >= 0])
                # Every island holding a texel centre is baked at all its texels.
                for island in covered:
                    inside = owner == island
                    self.assertTrue(filled[inside].all(),
                                    f"island {island}: {np.count_nonzero(~filled[inside])} "
                                    f"of {np.count_nonzero(inside)} texels unbaked")
                self.assertGreaterEqual(len(covered), len(islands) // 2)
                islands_mask = owner >= 0
                margin = bake.margin_pixels(PADDING)
                near = dilate(islands_mask, margin - 1, diagonal=False)
                far = ~dilate(islands_mask, margin + 2, diagonal=True)
                print(f"bake: {obj.name}: {len(islands)} islands ({len(covered)} holding a "
                      f"texel), {np.count_nonzero(islands_mask)} island texels, "
                      f"{np.count_nonzero(near & ~islands_mask)} margin texels checked, "
                      f"filled {filled.mean():.1%}")
                self.assertTrue(filled[near].all(),
                                f"{np.count_nonzero(~filled[near])} texels within "
                                f"{margin - 1} of an island unfilled")
                self.assertGreater(np.count_nonzero(far), 0)
                self.assertFalse(filled[far].any(), "the margin reaches past its width")

    def test_colour_is_the_blended_preview(self):
        # Each island's texels show the checker's two colours: the dark square and the
        # charts' hues, never a flat fill.
        objects = self.parameterized("head.off")
        image = self.baked(objects)[0]
        uv, triangles = atlas_triangles(objects[0].data)
        inside = rasterize(uv, triangles, SIZE) >= 0
        rgb = pixels(image)[:, :, :3][inside]
        brightest = rgb.max(axis=1)
        # The dark square is 0.08 linear (0.31 as an sRGB byte), the hues reach 0.95 linear.
        dark, bright = np.mean(brightest < 0.4), np.mean(brightest > 0.8)
        colours = len(np.unique(np.round(rgb, 2), axis=0))
        print(f"bake: head: {dark:.1%} of the island texels dark, {bright:.1%} bright, "
              f"{colours} distinct colours")
        self.assertTrue(0.1 < dark < 0.9, dark)
        self.assertTrue(0.1 < bright < 0.9, bright)
        self.assertGreater(colours, 20)

    def test_scene_left_as_it_was_and_rebake_identical(self):
        objects = self.parameterized("head.off")
        scene = bpy.context.scene
        scene.render.engine = 'BLENDER_WORKBENCH'
        before = bake_state()
        first = pixels(self.baked(objects)[0]).copy()
        after = bake_state()
        self.assertEqual(after[:4], before[:4])
        self.assertEqual(after[4], sorted(before[4] + ["MUV_Atlas_head"]))
        second = pixels(self.baked(objects)[0])
        self.assertEqual(sorted(i.name for i in bpy.data.images), ["MUV_Atlas_head"])
        np.testing.assert_array_equal(first, second)

    def test_texture_size_change_resizes_the_image(self):
        objects = self.parameterized("head.off")
        self.baked(objects)
        bpy.context.scene.manifold_uv.texture_size = 64
        self.assertEqual(bpy.ops.manifold_uv.bake_atlas(), {'FINISHED'})
        image = bpy.data.images["MUV_Atlas_head"]
        self.assertEqual(tuple(image.size), (64, 64))
        self.assertTrue(np.any(pixels(image)[:, :, :3] != 0.0))

    def test_unparameterized_mesh_is_refused(self):
        objects = self.parameterized("head.off")
        bpy.ops.mesh.primitive_cube_add(location=(0, -5, 0))
        helpers.select_only(*objects, bpy.data.objects["Cube"])
        before = bake_state()
        reports = helpers.Reports()
        operator = type("Op", (), {"report": reports.report})()
        status = operators.MANIFOLD_UV_OT_bake_atlas.execute(operator, bpy.context)
        self.assertEqual(status, {'CANCELLED'})
        self.assertIn("Cube", reports.reports[0][1])
        self.assertNotIn("head", reports.reports[0][1])
        self.assertEqual(bake_state(), before)
        helpers.select_only(bpy.data.objects["Cube"])
        self.assertFalse(operators.MANIFOLD_UV_OT_bake_atlas.poll(bpy.context))

    def test_bake_from_edit_mode_returns_to_edit_mode(self):
        objects = self.parameterized("head.off")
        bpy.ops.object.mode_set(mode='EDIT')
        try:
            self.assertEqual(bpy.ops.manifold_uv.bake_atlas(), {'FINISHED'})
            self.assertEqual(objects[0].mode, 'EDIT')
        finally:
            bpy.ops.object.mode_set(mode='OBJECT')
        self.assertIn("MUV_Atlas_head", bpy.data.images)

    def test_glb_carries_the_baked_image_and_the_atlas_uvs(self):
        objects = self.parameterized("head.off")
        image = self.baked(objects)[0]
        path = os.path.join(self.folder, "head.glb")
        self.assertEqual(test_export.export(path), {'FINISHED'})
        document, binary = test_export.read_glb(path)
        primitive = test_export.mesh_primitives(document, "head")[0]
        material = document["materials"][primitive["material"]]
        texture = material["pbrMetallicRoughness"]["baseColorTexture"]
        self.assertEqual(texture.get("texCoord", 0), 0)
        source = document["images"][document["textures"][texture["index"]]["source"]]
        self.assertEqual(source["mimeType"], "image/png")
        view = document["bufferViews"][source["bufferView"]]
        start = view.get("byteOffset", 0)
        png_path = os.path.join(self.folder, "embedded.png")
        with open(png_path, "wb") as f:
            f.write(binary[start:start + view["byteLength"]])
        embedded = bpy.data.images.load(png_path)
        try:
            self.assertEqual(tuple(embedded.size), (SIZE, SIZE))
            difference = np.abs(pixels(embedded) - pixels(image)).max()
            print(f"bake: glb image {view['byteLength']} bytes, max difference to the bake "
                  f"{difference:.2e}")
            self.assertLess(difference, 1.5 / 255)
        finally:
            bpy.data.images.remove(embedded)
        # ExportTest's TEXCOORD_0 check (it only uses the TestCase assertions).
        test_export.ExportTest.check_texcoords(self, document, binary, objects[0])


if __name__ == "__main__":
    unittest.main()
