"""The installable zip (build/manifold_uv-<version>.zip, CMake target addon_zip) installs into
an empty user scripts folder with Blender's own addon_install and works from there."""
import os
import subprocess
import sys
import tempfile
import unittest
import zipfile

import bpy

HERE = os.path.dirname(os.path.abspath(__file__))
ARCHIVE = os.environ.get("MANIFOLD_UV_ZIP")
if ARCHIVE is None:
    print("\n*** MANIFOLD_UV_ZIP is not set: the zip install test is SKIPPED. Build the zip "
          "with `cmake --build build --target addon_zip` and set "
          "MANIFOLD_UV_ZIP=build/manifold_uv-<version>.zip ***\n", file=sys.stderr)


@unittest.skipIf(ARCHIVE is None, "MANIFOLD_UV_ZIP is not set (the zip install is not tested)")
class ZipInstallTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        # Set but wrong (empty, or the zip was not built) is a failure, not a skip.
        if not os.path.isfile(ARCHIVE):
            raise AssertionError(f"MANIFOLD_UV_ZIP={ARCHIVE!r} is not a file: build it with "
                                 "`cmake --build build --target addon_zip`")

    def test_zip_holds_the_package(self):
        with zipfile.ZipFile(ARCHIVE) as archive:
            names = archive.namelist()
        for name in ("__init__.py", "core.py", "native.py", "mesh_io.py", "operators.py",
                     "panels.py", "properties.py", "blender_manifest.toml"):
            self.assertIn("manifold_uv/" + name, names)
        self.assertTrue(any(n.startswith("manifold_uv/_native.cpython-311-") for n in names),
                        names)
        self.assertFalse([n for n in names if "__pycache__" in n or n.endswith(".pyc")])
        self.assertTrue(all(n.startswith("manifold_uv/") for n in names), names)

    def test_install_enable_and_analyze(self):
        with tempfile.TemporaryDirectory(prefix="manifold_uv_scripts_") as scripts:
            env = dict(os.environ, BLENDER_USER_SCRIPTS=scripts,
                       MANIFOLD_UV_ZIP=os.path.abspath(ARCHIVE))
            # The repository's copy must not shadow the installed one.
            env.pop("PYTHONPATH", None)
            run = subprocess.run(
                [bpy.app.binary_path, "-b", "--factory-startup", "--python-exit-code", "1",
                 "--python", os.path.join(HERE, "zip_session.py")],
                env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                timeout=300)
            self.assertEqual(run.returncode, 0, run.stdout)
            self.assertIn("ZIP_SESSION_OK", run.stdout)
            installed = os.path.join(scripts, "addons", "manifold_uv")
            self.assertTrue(os.path.isfile(os.path.join(installed, "blender_manifest.toml")))
            self.assertTrue([n for n in os.listdir(installed) if n.startswith("_native.")])


if __name__ == "__main__":
    unittest.main()
