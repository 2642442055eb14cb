"""Render the partition and the blends of each canonical atlas to PNG, for docs/atlases.md.

Run inside Blender (Workbench engine, deterministic):
    blender -b --factory-startup --python-exit-code 1 --python scripts/render_atlases.py -- [OUTDIR]
OUTDIR defaults to docs/images. Writes atlas_<name>_partition.png and atlas_<name>_blend.png for
plane, cylinder, sphere, torus and n_torus2 (the genus-2 n_torus).

Each canonical surface is a fine grid over its parameter domain. Colours sit on the corner
domain: in the partition picture every face gets the palette colour of the partition chart at
its centre (crisp region borders); in the blend picture every corner gets Σ_c B_c colour_c at its
vertex, the palette mixed by the partition of unity."""
import math
import os
import sys

import bpy
import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(REPO, "addon"))

from manifold_uv import core  # noqa: E402

WIDTH, HEIGHT = 800, 600

# Tableau 10 without its grey, which would read as background: chart c gets PALETTE[c].
PALETTE_SRGB = np.array([
    (0x4E, 0x79, 0xA7), (0xF2, 0x8E, 0x2B), (0xE1, 0x57, 0x59), (0x76, 0xB7, 0xB2),
    (0x59, 0xA1, 0x4F), (0xED, 0xC9, 0x48), (0xB0, 0x7A, 0xA1), (0xFF, 0x9D, 0xA7),
    (0x9C, 0x75, 0x5F),
]) / 255.0


def srgb_to_linear(c):
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


PALETTE = srgb_to_linear(PALETTE_SRGB)


# --- canonical surfaces: param(u, v) with u, v in [0, 1] -> canonical points (N, 3) ------------

def plane(u, v):
    return np.stack([u, v, np.zeros_like(u)], axis=-1)


def cylinder(u, v):
    theta = 2 * np.pi * u
    return np.stack([np.cos(theta), v - 0.5, np.sin(theta)], axis=-1)


def sphere(u, v):
    lon, lat = 2 * np.pi * u, np.pi * (v - 0.5)
    return np.stack([np.cos(lat) * np.cos(lon), np.cos(lat) * np.sin(lon), np.sin(lat)], axis=-1)


def torus(u, v):
    theta, phi = 2 * np.pi * u, 2 * np.pi * v
    ring = 1.5 + np.cos(theta)
    return np.stack([ring * np.cos(phi), ring * np.sin(phi), np.sin(theta)], axis=-1)


def n_torus_polygon(n):
    """param(u, v) for the central regular 4n-gon of the Poincaré disk: u is the polar angle
    (a full turn), v the radius as a share of the distance to the polygon's boundary, so the
    grid is clipped to the polygon exactly (eqs. 30-34, docs/n_torus_atlas.md)."""
    N = 4 * n
    omega = 2 * np.pi / N
    inradius = math.acosh(1 / math.tan(math.pi / N))
    gamma = math.tanh(inradius / 2)
    h = (1 + gamma * gamma) / (2 * gamma)  # edge i: circle about h e^{i i ω}, radius √(h² − 1)

    def boundary_radius(alpha):
        # Ray t e^{iα} meets edge circle i where t² − 2th cos(α − iω) + 1 = 0; take the nearest.
        d = alpha[..., None] - omega * np.arange(N)
        c = h * np.cos(d)
        disc = c * c - 1
        t = np.where((disc >= 0) & (c > 0), c - np.sqrt(np.maximum(disc, 0)), np.inf)
        return t.min(axis=-1)

    def param(u, v):
        alpha = 2 * np.pi * u
        r = v * boundary_radius(alpha)
        return np.stack([r * np.cos(alpha), r * np.sin(alpha), np.zeros_like(r)], axis=-1)

    return param


# name, atlas kind, genus, surface, grid (faces along u, v), views, lighting.
# A view is (direction towards the camera, up) in canonical coordinates; several views of one
# surface are drawn side by side so that every chart shows.
SCENES = [
    ("plane", "plane", None, plane, (100, 100), [((0, 0, 1), (0, 1, 0))], "FLAT"),
    ("cylinder", "cylinder", None, cylinder, (360, 60),
     [((1, 0.75, 0), (0, 1, 0)), ((-1, 0.75, 0), (0, 1, 0))], "STUDIO"),
    ("sphere", "sphere", None, sphere, (720, 360),
     [((1, 1, 1), (0, 0, 1)), ((-1, -1, -1), (0, 0, 1))], "STUDIO"),
    ("torus", "torus", None, torus, (240, 240),
     [((0.35, -1, 1.1), (0, 0, 1)), ((-0.35, 1, -1.1), (0, 0, 1))], "STUDIO"),
    ("n_torus2", "n_torus", 2, n_torus_polygon(2), (1440, 240), [((0, 0, 1), (0, 1, 0))], "FLAT"),
]


def grid(param, nu, nv):
    """Quad grid of (nu + 1) x (nv + 1) vertices: vertex points V, quads Q (F, 4), the canonical
    points at the face centres (in parameter space, so they lie on the surface)."""
    u, v = np.meshgrid(np.linspace(0, 1, nu + 1), np.linspace(0, 1, nv + 1), indexing="ij")
    V = param(u.ravel(), v.ravel())
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    k = (i * (nv + 1) + j).ravel()
    Q = np.stack([k, k + nv + 1, k + nv + 2, k + 1], axis=-1)
    uc, vc = np.meshgrid((np.arange(nu) + 0.5) / nu, (np.arange(nv) + 0.5) / nv, indexing="ij")
    return V, Q, param(uc.ravel(), vc.ravel())


