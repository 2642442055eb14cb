"""Side-by-side benchmark of the map stage against CGAL's Floater map and Blender's unwraps.

    PYTHONPATH=addon /usr/bin/python3 bench/compare_map.py [--sizes 400000,1600000] [--closed]

Disks (bench/disk_meshes.py: a closed CGAL mesh minus one face, midpoint-subdivided): this
project's `manifold-uv map`, CGAL's Mean_value_coordinates_parameterizer_3 (build/bin/
cgal_floater, square border) and Blender's unwrap(method='CONFORMAL'). With --closed, closed CGAL
meshes: this project's atlas against Blender's Smart UV Project. Every process runs under
/usr/bin/time -v (wall time, maximum resident set size); every distortion figure is computed
here from the written UVs, the same way for all methods (INTERFACES.md "Words"). Prints
figures; it is not a test.
"""
import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import disk_meshes  # noqa: E402

ZERO_AREA = 1e-14  # relative to the squared bounding-box diagonal, as kZeroAreaTolerance
CLOSED_MESHES = ["bunny00.off", "armadillo.off", "knot1.off", "elk.off", "rotor_small.off"]


# ---------------------------------------------------------------------------------------------
# Processes


def run(cmd, timeout=3600):
    """(stdout, wall seconds, peak resident MB, CPU seconds) of `cmd` under /usr/bin/time -v."""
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
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited with {proc.returncode}:\n{proc.stderr[-2000:]}")
    return proc.stdout, wall, rss_kb / 1024, cpu


def blender_line(stdout):
    return json.loads(next(line for line in stdout.splitlines() if line.startswith("BENCH "))[6:])


# ---------------------------------------------------------------------------------------------
# Figures


def distortion(V, F, UV):
    """area_rms, conformal_mean, stretch_l2 (Sander et al. 2001: weighted by surface area, as
    the project's distortion.cpp), flipped faces (UV orientation against the majority, zero UV
    area included), of corner UVs UV (m,3,2) on the mesh (V, F)."""
    P = V[F]
    e1, e2 = P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]
    l1 = np.linalg.norm(e1, axis=1)
    cross = np.linalg.norm(np.cross(e1, e2), axis=1)
    mesh_area = cross / 2
    diagonal = np.linalg.norm(V.max(0) - V.min(0))
    keep = mesh_area > ZERO_AREA * diagonal * diagonal
    # The mesh triangle in a frame with corner 0 at the origin and corner 1 on the first axis.
    x = np.zeros((len(F), 2, 2))
    x[:, 0, 0] = l1
    x[:, 0, 1] = np.einsum("ij,ij->i", e2, e1) / np.where(l1 > 0, l1, 1)
    x[:, 1, 1] = cross / np.where(l1 > 0, l1, 1)
    q = np.stack([UV[:, 1] - UV[:, 0], UV[:, 2] - UV[:, 0]], axis=2)  # columns
    signed = np.linalg.det(q) / 2
    x, q, mesh_area, signed = x[keep], q[keep], mesh_area[keep], signed[keep]
    image_area = np.abs(signed)
    j = q @ np.linalg.inv(x)
    frob2 = np.einsum("ijk,ijk->i", j, j)
    det = np.abs(np.linalg.det(j))
    disc = np.sqrt(np.maximum(0, frob2 * frob2 / 4 - det * det))
    s1 = np.sqrt(frob2 / 2 + disc)
    s2 = np.where(s1 > 0, det / np.where(s1 > 0, s1, 1), 0)
    mesh_total, image_total = mesh_area.sum(), image_area.sum()
    with np.errstate(divide="ignore", invalid="ignore"):
        r = (image_area / image_total) / (mesh_area / mesh_total)
        log_r = np.log(r)
        conformal = np.where(s2 > 0, s1 / s2, np.inf)
        per_face = (1 / s1**2 + 1 / s2**2) / 2
    major = 1 if (signed > 0).sum() >= (signed < 0).sum() else -1
    return {
        "area_rms": float(np.sqrt((mesh_area * log_r**2).sum() / mesh_total)),
        "conformal_mean": float((mesh_area * conformal).sum() / mesh_total),
        "stretch_l2": float(np.sqrt(image_total / mesh_total)
                            * np.sqrt((mesh_area * per_face).sum() / mesh_total)),
        "flipped": int((np.sign(signed) != major).sum()),
    }


