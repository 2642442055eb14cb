"""The batch on Dask distributed: local clusters with injected tasks, bad arguments, and the
fault test with real dask-scheduler / dask-worker processes running Blender over CGAL meshes."""
import io
import json
import os
import socket
import time

import pytest

from dask.utils import key_split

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
