"""The batch on Dask distributed: local clusters with injected tasks, bad arguments, and the
fault test with real dask-scheduler / dask-worker processes running Blender over CGAL meshes."""
import io
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time

import pytest

from dask.utils import key_split

import batch_outputs
import cgal_data
import cluster_tasks
from manifold_uv.batch import cluster


def write_inputs(folder, contents):
    """{name: text} as files in `folder`; returns their paths in the order given."""
    os.makedirs(folder, exist_ok=True)
    paths = []
    for name, text in contents.items():
        path = os.path.join(folder, name)
        with open(path, "w") as f:
            f.write(text)
        paths.append(path)
    return paths


def outputs(folder):
    """{name: bytes} of the outputs in `folder` (the attempt counters aside)."""
    return {name: open(os.path.join(folder, name), "rb").read()
            for name in sorted(os.listdir(folder)) if name != cluster_tasks.ATTEMPTS}


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


# -- a local cluster with injected tasks ------------------------------------------------------


def test_every_file_once_in_order_and_equal_to_a_serial_run(tmp_path):
    contents = {f"m{n}.off": f"OFF mesh {n}\n" * (n + 1) for n in range(6)}
    contents["broken.off"] = "BAD mesh\n"
    contents["unreadable.off"] = "RAISE\n"
    files = write_inputs(tmp_path / "in", contents)
    files.reverse()  # records follow the input order, not the order of completion
    serial, distributed = tmp_path / "serial", tmp_path / "distributed"
    serial.mkdir()
    distributed.mkdir()
    expected = [cluster.run_task(cluster_tasks.fingerprint, p, str(serial), "blender", {})
                for p in files]

    stream = io.StringIO()
    records = cluster.run_on_cluster(files, str(distributed), "blender", workers=2,
                                     task=cluster_tasks.fingerprint, options={"delay": 0.2},
                                     progress=stream)

    assert [r["file"] for r in records] == files
    assert [r["ok"] for r in records] == [e["ok"] for e in expected]
    assert [r["error"] for r in records] == [e["error"] for e in expected]
    broken = records[files.index(str(tmp_path / "in" / "broken.off"))]
    assert broken["error"].endswith("bad mesh")
    unreadable = records[files.index(str(tmp_path / "in" / "unreadable.off"))]
    assert "RuntimeError: cannot read" in unreadable["error"]
    assert outputs(distributed) == outputs(serial)
    assert len(outputs(distributed)) == 6
    # A failing file is a result, not an exception: it ran once, as every other file.
    assert [cluster_tasks.attempts(str(distributed), p) for p in files] == [1] * len(files)
    lines = stream.getvalue().splitlines()
    assert len(lines) == len(files)
    assert lines[-1].endswith("8/8 done, 2 failed, 0 remaining, " + lines[-1].split(", ")[-1])
    assert lines[-1].startswith("[" + "#" * cluster.Progress.WIDTH + "]")


def test_a_file_listed_twice_is_one_task(tmp_path):
    files = write_inputs(tmp_path / "in", {"a.off": "OFF a\n", "b.off": "OFF b\n"})
    out = tmp_path / "out"
    out.mkdir()
    again = os.path.relpath(files[0])  # the same file, spelt differently
    records = cluster.run_on_cluster([files[0], files[1], again], str(out), "blender",
                                     workers=1, task=cluster_tasks.fingerprint,
                                     progress=io.StringIO())
    assert [r["file"] for r in records] == [files[0], files[1], again]
    assert all(r["ok"] for r in records)
    assert cluster_tasks.attempts(str(out), files[0]) == 1


