"""Driver of the Blender tests, run from the repository root as

    blender -b --factory-startup --python-exit-code 1 --python blender_tests/run.py [-- NAME...]

It puts <repo>/addon on sys.path, enables the add-on from there with addon_utils, runs the
unittest cases of blender_tests/test_*.py (or only those whose id contains one of NAME),
prints "N passed, N failed" as its last line and exits 1 on any failure. The zip install
(test_zip_install.py) runs in a sub-Blender and needs MANIFOLD_UV_ZIP, the zip's path.
"""
import os
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
ADDON = os.path.join(REPO, "addon")
for folder in (os.path.join(REPO, "tests"), ADDON, HERE):
    if folder not in sys.path:
        sys.path.insert(0, folder)

import addon_utils  # noqa: E402  (Blender's, importable once Blender runs this script)


def _names():
    return sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []


def _selected(suite, names):
    for test in suite:
        if isinstance(test, unittest.TestSuite):
            yield from _selected(test, names)
        elif not names or any(name in test.id() for name in names):
            yield test


class _Result(unittest.TextTestResult):
    """Counts passes itself: a setUpClass error is an error without a test run."""

    passed = 0

    def addSuccess(self, test):
        super().addSuccess(test)
        self.passed += 1


def main():
    module = addon_utils.enable("manifold_uv", default_set=True)
    if module is None or not os.path.abspath(module.__file__).startswith(ADDON + os.sep):
        print("error: could not enable manifold_uv from " + ADDON, file=sys.stderr)
        print("0 passed, 1 failed")
        sys.exit(1)
    loader = unittest.defaultTestLoader
    suite = unittest.TestSuite(_selected(loader.discover(HERE, "test_*.py", HERE), _names()))
    runner = unittest.TextTestRunner(stream=sys.stdout, verbosity=2, resultclass=_Result)
    result = runner.run(suite)
    failed = len(result.failures) + len(result.errors) + len(result.unexpectedSuccesses)
    passed = result.passed
    for test, reason in result.skipped:
        print(f"SKIPPED {test.id()}: {reason}", file=sys.stderr)
    if result.testsRun == 0 and not failed:
        failed = 1
        print("error: no test ran", file=sys.stderr)
    sys.stdout.flush()
    print(f"{passed} passed, {failed} failed")
    sys.stdout.flush()
    sys.exit(1 if failed else 0)


main()
