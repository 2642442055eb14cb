"""Run by test_zip_install.py in a fresh Blender whose BLENDER_USER_SCRIPTS is a temporary
folder: installs the zip MANIFOLD_UV_ZIP as a user would, enables it, analyses an ico sphere.
Any failure raises, which --python-exit-code 1 turns into exit status 1."""
import os
import sys

import addon_utils
import bpy

archive = os.environ["MANIFOLD_UV_ZIP"]
addons = os.path.join(os.environ["BLENDER_USER_SCRIPTS"], "addons")
assert "manifold_uv" not in sys.modules, "manifold_uv was imported before the install"
assert bpy.utils.user_resource('SCRIPTS', path="addons") == addons, \
    bpy.utils.user_resource('SCRIPTS', path="addons")

assert bpy.ops.preferences.addon_install(filepath=archive, overwrite=True) == {'FINISHED'}
module = addon_utils.enable("manifold_uv", default_set=True)
assert module is not None, "addon_utils.enable('manifold_uv') failed"
where = os.path.abspath(module.__file__)
assert where == os.path.join(addons, "manifold_uv", "__init__.py"), where

for obj in list(bpy.data.objects):
    bpy.data.objects.remove(obj)
bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=3)
assert bpy.ops.manifold_uv.analyze() == {'FINISHED'}
entries = list(bpy.context.scene.manifold_uv.results)
assert len(entries) == 1, len(entries)
entry = entries[0]
found = (entry.object_name, entry.genus, entry.manifold, entry.boundary_loops, entry.vertices,
         entry.faces)
assert found == ("Icosphere", 0, "sphere", 0, 162, 320), found
native_file = os.path.abspath(sys.modules["manifold_uv._native"].__file__)
assert native_file.startswith(os.path.join(addons, "manifold_uv") + os.sep), native_file
print("ZIP_SESSION_OK", where, native_file)
