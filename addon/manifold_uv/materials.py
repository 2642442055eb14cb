"""The preview material MUV_Preview, built from the layers Parameterize wrote on a mesh.

CHECKER: per chart c a checker texture on chart c's coordinates (a UV Map node for a chart
stored as a UV map, an Attribute node for a FLOAT2 corner attribute), multiplied by chart c's
blend weight (muv_blend_c) and summed over the charts. The weights are a partition of unity, so
the sum changes continuously across the charts' overlaps: the texture has no seams (the paper's
Fig. 8). Each chart's checker is dark and one hue of its own, so the overlaps show as cross-fades.
PARTITION: a hue per partition chart, from the face attribute muv_partition.
"""
import colorsys

import bpy

from . import mesh_io

TAG = "manifold_uv_preview"  # custom property of the material: the object it was built for
CHECKER_SCALE = 6.0


def chart_count(mesh):
    """How many muv_chart_<c> layers the mesh carries (0, 1, ... without gaps)."""
    c = 0
    while f"{mesh_io.PREFIX}blend_{c}" in mesh.attributes:
        c += 1
    return c


def chart_hue(c, count):
    return colorsys.hsv_to_rgb(c / max(count, 1), 0.65, 0.95) + (1.0,)


def _node(nodes, kind, location, **settings):
    node = nodes.new(kind)
    node.location = location
    for key, value in settings.items():
        setattr(node, key, value)
    return node


def _chart_coordinates(nodes, mesh, c, y):
    name = f"{mesh_io.PREFIX}chart_{c}"
    if name in mesh.uv_layers:
        node = _node(nodes, "ShaderNodeUVMap", (-900, y), uv_map=name)
        return node, node.outputs["UV"]
    node = _node(nodes, "ShaderNodeAttribute", (-900, y), attribute_type='GEOMETRY',
                 attribute_name=name)
    return node, node.outputs["Vector"]


def _checker_colour(tree, mesh):
    """The output socket of the blended checker sum."""
    nodes, links = tree.nodes, tree.links
    count = chart_count(mesh)
    total = None
    for c in range(count):
        y = -300 * c
        _, coordinates = _chart_coordinates(nodes, mesh, c, y)
        checker = _node(nodes, "ShaderNodeTexChecker", (-700, y), label=f"chart {c}")
        checker.inputs["Scale"].default_value = CHECKER_SCALE
        checker.inputs["Color1"].default_value = (0.08, 0.08, 0.08, 1.0)
        checker.inputs["Color2"].default_value = chart_hue(c, count)
        links.new(coordinates, checker.inputs["Vector"])
        weight = _node(nodes, "ShaderNodeAttribute", (-700, y - 150), attribute_type='GEOMETRY',
                       attribute_name=f"{mesh_io.PREFIX}blend_{c}", label=f"blend {c}")
        weighted = _node(nodes, "ShaderNodeMixRGB", (-450, y), blend_type='MULTIPLY',
                         label=f"weighted {c}")
        weighted.inputs["Fac"].default_value = 1.0
        links.new(checker.outputs["Color"], weighted.inputs["Color1"])
        links.new(weight.outputs["Fac"], weighted.inputs["Color2"])
        if total is None:
            total = weighted.outputs["Color"]
            continue
        add = _node(nodes, "ShaderNodeMixRGB", (-250, y), blend_type='ADD', label=f"sum {c}")
        add.inputs["Fac"].default_value = 1.0
        links.new(total, add.inputs["Color1"])
        links.new(weighted.outputs["Color"], add.inputs["Color2"])
        total = add.outputs["Color"]
    return total


def _partition_colour(tree, mesh):
    nodes, links = tree.nodes, tree.links
    count = max(chart_count(mesh), 1)
    partition = _node(nodes, "ShaderNodeAttribute", (-700, 0), attribute_type='GEOMETRY',
                      attribute_name=f"{mesh_io.PREFIX}partition")
    hue = _node(nodes, "ShaderNodeMath", (-500, 0), operation='DIVIDE')
    links.new(partition.outputs["Fac"], hue.inputs[0])
    hue.inputs[1].default_value = float(count)
    colour = _node(nodes, "ShaderNodeCombineColor", (-300, 0), mode='HSV')
    links.new(hue.outputs["Value"], colour.inputs[0])
    colour.inputs[1].default_value = 0.65
    colour.inputs[2].default_value = 0.95
    return colour.outputs["Color"]


def colour(tree, mesh, mode):
    """Adds to node tree `tree` the nodes computing the preview colour of `mesh` for mode
    'CHECKER' (the blended checkers) or 'PARTITION', and returns their colour output socket
    (None for a mesh without charts). Bake Atlas Texture bakes the same socket."""
    return _checker_colour(tree, mesh) if mode == 'CHECKER' else _partition_colour(tree, mesh)


def preview_material(obj):
    """The object's MUV_Preview material, or a new one (Blender numbers further copies)."""
    for material in bpy.data.materials:
        if material.get(TAG) == obj.name:
            return material
    material = bpy.data.materials.new("MUV_Preview")
    material[TAG] = obj.name
    return material


def build_preview(obj, mode):
    """Builds (or rebuilds) the preview material of `obj` for mode 'CHECKER' or 'PARTITION'
    and shows it on every face: a mesh without materials gets it as its material, otherwise
    each material slot is switched to the object link with the preview, which leaves the
    mesh's own materials in place."""
    mesh = obj.data
    material = preview_material(obj)
    material.use_nodes = True
    tree = material.node_tree
    tree.nodes.clear()
    output = _node(tree.nodes, "ShaderNodeOutputMaterial", (300, 0))
    shader = _node(tree.nodes, "ShaderNodeBsdfPrincipled", (0, 0))
    tree.links.new(shader.outputs["BSDF"], output.inputs["Surface"])
    socket = colour(tree, mesh, mode)
    if socket is not None:
        tree.links.new(socket, shader.inputs["Base Color"])
    if not obj.material_slots:
        mesh.materials.append(material)
    else:
        for slot in obj.material_slots:
            if slot.material is not material:
                slot.link = 'OBJECT'
                slot.material = material
    return material
