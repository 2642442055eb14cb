"""Meshes with known topology, generated with numpy for the Python and Blender tests."""
import numpy as np


def quad_grid(nu, nv, wrap_u=False, wrap_v=False, twist=False):
    """(V, (loop_vertices, face_sizes)) of an nu x nv quad grid; wrap_u glues u=0 to u=1
    (reversing v when twist: a Möbius band), wrap_v glues v=0 to v=1 (with wrap_u: a torus)."""
    cu, cv = (nu if wrap_u else nu + 1), (nv if wrap_v else nv + 1)
    u, v = np.meshgrid(np.arange(cu) / nu, np.arange(cv) / nv)
    u, v = u.ravel(), v.ravel()
    if wrap_u and wrap_v:
        th, ph = 2 * np.pi * v, 2 * np.pi * u
        V = np.stack([(1.5 + np.cos(th)) * np.cos(ph), (1.5 + np.cos(th)) * np.sin(ph), np.sin(th)], 1)
    elif wrap_u and twist:
        a, w = 2 * np.pi * u, v - 0.5
        r = 1 + w * np.cos(a / 2)
        V = np.stack([r * np.cos(a), r * np.sin(a), w * np.sin(a / 2)], 1)
    elif wrap_u:
        V = np.stack([np.cos(2 * np.pi * u), v - 0.5, np.sin(2 * np.pi * u)], 1)
    else:
        V = np.stack([u, v, np.zeros_like(u)], 1)

    def vid(i, j):
        i, j = np.asarray(i), np.asarray(j)
        if wrap_v:
            j = j % nv
        if wrap_u:
            at_seam = i == nu
            if twist:
                j = np.where(at_seam, nv - j, j)
            i = np.where(at_seam, 0, i)
        return j * cu + i

    i, j = np.meshgrid(np.arange(nu), np.arange(nv))
    i, j = i.ravel(), j.ravel()
    quads = np.stack([vid(i, j), vid(i + 1, j), vid(i + 1, j + 1), vid(i, j + 1)], 1)
    return V, (quads.ravel().astype(np.int32), np.full(len(quads), 4, np.int32))


def icosphere(levels):
    """(V, F (F,3)) subdivided icosahedron on the unit sphere, wound outward."""
    t = (1 + 5 ** 0.5) / 2
    V = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
         (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    V = [np.array(p) / np.linalg.norm(p) for p in V]
    F = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
         (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
         (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(levels):
        mid = {}

        def m(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                p = V[a] + V[b]
                V.append(p / np.linalg.norm(p))
                mid[key] = len(V) - 1
            return mid[key]

        G = []
        for a, b, c in F:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            G += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        F = G
    return np.array(V), np.array(F, dtype=np.int64)


def holed_slab(n):
    """(V, (loops, sizes)) closed surface of genus n: a (2n+1) x 3 grid of cells with n cells
    removed, doubled into top and bottom sheets joined by walls along every boundary."""
    W, H = 2 * n + 1, 3
    hole = lambda i, j: j == 1 and i % 2 == 1
    cell = lambda i, j: 0 <= i < W and 0 <= j < H and not hole(i, j)
    V = [(i, j, z) for z in (0, 1) for j in range(H + 1) for i in range(W + 1)]
    vid = lambda i, j, z: z * (W + 1) * (H + 1) + j * (W + 1) + i
    faces = []
    for j in range(H):
        for i in range(W):
            if not cell(i, j):
                continue
            faces.append([vid(i, j, 1), vid(i + 1, j, 1), vid(i + 1, j + 1, 1), vid(i, j + 1, 1)])
            faces.append([vid(i, j, 0), vid(i, j + 1, 0), vid(i + 1, j + 1, 0), vid(i + 1, j, 0)])
            sides = [((i, j), (i + 1, j), (i, j - 1)), ((i + 1, j), (i + 1, j + 1), (i + 1, j)),
                     ((i + 1, j + 1), (i, j + 1), (i, j + 1)), ((i, j + 1), (i, j), (i - 1, j))]
            for a, b, nb in sides:
                if not cell(*nb):
                    faces.append([vid(*b, 1), vid(*a, 1), vid(*a, 0), vid(*b, 0)])
    loops = np.array([v for f in faces for v in f], np.int32)
    return np.array(V, float), (loops, np.full(len(faces), 4, np.int32))


def triangle_fan_on_edge():
    """Three triangles sharing the edge (0, 1): a non-manifold edge."""
    V = np.array([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1)], float)
    return V, np.array([(0, 1, 2), (1, 0, 3), (0, 1, 4)])


def bow_tie():
    """Two triangles touching at vertex 0 only: a non-manifold vertex."""
    V = np.array([(0, 0, 0), (1, 0, 0), (1, 1, 0), (-1, 0, 0), (-1, -1, 0)], float)
    return V, np.array([(0, 1, 2), (0, 3, 4)])


def subdivided_holed_slab(n, levels):
    """(V, (loops, sizes)) holed_slab(n) as triangles (quads split at their first corner),
    subdivided `levels` times (midpoints, 1 -> 4)."""
    V, (loops, sizes) = holed_slab(n)
    T, at = [], 0
    for k in sizes:
        f = loops[at:at + k]
        at += k
        T += [(f[0], f[i], f[i + 1]) for i in range(1, k - 1)]
    V = [np.array(v) for v in V]
    for _ in range(levels):
        mid = {}

        def m(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                mid[key] = len(V)
                V.append((V[a] + V[b]) / 2)
            return mid[key]

        G = []
        for a, b, c in T:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            G += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        T = G
    return np.array(V, float), (np.array(T, np.int32).ravel(), np.full(len(T), 3, np.int32))


def capsule(length, segments=12, rings_per_unit=2):
    """(V, F) closed genus-0 triangle mesh: a tube of radius 1 and the given length along z,
    `segments` around and rings_per_unit · length rings along, closed by one apex at each end.
    Its conformal map onto the sphere crushes the ends like e^(−length): past about 85 the
    points near the poles are closer than doubles on the unit sphere resolve."""
    rings = int(round(rings_per_unit * length))
    V = [(np.cos(2 * np.pi * i / segments), np.sin(2 * np.pi * i / segments), length * j / rings)
         for j in range(rings + 1) for i in range(segments)]
    at = lambda i, j: j * segments + i % segments
    F = []
    for j in range(rings):
        for i in range(segments):
            F += [(at(i, j), at(i + 1, j), at(i + 1, j + 1)), (at(i, j), at(i + 1, j + 1), at(i, j + 1))]
    bottom, top = len(V), len(V) + 1
    V += [(0, 0, -0.5), (0, 0, length + 0.5)]
    for i in range(segments):
        F += [(bottom, at(i + 1, 0), at(i, 0)), (top, at(i, rings), at(i + 1, rings))]
    return np.array(V, float), np.array(F, np.int64)
