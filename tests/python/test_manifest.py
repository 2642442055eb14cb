"""The add-on's packaging: blender_manifest.toml (Blender 4.2+ extensions) against the schema's
rules and bl_info, and the package's imports (bpy-free at the top, relative inside).

Run with Debian's interpreter: /usr/bin/python3 -m pytest tests/python/test_manifest.py
"""
import ast
import copy
import keyword
import os
import re
import subprocess
import sys
import tomllib

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PACKAGE = os.path.join(REPO, "addon", "manifold_uv")
MANIFEST = os.path.join(PACKAGE, "blender_manifest.toml")

REQUIRED = ("schema_version", "id", "version", "name", "tagline", "maintainer", "type",
            "blender_version_min", "license")
SEMVER = re.compile(r"^(0|[1-9]\d*)\.(0|[1-9]\d*)\.(0|[1-9]\d*)"
                    r"(-[0-9A-Za-z-]+(\.[0-9A-Za-z-]+)*)?(\+[0-9A-Za-z-]+(\.[0-9A-Za-z-]+)*)?$")
PLATFORMS = {"windows-x64", "windows-arm64", "macos-x64", "macos-arm64", "linux-x64"}
ADDON_TAGS = {"3D View", "Add Curve", "Add Mesh", "Animation", "Bake", "Camera", "Compositing",
              "Development", "Game Engine", "Geometry Nodes", "Grease Pencil", "Import-Export",
              "Lighting", "Material", "Modeling", "Mesh", "Node", "Object", "Paint", "Pipeline",
              "Physics", "Render", "Rigging", "Scene", "Sculpt", "Sequencer", "System",
              "Text Editor", "Tracking", "User Interface", "UV"}


def bl_info_of(init_path):
    """bl_info of an add-on's __init__.py, read with ast (importing it would need bpy)."""
    with open(init_path) as f:
        tree = ast.parse(f.read(), init_path)
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(
                isinstance(t, ast.Name) and t.id == "bl_info" for t in node.targets):
            return ast.literal_eval(node.value)
    raise AssertionError(init_path + " has no bl_info")


def manifest_problems(manifest, package_name, bl_info_version):
    """Sentences naming what is wrong with a parsed manifest; empty when it is valid."""
    problems = [f"required key '{key}' is missing" for key in REQUIRED if key not in manifest]

    def text(key):
        value = manifest.get(key)
        return value if isinstance(value, str) else None

    if "schema_version" in manifest and text("schema_version") != "1.0.0":
        problems.append(f"schema_version is {manifest['schema_version']!r}, expected '1.0.0'")
    if "id" in manifest:
        ident = text("id")
        if ident is None or not ident.isidentifier() or keyword.iskeyword(ident):
            problems.append(f"id {manifest['id']!r} is not a valid Python identifier")
        elif ident != package_name:
            problems.append(f"id '{ident}' differs from the package name '{package_name}'")
    if "version" in manifest:
        version = text("version")
        if version is None or not SEMVER.match(version):
            problems.append(f"version {manifest['version']!r} is not semantic (X.Y.Z)")
        elif version != ".".join(str(n) for n in bl_info_version):
            problems.append(f"version '{version}' differs from bl_info's {bl_info_version}")
    for key in ("name", "maintainer"):
        if key in manifest and not (text(key) or "").strip():
            problems.append(f"{key} should be a non-empty string")
    if "tagline" in manifest:
        tagline = text("tagline")
        if not tagline:
            problems.append("tagline should be a non-empty string")
        elif len(tagline) > 64:
            problems.append(f"tagline has {len(tagline)} characters, at most 64 are allowed")
        elif not tagline[-1].isalnum():
            problems.append(f"tagline ends with {tagline[-1]!r}: no trailing punctuation")
    if "type" in manifest and manifest["type"] != "add-on":
        problems.append(f"type is {manifest['type']!r}, expected 'add-on'")
    if "blender_version_min" in manifest:
        minimum = text("blender_version_min")
        if minimum is None or not SEMVER.match(minimum):
            problems.append(f"blender_version_min {manifest['blender_version_min']!r} is not X.Y.Z")
        elif tuple(int(n) for n in minimum.split("-")[0].split(".")) < (4, 2, 0):
            problems.append(f"blender_version_min {minimum} is below 4.2.0, the first with "
                            "extensions")
    if "license" in manifest:
        licenses = manifest["license"]
        if not isinstance(licenses, list) or not licenses:
            problems.append("license should be a non-empty list")
        else:
            problems += [f"license {item!r} is not prefixed 'SPDX:'" for item in licenses
                         if not isinstance(item, str) or not item.startswith("SPDX:")]
    if "platforms" in manifest:
        platforms = manifest["platforms"]
        if not isinstance(platforms, list) or not platforms:
            problems.append("platforms should be a non-empty list")
        else:
            problems += [f"platform {item!r} is not one of {sorted(PLATFORMS)}"
                         for item in platforms if item not in PLATFORMS]
    if "tags" in manifest:
        tags = manifest["tags"]
        if not isinstance(tags, list):
            problems.append("tags should be a list")
        else:
            problems += [f"tag {item!r} is not an add-on tag" for item in tags
                         if item not in ADDON_TAGS]
    return problems


