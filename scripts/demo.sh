#!/usr/bin/env bash
# The main job on generated and bundled examples: installs and builds as needed, then runs
# Blender in background mode with the add-on, analyses the examples and prints the report.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh > build-setup.log 2>&1 || { cat build-setup.log; exit 1; }
exec blender -b --factory-startup --python-exit-code 1 --python scripts/demo_blender.py -- "$@"
