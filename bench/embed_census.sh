#!/bin/bash
# `manifold-uv embed MESH --json` on every CGAL mesh of the census up to 30,000 triangles (120 s
# timeout each): OUT/<mesh>.json, OUT/<mesh>.err and OUT/rc (mesh, triangles, exit status, wall
# seconds per line). Prints figures; not a test. Usage: bench/embed_census.sh [OUT]
set -u
cd "$(dirname "$0")/.."
OUT=${1:-build/embed_census}
mkdir -p "$OUT"
: > "$OUT/rc"
M=$(/usr/bin/python3 -c "import sys; sys.path.insert(0, 'tests'); import cgal_data; print(cgal_data.meshes_dir())")
grep -v '^#' ../shared/data/cgal_meshes_census.tsv | while IFS=$'\t' read -r name V T rest; do
  [ -f "$M/$name" ] && [ "$T" -le 30000 ] || continue
  start=$(date +%s.%N)
  timeout 120 build/bin/manifold-uv embed "$M/$name" --json > "$OUT/$name.json" 2> "$OUT/$name.err"
  rc=$?
  echo "$name $T $rc $(echo "$(date +%s.%N) - $start" | bc)" >> "$OUT/rc"
done
