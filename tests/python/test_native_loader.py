"""manifold_uv.native, the loader of the compiled module: when the module is missing or built
for another Python, the error names the file expected, the versions and the build command.

Each case copies the package's Python files (without any compiled module) to a temporary
folder and imports it there in a fresh /usr/bin/python3, so the real build is not disturbed.
"""
import os
import shutil
import subprocess
import sys
import sysconfig

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PACKAGE = os.path.join(REPO, "addon", "manifold_uv")
RUNNING = "%d.%d" % sys.version_info[:2]

PROBE = """
import manifold_uv.native as native
print(native.is_available())
print(native.missing_reason())
try:
    native.load()
except ImportError as error:
    print("ImportError:", error)
"""


def copy_package(tmp_path, extra_files=()):
    target = tmp_path / "manifold_uv"
    target.mkdir()
    for name in os.listdir(PACKAGE):
        if name.endswith(".py") and not name.startswith("_native"):
            shutil.copy(os.path.join(PACKAGE, name), target / name)
    for name, content in extra_files:
        (target / name).write_bytes(content)
    return target


def probe(tmp_path):
    run = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True,
                         env=dict(os.environ, PYTHONPATH=str(tmp_path)))
    assert run.returncode == 0, run.stderr
    available, reason, raised = run.stdout.strip().split("\n")
    return available, reason, raised


def test_missing_module_names_the_file_and_the_build(tmp_path):
    target = copy_package(tmp_path)
    available, reason, raised = probe(tmp_path)
    assert available == "False"
    expected = os.path.join(str(target), "_native" + sysconfig.get_config_var("EXT_SUFFIX"))
    assert expected.endswith("_native.cpython-311-x86_64-linux-gnu.so")
    assert "expected " + expected in reason
    assert f"Python {RUNNING} runs here" in reason
    assert "No _native module was found" in reason
    assert "cmake --build build -j2 --target _native" in reason
    assert raised == "ImportError: " + reason


def test_module_for_another_python_is_named(tmp_path):
    copy_package(tmp_path, [("_native.cpython-310-x86_64-linux-gnu.so", b"\x7fELF")])
    available, reason, _ = probe(tmp_path)
    assert available == "False"
    assert "_native.cpython-310-x86_64-linux-gnu.so (built for Python 3.10)" in reason
    assert f"Build it from the repository root with Python {RUNNING}" in reason


def test_unloadable_module_reports_the_loader_error(tmp_path):
    name = "_native" + sysconfig.get_config_var("EXT_SUFFIX")
    copy_package(tmp_path, [(name, b"not a shared object")])
    available, reason, _ = probe(tmp_path)
    assert available == "False"
    assert f"{name} (built for Python {RUNNING}), which this Python cannot load" in reason


@pytest.mark.skipif(not os.path.exists(os.path.join(
    PACKAGE, "_native" + sysconfig.get_config_var("EXT_SUFFIX"))), reason="_native is not built")
def test_built_module_loads():
    run = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True,
                         env=dict(os.environ, PYTHONPATH=os.path.join(REPO, "addon")))
    assert run.returncode == 0, run.stderr
    assert run.stdout.split("\n")[:2] == ["True", "None"]