def test_a_killed_worker_has_its_file_rerun_elsewhere(tmp_path):
    contents = {f"m{n}.off": f"OFF {n}\n" for n in range(5)}
    contents["doomed.off"] = "KILL\n"
    files = write_inputs(tmp_path / "in", contents)
    out = tmp_path / "out"
    out.mkdir()
    records = cluster.run_on_cluster(files, str(out), "blender", workers=2,
                                     task=cluster_tasks.kill_worker_once,
                                     options={"delay": 0.3}, progress=io.StringIO())
    assert all(r["ok"] for r in records), records
    doomed = str(tmp_path / "in" / "doomed.off")
    # One attempt died with its worker, one more finished it; nothing else was lost, though
    # the killed worker may have held a second file (re-run, so counted at most twice).
    assert cluster_tasks.attempts(str(out), doomed) == 2
    assert all(1 <= cluster_tasks.attempts(str(out), p) <= 2 for p in files)
    assert sorted(outputs(out)) == [f"m{n}.json" for n in range(5)]


def test_a_file_that_kills_every_worker_is_reported_after_allowed_failures(tmp_path,
                                                                           monkeypatch):
    monkeypatch.setattr(cluster, "ALLOWED_FAILURES", 1)  # not Dask's default 3: it is applied
    contents = {"poison.off": "KILL\n", "a.off": "OFF a\n", "b.off": "OFF b\n"}
    files = write_inputs(tmp_path / "in", contents)
    out = tmp_path / "out"
    out.mkdir()
    records = cluster.run_on_cluster(files, str(out), "blender", workers=2,
                                     task=cluster_tasks.kill_worker_always,
                                     progress=io.StringIO())
    poison, a, b = records
    assert not poison["ok"]
    assert "lost" in poison["error"] and "allowed-failures is 1" in poison["error"]
    assert cluster_tasks.attempts(str(out), files[0]) == 2
    assert a["ok"] and b["ok"]
    assert sorted(outputs(out)) == ["a.json", "b.json"]


def test_scratch_folders_of_lost_workers_are_removed(tmp_path):
    files = write_inputs(tmp_path / "in", {"a.off": "OFF a\n"})
    out = tmp_path / "out"
    (out / ".a.muv-dead1234").mkdir(parents=True)  # what a worker killed in job.run_file leaves
    (out / ".other.muv-keep").mkdir()  # not a file of this batch: left alone
    cluster.run_on_cluster(files, str(out), "blender", workers=1, task=cluster_tasks.fingerprint,
                           progress=io.StringIO())
    assert sorted(os.listdir(out)) == [".other.muv-keep", "a.json", cluster_tasks.ATTEMPTS]


def test_no_files_start_no_cluster(tmp_path):
    assert cluster.run_on_cluster([], str(tmp_path), "blender", workers=2) == []


# -- the task key, the progress bar ------------------------------------------------------------


def test_task_keys_follow_the_paths_and_form_one_group(tmp_path):
    a = str(tmp_path / "a.off")
    assert cluster.task_key(a, str(tmp_path)) == cluster.task_key(os.path.relpath(a),
                                                                  os.path.relpath(tmp_path))
    assert cluster.task_key(a, str(tmp_path)) != cluster.task_key(a, str(tmp_path / "x"))
    assert cluster.task_key(a, str(tmp_path)) != cluster.task_key(str(tmp_path / "b.off"),
                                                                  str(tmp_path))
    assert key_split(cluster.task_key(a, str(tmp_path))) == cluster.KEY_PREFIX


class Terminal(io.StringIO):
    def isatty(self):
        return True


def test_progress_redraws_one_line_on_a_terminal():
    stream = Terminal()
    bar = cluster.Progress(4, stream)
    for ok in (True, False, True, True):
        bar.update({"ok": ok})
    bar.close()
    text = stream.getvalue()
    assert text.count("\n") == 1 and text.endswith("\n")
    frames = text.strip("\n").split("\r")[1:]
    assert [f.split("] ")[1].split(", ")[:3] for f in frames] == [
        ["1/4 done", "0 failed", "3 remaining"], ["2/4 done", "1 failed", "2 remaining"],
        ["3/4 done", "1 failed", "1 remaining"], ["4/4 done", "1 failed", "0 remaining"]]
    assert frames[1].startswith("[" + "#" * 15 + "-" * 15 + "]")
    rate = float(frames[-1].split(", ")[-1].split()[0])
    assert rate > 0


