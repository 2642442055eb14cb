"""manifold-uv analyze: exit statuses, error messages, and JSON equal to the Python front."""
import json
import subprocess

import numpy as np
import pytest

import meshgen
from manifold_uv import core


def write_off(path, V, faces):
    with open(path, "w") as f:
        f.write(f"OFF\n{len(V)} {len(faces)} 0\n")
        for p in V:
            f.write("%r %r %r\n" % tuple(float(x) for x in p))
        for face in faces:
            f.write(f"{len(face)} " + " ".join(str(int(v)) for v in face) + "\n")


def run(cli, *args):
    return subprocess.run([cli, *args], capture_output=True, text=True)


def test_json_equals_the_python_front(cli, tmp_path):
    for n, (V, F) in enumerate([meshgen.icosphere(1), meshgen.holed_slab(2)]):
        if isinstance(F, tuple):
            loops, sizes = F
            faces = np.split(loops, np.cumsum(sizes)[:-1])
        else:
            faces = list(F)
        path = tmp_path / f"m{n}.off"
        write_off(path, V, faces)
        for rule in ("auto", "all"):
            p = run(cli, "analyze", str(path), "--json", "--cap-holes", rule)
            assert p.returncode == 0, p.stderr
            assert json.loads(p.stdout) == core.analyze(V, F, cap_holes=rule).to_dict()
            assert p.stdout.count("\n") == 1  # exactly one JSON object


def test_text_report(cli, tmp_path):
    V, F = meshgen.icosphere(0)
    write_off(tmp_path / "s.off", V, F)
    p = run(cli, "analyze", str(tmp_path / "s.off"))
    assert p.returncode == 0 and "genus 0, manifold sphere" in p.stdout


@pytest.mark.parametrize("mesh, message", [
    (meshgen.triangle_fan_on_edge(), "shared by more than two faces"),
    (meshgen.bow_tie(), "more than one fan"),
])
def test_bad_meshes_exit_2(cli, tmp_path, mesh, message):
    write_off(tmp_path / "bad.off", *mesh)
    p = run(cli, "analyze", str(tmp_path / "bad.off"), "--json")
    assert p.returncode == 2
    assert p.stderr.startswith("error:") and message in p.stderr
    assert p.stdout == ""


def test_nan_coordinates_exit_2(cli, tmp_path):
    (tmp_path / "nan.off").write_text("OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n")
    p = run(cli, "analyze", str(tmp_path / "nan.off"))
    assert p.returncode == 2 and p.stderr.startswith("error:")


def test_unreadable_and_bad_arguments_exit_2(cli, tmp_path):
    p = run(cli, "analyze", str(tmp_path / "missing.off"))
    assert p.returncode == 2 and p.stderr.startswith("error:") and "missing.off" in p.stderr
    (tmp_path / "s.off").write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    p = run(cli, "analyze", str(tmp_path / "s.off"), "--cap-holes", "some")
    assert p.returncode == 2 and p.stderr.startswith("error:")
    p = run(cli, "frobnicate")
    assert p.returncode == 2 and p.stderr.startswith("error:")


def test_point_cloud_is_refused_naming_it(cli):
    import cgal_data
    p = run(cli, "analyze", cgal_data.mesh_path("b9.ply"), "--json")
    assert p.returncode == 2
    assert "no faces, only 22300 vertices (a point cloud?)" in p.stderr
