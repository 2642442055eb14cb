"""The Slurm adapter: the generated job array and merge, run by bash as Slurm would run them and
by a real local slurmctld + slurmd (started here when Debian's slurm-wlm is installed). The
per-file run is job.run_file with tests/python/fake_blender.py as Blender: this tests the engine
plumbing; the Blender side is tested by the batch's own tests and the Dask fault test."""
import json
import os
import shutil
import socket
import subprocess
import sys
import time

import pytest

from manifold_uv.batch import job, slurm

HERE = os.path.dirname(os.path.abspath(__file__))
FAKE_BLENDER = os.path.join(HERE, "fake_blender.py")


def inputs(folder, count=3, bad=True):
    os.makedirs(folder, exist_ok=True)
    paths = []
    for n in range(count):
        paths.append(os.path.join(folder, f"mesh {n}.off"))  # a space: quoting matters
        with open(paths[-1], "w") as f:
            f.write(f"OFF {n}\n" * (n + 1))
    if bad:
        paths.append(os.path.join(folder, "broken.off"))
        with open(paths[-1], "w") as f:
            f.write("BAD\n")
    return paths


def serial(files, folder):
    os.makedirs(folder, exist_ok=True)
    return [job.run_file(p, folder, FAKE_BLENDER) for p in files]


def outputs(folder):
    """{name: bytes} of the files in `folder` except the job folder and batch.json."""
    return {name: open(os.path.join(folder, name), "rb").read()
            for name in sorted(os.listdir(folder)) if name not in (slurm.JOB_FOLDER, "batch.json")}


def directives(script):
    """{option: value} of the #SBATCH lines."""
    lines = [line.split(None, 1)[1] for line in script.splitlines() if line.startswith("#SBATCH")]
    return dict(line.lstrip("-").split("=", 1) for line in lines if "=" in line) | {
        line.lstrip("-"): None for line in lines if "=" not in line}


def test_the_array_has_one_task_per_file_and_the_documented_options(tmp_path):
    files = inputs(str(tmp_path / "in"), count=5)
    out = tmp_path / "out"
    out.mkdir()
    array, merge = slurm.write_job(files, str(out), FAKE_BLENDER, partition="gpu",
                                   time_limit="1:00:00", max_parallel=2)
    text = open(array).read()
    options = directives(text)
    assert options["array"] == "0-5%2"
    assert options["partition"] == "gpu" and options["time"] == "1:00:00"
    assert options["cpus-per-task"] == "1" and "requeue" in options
    assert options["output"] == str(out / ".slurm" / "logs" / "%A_%a.out")
    assert '--index "$SLURM_ARRAY_TASK_ID"' in text
    assert slurm.listed_files(str(out)) == files
    assert "array" not in directives(open(merge).read())
    for script in (array, merge):
        assert subprocess.run(["bash", "-n", script]).returncode == 0
    no_limit = directives(slurm.array_script(7, str(out), FAKE_BLENDER))
    assert no_limit["array"] == "0-6" and "partition" not in no_limit and "time" not in no_limit
    assert "--texture-size" not in text
    sized = slurm.array_script(2, str(out), FAKE_BLENDER,
                               options={"texture_size": 64, "render_size": 32})
    assert "--render-size 32 --texture-size 64 --index" in sized


def test_the_scripts_run_as_slurm_runs_them_give_a_serial_runs_outputs(tmp_path):
    files = inputs(str(tmp_path / "in"))
    expected = serial(files, str(tmp_path / "serial"))
    out = tmp_path / "out"
    out.mkdir()
    array, merge = slurm.write_job(files, str(out), FAKE_BLENDER)
    for index in reversed(range(len(files))):  # array tasks run in any order
        env = dict(os.environ, SLURM_ARRAY_TASK_ID=str(index))
        done = subprocess.run(["bash", array], env=env, capture_output=True, text=True)
        assert done.returncode == (0 if expected[index]["ok"] else 1), done.stderr
    done = subprocess.run(["bash", merge], capture_output=True, text=True)
    assert done.returncode == 1  # one file failed
    assert outputs(str(out)) == outputs(str(tmp_path / "serial"))
    assert len(outputs(str(out))) == 4 * 3
    report = json.load(open(out / "batch.json"))
    assert report["files"] == 4 and report["succeeded"] == 3
    assert report["failed"] == [{"file": files[3], "error": expected[3]["error"]}]
    assert "not a mesh" in report["failed"][0]["error"]
    assert report["seconds"] >= 0


