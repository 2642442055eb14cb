#!/usr/bin/env bash
# Runs every test: C++ (GoogleTest under CTest), Python (pytest under Debian's interpreter)
# and Blender (inside blender -b). Installs and builds first where needed. Exits non-zero if
# any tier fails; every tier runs even when an earlier one failed.
set -uo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh || exit 1

status=0
echo "== C++ tests"
ctest --test-dir build --output-on-failure -j2 || status=1
echo "== Python tests"
/usr/bin/python3 -m pytest -q tests/python || status=1
echo "== Blender tests"
MANIFOLD_UV_ZIP="$(ls build/manifold_uv-*.zip)" \
  blender -b --factory-startup --python-exit-code 1 --python blender_tests/run.py || status=1
exit $status
