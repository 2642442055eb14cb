"""§7 on the embedded manifold through the Python front and the command line: points,
regions, lines, segment. Shapes of the arrays, properties of the results on a torus, the CLI's
JSON and files, and every validation fed bad input."""
import json
import subprocess

import numpy as np
import pytest

import cgal_data
import meshgen
from manifold_uv import _native, core


@pytest.fixture(scope="module")
def torus():
    # The torus of radii 3/2 and 1 as quads (bounding diagonal sqrt(5^2 + 5^2 + 2^2)).
    return meshgen.quad_grid(24, 12, wrap_u=True, wrap_v=True)


def diagonal(V):
    return float(np.linalg.norm(V.max(axis=0) - V.min(axis=0)))


def test_points_are_spread_on_the_torus(torus):
    V, F = torus
    r = core.points(V, F, spacing=0.1)
    d = 0.1 * diagonal(V)
    assert r.positions.shape == (r.points, 3) and r.positions.dtype == np.float64
    assert r.component.shape == (r.points,) and set(r.component.tolist()) == {0}
    # On the torus surface: |(rho - 3/2, z)| = 1 up to the fit's error.
    rho = np.hypot(r.positions[:, 0], r.positions[:, 1])
    assert np.abs(np.hypot(rho - 1.5, r.positions[:, 2]) - 1).max() < 0.05
    # Chords are shorter than surface distances: no chord far below the spacing.
    chords = np.linalg.norm(r.positions[:, None] - r.positions[None], axis=2)
    np.fill_diagonal(chords, np.inf)
    assert chords.min() > 0.7 * d
    assert r.closest >= 0.8


def test_regions_give_every_face_an_id(torus):
    V, F = torus
    r = core.regions(V, F, spacing=0.1)
    assert r.face_region.shape == (len(F[1]) if isinstance(F, tuple) else len(F),)
    assert r.face_region.min() >= 0 and r.face_region.max() < r.regions
    assert r.area.shape == (r.regions,)
    assert r.area_cv < 0.35


def test_lines_on_the_torus(torus):
    V, F = torus
    r = core.lines(V, F, spacing=0.1)
    assert len(r.polylines) == r.lines == r.max_lines + r.min_lines
    assert all(p.ndim == 2 and p.shape[1] == 3 and p.shape[0] >= 2 for p in r.polylines)
    assert set(r.family.tolist()) == {1, 2} and r.closed.dtype == bool
    # Lines of k1 are meridians: they stay at one axis angle.
    for p, f in zip(r.polylines, r.family):
        if f == 1:
            phi = np.unwrap(np.arctan2(p[:, 1], p[:, 0]))
            assert np.ptp(phi) < 0.05


def test_segment_splits_the_torus(torus):
    V, F = torus
    r = core.segment(V, F)
    assert r.face_segment.shape == r.face_gaussian.shape
    assert r.face_segment.min() == 0 and r.face_segment.max() == r.segments - 1
    # No segment mixes elliptic and hyperbolic faces.
    for s in range(r.segments):
        k = r.face_gaussian[r.face_segment == s]
        assert (k > 0).all() or (k <= 0).all()


@pytest.mark.parametrize("call", [
    lambda V, F: core.points(V, F, spacing=0),
    lambda V, F: core.points(V, F, spacing="big"),
    lambda V, F: core.regions(V, F, spacing=-1),
    lambda V, F: core.lines(V, F, spacing=float("nan")),
    lambda V, F: core.lines(V, F, method="nurbs"),
    lambda V, F: core.segment(V, F, classes=0),
    lambda V, F: core.segment(V, F, min_area=1.5),
    lambda V, F: core.points(V[:, :2], F),
])
def test_bad_arguments_raise(torus, call):
    V, F = torus
    with pytest.raises(ValueError):
        call(V, F)