def seams_and_islands(V, F, UV):
    """(islands, seam length / bounding-box diagonal): faces are joined across an edge whose two
    UV corners coincide on both sides; every other interior edge is a seam."""
    m = len(F)
    a, b = F, np.roll(F, -1, axis=1)  # half-edge k of face f runs F[f,k] -> F[f,k+1]
    ua, ub = UV, np.roll(UV, -1, axis=1)
    a, b, ua, ub = a.ravel(), b.ravel(), ua.reshape(-1, 2), ub.reshape(-1, 2)
    face = np.repeat(np.arange(m), 3)
    # Pair each half-edge with its twin through the sorted undirected key.
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    order = np.lexsort((face, hi, lo))
    lo_s, hi_s = lo[order], hi[order]
    same = (lo_s[:-1] == lo_s[1:]) & (hi_s[:-1] == hi_s[1:])
    h1, h2 = order[:-1][same], order[1:][same]
    extent = max(np.ptp(UV[..., 0]), np.ptp(UV[..., 1]))
    tol = 1e-9 * extent
    # h1 runs a->b, its twin h2 runs b->a: corner a of h1 must match corner b of h2 and so on.
    joined = (np.abs(ua[h1] - ub[h2]).max(1) <= tol) & (np.abs(ub[h1] - ua[h2]).max(1) <= tol)
    length = np.linalg.norm(V[a[h1]] - V[b[h1]], axis=1)
    diagonal = np.linalg.norm(V.max(0) - V.min(0))
    seam = float(length[~joined].sum() / diagonal)
    parent = np.arange(m)

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for f1, f2 in zip(face[h1[joined]].tolist(), face[h2[joined]].tolist()):
        r1, r2 = find(f1), find(f2)
        if r1 != r2:
            parent[max(r1, r2)] = min(r1, r2)
    islands = sum(1 for i in range(m) if find(i) == i)
    return islands, seam


# ---------------------------------------------------------------------------------------------
# Methods


def ours(binary, mesh, work, repeats):
    """Timing runs (no output written; the fastest of `repeats` counts, the machine being
    shared), then a run with --out for the atlas UVs."""
    best = None
    for _ in range(repeats):
        stdout, wall, mb, cpu = run([binary, "map", mesh, "--json"])
        report = json.loads(stdout)
        if best is None or report["seconds"] < best[0]["seconds"]:
            best = report, wall, mb, cpu
    report, wall, mb, cpu = best
    prefix = os.path.join(work, "ours_" + os.path.splitext(os.path.basename(mesh))[0])
    run([binary, "map", mesh, "--json", "--out", prefix])
    V, F, UV = disk_meshes.read_obj(prefix + ".obj")
    return report, wall, mb, cpu, (V, F, UV)


def cgal(binary, mesh, work):
    out = os.path.join(work, "cgal_" + os.path.splitext(os.path.basename(mesh))[0] + ".obj")
    stdout, wall, mb, cpu = run([binary, mesh, out, "square"])
    report = json.loads(stdout)
    return report, wall, mb, cpu, disk_meshes.read_obj(out)


def blender(mesh, work, method):
    out = os.path.join(work, f"blender_{method}_" + os.path.splitext(os.path.basename(mesh))[0]
                       + ".npy")
    stdout, wall, mb, cpu = run(["blender", "-b", "--factory-startup", "--python",
                            os.path.join(HERE, "blender_unwrap.py"), "--", mesh, out, method])
    report = blender_line(stdout)
    V, F = disk_meshes.read_off(mesh)
    return report, wall, mb, cpu, (V, F, np.load(out).reshape(-1, 3, 2))


# ---------------------------------------------------------------------------------------------
# Tables