def test_a_task_that_left_no_record_is_a_failed_file(tmp_path):
    files = inputs(str(tmp_path / "in"), count=2, bad=False)
    out = tmp_path / "out"
    out.mkdir()
    slurm.write_job(files, str(out), FAKE_BLENDER)
    slurm.run_task(str(out), FAKE_BLENDER, 1)  # task 0 never ran (cancelled, out of time)
    report = slurm.merge(str(out))
    assert report["succeeded"] == 1
    assert report["failed"] == [{"file": files[0], "error":
                                 f"{files[0]}: array task 0 left no record (see "
                                 f"{out / '.slurm' / 'logs' / '*_0.out'})"}]


def test_resubmitting_forgets_the_earlier_records(tmp_path):
    files = inputs(str(tmp_path / "in"), count=1, bad=False)
    out = tmp_path / "out"
    out.mkdir()
    slurm.write_job(files, str(out), FAKE_BLENDER)
    slurm.run_task(str(out), FAKE_BLENDER, 0)
    slurm.write_job(files, str(out), FAKE_BLENDER)
    assert slurm.merge(str(out))["succeeded"] == 0


def test_bad_jobs_are_refused(tmp_path):
    out = str(tmp_path)
    with pytest.raises(ValueError, match="at least one input file"):
        slurm.write_job([], out, "blender")
    with pytest.raises(ValueError, match="line break in its name"):
        slurm.write_job([str(tmp_path / "a\nb.off")], out, "blender")
    with pytest.raises(ValueError, match="would both write cow"):
        slurm.write_job([str(tmp_path / "x" / "cow.off"), str(tmp_path / "cow.ply")], out,
                        "blender")
    with pytest.raises(ValueError, match="output folder .*nowhere does not exist"):
        slurm.write_job([str(tmp_path / "a.off")], str(tmp_path / "nowhere"), "blender")
    for bad in (0, -2, 1.5, True):
        with pytest.raises(ValueError, match="max_parallel should be a whole number"):
            slurm.write_job([str(tmp_path / "a.off")], out, "blender", max_parallel=bad)
    for bad in (0, 16385, 2.5, "64"):
        with pytest.raises(ValueError, match="texture_size should be a whole number from 1"):
            slurm.write_job([str(tmp_path / "a.off")], out, "blender",
                            options={"texture_size": bad})
    with pytest.raises(ValueError, match="unknown job option 'samples'"):
        slurm.write_job([str(tmp_path / "a.off")], out, "blender", options={"samples": 4})


def test_an_index_outside_the_list_is_refused(tmp_path):
    files = inputs(str(tmp_path / "in"), count=2, bad=False)
    slurm.write_job(files, str(tmp_path), FAKE_BLENDER)
    for index in (-1, 2):
        with pytest.raises(ValueError, match=f"array index {index} is outside the file list "
                                             f"of 2 files"):
            slurm.run_task(str(tmp_path), FAKE_BLENDER, index)


def test_sbatch_output_is_parsed_or_refused():
    assert slurm.job_id("1234\n") == "1234"
    assert slurm.job_id("77;cluster\n") == "77"
    with pytest.raises(ValueError, match="sbatch printed 'Submitted batch job 5'"):
        slurm.job_id("Submitted batch job 5")


def test_the_command_line_reports_bad_arguments_with_status_2(tmp_path, capsys):
    assert slurm.main(["script", "--out", str(tmp_path / "nowhere"), "a.off"]) == 2
    assert "output folder" in capsys.readouterr().err
    assert slurm.main(["script", "--out", str(tmp_path), "a.off"]) == 0
    printed = capsys.readouterr().out.splitlines()
    assert printed[0].startswith("ARRAY=$(sbatch --parsable ")
    assert printed[1].startswith("sbatch --parsable --dependency=afterany:$ARRAY ")


