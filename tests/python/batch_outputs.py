"""Compares two batch output folders by the reproducibility rule: .glb and .png bit for bit,
the JSON reports and batch.json with their "seconds" fields aside, .blend files by their mesh
data (blend_digest.py in Blender: meshes, attributes, UV maps, packed images)."""
import json
import os
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
DIGEST = os.path.join(HERE, "blend_digest.py")


def without_seconds(value):
    """`value` with every timing field ("seconds", "fit_seconds", ...) removed, at any depth."""
    if isinstance(value, dict):
        return {k: without_seconds(v) for k, v in value.items() if not k.endswith("seconds")}
    if isinstance(value, list):
        return [without_seconds(v) for v in value]
    return value


def visible_files(folder):
    """The outputs: every file not hidden (scratch folders start with a dot)."""
    return sorted(name for name in os.listdir(folder) if not name.startswith("."))


def blend_digests(blender, paths):
    """{path: digest} of .blend files by blend_digest.py, one Blender run for all of them."""
    done = subprocess.run([blender, "-b", "--factory-startup", "--python-exit-code", "1",
                           "--python", DIGEST, "--", *paths],
                          capture_output=True, text=True, timeout=300)
    lines = [line for line in done.stdout.splitlines() if line.startswith("DIGEST ")]
    if done.returncode != 0 or len(lines) != 1:
        raise RuntimeError(f"blend_digest.py failed: {done.stderr[-2000:]}")
    return json.loads(lines[0][len("DIGEST "):])


def differences(expected, actual, blender):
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
        data = blend_digests(blender, [os.path.join(d, n) for n in blends
                                       for d in (expected, actual)])
        for name in blends:
            digest_a = data[os.path.join(expected, name)]
            digest_b = data[os.path.join(actual, name)]
            if not digest_a["meshes"]:
                problems.append(f"{name}: no mesh in the expected .blend")
            if digest_a != digest_b:
                problems.append(f"{name}: mesh data differs")
    return problems
