"""Generate Smooth Surface: the smooth embedding (§6) of every component of a mesh, tessellated
into one watertight mesh with the surface's curvature at each point, written as a new object
`<name>_smooth` with a material colouring Gaussian curvature as the paper's Fig. 7.

The tessellation is the one of ComponentEmbedding.tessellate(k) (every map triangle split into
k² triangles at barycentric steps of 1/k, points on mesh edges and vertices shared), rebuilt
here with numpy because evaluate() at the same (triangle, barycentric) points also gives the
curvature, which tessellate() does not return. Points come in the same order, so positions
equal tessellate()'s.

Only the functions that touch Blender data import bpy, so the numpy part runs in plain Python.
"""
import numpy as np

SUFFIX = "_smooth"
TAG = "manifold_uv_smooth_of"  # custom property of a smooth object: its source object
MATERIAL_TAG = "manifold_uv_curvature"  # custom property of the material: its smooth object
# The names of INTERFACES.md (mesh_io.PREFIX, which needs bpy to import).
GAUSSIAN = "muv_gaussian"
MEAN = "muv_mean"
COMPONENT = "muv_component"  # INT, point: the component of the input each point belongs to
# Fig. 7: blue where |g| < 0.05, red (2g, 0, 0) where g > 0, green (0, -2g, 0) where g < 0.
BLUE_BELOW = 0.05
RED_GREEN_GAIN = 2.0


def method_word(item):
    """'SPLINE' -> 'spline', 'RBF_EXACT' -> 'rbf-exact' (core.embed's words)."""
    return item.lower().replace("_", "-")


def grid(k):
    """The tessellation of one triangle into k² triangles, in tessellate()'s order:
    (bary (G,3) int, numerators of 1/k, G = (k+1)(k+2)/2 points row by row, and
    triangles (k², 3), indices into the G points)."""
    points = [(k - i - j, i, j) for j in range(k + 1) for i in range(k + 1 - j)]
    index = {(b[1], b[2]): g for g, b in enumerate(points)}
    triangles = []
    for j in range(k):
        for i in range(k - j):
            triangles.append((index[i, j], index[i + 1, j], index[i, j + 1]))
            if i + j + 1 < k:
                triangles.append((index[i + 1, j], index[i + 1, j + 1], index[i, j + 1]))
    return np.array(points, dtype=np.int64), np.array(triangles, dtype=np.int64)


def shared_points(triangles, k):
    """Which grid points of the map triangles (T,3) are one surface point.

    Returns (point (T·G,), the point of grid point g of triangle t at t·G + g, numbered by first
    occurrence in (t, g) order; first (P,), the t·G + g of each point's first occurrence).
    A mesh vertex is one point, an edge point is keyed by the edge and its steps from the
    lower vertex id, an interior point is its triangle's own. Cost O(T·G log(T·G))."""
    bary, _ = grid(k)
    T, G = len(triangles), len(bary)
    tri = np.asarray(triangles, dtype=np.int64)
    nonzero = bary > 0
    count = nonzero.sum(axis=1)
    keys = np.zeros((T, G, 4), dtype=np.int64)
    keys[:, :, 0] = count[None, :]
    for g in range(G):
        corners = np.flatnonzero(nonzero[g])
        if count[g] == 1:
            keys[:, g, 1] = tri[:, corners[0]]
        elif count[g] == 2:
            a, b = tri[:, corners[0]], tri[:, corners[1]]
            lower_first = a < b
            keys[:, g, 1] = np.where(lower_first, a, b)
            keys[:, g, 2] = np.where(lower_first, b, a)
            keys[:, g, 3] = np.where(lower_first, bary[g, corners[0]], bary[g, corners[1]])
        else:
            keys[:, g, 1] = np.arange(T)
            keys[:, g, 2] = g
    _, first, inverse = np.unique(keys.reshape(-1, 4), axis=0, return_index=True,
                                  return_inverse=True)
    order = np.argsort(first, kind="stable")
    rank = np.empty_like(order)
    rank[order] = np.arange(order.size)
    return rank[inverse.ravel()], first[order]


class SmoothMesh:
    """The tessellated smooth surface of every component of one mesh, in the input mesh's
    coordinates: positions, normals (P,3), triangles (S,3), gaussian, mean (P,), and per point
    its component (P,)."""

    def __init__(self, positions, normals, triangles, gaussian, mean, component):
        self.positions = positions
        self.normals = normals
        self.triangles = triangles
        self.gaussian = gaussian
        self.mean = mean
        self.component = component