def view_rotation(direction, up):
    """Rotation taking `direction` to −y (towards the camera, which looks along +y) and `up`
    (made orthogonal) to +z."""
    d = np.asarray(direction, float)
    d /= np.linalg.norm(d)
    w = np.asarray(up, float) - np.dot(up, d) * d
    w /= np.linalg.norm(w)
    r = np.cross(w, d)
    world = np.array([[1, 0, 0], [0, -1, 0], [0, 0, 1]], float).T  # columns: right, toward, up
    return world @ np.stack([r, d, w], axis=1).T


def partition_colours(atlas, centres, Q):
    chart = atlas.partition_chart(centres)
    assert chart.min() >= 0 and chart.max() < atlas.chart_count
    st = atlas.canonical_to_charts(centres)[np.arange(len(chart)), chart]
    assert np.all(np.isfinite(st)), "a partition chart does not hold its point"
    return np.repeat(PALETTE[chart], Q.shape[1], axis=0)  # face colour on each of its corners


def blend_colours(atlas, V, Q):
    B = atlas.blend(V)
    assert np.all(np.isfinite(B)) and np.allclose(B.sum(axis=1), 1, atol=1e-9)
    outside = np.isnan(atlas.canonical_to_charts(V)[:, :, 0])
    assert np.all(B[outside] == 0), "a blend is nonzero outside its chart"
    return (B @ PALETTE[:atlas.chart_count])[Q.ravel()]


def add_mesh(name, V, Q, corner_rgb, smooth):
    mesh = bpy.data.meshes.new(name)
    mesh.vertices.add(len(V))
    mesh.vertices.foreach_set("co", V.astype(np.float32).ravel())
    mesh.loops.add(Q.size)
    mesh.loops.foreach_set("vertex_index", Q.astype(np.int32).ravel())
    mesh.polygons.add(len(Q))
    mesh.polygons.foreach_set("loop_start", np.arange(0, Q.size, Q.shape[1], dtype=np.int32))
    mesh.polygons.foreach_set("loop_total", np.full(len(Q), Q.shape[1], dtype=np.int32))
    mesh.polygons.foreach_set("use_smooth", np.full(len(Q), smooth, dtype=bool))
    mesh.update(calc_edges=True)
    attr = mesh.color_attributes.new("chart_colour", "FLOAT_COLOR", "CORNER")
    rgba = np.concatenate([corner_rgb, np.ones((len(corner_rgb), 1))], axis=1)
    attr.data.foreach_set("color", rgba.astype(np.float32).ravel())
    mesh.color_attributes.active_color = attr
    obj = bpy.data.objects.new(name, mesh)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def setup_scene():
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    scene = bpy.context.scene
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.render.resolution_x, scene.render.resolution_y = WIDTH, HEIGHT
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = False
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGB"
    scene.render.image_settings.compression = 90
    scene.render.dither_intensity = 0.0  # no noise: flat colours compress, bytes stay put
    for key in dir(scene.render):  # no date, render time etc. in the PNG: same input, same bytes
        if key.startswith("use_stamp"):
            setattr(scene.render, key, False)
    scene.display.render_aa = "16"
    scene.display.shading.color_type = "VERTEX"
    scene.display.shading.studio_light = "paint.sl"  # the brightest of the shipped studio lights
    scene.display.shading.show_object_outline = True
    scene.display.shading.object_outline_color = (0.1, 0.1, 0.1)
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    if scene.world is None:
        scene.world = bpy.data.worlds.new("World")
    scene.world.color = (1.0, 1.0, 1.0)
    cam = bpy.data.cameras.new("Camera")
    cam.type = "ORTHO"
    cam_obj = bpy.data.objects.new("Camera", cam)
    scene.collection.objects.link(cam_obj)
    cam_obj.rotation_euler = (math.pi / 2, 0, 0)  # looks along +y, up +z
    scene.camera = cam_obj
    return scene, cam_obj


def render(name, kind, genus, param, resolution, views, lighting, outdir):
    atlas = core.atlas(kind, genus)
    V, Q, centres = grid(param, *resolution)
    colours = {"partition": partition_colours(atlas, centres, Q),
               "blend": blend_colours(atlas, V, Q)}
    placed = [V @ view_rotation(d, up).T for d, up in views]
    gap = 0.25 * max(np.ptp(P[:, 0]) for P in placed)
    x = 0.0
    for P in placed:  # side by side along x, in the camera plane x-z
        P[:, 0] += x - P[:, 0].min()
        x = P[:, 0].max() + gap
    allP = np.concatenate(placed)
    lo, hi = allP.min(axis=0), allP.max(axis=0)
    centre = (lo + hi) / 2
    for picture, corner_rgb in colours.items():
        scene, cam_obj = setup_scene()
        scene.display.shading.light = lighting
        for i, P in enumerate(placed):
            add_mesh(f"{name}_{picture}_{i}", P - centre, Q, corner_rgb, lighting != "FLAT")
        cam_obj.location = (0, lo[1] - centre[1] - 10, 0)
        cam_obj.data.clip_end = 100
        cam_obj.data.ortho_scale = 1.12 * max(hi[0] - lo[0], (hi[2] - lo[2]) * WIDTH / HEIGHT)
        scene.render.filepath = os.path.join(outdir, f"atlas_{name}_{picture}.png")
        bpy.ops.render.render(write_still=True)
        print(f"wrote {scene.render.filepath}")


def main():
    args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    outdir = os.path.abspath(args[0] if args else os.path.join(REPO, "docs", "images"))
    os.makedirs(outdir, exist_ok=True)
    for spec in SCENES:
        render(*spec, outdir)


main()
