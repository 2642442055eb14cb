"""Loader of the compiled module `manifold_uv._native`, with a message naming what is missing.

The module is built by CMake into this folder. When it is absent, or built for another Python
than the one running (Blender embeds its own), load() says which file it expected, which
files it found and how to build the right one.
"""
import glob
import importlib
import os
import sys
import sysconfig

HERE = os.path.dirname(os.path.abspath(__file__))
MODULE = "_native"
BUILD_COMMAND = ("cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && "
                 "cmake --build build -j2 --target _native")

_module = None


def expected_path():
    """Where the module for the running interpreter must be."""
    suffix = sysconfig.get_config_var("EXT_SUFFIX") or ".so"
    return os.path.join(HERE, MODULE + suffix)


def _found_builds():
    return sorted(os.path.basename(p) for p in glob.glob(os.path.join(HERE, MODULE + ".*"))
                  if p.endswith((".so", ".pyd")))


def _tag_version(filename):
    """'3.10' from '_native.cpython-310-x86_64-linux-gnu.so', None when there is no tag."""
    for part in filename.split("."):
        if part.startswith("cpython-"):
            digits = part.split("-")[1]
            return digits[0] + "." + digits[1:]
    return None


def _explain(error):
    running = "%d.%d" % sys.version_info[:2]
    lines = ["manifold_uv's native module is not available: expected " + expected_path() +
             " (Python " + running + " runs here, " + sys.version.split()[0] + ")."]
    found = _found_builds()
    if found:
        versions = ", ".join(
            "%s (built for Python %s)" % (name, _tag_version(name) or "unknown")
            for name in found)
        lines.append("Found " + versions + ", which this Python cannot load: " + str(error) + ".")
    else:
        lines.append("No _native module was found in " + HERE + ".")
    lines.append("Build it from the repository root with Python " + running + ": " + BUILD_COMMAND)
    return " ".join(lines)


def load():
    """The compiled module; raises ImportError with the message above when it cannot load."""
    global _module
    if _module is None:
        try:
            _module = importlib.import_module("." + MODULE, __package__)
        except ImportError as error:
            raise ImportError(_explain(error)) from error
    return _module


def is_available():
    try:
        load()
    except ImportError:
        return False
    return True


def missing_reason():
    """None when the module loads, else the sentence load() would raise."""
    try:
        load()
    except ImportError as error:
        return str(error)
    return None
