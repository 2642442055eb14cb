"""Benchmark of the distributed batch (issue 9): files per minute with 1 and 2 Dask workers on
this machine, beside the serial batch, and the scheduler's overhead per file.

    PYTHONPATH=addon /usr/bin/python3 bench/bench_cluster.py [--files 8] [--trivial 400] \
        [--blender blender] [--size 64]

Real files: the first --files small CGAL meshes (tests/cgal_data.py) through job.run_file
(Blender in background, atlas and preview of --size pixels), serially and by run_on_cluster on a
LocalCluster of 1 and 2 worker processes; the cluster times include starting the cluster.
Overhead: run_on_cluster on a LocalCluster of 2 workers with a task that does nothing, for 1
file and for --trivial files; (T(n) - T(1)) / (n - 1) is what the scheduler costs per file
(submission, scheduling, the result's round trip, the progress bar). Prints figures; not a test.
"""
import argparse
import io
import os
import platform
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "addon"))
sys.path.insert(0, os.path.join(ROOT, "tests"))

import cgal_data  # noqa: E402
from manifold_uv.batch import cluster, job  # noqa: E402

# Small CGAL meshes the map handles (spheres, disks, a torus), smallest first.
MESHES = ["beam.off", "cheese-box.off", "corner.off", "corner_poly.off", "cross.off",
          "corner_with_hole.off", "corner_tris_with_hole.off", "P.off", "blob.off",
          "blob-closed.off", "cactus.off", "cow.off"]


def nothing(path, out_dir, blender):
    """The trivial task: a record, no work."""
    return {"file": path, "ok": True, "error": None, "seconds": 0.0}


def timed(function):
    start = time.perf_counter()
    result = function()
    return result, time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--files", type=int, default=8)
    parser.add_argument("--trivial", type=int, default=400)
    parser.add_argument("--blender", default=os.environ.get("MANIFOLD_UV_BLENDER", "blender"))
    parser.add_argument("--size", type=int, default=64)
    args = parser.parse_args()
    if not 1 <= args.files <= len(MESHES):
        parser.error(f"--files should be between 1 and {len(MESHES)}")
    if args.trivial < 2:
        parser.error("--trivial should be at least 2")
    files = [cgal_data.mesh_path(name) for name in MESHES[:args.files]]
    options = {"texture_size": args.size, "render_size": args.size}
    print(f"# {platform.node()}: {os.cpu_count()} cores, {len(files)} CGAL meshes, "
          f"atlas and preview {args.size} px")

    with tempfile.TemporaryDirectory() as scratch:
        def folder(name):
            path = os.path.join(scratch, name)
            os.makedirs(path)
            return path

        out = folder("serial")
        records, seconds = timed(lambda: [job.run_file(p, out, args.blender, **options)
                                          for p in files])
        ok = sum(r["ok"] for r in records)
        print(f"serial         {seconds:7.1f} s  {60 * len(files) / seconds:6.1f} files/min  "
              f"({ok}/{len(files)} ok)")
        for workers in (1, 2):
            out = folder(f"workers{workers}")
            records, seconds = timed(lambda: cluster.run_on_cluster(
                files, out, args.blender, workers=workers, options=options,
                progress=io.StringIO()))
            ok = sum(r["ok"] for r in records)
            print(f"{workers} worker{'s' if workers > 1 else ' '}      {seconds:7.1f} s  "
                  f"{60 * len(files) / seconds:6.1f} files/min  ({ok}/{len(files)} ok)")

        out = folder("trivial")
        many = [os.path.join(out, f"f{i}.off") for i in range(args.trivial)]
        _, one = timed(lambda: cluster.run_on_cluster(many[:1], out, "", workers=2,
                                                      task=nothing, progress=io.StringIO()))
        _, all_ = timed(lambda: cluster.run_on_cluster(many, out, "", workers=2, task=nothing,
                                                       progress=io.StringIO()))
        per_file = (all_ - one) / (args.trivial - 1)
        print(f"trivial task   1 file {one:.2f} s (cluster start and stop), {args.trivial} "
              f"files {all_:.2f} s: scheduler overhead {1000 * per_file:.1f} ms per file")


if __name__ == "__main__":
    main()