@pytest.fixture(scope="module")
def manifest():
    with open(MANIFEST, "rb") as f:
        return tomllib.load(f)


@pytest.fixture(scope="module")
def bl_info():
    return bl_info_of(os.path.join(PACKAGE, "__init__.py"))


def test_manifest_is_valid(manifest, bl_info):
    assert manifest_problems(manifest, "manifold_uv", bl_info["version"]) == []


def test_manifest_values(manifest, bl_info):
    assert manifest["id"] == os.path.basename(PACKAGE)
    assert manifest["name"] == bl_info["name"]
    assert manifest["platforms"] == ["linux-x64"]  # it carries a Linux x86-64 native module
    assert manifest["license"] == ["SPDX:GPL-3.0-or-later"]


def test_bl_info(bl_info):
    assert bl_info["name"] == "Manifold UV"
    assert bl_info["blender"] == (3, 4, 0)
    assert bl_info["category"] == "UV"
    assert bl_info["location"] == "View3D > Sidebar > Manifold UV"
    assert bl_info["description"]
    assert len(bl_info["version"]) == 3 and all(isinstance(n, int) for n in bl_info["version"])


def test_zip_name_version_matches(manifest):
    """CMake names the zip manifold_uv-<project version>.zip: the same version."""
    with open(os.path.join(REPO, "CMakeLists.txt")) as f:
        match = re.search(r"project\(\s*manifold_uv\s+VERSION\s+([0-9.]+)", f.read())
    assert match, "CMakeLists.txt has no project(manifold_uv VERSION ...)"
    assert match.group(1) == manifest["version"]


def _broken(manifest, change):
    broken = copy.deepcopy(manifest)
    change(broken)
    return broken