# -- bad arguments ---------------------------------------------------------------------------


@pytest.mark.parametrize("address", ["127.0.0.1:8786", "tcp://127.0.0.1", "tcp://:8786",
                                     "tcp://127.0.0.1:0", "tcp://127.0.0.1:70000",
                                     "tcp://127.0.0.1:port", "inproc://x", 8786])
def test_a_malformed_scheduler_address_is_refused(tmp_path, address):
    with pytest.raises(ValueError, match="should look like tcp://HOST:PORT"):
        cluster.run_on_cluster(["a.off"], str(tmp_path), "blender", scheduler=address)


@pytest.mark.parametrize("workers", [0, -1, 1.5, "2", True])
def test_a_bad_number_of_workers_is_refused(tmp_path, workers):
    with pytest.raises(ValueError, match="workers should be a whole number of at least 1"):
        cluster.run_on_cluster(["a.off"], str(tmp_path), "blender", workers=workers)


def test_scheduler_or_workers_exactly_one(tmp_path):
    with pytest.raises(ValueError, match="either a scheduler address or a number of workers"):
        cluster.run_on_cluster(["a.off"], str(tmp_path), "blender")
    with pytest.raises(ValueError, match="not both"):
        cluster.run_on_cluster(["a.off"], str(tmp_path), "blender",
                               scheduler="tcp://127.0.0.1:8786", workers=2)


def test_a_missing_output_folder_is_refused(tmp_path):
    with pytest.raises(ValueError, match=f"output folder {tmp_path / 'nowhere'} does not exist"):
        cluster.run_on_cluster(["a.off"], str(tmp_path / "nowhere"), "blender", workers=1)


def test_two_files_with_one_stem_are_refused(tmp_path):
    first, second = str(tmp_path / "x" / "cow.off"), str(tmp_path / "y" / "cow.obj")
    with pytest.raises(ValueError, match=f"{first} and {second} would both write cow"):
        cluster.run_on_cluster([first, second], str(tmp_path), "blender", workers=1)


def test_an_unreachable_scheduler_fails_at_once(tmp_path):
    address = f"tcp://127.0.0.1:{free_port()}"  # nothing listens there
    start = time.perf_counter()
    with pytest.raises(ConnectionError, match=f"cannot reach the Dask scheduler at {address}"):
        cluster.run_on_cluster(["a.off"], str(tmp_path), "blender", scheduler=address)
    assert time.perf_counter() - start < 1.0


def test_an_unroutable_scheduler_fails_within_the_connect_timeout(tmp_path):
    address = "tcp://192.0.2.1:8786"  # TEST-NET-1 (RFC 5737): never routed
    start = time.perf_counter()
    with pytest.raises(ConnectionError, match="cannot reach the Dask scheduler at tcp://192.0.2"):
        cluster.run_on_cluster(["a.off"], str(tmp_path), "blender", scheduler=address)
    assert time.perf_counter() - start < cluster.CONNECT_SECONDS + 1.0


# -- the fault test: dask-scheduler and two dask-worker processes, Blender, CGAL meshes -------

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ADDON = os.path.join(REPO, "addon")
# A dozen small CGAL meshes of the shapes the map handles: spheres, disks, a torus.
FAULT_MESHES = ["beam.off", "cheese-box.off", "corner.off", "corner_poly.off", "cross.off",
                "corner_with_hole.off", "corner_tris_with_hole.off", "P.off", "blob.off",
                "blob-closed.off", "cactus.off"]
SIZES = ["--texture-size", "64", "--render-size", "48"]
BATCH_TIMEOUT = 600


