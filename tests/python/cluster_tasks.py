"""Per-file tasks for the cluster tests that need no Blender, importable by Dask workers.

Each one has job.run_file's signature and record. `fingerprint` writes DIR/<stem>.json from the
input's bytes (so outputs can be compared with a serial run) and counts its attempts in
DIR/attempts/, one file per attempt, so a test can tell a re-run from a run.
"""
import hashlib
import json
import os
import signal
import time

ATTEMPTS = "attempts"


def attempts(out_dir, path):
    """How many times a task started on input `path` writing into `out_dir`."""
    folder = os.path.join(out_dir, ATTEMPTS)
    if not os.path.isdir(folder):
        return 0
    prefix = os.path.basename(path) + "."
    return sum(1 for name in os.listdir(folder) if name.startswith(prefix))


def _count_attempt(path, out_dir):
    folder = os.path.join(out_dir, ATTEMPTS)
    os.makedirs(folder, exist_ok=True)
    name = f"{os.path.basename(path)}.{os.getpid()}.{time.time_ns()}"
    with open(os.path.join(folder, name), "x"):
        pass


def fingerprint(path, out_dir, blender, delay=0.0):
    """Writes DIR/<stem>.json = {"sha256": ..., "bytes": ...}; a file starting with BAD fails."""
    start = time.perf_counter()
    _count_attempt(path, out_dir)
    time.sleep(delay)
    with open(path, "rb") as f:
        data = f.read()
    stem = os.path.splitext(os.path.basename(path))[0]
    if data.startswith(b"BAD"):
        return {"file": path, "ok": False, "error": f"{path}: bad mesh",
                "seconds": round(time.perf_counter() - start, 3)}
    if data.startswith(b"RAISE"):
        raise RuntimeError(f"cannot read {path}")
    report = {"sha256": hashlib.sha256(data).hexdigest(), "bytes": len(data)}
    target = os.path.join(out_dir, stem + ".json")
    with open(target + ".part", "w") as f:
        json.dump(report, f, sort_keys=True)
    os.replace(target + ".part", target)
    return {"file": path, "ok": True, "error": None,
            "seconds": round(time.perf_counter() - start, 3)}


def kill_worker_once(path, out_dir, blender, delay=0.0):
    """SIGKILLs its own worker the first time it runs on a file starting with KILL, then works."""
    with open(path, "rb") as f:
        doomed = f.read().startswith(b"KILL")
    if doomed and attempts(out_dir, path) == 0:
        _count_attempt(path, out_dir)
        os.kill(os.getpid(), signal.SIGKILL)
    if doomed:
        _count_attempt(path, out_dir)
        return {"file": path, "ok": True, "error": None, "seconds": 0.0}
    return fingerprint(path, out_dir, blender, delay)


def kill_worker_always(path, out_dir, blender, delay=0.0):
    """SIGKILLs its own worker on every run on a file starting with KILL (a poison file)."""
    with open(path, "rb") as f:
        doomed = f.read().startswith(b"KILL")
    if doomed:
        _count_attempt(path, out_dir)
        os.kill(os.getpid(), signal.SIGKILL)
    return fingerprint(path, out_dir, blender, delay)

