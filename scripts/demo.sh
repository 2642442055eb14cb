#!/usr/bin/env bash
# The main job on generated and bundled examples: installs and builds as needed, then runs
# Blender in background to write example meshes (Blender primitives as .blend, .glb, .obj,
# .ply; CGAL meshes as .off) and the background batch over them, which writes per file the
# parameterized .blend, a .glb with the baked atlas, a JSON report and a preview PNG into
# build/demo/. Extra arguments are mesh files added to the examples. Exits 0 when every file
# succeeded.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh > build-setup.log 2>&1 || { cat build-setup.log; exit 1; }
exec blender -b --factory-startup --python-exit-code 1 --python scripts/demo_blender.py -- "$@"
