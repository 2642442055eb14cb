"""Disk meshes for bench/compare_map.py, and the mesh I/O the benchmark shares.

A disk is made from a closed genus-0 CGAL mesh by removing its first face and
midpoint-subdividing (1 to 4, new vertices at edge midpoints, so the surface does not move)
until it has at least the asked number of triangles. Everything is deterministic: the same
base mesh and size give the same file, byte for byte.

    /usr/bin/python3 bench/disk_meshes.py OUT_DIR [--base bear.off] [--sizes 400000,1600000]
"""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tests"))
import cgal_data  # noqa: E402

# bear.off has 27648 triangles: 27647 · 4² = 442,352 and · 4³ = 1,769,408, just above 400k and
# 1.6M (bunny00.off, 75,408 triangles, would jump from 301k to 1.2M).
DEFAULT_BASE = "bear.off"


def read_off(path):
    """V (n,3) float64, F (m,3) int64 of a triangle OFF file."""
    with open(path) as f:
        tokens = f.read().split()
    if not tokens or not tokens[0].endswith("OFF"):
        raise ValueError(f"{path}: not an OFF file (first token {tokens[:1]})")
    nv, nf = int(tokens[1]), int(tokens[2])
    start = 4
    V = np.array(tokens[start:start + 3 * nv], dtype=np.float64).reshape(nv, 3)
    rest = np.array(tokens[start + 3 * nv:start + 3 * nv + 4 * nf], dtype=np.int64)
    if rest.size != 4 * nf or np.any(rest.reshape(nf, 4)[:, 0] != 3):
        raise ValueError(f"{path}: only triangle OFF files are supported")
    return V, rest.reshape(nf, 4)[:, 1:].copy()


def read_obj(path):
    """V (n,3), F (m,3) vertex indices, UV (m,3,2) per corner (None without vt), triangle OBJ."""
    v, vt, f = [], [], []
    with open(path) as file:
        for line in file:
            if line.startswith("v "):
                v.append(line[2:])
            elif line.startswith("vt "):
                vt.append(line[3:])
            elif line.startswith("f "):
                f.append(line[2:].replace("/", " ", 2).replace("/", " ", 2))
    V = np.array(" ".join(v).split(), dtype=np.float64).reshape(-1, 3)
    face_tokens = [row.split() for row in f]
    if any(len(t) not in (3, 6, 9) for t in face_tokens):
        raise ValueError(f"{path}: only triangle faces are supported")
    per_corner = len(face_tokens[0]) // 3
    raw = np.array(" ".join(f).split(), dtype=np.int64).reshape(len(f), 3, per_corner)
    F = raw[:, :, 0] - 1
    UV = None
    if vt and per_corner >= 2:
        T = np.array(" ".join(line.split()[0] + " " + line.split()[1] for line in vt).split(),
                     dtype=np.float64).reshape(-1, 2)
        UV = T[raw[:, :, 1] - 1]
    return V, F, UV


def write_off(path, V, F):
    with open(path, "w") as f:
        f.write(f"OFF\n{len(V)} {len(F)} 0\n")
        np.savetxt(f, V, fmt="%.17g")
        np.savetxt(f, np.hstack([np.full((len(F), 1), 3), F]), fmt="%d")


def write_obj(path, V, F):
    with open(path, "w") as f:
        np.savetxt(f, V, fmt="v %.17g %.17g %.17g")
        np.savetxt(f, F + 1, fmt="f %d %d %d")


def subdivide(V, F):
    """One 1-to-4 midpoint subdivision; edge midpoints numbered in sorted edge order."""
    edges = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    keys = np.sort(edges, axis=1)
    unique, inverse = np.unique(keys, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    mid = (V[unique[:, 0]] + V[unique[:, 1]]) / 2
    m = len(F)
    e01, e12, e20 = (inverse[i * m:(i + 1) * m] + len(V) for i in range(3))
    a, b, c = F[:, 0], F[:, 1], F[:, 2]
    F2 = np.concatenate([np.stack([a, e01, e20], 1), np.stack([e01, b, e12], 1),
                         np.stack([e20, e12, c], 1), np.stack([e01, e12, e20], 1)])
    return np.vstack([V, mid]), F2


def make_disk(base, triangles):
    """(V, F) of the disk cut from CGAL mesh `base`, subdivided to >= `triangles`."""
    V, F = read_off(cgal_data.mesh_path(base))
    F = F[1:]
    while len(F) < triangles:
        V, F = subdivide(V, F)
    return V, F


def disk_path(folder, base, triangles):
    """The OFF path of a disk (an OBJ with the same stem is written beside it), made once."""
    stem = os.path.join(folder, f"disk_{os.path.splitext(base)[0]}_{triangles}")
    if not (os.path.exists(stem + ".off") and os.path.exists(stem + ".obj")):
        os.makedirs(folder, exist_ok=True)
        V, F = make_disk(base, triangles)
        write_off(stem + ".off.part", V, F)
        write_obj(stem + ".obj.part", V, F)
        os.replace(stem + ".off.part", stem + ".off")
        os.replace(stem + ".obj.part", stem + ".obj")
    return stem + ".off"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out_dir")
    parser.add_argument("--base", default=DEFAULT_BASE, help="closed genus-0 CGAL mesh")
    parser.add_argument("--sizes", default="400000", help="comma-separated minimum triangles")
    args = parser.parse_args()
    for size in (int(s) for s in args.sizes.split(",")):
        print(disk_path(args.out_dir, args.base, size))


if __name__ == "__main__":
    main()
