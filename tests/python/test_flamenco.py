"""The Flamenco 3 job type, compiled by Node.js against tests/python/flamenco_mock/ (Flamenco
is not in Debian): its tasks and commands, its refusals, and the command lines a Worker would
run, and those command lines run with the real Blender, whose outputs must be a serial run's."""
import json
import os
import shutil
import subprocess

import pytest

import batch_outputs
import cgal_data
from manifold_uv.batch import job

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
JOB_TYPE = os.path.join(REPO, "addon", "manifold_uv", "batch", "flamenco", "manifold_uv_batch.js")
MOCK = os.path.join(HERE, "flamenco_mock", "compile_job.js")
VARIABLES = {"blender": "/opt/blender/blender", "blenderArgs": "-b -y"}


def node():
    path = shutil.which("node")
    if path is None:
        pytest.fail("node is missing (Node.js runs the Flamenco job compiler)")
    return path


def compile_job(tmp_path, settings, variables=VARIABLES):
    """(exit status, compiled job or None, stderr) of the job type on `settings`."""
    job_file, vars_file = tmp_path / "job.json", tmp_path / "vars.json"
    job_file.write_text(json.dumps({"name": "test", "settings": settings}))
    vars_file.write_text(json.dumps(variables))
    done = subprocess.run([node(), MOCK, JOB_TYPE, str(job_file), str(vars_file)],
                          capture_output=True, text=True, timeout=60)
    compiled = json.loads(done.stdout) if done.returncode == 0 else None
    return done.returncode, compiled, done.stderr


def settings_for(files, out_dir="/srv/out", **more):
    return {"files": "\n".join(files), "out_dir": out_dir,
            "batch_script": "/srv/addon/manifold_uv/batch/blender_job.py", **more}


def test_one_blender_render_task_per_file_running_the_batch_script(tmp_path):
    files = ["/srv/in/cow.off", "/srv/in/bunny.obj", "/srv/in/a b.ply"]
    status, compiled, err = compile_job(tmp_path, settings_for(files))
    assert status == 0, err
    assert compiled["label"] == "Manifold UV Batch"
    tasks = compiled["tasks"]
    assert [t["name"] for t in tasks] == ["manifold_uv-cow", "manifold_uv-bunny", "manifold_uv-a b"]
    for task, path in zip(tasks, files):
        assert task["type"] == "blender" and task["dependencies"] == []
        [command] = task["commands"]
        assert command["name"] == "blender-render"
        argv = command["argv"]
        assert argv[:4] == ["/opt/blender/blender", "-b", "-y", "-b"]
        scratch = f"/srv/out/.{job.stem(path)}.muv-flamenco"
        # The same Blender run as job.run_file's, writing into its own scratch folder.
        serial = job.blender_command("/opt/blender/blender", path, scratch)
        separator = argv.index("--")
        assert argv[separator:] == serial[serial.index("--"):]
        before = argv[:separator]
        assert before[before.index("--python") + 1] == "/srv/addon/manifold_uv/batch/blender_job.py"
        for flag in ("--factory-startup", "--python-exit-code"):
            assert flag in before and before.index(flag) < before.index("--python")
        assert before[before.index("--python-exit-code") + 1] == "1"
        # Prepare, script, then the renames into the output folder, in that order.
        exprs = [i for i, a in enumerate(before) if a == "--python-expr"]
        assert len(exprs) == 2 and exprs[0] < before.index("--python") < exprs[1]


def test_sizes_reach_the_batch_script(tmp_path):
    status, compiled, err = compile_job(tmp_path, settings_for(["/m/x.off"], texture_size=256,
                                                               render_size=64))
    assert status == 0, err
    argv = compiled["tasks"][0]["commands"][0]["argv"]
    tail = argv[argv.index("--"):]
    assert tail[tail.index("--texture-size") + 1] == "256"
    assert tail[tail.index("--render-size") + 1] == "64"
    status, compiled, err = compile_job(tmp_path, settings_for(["/m/x.off"]))
    assert "--texture-size" not in compiled["tasks"][0]["commands"][0]["argv"]


def test_stems_are_pythons(tmp_path):
    names = ["/d/plain.off", "/d/two.dots.obj", "/d/.hidden.ply", "/d/UPPER.OFF", "/d/x.glb"]
    status, compiled, err = compile_job(tmp_path, settings_for(names))
    assert status == 0, err
    assert [t["name"] for t in compiled["tasks"]] == ["manifold_uv-" + job.stem(n) for n in names]


