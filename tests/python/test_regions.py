"""§7.3's regions on meshes through the Python front: roughly circular (the report's roundness,
the farthest cell of a region over the nearest cell of another, measured on the surface from
the region's centre), of similar area, as many as the surface holds disks of diameter d, the
same on every run, and a clear refusal of a diameter the surface cannot hold."""
import subprocess

import numpy as np
import pytest

import cgal_data
import meshgen
from manifold_uv import _native, core
from test_surface_algorithms import write_obj


def diagonal(V):
    return float(np.linalg.norm(V.max(axis=0) - V.min(axis=0)))


# Roundness 1 is a disk, 1.155 a regular hexagon, 1.414 a square; the uniform grid's strips of
# the earlier regions were about 3:1 (over 3). Counts: touching disks of diameter d packed
# hexagonally give 0.907 · area / disk, 1.2 allows centres about 0.87 d apart.
def check(r, area, d, name, cv, median, p90):
    disk = np.pi * d * d / 4
    print(f"\n{name}: {r.regions} regions (area / disk {area / disk:.1f}), area mean "
          f"{r.area.mean() / disk:.3f} disk, min {r.area.min() / disk:.2f} max "
          f"{r.area.max() / disk:.2f}, cv {r.area_cv:.3f}, roundness median "
          f"{r.roundness_median:.3f} p90 {r.roundness_p90:.3f}, {r.seconds:.1f} s")
    assert r.area.sum() == pytest.approx(area, rel=0.02)
    assert 0.5 * area / disk <= r.regions <= 1.2 * area / disk
    assert r.area_cv < cv
    assert r.roundness_median < median and r.roundness_p90 < p90


@pytest.mark.parametrize("nu,nv", [(24, 12), (48, 24)])
def test_regions_on_quad_tori(nu, nv):
    V, F = meshgen.quad_grid(nu, nv, wrap_u=True, wrap_v=True)
    r = core.regions(V, F, spacing=0.1)
    (component,) = core.embed(V, F).components
    # Measured: cv 0.103 and 0.108, roundness median 1.40 and 1.39, p90 1.59 and 1.59.
    check(r, component.area, 0.1 * diagonal(V), f"{nu} x {nv} torus", 0.15, 1.55, 1.8)


def test_regions_on_the_genus_2_mesh():
    V, loops, sizes = _native.read_mesh(cgal_data.mesh_path("eight.off"))
    r = core.regions(V, (loops, sizes), spacing=0.1)
    (component,) = core.embed(V, (loops, sizes)).components
    # Measured: cv 0.149, roundness median 1.52, p90 1.81: less even than on the tori, on a
    # surface that folds where issue 6 is open (see test_surface_algorithms.py).
    check(r, component.area, 0.1 * diagonal(V), "eight.off", 0.2, 1.65, 2.0)


def test_regions_are_deterministic():
    V, F = meshgen.quad_grid(24, 12, wrap_u=True, wrap_v=True)
    a, b = core.regions(V, F, spacing=0.15), core.regions(V, F, spacing=0.15)
    assert np.array_equal(a.face_region, b.face_region)
    assert np.array_equal(a.area, b.area)
    assert a.roundness_median == b.roundness_median


@pytest.mark.parametrize("spacing", [0, -0.1, float("nan")])
def test_regions_refuse_a_diameter_out_of_range(spacing):
    V, F = meshgen.quad_grid(24, 12, wrap_u=True, wrap_v=True)
    with pytest.raises(ValueError, match="spacing should be positive"):
        core.regions(V, F, spacing=spacing)


def test_regions_refuse_a_diameter_larger_than_the_surface(cli, tmp_path):
    # Twice the diagonal: a disk of area 170 on a torus of area 59.
    V, F = meshgen.quad_grid(24, 12, wrap_u=True, wrap_v=True)
    with pytest.raises(ValueError, match="region diameter 2 of the bounding diagonal .* larger "
                       "than component 0's whole surface"):
        core.regions(V, F, spacing=2.0)
    # Once the surface holds one disk, there are regions.
    assert core.regions(V, F, spacing=0.9).regions >= 1
    mesh = tmp_path / "torus.obj"
    write_obj(mesh, V, F)
    p = subprocess.run([cli, "regions", str(mesh), "--json", "--out", str(tmp_path / "r"),
                        "--spacing", "2"], capture_output=True, text=True)
    assert p.returncode == 2 and "larger than component 0's whole surface" in p.stderr