def write_obj(path, V, F):
    loops, sizes = F if isinstance(F, tuple) else (np.asarray(F).ravel(), np.full(len(F), 3))
    with open(path, "w") as f:
        for p in V:
            f.write("v %r %r %r\n" % tuple(float(x) for x in p))
        start = 0
        for s in sizes:
            f.write("f " + " ".join(str(int(v) + 1) for v in loops[start:start + s]) + "\n")
            start += s


def test_cli_writes_the_documented_files(cli, torus, tmp_path):
    V, F = torus
    mesh = tmp_path / "torus.obj"
    write_obj(mesh, V, F)
    faces = len(F[1]) if isinstance(F, tuple) else len(F)
    for command, count, suffix in (("points", "points", "obj"), ("regions", "regions", "json"),
                                   ("lines", "lines", "obj"), ("segment", "segments", "json")):
        prefix = tmp_path / command
        extra = [] if command == "segment" else ["--spacing", "0.2"]
        p = subprocess.run([cli, command, str(mesh), "--json", "--out", str(prefix), *extra],
                           capture_output=True, text=True)
        assert p.returncode == 0, p.stderr
        summary = json.loads(p.stdout)
        assert summary[count] > 0
        text = (tmp_path / f"{command}.{suffix}").read_text()
        if command == "points":
            assert sum(line.startswith("v ") for line in text.splitlines()) == summary["points"]
        elif command == "lines":
            assert sum(line.startswith("l ") for line in text.splitlines()) == summary["lines"]
        else:
            ids = json.loads(text)["face_region" if command == "regions" else "face_segment"]
            assert len(ids) == faces and max(ids) == summary[count] - 1


def test_cli_rejects_bad_spacing(cli, torus, tmp_path):
    V, F = torus
    mesh = tmp_path / "torus.obj"
    write_obj(mesh, V, F)
    p = subprocess.run([cli, "points", str(mesh), "--json", "--out", str(tmp_path / "p"), "--spacing", "-1"],
                       capture_output=True, text=True)
    assert p.returncode == 2 and p.stderr.startswith("error:")


@pytest.fixture(scope="module")
def eight_points():
    # CGAL's eight.off, genus 2: it maps onto the n-holed torus and embeds (the coarse
    # generated slab has faces in no chart). d = 0.1 of the diagonal; about 2 to 4 minutes.
    V, loops, sizes = _native.read_mesh(cgal_data.mesh_path("eight.off"))
    return V, (loops, sizes), core.points(V, (loops, sizes), spacing=0.1)


def test_points_cover_the_genus_2_surface(eight_points):
    V, F, r = eight_points
    d = 0.1 * diagonal(V)
    assert r.points > 0 and set(r.component.tolist()) == {0}
    # Dense samples of the same smooth surface: every one within 1.1 d of a point (chords are
    # no longer than surface distances, so this is at least as strict as on the surface).
    (component,) = core.embed(V, F).components
    samples, _, _ = component.tessellate(2)
    nearest = np.min(np.linalg.norm(samples[:, None] - r.positions[None], axis=2), axis=1)
    print(f"eight.off: {r.points} points, coverage {nearest.max() / d:.3f} d, closest "
          f"{r.closest:.3f} d, {r.iterations} iterations, {r.seconds:.0f} s")
    assert nearest.max() < 1.1 * d


def test_points_keep_the_spacing_on_the_genus_2_surface(eight_points):
    # The native tests' bound on the surface distance of the closest pair. Measured: 0.84 d.
    assert eight_points[2].closest >= 0.8


# Was a strict xfail (issue 6: eight.off's surface folded, 58 pairs of points under 0.7 d apart
# in space); passes since main's new canonical schema (its loops give eight.off another map).
def test_points_are_apart_in_space_on_the_genus_2_surface(eight_points):
    V, F, r = eight_points
    chords = np.linalg.norm(r.positions[:, None] - r.positions[None], axis=2)
    np.fill_diagonal(chords, np.inf)
    assert chords.min() > 0.7 * 0.1 * diagonal(V)