def tessellate_with_curvature(embedding, k):
    """SmoothMesh of one core.embed component at k segments per mesh edge. Raises ValueError
    for a component without a surface or a triangle no chart holds. Cost: one evaluate() per
    point, about T·k²/2 of them."""
    if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or k < 1:
        raise ValueError(f"the density should be an int >= 1; got {k!r}")
    bary, local = grid(int(k))
    triangles = np.asarray(embedding.triangles, dtype=np.int64)
    point, first = shared_points(triangles, int(k))
    G = len(bary)
    s = embedding.evaluate(first // G, bary[first % G] / float(k))
    T = len(triangles)
    faces = point.reshape(T, G)[:, local].reshape(-1, 3)
    return SmoothMesh(s.position, s.normal, faces, s.gaussian, s.mean,
                      np.zeros(len(first), dtype=np.int32))


def smooth_mesh(result, k):
    """One SmoothMesh of every component of a core.embed result. Raises ValueError naming a
    component without a surface."""
    parts = []
    for index, component in enumerate(result.components):
        failure = component.to_dict().get("failure")
        if failure:
            raise ValueError(f"component {index} has no smooth surface: {failure}")
        try:
            part = tessellate_with_curvature(component, k)
        except ValueError as error:
            raise ValueError(f"component {index}: {error}") from None
        part.component[:] = index
        parts.append(part)
    offsets = np.cumsum([0] + [len(p.positions) for p in parts])
    return SmoothMesh(np.concatenate([p.positions for p in parts]),
                      np.concatenate([p.normals for p in parts]),
                      np.concatenate([p.triangles + o for p, o in zip(parts, offsets)]),
                      np.concatenate([p.gaussian for p in parts]),
                      np.concatenate([p.mean for p in parts]),
                      np.concatenate([p.component for p in parts]))


def bounding_diagonal(V, loop_vertices):
    """The bounding-box diagonal of the vertices the loops reference (the CLI's unit of
    distance)."""
    used = V[np.unique(loop_vertices)]
    return float(np.linalg.norm(used.max(axis=0) - used.min(axis=0)))


def curvature_unit(diagonal):
    """The Gaussian curvature that Fig. 7's colours call g = 1, so that they do not depend on
    the mesh's size: twice that of the sphere whose bounding box has the input's diagonal
    (radius diagonal / (2√3)), which so reads g = 1/2, full red."""
    return 24.0 / diagonal ** 2


class SmoothPlan:
    """What Generate Smooth Surface writes for one source object, computed before the scene
    is touched."""

    def __init__(self, source, result, surface, diagonal):
        self.source = source
        self.result = result
        self.surface = surface
        self.diagonal = diagonal

    @property
    def name(self):
        return self.source.name + SUFFIX


def plan_smooth(core, obj, method, k, cap_holes):
    """The SmoothPlan of mesh object `obj`; raises ValueError for a bad mesh, a map that is not
    bijective or a surface that cannot be tessellated."""
    from . import mesh_io
    mesh = mesh_io.object_mesh(obj)
    V, loop_vertices, face_sizes = mesh_io.mesh_arrays(mesh)
    result = core.embed(V, (loop_vertices, face_sizes), method=method, cap_holes=cap_holes)
    surface = smooth_mesh(result, k)
    bad = np.flatnonzero(~np.isfinite(surface.positions).all(axis=1))
    if bad.size:
        raise ValueError(f"the smooth surface is not finite at point {int(bad[0])}")
    return SmoothPlan(obj, result, surface, bounding_diagonal(V, loop_vertices))


def smooth_object_of(source_name):
    """The smooth object made from the object named `source_name`, or None."""
    import bpy
    obj = bpy.data.objects.get(source_name + SUFFIX)
    return obj if obj is not None and obj.get(TAG) == source_name else None


def source_of(obj):
    """The source object of smooth object `obj`, None when it is gone or `obj` is not one."""
    import bpy
    name = obj.get(TAG)
    return bpy.data.objects.get(name) if isinstance(name, str) else None


def check_name_free(plan):
    """Raises ValueError when an object that is not this add-on's holds the smooth name."""
    import bpy
    other = bpy.data.objects.get(plan.name)
    if other is not None and other.get(TAG) != plan.source.name:
        raise ValueError(f"an object named {plan.name} exists and was not made by Generate Smooth "
                         "Surface; rename it to keep it")


def write_object(plan):
    """Creates the object `<name>_smooth` from `plan` (replacing the previous one and its
    mesh), beside the source object with the source's transform; returns it."""
    import bpy
    from . import mesh_io
    surface = plan.surface
    old = smooth_object_of(plan.source.name)
    old_mesh = old.data if old is not None else None
    collections = list(old.users_collection) if old is not None else []
    if old is not None:
        bpy.data.objects.remove(old)
    if old_mesh is not None and old_mesh.users == 0:
        bpy.data.meshes.remove(old_mesh)
    S = len(surface.triangles)
    mesh = mesh_io.new_mesh(plan.name, surface.positions, surface.triangles.ravel(),
                            np.full(S, 3, dtype=np.int32))
    mesh.polygons.foreach_set("use_smooth", np.ones(S, dtype=bool))
    # The surface's own normals, not Blender's average of the flat triangles'.
    mesh.use_auto_smooth = True
    mesh.normals_split_custom_set_from_vertices(
        np.ascontiguousarray(surface.normals, dtype=np.float32).reshape(-1, 3).tolist())
    mesh_io.write_attribute(mesh, GAUSSIAN, 'FLOAT', 'POINT', surface.gaussian)
    mesh_io.write_attribute(mesh, MEAN, 'FLOAT', 'POINT', surface.mean)
    mesh_io.write_attribute(mesh, COMPONENT, 'INT', 'POINT', surface.component)
    obj = bpy.data.objects.new(plan.name, mesh)
    obj[TAG] = plan.source.name
    obj.matrix_world = plan.source.matrix_world.copy()
    for collection in collections or list(plan.source.users_collection) or \
            [bpy.context.scene.collection]:
        collection.objects.link(obj)
    build_material(obj, curvature_unit(plan.diagonal))
    return obj


def _node(nodes, kind, location, **settings):
    node = nodes.new(kind)
    node.location = location
    for key, value in settings.items():
        setattr(node, key, value)
    return node


def _math(nodes, location, operation, a=None, b=None, clamp=False):
    node = _node(nodes, "ShaderNodeMath", location, operation=operation, use_clamp=clamp)
    for socket, value in ((0, a), (1, b)):
        if isinstance(value, (int, float)):
            node.inputs[socket].default_value = float(value)
    return node


def build_material(obj, unit):
    """The curvature material of smooth object `obj` (built anew): g = muv_gaussian / unit,
    blue where |g| < 0.05, else red 2g where g > 0 and green -2g where g < 0 (Fig. 7)."""
    import bpy
    material = next((m for m in bpy.data.materials if m.get(MATERIAL_TAG) == obj.name), None)
    if material is None:
        material = bpy.data.materials.new("MUV_Curvature")
        material[MATERIAL_TAG] = obj.name
    material.use_nodes = True
    tree = material.node_tree
    nodes, links = tree.nodes, tree.links
    nodes.clear()
    attribute = _node(nodes, "ShaderNodeAttribute", (-900, 0), attribute_type='GEOMETRY',
                      attribute_name=GAUSSIAN)
    g = _math(nodes, (-700, 0), 'DIVIDE', b=unit)
    links.new(attribute.outputs["Fac"], g.inputs[0])
    red = _math(nodes, (-500, 150), 'MULTIPLY', b=RED_GREEN_GAIN, clamp=True)
    green = _math(nodes, (-500, 0), 'MULTIPLY', b=-RED_GREEN_GAIN, clamp=True)
    size = _math(nodes, (-500, -150), 'ABSOLUTE')
    blue = _math(nodes, (-300, -150), 'LESS_THAN', b=BLUE_BELOW)
    other = _math(nodes, (-300, -300), 'SUBTRACT', a=1.0)
    for node in (red, green, size):
        links.new(g.outputs["Value"], node.inputs[0])
    links.new(size.outputs["Value"], blue.inputs[0])
    links.new(blue.outputs["Value"], other.inputs[1])
    rgb = _node(nodes, "ShaderNodeCombineColor", (100, 0), mode='RGB')
    for channel, node in ((0, red), (1, green)):
        masked = _math(nodes, (-100, 150 - 150 * channel), 'MULTIPLY')
        links.new(node.outputs["Value"], masked.inputs[0])
        links.new(other.outputs["Value"], masked.inputs[1])
        links.new(masked.outputs["Value"], rgb.inputs[channel])
    links.new(blue.outputs["Value"], rgb.inputs[2])
    shader = _node(nodes, "ShaderNodeBsdfPrincipled", (300, 0))
    output = _node(nodes, "ShaderNodeOutputMaterial", (600, 0))
    links.new(rgb.outputs["Color"], shader.inputs["Base Color"])
    links.new(shader.outputs["BSDF"], output.inputs["Surface"])
    obj.data.materials.clear()
    obj.data.materials.append(material)
    material["unit"] = unit
    return material
