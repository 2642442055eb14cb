#!/usr/bin/env bash
# Bounded fuzzing of the three mesh readers: scripts/fuzz.sh [SECONDS, default 60].
# Configures build-fuzz/ with clang, builds fuzz_obj, fuzz_off and fuzz_ply (libFuzzer with
# AddressSanitizer and UndefinedBehaviorSanitizer), runs each for SECONDS seeded from
# tests/data/fuzz/<format>/seeds and .../regressions, and exits non-zero if any target crashed.
# A crashing input lands in build-fuzz/crashes/<format>/: fix the reader, then copy the input
# into tests/data/fuzz/<format>/regressions/ where test_io replays it.
set -euo pipefail

seconds=${1:-60}
if ! [[ $seconds =~ ^[0-9]+$ ]] || [[ $seconds -eq 0 ]]; then
  echo "usage: scripts/fuzz.sh [SECONDS]  (a positive whole number, default 60)" >&2
  exit 2
fi
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$root/build-fuzz

mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=None \
  -DMANIFOLD_UV_FUZZ=ON -DMANIFOLD_UV_PYTHON=OFF -DMANIFOLD_UV_TESTS=OFF >"$build/configure.log" \
  || { cat "$build/configure.log" >&2; exit 1; }
cmake --build "$build" -j2 --target fuzz_obj fuzz_off fuzz_ply

status=0
for format in obj off ply; do
  corpus=$build/corpus/$format
  crashes=$build/crashes/$format
  mkdir -p "$corpus" "$crashes"
  seeds=("$root/tests/data/fuzz/$format/seeds")
  [[ -d $root/tests/data/fuzz/$format/regressions ]] &&
    seeds+=("$root/tests/data/fuzz/$format/regressions")
  echo "== fuzz_$format for ${seconds}s"
  # -rss_limit_mb: a reader must not allocate gigabytes from a small file.
  if ! "$build/bin/fuzz_$format" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=1024 \
      -max_len=16384 -dict="$root/native/fuzz/$format.dict" -artifact_prefix="$crashes/" \
      -print_final_stats=1 "$corpus" "${seeds[@]}" 2>"$build/fuzz_$format.log"; then
    echo "fuzz_$format FAILED: see $build/fuzz_$format.log and $crashes/" >&2
    tail -n 40 "$build/fuzz_$format.log" >&2
    status=1
  fi
  grep -E "^#[0-9]+.*DONE|stat::number_of_executed_units|stat::peak_rss_mb" \
    "$build/fuzz_$format.log" || true
done
exit $status