BREAKAGES = {
    "missing id": (lambda m: m.pop("id"), "required key 'id' is missing"),
    "missing tagline": (lambda m: m.pop("tagline"), "required key 'tagline' is missing"),
    "missing license": (lambda m: m.pop("license"), "required key 'license' is missing"),
    "missing maintainer": (lambda m: m.pop("maintainer"), "required key 'maintainer' is missing"),
    "missing blender_version_min": (lambda m: m.pop("blender_version_min"),
                                    "required key 'blender_version_min' is missing"),
    "schema 2": (lambda m: m.update(schema_version="2.0.0"), "schema_version is '2.0.0'"),
    "id with a dash": (lambda m: m.update(id="manifold-uv"), "is not a valid Python identifier"),
    "id a keyword": (lambda m: m.update(id="import"), "is not a valid Python identifier"),
    "id of another package": (lambda m: m.update(id="magic_uv"), "differs from the package"),
    "version of two parts": (lambda m: m.update(version="0.1"), "is not semantic"),
    "version with a v": (lambda m: m.update(version="v0.1.0"), "is not semantic"),
    "version unlike bl_info": (lambda m: m.update(version="0.2.0"), "differs from bl_info"),
    "empty name": (lambda m: m.update(name=" "), "name should be a non-empty string"),
    "long tagline": (lambda m: m.update(tagline="x" * 65), "65 characters, at most 64"),
    "tagline with a period": (lambda m: m.update(tagline="UV maps for any topology."),
                              "no trailing punctuation"),
    "type theme": (lambda m: m.update(type="theme"), "expected 'add-on'"),
    "type addon": (lambda m: m.update(type="addon"), "expected 'add-on'"),
    "blender 4.1": (lambda m: m.update(blender_version_min="4.1.0"), "below 4.2.0"),
    "blender 4.2": (lambda m: m.update(blender_version_min="4.2"), "is not X.Y.Z"),
    "license without SPDX": (lambda m: m.update(license=["GPL-3.0-or-later"]),
                             "is not prefixed 'SPDX:'"),
    "license a string": (lambda m: m.update(license="SPDX:GPL-3.0-or-later"),
                         "license should be a non-empty list"),
    "unknown platform": (lambda m: m.update(platforms=["linux-x86_64"]), "is not one of"),
    "unknown tag": (lambda m: m.update(tags=["Texturing"]), "is not an add-on tag"),
}


@pytest.mark.parametrize("breakage", sorted(BREAKAGES))
def test_broken_manifest_is_rejected(manifest, bl_info, breakage):
    change, words = BREAKAGES[breakage]
    problems = manifest_problems(_broken(manifest, change), "manifold_uv", bl_info["version"])
    assert len(problems) == 1 and words in problems[0], problems


def test_broken_manifest_file_is_rejected(tmp_path, bl_info):
    """A whole file, parsed as Blender would: an unquoted version and a missing key."""
    path = tmp_path / "blender_manifest.toml"
    path.write_text('schema_version = "1.0.0"\nid = "manifold_uv"\nversion = "0.1.0.0"\n'
                    'name = "Manifold UV"\ntagline = "UV maps!"\ntype = "add-on"\n'
                    'blender_version_min = "4.2.0"\nlicense = ["SPDX:GPL-3.0-or-later"]\n')
    with open(path, "rb") as f:
        problems = manifest_problems(tomllib.load(f), "manifold_uv", bl_info["version"])
    assert sorted(problems) == sorted(["required key 'maintainer' is missing",
                                       "version '0.1.0.0' is not semantic (X.Y.Z)",
                                       "tagline ends with '!': no trailing punctuation"])


def _python_files():
    return sorted(os.path.join(PACKAGE, n) for n in os.listdir(PACKAGE) if n.endswith(".py"))


def test_init_imports_nothing_at_module_level():
    with open(os.path.join(PACKAGE, "__init__.py")) as f:
        tree = ast.parse(f.read())
    top = [node for node in tree.body if isinstance(node, (ast.Import, ast.ImportFrom))]
    assert top == [], "__init__.py imports at module level: " + ast.dump(top[0])


def test_imports_inside_the_package_are_relative():
    for path in _python_files():
        with open(path) as f:
            tree = ast.parse(f.read(), path)
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.level == 0:
                assert not (node.module or "").startswith("manifold_uv"), (path, node.lineno)
            elif isinstance(node, ast.Import):
                for alias in node.names:
                    assert not alias.name.startswith("manifold_uv"), (path, node.lineno)


def test_package_imports_without_bpy():
    code = ("import sys, manifold_uv, manifold_uv.native; "
            "assert 'bpy' not in sys.modules; print(manifold_uv.bl_info['name'])")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env=dict(os.environ, PYTHONPATH=os.path.join(REPO, "addon")))
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == "Manifold UV"
