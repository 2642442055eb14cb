"""Topology of CGAL's meshes (Debian's libcgal-demo) against the census in shared/, which
was computed independently of this project."""
import numpy as np
import pytest

import cgal_data
from manifold_uv import _native, core

CENSUS = cgal_data.census()
# Every OFF mesh of the census: genus 0 to 133, disks, cylinders, holed, several components,
# inconsistently wound ones, and non-manifold ones.
NAMES = sorted(name for name in CENSUS if name.endswith(".off"))


def load(name):
    V, loops, sizes = _native.read_mesh(cgal_data.mesh_path(name))
    return V, (loops, sizes)


def test_census_covers_what_the_issue_asks():
    rows = [CENSUS[n] for n in NAMES]
    genera = {r["genus"] for r in rows if r["genus"] is not None}
    assert set(range(0, 12)) - {5, 6, 7, 8, 10} <= genera  # 0-4, 9, 11 occur in CGAL's data
    assert any(r["boundary_loops"] == 1 and r["genus"] == 0 for r in rows)
    assert any(r["boundary_loops"] == 2 and r["genus"] == 0 for r in rows)
    assert any(r["boundary_loops"] >= 3 for r in rows)
    assert any(r["orientation_conflicts"] > 0 for r in rows)
    assert len(rows) >= 25


@pytest.mark.parametrize("name", NAMES)
def test_mesh_matches_census(name):
    row = CENSUS[name]
    V, F = load(name)
    if row["nonmanifold_edges"] or row["nonmanifold_vertices"]:
        with pytest.raises(ValueError, match="non-manifold"):
            core.analyze(V, F)
        return
    r = core.analyze(V, F)
    assert r.vertices == row["vertices"]
    assert r.triangles == row["triangles"]
    assert len(r.components) == row["components"]
    assert sum(c.boundary_loops for c in r.components) == row["boundary_loops"]
    assert sum(c.euler_characteristic for c in r.components) == row["euler"]
    assert (r.reoriented_faces > 0) == (row["orientation_conflicts"] > 0)
    if row["genus"] is not None:
        c = r.components[0]
        assert c.orientable
        assert c.genus == row["genus"]
        loops = row["boundary_loops"]
        expected = ("n_torus" if c.genus >= 2 else "torus" if c.genus == 1 else
                    "plane" if loops == 1 else "cylinder" if loops == 2 else "sphere")
        assert c.manifold == expected
        assert c.holes_capped == (loops if expected in ("sphere", "torus", "n_torus") else 0)


def test_extraction_side_by_side_never_shows_a_half_extracted_folder(tmp_path):
    """ctest -j2 and pytest extract on first use, several processes at once: the meshes folder
    appears only complete. One process extracts; the moment the folder exists, it is counted."""
    import os
    import subprocess
    import sys
    import time
    expected = sorted(os.listdir(cgal_data.meshes_dir()))
    code = ("import sys; sys.path.insert(0, %r); import cgal_data; cgal_data.meshes_dir(%r)"
            % (os.path.dirname(cgal_data.__file__), str(tmp_path)))
    extracting = subprocess.Popen([sys.executable, "-c", code])
    folder = tmp_path / "data" / "meshes"
    while not folder.is_dir() and extracting.poll() is None:
        time.sleep(0.0005)
    seen = sorted(os.listdir(cgal_data.meshes_dir(str(tmp_path))))
    assert extracting.wait() == 0
    assert seen == expected
    assert sorted(os.listdir(tmp_path / "data")) == ["meshes"]  # no scratch folder left
