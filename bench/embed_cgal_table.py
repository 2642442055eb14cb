"""The spline surface on CGAL's meshes (issue #6): `manifold-uv embed MESH --json` on every
single-component manifold mesh of the census up to a triangle count, as a Markdown table of
vertex_error_max, distance_max (to OpenSubdiv's limit), the surface's area over the mesh's,
gaussian_rms_difference (already scale-free: ΔK × diagonal², see limit_surface.h) and the fit
seconds. Prints figures; not a test.

    /usr/bin/python3 bench/embed_cgal_table.py [--max-triangles 30000] [--timeout 300] [NAMES...]
"""
import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(REPO, "tests"))
import cgal_data  # noqa: E402

# Meshes the map does not verify or takes minutes on (README "n-holed tori"): left out.
SKIPPED = {"couplingdown.off", "turbine.off", "cheese.off"}


def mesh_area(path):
    """Total area of the mesh's polygons (fan-triangulated), from the OFF file. Read line by
    line: a vertex line may carry colours or normals after its three coordinates, a face line
    a colour after its indices (COFF, NOFF)."""
    with open(path) as f:
        lines = [ln.split("#")[0].split() for ln in f]
    lines = [w for w in lines if w]
    k = 0
    if lines[0][0].upper().endswith("OFF"):
        head = lines[0][1:]
        k = 1
        if not head:
            head = lines[1]
            k = 2
    else:
        head = lines[0]
        k = 1
    nv, nf = int(head[0]), int(head[1])
    V = np.array([[float(x) for x in lines[k + i][:3]] for i in range(nv)])
    area = 0.0
    for words in lines[k + nv:k + nv + nf]:
        n = int(words[0])
        idx = [int(w) for w in words[1:1 + n]]
        for i in range(1, n - 1):
            area += 0.5 * np.linalg.norm(np.cross(V[idx[i]] - V[idx[0]], V[idx[i + 1]] - V[idx[0]]))
    return area


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--max-triangles", type=int, default=30000)
    parser.add_argument("--timeout", type=float, default=300)
    parser.add_argument("--cli", default=os.path.join(REPO, "build", "bin", "manifold-uv"))
    parser.add_argument("names", nargs="*")
    args = parser.parse_args()
    census = cgal_data.census()
    names = args.names or sorted(
        (n for n, r in census.items()
         if n.endswith(".off") and r["components"] == 1 and r["genus"] is not None
         and not r["nonmanifold_edges"] and not r["nonmanifold_vertices"]
         and r["triangles"] <= args.max_triangles and n not in SKIPPED),
        key=lambda n: (census[n]["triangles"], n))
    print("| mesh | kind | triangles | vertex_error_max | distance_max | area / mesh | "
          "gaussian_rms_difference (ΔK·diag²) | fit s |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    under = total = 0
    for name in names:
        path = cgal_data.mesh_path(name)
        start = time.time()
        try:
            p = subprocess.run([args.cli, "embed", path, "--json"], capture_output=True, text=True,
                               timeout=args.timeout)
        except subprocess.TimeoutExpired:
            print(f"| {name} | | {census[name]['triangles']} | timeout {args.timeout:.0f} s | | | | |",
                  flush=True)
            continue
        wall = time.time() - start
        try:
            c = json.loads(p.stdout)["components"][0]
        except (ValueError, KeyError, IndexError):
            print(f"| {name} | | {census[name]['triangles']} | exit {p.returncode} | | | | |",
                  flush=True)
            continue
        kind = f"{c['manifold']} g{c['genus']}"
        if c["area"] is None:
            print(f"| {name} | {kind} | {census[name]['triangles']} | no surface | | | | |",
                  flush=True)
            continue
        total += 1
        o = c["opensubdiv"]
        ok = c["vertex_error_max"] < 1e-2 and o["distance_max"] < 1e-2
        under += ok
        fit = c.get("fit_seconds", wall)
        print(f"| {name} | {kind} | {census[name]['triangles']} | {c['vertex_error_max']:.1e} | "
              f"{o['distance_max']:.1e} | {c['area'] / mesh_area(path):.3f} | "
              f"{o['gaussian_rms_difference']:.2g} | {fit:.2f} |", flush=True)
    print(f"\n{under} of {total} embedded meshes have vertex_error_max and distance_max under 1%.")


if __name__ == "__main__":
    main()