# -- a real Slurm: slurmctld + slurmd on this machine ------------------------------------------


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def slurm_binaries():
    names = ("slurmctld", "slurmd", "sbatch", "sinfo")
    found = {n: shutil.which(n) or shutil.which(n, path="/usr/sbin:/usr/bin") for n in names}
    return found if all(found.values()) else None


@pytest.fixture
def local_slurm(tmp_path, monkeypatch):
    """SLURM_CONF of a one-node cluster (this machine, 2 CPUs) whose daemons run in the test."""
    found = slurm_binaries()
    if found is None:
        pytest.skip("Debian's slurmctld/slurmd/slurm-client are not installed")
    import getpass
    root = tmp_path / "slurm"
    for sub in ("state", "spool", "log"):
        (root / sub).mkdir(parents=True)
    node, user = socket.gethostname().split(".")[0], getpass.getuser()
    conf = root / "slurm.conf"
    conf.write_text(f"""ClusterName=manifolduv
SlurmctldHost={node}(127.0.0.1)
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
AuthType=auth/none
CredType=cred/none
SlurmUser={user}
SlurmdUser={user}
StateSaveLocation={root}/state
SlurmdSpoolDir={root}/spool
SlurmctldPidFile={root}/slurmctld.pid
SlurmdPidFile={root}/slurmd.pid
SlurmctldLogFile={root}/log/slurmctld.log
SlurmdLogFile={root}/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
NodeName={node} NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=batch Nodes={node} Default=YES MaxTime=INFINITE State=UP
""")
    monkeypatch.setenv("SLURM_CONF", str(conf))
    daemons = []
    try:
        for name in ("slurmctld", "slurmd"):
            log = open(root / "log" / f"{name}.out", "w")
            daemons.append(subprocess.Popen([found[name], "-D", "-f", str(conf)], stdout=log,
                                            stderr=subprocess.STDOUT, start_new_session=True))
            log.close()
            time.sleep(1.0)
        deadline = time.monotonic() + 30
        while True:
            state = subprocess.run([found["sinfo"], "-h", "-o", "%T"], capture_output=True,
                                   text=True).stdout.strip()
            if state == "idle":
                break
            if time.monotonic() > deadline or any(d.poll() is not None for d in daemons):
                pytest.fail(f"the local Slurm did not come up (node state {state!r}); logs in "
                            f"{root / 'log'}")
            time.sleep(0.5)
        yield conf
    finally:
        for daemon in reversed(daemons):
            daemon.terminate()
            try:
                daemon.wait(timeout=10)
            except subprocess.TimeoutExpired:
                daemon.kill()
                daemon.wait()


def test_a_real_slurm_runs_the_array_and_the_merge(tmp_path, local_slurm):
    files = inputs(str(tmp_path / "in"), count=4)
    serial(files, str(tmp_path / "serial"))
    out = tmp_path / "out"
    out.mkdir()
    done = subprocess.run([sys.executable, "-m", "manifold_uv.batch.slurm", "submit", "--out",
                           str(out), "--blender", FAKE_BLENDER, *files],
                          capture_output=True, text=True, env=dict(os.environ,
                                                                   PYTHONPATH=slurm.ADDON_DIR))
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("submitted array job ")
    deadline = time.monotonic() + 90
    while not (out / "batch.json").exists():
        assert time.monotonic() < deadline, "the Slurm batch did not finish within 90 s"
        time.sleep(0.5)
    report = json.load(open(out / "batch.json"))
    assert report["files"] == 5 and report["succeeded"] == 4
    assert [f["file"] for f in report["failed"]] == [files[4]]
    assert outputs(str(out)) == outputs(str(tmp_path / "serial"))
    logs = sorted(os.listdir(out / ".slurm" / "logs"))
    assert len([name for name in logs if not name.startswith("merge_")]) == 5
