"""The batch command: a folder of CGAL meshes (OFF, OBJ, PLY) plus one bad file through Blender
(outputs, batch.json, exit 1), a re-run reproducing the outputs, bad arguments (exit 2), and
job.run_file's atomicity against a stand-in Blender that fails, hangs or writes half."""
import json
import os
import shutil
import stat
import struct
import subprocess
import sys
import types

import numpy as np
import pytest

import cgal_data
from batch_outputs import without_seconds
from manifold_uv.batch import __main__ as batch_main
from manifold_uv.batch import job, png, summary

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
ADDON = os.path.join(REPO, "addon")
BLENDER = shutil.which("blender")
GLB_MAGIC = 0x46546C67
# Small meshes of three topologies, each in its own format.
GOOD = {"blob-closed.off": ("blob-closed.off", "sphere"), "elk.off": ("elk.obj", "torus"),
        "dragknob.off": ("dragknob.ply", "sphere")}
SIZES = ["--texture-size", "128", "--render-size", "96"]


def batch(*args, env=None):
    """Runs `python3 -m manifold_uv.batch ARGS` with Debian's interpreter."""
    environment = dict(os.environ, PYTHONPATH=ADDON, **(env or {}))
    return subprocess.run([sys.executable, "-m", "manifold_uv.batch", *map(str, args)],
                          capture_output=True, text=True, env=environment, timeout=1200)


def read_off(path):
    with open(path) as f:
        words = f.read().split()
    assert words[0] == "OFF"
    n, m = int(words[1]), int(words[2])
    values = words[4:]
    V = np.array(values[:3 * n], dtype=float).reshape(n, 3)
    faces, k = [], 3 * n
    for _ in range(m):
        size = int(values[k])
        faces.append([int(v) for v in values[k + 1:k + 1 + size]])
        k += 1 + size
    return V, faces


def write_obj(path, V, faces):
    with open(path, "w") as f:
        f.writelines("v %r %r %r\n" % tuple(p) for p in V)
        f.writelines("f " + " ".join(str(v + 1) for v in face) + "\n" for face in faces)


def write_ply(path, V, faces):
    with open(path, "w") as f:
        f.write(f"ply\nformat ascii 1.0\nelement vertex {len(V)}\nproperty float x\n"
                f"property float y\nproperty float z\nelement face {len(faces)}\n"
                "property list uchar int vertex_indices\nend_header\n")
        f.writelines("%r %r %r\n" % tuple(p) for p in V)
        f.writelines(f"{len(face)} " + " ".join(map(str, face)) + "\n" for face in faces)


def mesh_folder(folder):
    """The CGAL meshes of GOOD in their formats and bad.off (a NaN coordinate)."""
    folder.mkdir()
    for source, (name, _) in GOOD.items():
        path = cgal_data.mesh_path(source)
        if name.endswith(".off"):
            shutil.copy(path, folder / name)
        else:
            V, faces = read_off(path)
            (write_obj if name.endswith(".obj") else write_ply)(folder / name, V, faces)
    (folder / "bad.off").write_text("OFF\n4 2 0\n0 0 0\n1 0 0\n0 nan 0\n0 0 1\n"
                                    "3 0 1 2\n3 0 2 3\n")
    return folder


def parse_glb(path):
    data = path.read_bytes()
    magic, version, length = struct.unpack_from("<III", data, 0)
    assert (magic, version, length) == (GLB_MAGIC, 2, len(data))
    chunk_length, _ = struct.unpack_from("<II", data, 12)
    return json.loads(data[20:20 + chunk_length])