def table(header, rows):
    widths = [max(len(str(r[i])) for r in [header] + rows) for i in range(len(header))]
    lines = ["  ".join(str(c).rjust(w) if k else str(c).ljust(w)
                       for k, (c, w) in enumerate(zip(r, widths))) for r in [header] + rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def disks(args, work):
    rows = []
    for size in args.sizes:
        mesh = disk_meshes.disk_path(args.data, args.base, size)
        triangles = len(disk_meshes.read_off(mesh)[1])
        print(f"# disk {os.path.basename(mesh)}: {triangles} triangles", flush=True)
        results = []
        report, wall, mb, cpu, (V, F, UV) = ours(args.manifold_uv, mesh, work, args.repeats)
        component = report["components"][0]
        d = distortion(V, F, UV)
        print(f"#   ours: JSON {json.dumps(component['distortion'])}", flush=True)
        results.append(("manifold-uv map", report["seconds"], wall, cpu, mb, d,
                        seams_and_islands(V, F, UV)[0]))
        if os.path.exists(args.cgal):
            try:
                report, wall, mb, cpu, (V, F, UV) = cgal(args.cgal, mesh, work)
                results.append(("CGAL Floater MVC (square)", report["seconds"], wall, cpu, mb,
                                distortion(V, F, UV), seams_and_islands(V, F, UV)[0]))
                print(f"#   cgal: {json.dumps(report)}", flush=True)
            except RuntimeError as error:
                print(f"#   cgal failed: {error}", flush=True)
        else:
            print(f"#   cgal: {args.cgal} is not built (CGAL not found by CMake)", flush=True)
        if not args.no_blender:
            report, wall, mb, cpu, (V, F, UV) = blender(mesh, work, "conformal")
            results.append(("Blender unwrap CONFORMAL", report["seconds"], wall, cpu, mb,
                            distortion(V, F, UV), seams_and_islands(V, F, UV)[0]))
            print(f"#   blender: {json.dumps(report)}", flush=True)
        base, base_cpu = results[0][1], results[0][3]
        for name, seconds, wall, cpu, mb, d, islands in results:
            rows.append([name, triangles, f"{seconds:.2f}", f"{wall:.2f}", f"{cpu:.2f}",
                         f"{mb:.0f}", f"{seconds / base:.1f}", f"{cpu / base_cpu:.1f}",
                         f"{d['area_rms']:.4f}",
                         f"{d['conformal_mean']:.4f}", f"{d['stretch_l2']:.4g}",
                         d["flipped"], islands])
    return table(["method", "triangles", "seconds", "wall s", "CPU s", "peak MB", "x ours",
                  "x ours CPU", "area_rms",
                  "conformal_mean", "stretch_l2", "flipped", "islands"], rows)


def closed(args, work):
    import cgal_data
    rows = []
    for name in args.closed_meshes:
        mesh = cgal_data.mesh_path(name)
        V0, F0 = disk_meshes.read_off(mesh)
        print(f"# closed {name}: {len(F0)} triangles", flush=True)
        report, wall, mb, _, (V, F, UV) = ours(args.manifold_uv, mesh, work, args.repeats)
        component = report["components"][0]
        islands, seam = seams_and_islands(V, F, UV)
        d = distortion(V, F, UV)
        rows.append([name, len(F0), "manifold-uv map", component["manifold"],
                     f"{report['seconds']:.2f}", f"{wall:.2f}", f"{mb:.0f}",
                     f"{report['atlas']['islands']}/{islands}", f"{seam:.2f}",
                     f"{d['conformal_mean']:.4f}",
                     f"{component['distortion']['conformal_mean']:.4f}", d["flipped"]])
        if not args.no_blender:
            report, wall, mb, _, (V, F, UV) = blender(mesh, work, "smart")
            islands, seam = seams_and_islands(V, F, UV)
            d = distortion(V, F, UV)
            rows.append([name, len(F0), "Blender Smart UV Project", "-",
                         f"{report['seconds']:.2f}", f"{wall:.2f}", f"{mb:.0f}", f"-/{islands}",
                         f"{seam:.2f}", f"{d['conformal_mean']:.4f}", "-", d["flipped"]])
    return table(["mesh", "triangles", "method", "manifold", "seconds", "wall s", "peak MB",
                  "islands json/uv", "seam/diag", "conformal_mean uv", "conformal_mean json",
                  "flipped"], rows)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="400000",
                        help="comma-separated minimum disk triangle counts (default 400000)")
    parser.add_argument("--base", default=disk_meshes.DEFAULT_BASE,
                        help="closed genus-0 CGAL mesh the disks are cut from")
    parser.add_argument("--closed", action="store_true",
                        help="also compare atlases of closed meshes with Smart UV Project")
    parser.add_argument("--closed-meshes", default=",".join(CLOSED_MESHES))
    parser.add_argument("--no-disks", action="store_true", help="skip the disk table")
    parser.add_argument("--no-blender", action="store_true")
    parser.add_argument("--repeats", type=int, default=3,
                        help="runs of ours per mesh, the fastest counts (default 3)")
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--data", default=None, help="folder for the disk meshes "
                        "(default BUILD/bench_data)")
    args = parser.parse_args()
    args.sizes = [int(s) for s in args.sizes.split(",") if s]
    args.closed_meshes = [s for s in args.closed_meshes.split(",") if s]
    args.data = args.data or os.path.join(args.build, "bench_data")
    args.manifold_uv = os.path.join(args.build, "bin", "manifold-uv")
    args.cgal = os.path.join(args.build, "bin", "cgal_floater")
    print(f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, {platform.node()}, "
          f"{os.cpu_count()} cores, {platform.processor() or platform.machine()}, load average "
          f"{os.getloadavg()[0]:.1f}", flush=True)
    with tempfile.TemporaryDirectory(prefix="compare_map_") as work:
        outputs = []
        if not args.no_disks:
            outputs.append("Disks: seconds = the method's own timing (ours: JSON \"seconds\"; "
                           "CGAL: parameterize(); Blender: the unwrap operator); wall s and peak "
                           "MB: the whole process\n" + disks(args, work))
        if args.closed:
            outputs.append("Closed meshes: islands json/uv = the atlas's count / connected UV "
                           "islands; conformal_mean uv = of the written UVs, json = ours against "
                           "the canonical surface\n" + closed(args, work))
    print("\n\n".join(outputs))
    print(f"# load average at the end {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