def blender_path():
    path = os.environ.get("MANIFOLD_UV_BLENDER") or shutil.which("blender")
    if path is None:
        pytest.fail("blender is missing (Debian's blender runs each batch file)")
    native = [n for n in os.listdir(os.path.join(ADDON, "manifold_uv")) if n.startswith("_native")]
    if not native:
        pytest.fail("addon/manifold_uv/_native*.so is missing: build first (see README)")
    return path


def batch_command(out, *args):
    return [sys.executable, "-m", "manifold_uv.batch", "--out", str(out), *SIZES, *args]


def addon_env():
    return dict(os.environ, PYTHONPATH=ADDON + os.pathsep + os.environ.get("PYTHONPATH", ""))


class Processes:
    """Processes started in their own sessions, SIGKILLed with their children at the end."""

    def __init__(self):
        self.started = []

    def start(self, command, log, **env):
        with open(log, "w") as f:
            process = subprocess.Popen(command, stdout=f, stderr=subprocess.STDOUT,
                                       env=dict(addon_env(), **env), start_new_session=True)
        self.started.append(process)
        return process

    def kill(self, process):
        try:
            os.killpg(process.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        process.wait(timeout=30)

    def stop_all(self):
        for process in reversed(self.started):
            self.kill(process)


@pytest.fixture
def processes():
    started = Processes()
    yield started
    started.stop_all()


@pytest.fixture(scope="module")
def fault_inputs(tmp_path_factory):
    """The meshes (copied, so their paths are the test's) and one bad: a truncated OFF."""
    folder = tmp_path_factory.mktemp("inputs")
    files = []
    for name in FAULT_MESHES:
        files.append(str(folder / name))
        shutil.copyfile(cgal_data.mesh_path(name), files[-1])
    bad = folder / "truncated.off"
    with open(cgal_data.mesh_path("cow.off")) as f:
        bad.write_text("".join(f.readlines()[:40]))
    files.insert(5, str(bad))
    return files


@pytest.fixture(scope="module")
def serial_outputs(fault_inputs, tmp_path_factory):
    """The serial batch's outputs of the fault test's inputs."""
    blender_path()
    out = tmp_path_factory.mktemp("serial")
    done = subprocess.run(batch_command(out, *fault_inputs), capture_output=True, text=True,
                          env=addon_env(), timeout=BATCH_TIMEOUT)
    assert done.returncode == 1, done.stderr  # the truncated file fails, the others succeed
    report = json.load(open(out / "batch.json"))
    assert report["succeeded"] == len(fault_inputs) - 1, report["failed"]
    return out


def wait_for(condition, seconds, what):
    deadline = time.monotonic() + seconds
    while True:
        value = condition()
        if value:
            return value
        if time.monotonic() > deadline:
            pytest.fail(f"timed out after {seconds} s waiting for {what}")
        time.sleep(0.2)


def test_a_worker_killed_mid_batch_changes_no_output(fault_inputs, serial_outputs, tmp_path,
                                                     processes):
    from distributed import Client

    def transitions(dask_scheduler):
        """On the scheduler (a local function, so it is pickled by value): the transition log
        as (key, from, to, stimulus)."""
        return [(e[0], e[1], e[2], e[4]) for e in dask_scheduler.transition_log]

    blender = blender_path()
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    # One file per worker at a time and no stealing (README's advice for a batch scheduler):
    # then a task is sent to a worker only to run there, and the transition log counts runs.
    processes.start(["dask-scheduler", "--host", "127.0.0.1", "--port", str(port),
                     "--no-dashboard"], tmp_path / "scheduler.log",
                    DASK_DISTRIBUTED__SCHEDULER__WORKER_SATURATION="1.0",
                    DASK_DISTRIBUTED__SCHEDULER__WORK_STEALING="False")
    wait_for(lambda: _accepts(port), 60, "the scheduler to listen")
    workers = {}
    for name in ("victim", "survivor"):
        workers[name] = processes.start(
            ["dask-worker", address, "--name", name, "--nworkers", "1", "--nthreads", "1",
             "--host", "127.0.0.1", "--no-dashboard", "--death-timeout", "60"],
            tmp_path / f"{name}.log")
    out = tmp_path / "distributed"
    with Client(address, timeout="30s", set_as_default=False) as observer:
        observer.wait_for_workers(2, timeout=60)
        victim = {w["name"]: a for a, w in observer.scheduler_info()["workers"].items()}["victim"]
        batch = processes.start(batch_command(out, "--scheduler", address, "--blender", blender,
                                              *fault_inputs), tmp_path / "batch.log")

        bad_key = cluster.task_key(fault_inputs[5], str(out))

        def held_on_victim(dask_scheduler):
            return [ts.key for ts in dask_scheduler.workers[victim].has_what]

        def victim_busy_after_a_finished_file():
            # Mid-run: a file is done, the victim runs a good file (the bad one must run once)
            # and holds no result the client has not collected yet (such a result would be
            # lost with it and its file run again, as Dask does for lost data).
            done = os.path.isdir(out) and any(n.endswith(".json") for n in os.listdir(out))
            busy = [k for k in observer.processing(workers=[victim]).get(victim, ())
                    if k != bad_key]
            held = observer.run_on_scheduler(held_on_victim)
            return busy if done and busy and not held else None

        wait_for(victim_busy_after_a_finished_file, BATCH_TIMEOUT, "a busy victim")
        processes.kill(workers["victim"])  # SIGKILL: the worker, its nanny and its Blender
        status = batch.wait(timeout=BATCH_TIMEOUT)
        log = open(tmp_path / "batch.log").read()
        assert status == 1, log  # only the truncated file failed
        log_entries = observer.run_on_scheduler(transitions)

    keys = {cluster.task_key(p, str(out)): p for p in fault_inputs}
    started = {}  # key -> times sent to a worker
    for key, _, finish, _ in log_entries:
        if finish == "processing":
            started[key] = started.get(key, 0) + 1
    story = [e for e in log_entries if started.get(e[0], 0) > 1]
    # The file the victim was running ran again on the survivor, and at most one more: the
    # one it may have finished in the instant before the kill whose record never reached the
    # scheduler (seen in 2 of 5 runs here at load 12: the same outputs, renamed over). Every
    # other file, the failed one too, ran once.
    assert sorted(k for k in started if k in keys) == sorted(keys)
    runs = sorted(started[k] for k in keys)
    assert runs[-1] == 2 and runs.count(2) <= 2 and set(runs) == {1, 2}, (runs, story)
    assert started[bad_key] == 1
    report = json.load(open(out / "batch.json"))
    expected = json.load(open(serial_outputs / "batch.json"))
    assert batch_outputs.without_seconds(report) == batch_outputs.without_seconds(expected)
    assert [f["file"] for f in report["failed"]] == [fault_inputs[5]]
    assert not [n for n in os.listdir(out) if n.startswith(".")]  # no scratch folder left
    assert batch_outputs.differences(str(serial_outputs), str(out), blender) == []
    progress = [line for line in log.splitlines() if " done, " in line]
    assert progress[-1].split("] ")[1].startswith(
        f"{len(fault_inputs)}/{len(fault_inputs)} done, 1 failed, 0 remaining")


def _accepts(port):
    try:
        with socket.create_connection(("127.0.0.1", port), timeout=1):
            return True
    except OSError:
        return False


def test_the_batch_command_refuses_an_unreachable_scheduler_at_once(tmp_path, fault_inputs):
    address = f"tcp://127.0.0.1:{free_port()}"
    start = time.perf_counter()
    done = subprocess.run(batch_command(tmp_path / "out", "--scheduler", address,
                                        fault_inputs[0]), capture_output=True, text=True,
                          env=addon_env(), timeout=60)
    assert done.returncode == 2
    assert f"cannot reach the Dask scheduler at {address}" in done.stderr
    assert time.perf_counter() - start < 15  # the interpreter and dask imports included


def test_a_scheduler_lost_mid_batch_is_a_connection_error(tmp_path, processes):
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    here = os.path.dirname(os.path.abspath(__file__))
    scheduler = processes.start(["dask-scheduler", "--host", "127.0.0.1", "--port", str(port),
                                 "--no-dashboard"], tmp_path / "scheduler.log")
    wait_for(lambda: _accepts(port), 60, "the scheduler to listen")
    processes.start(["dask-worker", address, "--nthreads", "1", "--host", "127.0.0.1",
                     "--no-dashboard", "--death-timeout", "30"], tmp_path / "worker.log",
                    PYTHONPATH=ADDON + os.pathsep + here)  # cluster_tasks for the workers
    files = write_inputs(tmp_path / "in", {f"m{n}.off": f"OFF {n}\n" for n in range(4)})
    out = tmp_path / "out"
    out.mkdir()
    stream = io.StringIO()

    def kill_after_the_first_file():
        wait_for(lambda: "1/4 done" in stream.getvalue(), 120, "the first file")
        processes.kill(scheduler)

    killer = threading.Thread(target=kill_after_the_first_file, daemon=True)
    killer.start()
    start = time.perf_counter()
    with pytest.raises(ConnectionError, match=f"lost the Dask scheduler at {address} mid-batch"):
        cluster.run_on_cluster(files, str(out), "blender", scheduler=address,
                               task=cluster_tasks.fingerprint, options={"delay": 2.0},
                               progress=stream)
    killer.join(timeout=5)
    assert time.perf_counter() - start < 60


def test_a_task_the_workers_cannot_import_is_a_failed_file_each(tmp_path, monkeypatch):
    """A worker without the task's module (manifold_uv off its PYTHONPATH, say) reports it."""
    hidden = tmp_path / "client_only"
    hidden.mkdir()
    (hidden / "client_only_task.py").write_text(
        "def run(path, out_dir, blender):\n"
        "    return {'file': path, 'ok': True, 'error': None, 'seconds': 0.0}\n")
    monkeypatch.syspath_prepend(str(hidden))
    import client_only_task
    monkeypatch.setattr(sys, "path", [p for p in sys.path if p != str(hidden)])
    files = write_inputs(tmp_path / "in", {"a.off": "OFF a\n", "b.off": "OFF b\n"})
    out = tmp_path / "out"
    out.mkdir()
    records = cluster.run_on_cluster(files, str(out), "blender", workers=1,
                                     task=client_only_task.run, progress=io.StringIO())
    assert [r["ok"] for r in records] == [False, False]
    for record, path in zip(records, files):
        assert record["file"] == path
        assert record["error"].startswith(f"{path}: the task failed on the worker: ")
        assert "No module named 'client_only_task'" in record["error"]


def test_the_output_comparison_sees_what_differs(tmp_path):
    """batch_outputs.differences, which the fault test relies on, can fail: seconds aside,
    every changed byte or field and every missing file is named."""
    a, b = tmp_path / "a", tmp_path / "b"
    for folder, seconds in ((a, 1.5), (b, 7.25)):
        folder.mkdir()
        (folder / "m.json").write_text(json.dumps({"seconds": seconds, "map": {"charts": 6,
                                                                              "seconds": seconds}}))
        (folder / "m.png").write_bytes(b"\x89PNG same")
        (folder / ".m.muv-scratch").mkdir()  # hidden scratch folders are not outputs
    assert batch_outputs.differences(str(a), str(b), "blender") == []
    (b / "m.json").write_text(json.dumps({"seconds": 1.5, "map": {"charts": 9, "seconds": 1.5}}))
    (b / "m.png").write_bytes(b"\x89PNG diff")
    (a / "n.glb").write_bytes(b"glTF")
    assert batch_outputs.differences(str(a), str(b), "blender") == [
        "files differ: ['m.json', 'm.png', 'n.glb'] vs ['m.json', 'm.png']",
        "m.json: JSON differs beyond its seconds fields", "m.png: bytes differ"]
