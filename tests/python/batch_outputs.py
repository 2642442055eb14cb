"""Compares two batch output folders by the reproducibility rule: .glb and .png bit for bit,
the JSON reports and batch.json with their "seconds" fields aside, .blend files by their mesh
data (blend_mesh_data.py in Blender)."""
import json
import os
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
MESH_DATA = os.path.join(HERE, "blend_mesh_data.py")


def without_seconds(value):
    """`value` with every "seconds" field removed, at any depth (they time the run)."""
    if isinstance(value, dict):
        return {k: without_seconds(v) for k, v in value.items() if k != "seconds"}
    if isinstance(value, list):
        return [without_seconds(v) for v in value]
    return value


def visible_files(folder):
    """The outputs: every file not hidden (scratch folders start with a dot)."""
    return sorted(name for name in os.listdir(folder) if not name.startswith("."))


def blend_data(blender, paths, scratch):
    out = os.path.join(scratch, "blend_mesh_data.json")
    done = subprocess.run([blender, "-b", "--factory-startup", "--python-exit-code", "1",
                           "--python", MESH_DATA, "--", out, *paths],
                          capture_output=True, text=True, timeout=300)
    if done.returncode != 0:
        raise RuntimeError(f"blend_mesh_data.py failed: {done.stderr[-2000:]}")
    with open(out) as f:
        return json.load(f)


def differences(expected, actual, blender, scratch):
    """Sentences naming each output that differs between the folders; empty when none does."""
    problems = []
    names = visible_files(expected)
    if visible_files(actual) != names:
        problems.append(f"files differ: {visible_files(expected)} vs {visible_files(actual)}")
    blends = []
    for name in names:
        a, b = os.path.join(expected, name), os.path.join(actual, name)
        if not os.path.exists(b):
            continue
        ext = os.path.splitext(name)[1]
        if ext == ".json":
            if without_seconds(json.load(open(a))) != without_seconds(json.load(open(b))):
                problems.append(f"{name}: JSON differs beyond its seconds fields")
        elif ext == ".blend":
            blends.append(name)
        elif open(a, "rb").read() != open(b, "rb").read():
            problems.append(f"{name}: bytes differ")
    if blends:
        data = blend_data(blender, [os.path.join(d, n) for n in blends for d in (expected, actual)],
                          scratch)
        for name in blends:
            mesh_a = data[os.path.join(expected, name)]
            mesh_b = data[os.path.join(actual, name)]
            if not mesh_a:
                problems.append(f"{name}: no mesh object in the expected .blend")
            if mesh_a != mesh_b:
                problems.append(f"{name}: mesh data differs")
    return problems
