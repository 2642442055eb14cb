#!/bin/sh
# Builds the add-on zip and runs every Blender test, the zip install included:
#   blender_tests/run.sh [BUILD_DIR]      (BUILD_DIR defaults to build/, configured already)
# Exit status 0 when every test passed.
set -eu
repo=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$repo/build}
cmake --build "$build" -j2 --target addon_zip
version=$(sed -n 's/^version = "\(.*\)"$/\1/p' "$repo/addon/manifold_uv/blender_manifest.toml")
MANIFOLD_UV_ZIP="$build/manifold_uv-$version.zip"
export MANIFOLD_UV_ZIP
exec blender -b --factory-startup --python-exit-code 1 --python "$repo/blender_tests/run.py"