def test_blank_lines_and_spaces_around_paths_are_ignored(tmp_path):
    settings = settings_for([])
    settings["files"] = "\n  /d/a.off  \n\r\n/d/b.off\n"
    status, compiled, err = compile_job(tmp_path, settings)
    assert status == 0, err
    assert [t["name"] for t in compiled["tasks"]] == ["manifold_uv-a", "manifold_uv-b"]


@pytest.mark.parametrize("settings, message", [
    (settings_for([" ", ""]), "the files setting lists no input file"),
    (settings_for(["/d/a.off", "/d/notes.txt"]), "/d/notes.txt: unsupported file type '.txt'"),
    (settings_for(["/d/noext"]), "/d/noext: unsupported file type ''"),
    (settings_for(["/d/x/cow.off", "/d/y/cow.obj"]),
     "input files /d/x/cow.off and /d/y/cow.obj would both write cow.*"),
    (settings_for(["/d/a.off"], texture_size=-4), "texture_size should be a whole number"),
    (settings_for(["/d/a.off"], render_size=2.5), "render_size should be a whole number"),
    ({"files": "/d/a.off", "batch_script": "/s.py"}, "missing the required setting out_dir"),
    ({"files": "/d/a.off", "out_dir": "/o"}, "missing the required setting batch_script"),
])
def test_bad_jobs_are_refused(tmp_path, settings, message):
    status, compiled, err = compile_job(tmp_path, settings)
    assert status == 1 and compiled is None
    assert message in err


def test_the_mock_refuses_a_broken_job_type(tmp_path):
    """The mock's own checks can fail: a job type with a bad setting type is refused."""
    broken = tmp_path / "broken.js"
    broken.write_text(open(JOB_TYPE).read().replace('type: "int32"', 'type: "integer"', 1))
    job_file = tmp_path / "job.json"
    job_file.write_text(json.dumps({"settings": settings_for(["/d/a.off"])}))
    done = subprocess.run([node(), MOCK, str(broken), str(job_file)], capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 1 and "has unknown type integer" in done.stderr


def test_the_workers_command_lines_give_a_serial_runs_outputs(tmp_path):
    """What a Worker would run, run here with the real Blender: the outputs are job.run_file's."""
    blender = shutil.which("blender")
    if blender is None or not any(n.startswith("_native") for n in os.listdir(
            os.path.join(REPO, "addon", "manifold_uv"))):
        pytest.fail("blender and addon/manifold_uv/_native*.so are needed: build first")
    folder = tmp_path / "in"
    folder.mkdir()
    files = []
    for name in ("beam.off", "P.off"):
        files.append(str(folder / name))
        shutil.copyfile(cgal_data.mesh_path(name), files[-1])
    files.append(str(folder / "truncated.off"))
    with open(cgal_data.mesh_path("cow.off")) as f:
        open(files[-1], "w").write("".join(f.readlines()[:40]))
    serial, out = tmp_path / "serial", tmp_path / "flamenco"
    serial.mkdir()
    out.mkdir()
    records = [job.run_file(p, str(serial), blender, texture_size=64, render_size=48)
               for p in files]
    assert [r["ok"] for r in records] == [True, True, False], records

    settings = settings_for(files, out_dir=str(out), texture_size=64, render_size=48)
    settings["batch_script"] = job.BLENDER_JOB
    status, compiled, err = compile_job(tmp_path, settings,
                                        {"blender": blender, "blenderArgs": "-b -y"})
    assert status == 0, err
    for task, record in zip(compiled["tasks"], records):
        done = subprocess.run(task["commands"][0]["argv"], capture_output=True, text=True,
                              timeout=300)
        assert done.returncode == (0 if record["ok"] else 1), done.stderr[-2000:]
    assert batch_outputs.differences(str(serial), str(out), blender) == []
    # A failed file moved nothing; its scratch folder keeps the reason for Flamenco's retry.
    error = (out / ".truncated.muv-flamenco" / job.ERROR_FILE).read_text()
    assert error.strip() in records[2]["error"]
    assert sorted(n for n in os.listdir(out) if n.startswith(".")) == [".truncated.muv-flamenco"]