def blend_digests(paths):
    script = os.path.join(HERE, "blend_digest.py")
    p = subprocess.run([BLENDER, "-b", "--factory-startup", "--python-exit-code", "1",
                        "--python", script, "--", *map(str, paths)],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr[-2000:]
    line = next(line for line in p.stdout.splitlines() if line.startswith("DIGEST "))
    return json.loads(line[len("DIGEST "):])


@pytest.fixture(scope="module")
def two_runs(tmp_path_factory):
    if BLENDER is None:
        pytest.fail("blender is not on PATH")
    root = tmp_path_factory.mktemp("batch")
    inputs = mesh_folder(root / "in")
    runs = []
    for name in ("first", "second"):
        p = batch("--out", root / name, *SIZES, inputs)
        runs.append((root / name, p))
    return inputs, runs


def test_batch_over_a_folder_with_a_bad_file(two_runs):
    inputs, runs = two_runs
    out, p = runs[0]
    print(p.stdout, p.stderr)
    assert p.returncode == 1, p.stderr
    document = json.loads((out / "batch.json").read_text())
    assert document["files"] == len(GOOD) + 1
    assert document["succeeded"] == len(GOOD)
    assert [f["file"] for f in document["failed"]] == [str(inputs / "bad.off")]
    error = document["failed"][0]["error"]
    assert str(inputs / "bad.off") in error and "NaN" in error, error
    assert document["seconds"] > 0
    assert not (out / "bad.json").exists() and not (out / "bad.glb").exists()
    assert sorted(os.listdir(out)) == sorted(
        ["batch.json"] + [job.stem(n) + e for n, _ in GOOD.values() for e in job.OUTPUTS])
    for name, manifold in GOOD.values():
        stem = out / job.stem(name)
        report = json.loads(stem.with_suffix(".json").read_text())
        assert report["file"] == str(inputs / name)
        [entry] = report["objects"]
        components = entry["map"]["components"]
        assert [c["manifold"] for c in components] == [manifold]
        assert all(c["bijective"] for c in components)
        assert entry["bake"]["size"] == [128, 128] and entry["bake"]["packed"]
        assert 0.2 < entry["bake"]["texels_filled"] < 1.0
        document = parse_glb(stem.with_suffix(".glb"))
        [mesh] = document["meshes"]
        assert all("TEXCOORD_0" in prim["attributes"] and "TEXCOORD_1" not in prim["attributes"]
                   for prim in mesh["primitives"])
        assert [image["name"] for image in document["images"]] == ["MUV_Atlas_" + entry["name"]]
        assert report["export"]["bytes"] == stem.with_suffix(".glb").stat().st_size
        data = stem.with_suffix(".png").read_bytes()
        assert png.size(data) == (96, 96)
        assert not [k for k, _ in png.chunks(data) if k in png.TEXT_CHUNKS]
        assert stem.with_suffix(".blend").read_bytes()[:7] == b"BLENDER"
        print(f"{name}: {entry['faces']} faces, {manifold}, glb "
              f"{report['export']['bytes']} bytes, job {report['seconds']:.2f} s")


def test_rerun_reproduces_the_outputs(two_runs):
    _, ((first, p1), (second, p2)) = two_runs
    assert p1.returncode == p2.returncode == 1
    for name, _ in GOOD.values():
        stem = job.stem(name)
        for ext in (".glb", ".png"):
            assert (first / (stem + ext)).read_bytes() == (second / (stem + ext)).read_bytes(), \
                stem + ext
        a, b = (json.loads((folder / (stem + ".json")).read_text()) for folder in (first, second))
        assert without_seconds(a) == without_seconds(b)
        assert a != without_seconds(a)  # the timings are there, and only they were dropped
    one, two = (without_seconds(json.loads((f / "batch.json").read_text()))
                for f in (first, second))
    assert one == two
    blends = [folder / (job.stem(name) + ".blend") for name, _ in GOOD.values()
              for folder in (first, second)]
    digests = blend_digests(blends)
    for k in range(0, len(blends), 2):
        a, b = digests[str(blends[k])], digests[str(blends[k + 1])]
        assert a == b, blends[k].name
        [mesh] = a["meshes"].values()
        assert "uv:muv_atlas" in mesh and "attribute:muv_partition:FACE:INT" in mesh
        assert any(name.startswith("MUV_Atlas_") for name in a["images"])


# Bad arguments: exit status 2 with a message, before any Blender runs.

def test_no_input_files(tmp_path):
    p = batch("--out", tmp_path / "out")
    assert p.returncode == 2 and "no input files" in p.stderr
    (tmp_path / "empty").mkdir()
    (tmp_path / "empty" / "notes.txt").write_text("not a mesh")
    p = batch("--out", tmp_path / "out", tmp_path / "empty")
    assert p.returncode == 2 and "no input files" in p.stderr, p.stderr


def test_blender_not_found(tmp_path):
    mesh = tmp_path / "m.off"
    mesh.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    p = batch("--out", tmp_path / "out", "--blender", tmp_path / "no-blender", mesh)
    assert p.returncode == 2 and "blender not found" in p.stderr, p.stderr
    assert not (tmp_path / "out" / "batch.json").exists()
    p = batch("--out", tmp_path / "out", mesh, env={"MANIFOLD_UV_BLENDER": "no-such-blender"})
    assert p.returncode == 2 and "no-such-blender" in p.stderr, p.stderr


@pytest.mark.parametrize("args, words", [
    (["--workers", "0"], "at least 1"),
    (["--workers", "2", "--scheduler", "tcp://127.0.0.1:1"], "not allowed with"),
    (["--workers", "two"], "invalid int"),
    (["--texture-size", "0"], "between 1 and 16384"),
    (["--frobnicate"], "unrecognized"),
])
def test_bad_options(tmp_path, args, words):
    mesh = tmp_path / "m.off"
    mesh.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    p = batch("--out", tmp_path / "out", *args, mesh)
    assert p.returncode == 2, p.stderr
    assert p.stderr.startswith("error: ") and words in p.stderr, p.stderr


def test_missing_out_and_out_is_a_file(tmp_path):
    mesh = tmp_path / "m.off"
    mesh.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    p = batch(mesh)
    assert p.returncode == 2 and "--out" in p.stderr
    p = batch("--out", mesh, mesh)
    assert p.returncode == 2 and "not a folder" in p.stderr, p.stderr


def test_inputs_sharing_a_stem(tmp_path):
    for name in ("m.off", "m.obj"):
        (tmp_path / name).write_text("x")
    p = batch("--out", tmp_path / "out", tmp_path / "m.off", tmp_path / "m.obj")
    assert p.returncode == 2 and "both write m.*" in p.stderr, p.stderr


@pytest.mark.parametrize("raised", [ConnectionError("no scheduler at tcp://127.0.0.1:1"),
                                    ValueError("scheduler address 'x' is not tcp://HOST:PORT")])
def test_unusable_scheduler_is_exit_2(tmp_path, monkeypatch, capsys, raised):
    calls = []

    def run_on_cluster(files, out_dir, blender, scheduler=None, workers=None, options=None):
        calls.append((files, scheduler, workers, options))
        raise raised

    fake = types.ModuleType("manifold_uv.batch.cluster")
    fake.run_on_cluster = run_on_cluster
    monkeypatch.setitem(sys.modules, "manifold_uv.batch.cluster", fake)
    import manifold_uv.batch
    monkeypatch.setattr(manifold_uv.batch, "cluster", fake, raising=False)
    mesh = tmp_path / "m.off"
    mesh.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    status = batch_main.main(["--out", str(tmp_path / "out"), "--blender", sys.executable,
                              "--scheduler", "tcp://127.0.0.1:1", "--texture-size", "64",
                              str(mesh)])
    assert status == 2
    assert str(raised) in capsys.readouterr().err
    assert calls == [([str(mesh)], "tcp://127.0.0.1:1", None, {"texture_size": 64})]
    assert not (tmp_path / "out" / "batch.json").exists()


def test_cluster_records_make_the_summary(tmp_path, monkeypatch):
    def run_on_cluster(files, out_dir, blender, scheduler=None, workers=None, options=None):
        return [{"file": f, "ok": not f.endswith("bad.off"), "seconds": 1.0,
                 "error": f"{f}: broken" if f.endswith("bad.off") else None} for f in files]

    fake = types.ModuleType("manifold_uv.batch.cluster")
    fake.run_on_cluster = run_on_cluster
    monkeypatch.setitem(sys.modules, "manifold_uv.batch.cluster", fake)
    import manifold_uv.batch
    monkeypatch.setattr(manifold_uv.batch, "cluster", fake, raising=False)
    files = [str(tmp_path / n) for n in ("a.off", "bad.off")]
    status = batch_main.main(["--out", str(tmp_path / "out"), "--blender", sys.executable,
                              "--workers", "2", *files])
    assert status == 1
    document = json.loads((tmp_path / "out" / "batch.json").read_text())
    assert (document["files"], document["succeeded"]) == (2, 1)
    assert document["failed"] == [{"file": files[1], "error": files[1] + ": broken"}]


# job.run_file against a stand-in Blender (a Python script taking blender_job.py's arguments).

FAKE = """#!/usr/bin/python3
import os, sys, time
args = sys.argv[sys.argv.index("--") + 1:]
options = dict(zip(args[0::2], args[1::2]))
scratch, stem = options["--out"], options["--stem"]
mode = open(options["--input"]).read().split()[-1]
outputs = [".blend", ".glb", ".png", ".json"]
if mode in ("half", "hang"):
    for ext in outputs[:2]:
        open(os.path.join(scratch, stem + ext), "w").write("partial")
if mode == "half":
    open(os.path.join(scratch, "error.txt"), "w").write("the bake ran out of memory")
    sys.exit(1)
if mode == "hang":
    time.sleep(60)
if mode == "crash":
    print("Segmentation fault", file=sys.stderr)
    sys.exit(139)
for ext in outputs[:3] if mode == "short" else outputs:
    open(os.path.join(scratch, stem + ext), "w").write(mode + ext)
"""


@pytest.fixture
def fake_blender(tmp_path):
    path = tmp_path / "fake-blender"
    path.write_text(FAKE)
    path.chmod(path.stat().st_mode | stat.S_IXUSR)
    return str(path)


def mesh_file(tmp_path, name, mode):
    path = tmp_path / name
    path.write_text("OFF\n" + mode + "\n")
    return str(path)


def test_run_file_renames_the_outputs_into_place(tmp_path, fake_blender):
    out = tmp_path / "out"
    out.mkdir()
    record = job.run_file(mesh_file(tmp_path, "good.off", "ok"), str(out), fake_blender)
    assert record["ok"] and record["error"] is None and record["seconds"] >= 0
    assert sorted(os.listdir(out)) == ["good" + e for e in sorted(job.OUTPUTS)]
    assert (out / "good.json").read_text() == "ok.json"


@pytest.mark.parametrize("mode, words", [
    ("half", "the bake ran out of memory"),
    ("crash", "status 139: Segmentation fault"),
    ("short", "without writing good.json"),
    ("hang", "did not finish within 1 s"),
])
def test_failed_run_leaves_no_outputs(tmp_path, fake_blender, mode, words):
    out = tmp_path / "out"
    out.mkdir()
    path = mesh_file(tmp_path, "good.off", "ok")
    assert job.run_file(path, str(out), fake_blender)["ok"]
    path = mesh_file(tmp_path, "good.off", mode)
    record = job.run_file(path, str(out), fake_blender, timeout=1)
    assert not record["ok"]
    assert record["error"].startswith(path + ": ") and words in record["error"], record
    # The earlier run's outputs are gone too: DIR agrees with batch.json.
    assert os.listdir(out) == []


def test_serial_batch_removes_scratch_a_killed_run_left(tmp_path, fake_blender):
    out = tmp_path / "out"
    (out / ".good.muv-dead1234").mkdir(parents=True)
    (out / ".good.muv-dead1234" / "good.glb").write_text("partial")
    (out / ".other.muv-keep").mkdir()
    path = mesh_file(tmp_path, "good.off", "ok")
    assert batch_main.main(["--out", str(out), "--blender", fake_blender, path]) == 0
    assert sorted(os.listdir(out)) == sorted([".other.muv-keep", "batch.json"] +
                                             ["good" + e for e in job.OUTPUTS])


def test_run_file_refuses_before_starting_blender(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    never = str(tmp_path / "never-run")
    missing = job.run_file(str(tmp_path / "gone.obj"), str(out), never)
    assert not missing["ok"] and "no such file" in missing["error"]
    (tmp_path / "mesh.stl").write_text("solid")
    wrong = job.run_file(str(tmp_path / "mesh.stl"), str(out), never)
    assert not wrong["ok"] and "unsupported file type '.stl'" in wrong["error"]
    (tmp_path / "mesh.obj").write_text("v 0 0 0")
    nothing = job.run_file(str(tmp_path / "mesh.obj"), str(out), never)
    assert not nothing["ok"] and "cannot run blender" in nothing["error"], nothing
    assert os.listdir(out) == []


def test_png_text_chunks_are_stripped(tmp_path):
    header = struct.pack(">IIBBBBB", 2, 1, 8, 2, 0, 0, 0)
    import zlib
    image = zlib.compress(b"\x00" + bytes([10, 20, 30, 40, 50, 60]))
    original = [(b"IHDR", header), (b"tEXt", b"cycles.render_time\x0000:01.02"),
                (b"IDAT", image), (b"tIME", b"\x07\xea\x0c\x0e\x17\x00\x00"), (b"IEND", b"")]
    path = tmp_path / "a.png"
    path.write_bytes(png.encode(original))
    png.strip_text(str(path))
    data = path.read_bytes()
    assert png.chunks(data) == [(b"IHDR", header), (b"IDAT", image), (b"IEND", b"")]
    assert png.size(data) == (2, 1)


@pytest.mark.parametrize("damage, words", [
    (lambda d: b"GIF89a" + d[6:], "signature"),
    (lambda d: d[:-2], "runs past the end"),
    (lambda d: d[:-6], "header cut off"),
    (lambda d: d[:20] + bytes([d[20] ^ 1]) + d[21:], "bad CRC"),
    (lambda d: d[:-12], "no IEND"),
])
def test_damaged_png_is_refused(damage, words):
    header = struct.pack(">IIBBBBB", 1, 1, 8, 0, 0, 0, 0)
    data = png.encode([(b"IHDR", header), (b"IEND", b"")])
    with pytest.raises(ValueError, match=words):
        png.chunks(damage(data))


def test_summary_counts_and_order(tmp_path):
    records = [{"file": "a.off", "ok": True, "error": None, "seconds": 1.0},
               {"file": "b.obj", "ok": False, "error": "b.obj: no mesh", "seconds": 0.5},
               {"file": "c.ply", "ok": True, "error": None, "seconds": 2.0}]
    document = summary.write_summary(records, str(tmp_path), 3.25)
    assert document == {"files": 3, "succeeded": 2, "seconds": 3.25,
                        "failed": [{"file": "b.obj", "error": "b.obj: no mesh"}]}
    assert json.loads((tmp_path / "batch.json").read_text()) == document
    assert os.listdir(tmp_path) == ["batch.json"]


def test_blender_runs_with_huge_pages_unless_told_otherwise():
    from manifold_uv.batch import job
    assert job.blender_environment({"PATH": "/usr/bin"}) == {"PATH": "/usr/bin",
                                                             "MALLOC_CONF": "thp:always"}
    mine = {"MALLOC_CONF": "narenas:1"}
    assert job.blender_environment(mine)["MALLOC_CONF"] == "narenas:1"
    assert mine == {"MALLOC_CONF": "narenas:1"}  # the caller's mapping is left alone
