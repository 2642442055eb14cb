"""The map benchmark's n-holed torus row (issue #5, item 5): CGAL's genus-3 refined_elephant
(~90k faces) end to end through `manifold-uv map`, under /usr/bin/time -v.

    PYTHONPATH=addon /usr/bin/python3 bench/n_torus_map.py [names...] [--mesh refined_elephant.off] [--all]

--all runs every closed orientable CGAL mesh of genus 2 to 11 (and double-torus-3-holes,
capped), one row each, smallest first; --timeout bounds each run. Prints one row per mesh:
triangles, the map's own seconds, wall seconds, peak MB, bijective, flipped
faces, loops' length and the hyperbolic distortion figures, and the loops stage alone
(canonical_schema through build/bin/bench_canonical_schema: refined triangles, CPU seconds;
CPU is the figure to compare on a shared machine). It is not a test.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, "tests"))
import cgal_data  # noqa: E402


def run(cmd, timeout=3600):
    """(stdout, wall seconds, peak MB, CPU seconds); exit status 3 (a map not verified bijective) is a
    result here, not an error."""
    with tempfile.NamedTemporaryFile("r", suffix=".time") as log:
        start = time.perf_counter()
        proc = subprocess.run(["/usr/bin/time", "-v", "-o", log.name] + cmd, capture_output=True,
                              text=True, timeout=timeout)
        wall = time.perf_counter() - start
        lines = log.read().splitlines()
        rss_kb = next((int(line.split(":")[1]) for line in lines
                       if "Maximum resident set size" in line), 0)
        cpu = sum(float(line.split(":")[1]) for line in lines
                  if "User time" in line or "System time" in line)
    if proc.returncode not in (0, 3):
        raise RuntimeError(f"{' '.join(cmd)} exited with {proc.returncode}:\n{proc.stderr[-2000:]}")
    return proc.stdout, wall, rss_kb / 1024, cpu


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("meshes", nargs="*",
                        help="mesh names, with or without .off (e.g. couplingdown turbine)")
    parser.add_argument("--mesh", default="refined_elephant.off", help="one mesh, without names")
    parser.add_argument("--all", action="store_true", help="every CGAL mesh of genus 2 to 11")
    parser.add_argument("--timeout", type=float, default=3600, help="seconds per mesh")
    parser.add_argument("--binary", default=os.path.join(ROOT, "build", "bin", "manifold-uv"))
    parser.add_argument("--loops-binary",
                        default=os.path.join(ROOT, "build", "bin", "bench_canonical_schema"),
                        help="the loops stage alone (skipped when missing)")
    parser.add_argument("--skip", nargs="*", default=[], help="mesh files to leave out")
    args = parser.parse_args()
    census = cgal_data.census()
    meshes = [n if n.endswith(".off") else n + ".off" for n in args.meshes] or [args.mesh]
    if args.all:
        meshes = sorted((n for n, r in census.items()
                         if n.endswith(".off") and r["components"] == 1 and r["genus"] is not None
                         and 2 <= r["genus"] <= 11 and not r["nonmanifold_edges"]
                         and not r["nonmanifold_vertices"]
                         and (r["boundary_loops"] == 0 or n == "double-torus-3-holes.off")),
                        key=lambda n: census[n]["triangles"])
    if args.skip:
        meshes = [m for m in meshes if m not in args.skip]
    for mesh in meshes:
        try:
            row(args, census, mesh)
        except RuntimeError as error:  # the map stage refused the mesh: a result, one row
            print(f"{mesh}\ttriangles {census[mesh]['triangles']}\tgenus {census[mesh]['genus']}"
                  f"\terror {str(error).splitlines()[-1]}", flush=True)
        except subprocess.TimeoutExpired:
            print(f"{mesh}\ttriangles {census[mesh]['triangles']}\tgenus {census[mesh]['genus']}"
                  f"\ttimeout {args.timeout:.0f}", flush=True)


def loops_stage(args, mesh):
    """' loops_refined N loops_cpu S' from bench_canonical_schema, or '' without it."""
    if not os.path.exists(args.loops_binary):
        return ""
    out = subprocess.run([args.loops_binary, cgal_data.mesh_path(mesh)], capture_output=True,
                         text=True, timeout=args.timeout, check=True).stdout
    fields = dict(f.split(" ", 1) for f in out.strip().split("\t")[1:])
    return f"\tloops_refined {fields['refined']}\tloops_cpu {fields['cpu']}"


def row(args, census, mesh):
    loops = loops_stage(args, mesh)
    stdout, wall, mb, cpu = run([args.binary, "map", cgal_data.mesh_path(mesh), "--json"],
                           timeout=args.timeout)
    report = json.loads(stdout)
    triangles = census[mesh]["triangles"]

    def f(x):
        return "-" if x is None else f"{x:.3f}"

    for c in report["components"]:
        d = c["distortion"]
        print(f"{mesh}\ttriangles {triangles}\tgenus {c['genus']}\tseconds {report['seconds']:.2f}"
              f"\twall {wall:.2f}\tcpu {cpu:.2f}\tpeak_mb {mb:.0f}\tbijective {c['bijective']}"
              f"\tflipped {c['flipped_faces']}\twithout_chart {c['faces_without_chart']}"
              f"\tloops_length {f(c.get('loops_length'))}\tarea_rms {f(d['area_rms'])}"
              f"\tconformal_mean {f(d['conformal_mean'])}\tstretch_l2 {f(d['stretch_l2'])}"
              f"{loops}\tfailure {c.get('failure', '')}", flush=True)


if __name__ == "__main__":
    main()
