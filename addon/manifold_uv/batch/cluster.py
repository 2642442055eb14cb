"""The batch on Dask distributed: one task per input file, each running job.run_file on a worker.

    run_on_cluster(files, out_dir, blender, scheduler="tcp://HOST:PORT")  # an existing cluster
    run_on_cluster(files, out_dir, blender, workers=N)                   # N local processes

No bpy here. Every worker must see the input files and the output folder under the same
absolute paths as the client (a shared file system), import manifold_uv (PYTHONPATH=addon) and
run the Blender given by `blender`. Outputs are written by job.run_file exactly as in a serial
run, so a run on the cluster and a serial run leave the same files in the output folder.

Faults: a worker that dies (SIGKILL, lost machine) has its tasks re-run by the scheduler on
another worker, up to the scheduler's `distributed.scheduler.allowed-failures` losses per task
(ALLOWED_FAILURES for a local cluster; an existing scheduler keeps its own setting), after which
the file is reported failed. A file that fails (a bad mesh) is a record with ok false, never an
exception, so Dask does not retry it and the batch goes on. Results are released as they
arrive, so a lost worker re-runs only the file it was running (with one file per worker at a
time: worker-saturation 1.0, set here for local clusters, advised for a batch scheduler).
"""
import hashlib
import os
import socket
import sys
import time

from . import job

# Seconds to wait for an existing scheduler to accept a connection before giving up.
CONNECT_SECONDS = 3.0
# Worker losses a task may live through on a local cluster before its file is reported failed.
ALLOWED_FAILURES = 3
# Prefix of every task key, so that all files form one task group on the scheduler (queued
# and balanced together rather than as thousands of one-task groups).
KEY_PREFIX = "manifold_uv_file"


def task_key(path, out_dir):
    """The Dask key of the task of input `path` writing into `out_dir`.

    Derived from both absolute paths, so a file submitted twice is one task and two batches
    into different folders never share a result. Cost: one SHA-1 of the two paths.
    """
    text = os.path.abspath(path) + "\0" + os.path.abspath(out_dir)
    return f"{KEY_PREFIX}-{hashlib.sha1(text.encode('utf-8')).hexdigest()[:32]}"


def scheduler_address(scheduler):
    """(host, port) of a scheduler address 'tcp://HOST:PORT'; ValueError naming it otherwise."""
    prefix = "tcp://"
    if not isinstance(scheduler, str) or not scheduler.startswith(prefix):
        raise ValueError(f"scheduler address {scheduler!r} should look like tcp://HOST:PORT")
    host, sep, port = scheduler[len(prefix):].rpartition(":")
    host = host.strip("[]")  # IPv6 literals are written tcp://[::1]:8786
    if not sep or not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise ValueError(f"scheduler address {scheduler!r} should look like tcp://HOST:PORT "
                         f"with a port from 1 to 65535")
    return host, int(port)


def _probe(scheduler):
    """Fails at once with ConnectionError when nothing accepts connections at `scheduler`.

    distributed.Client would keep retrying a refused connection until its timeout; a plain
    socket says "refused" immediately and bounds an unroutable host by CONNECT_SECONDS.
    """
    host, port = scheduler_address(scheduler)
    try:
        with socket.create_connection((host, port), timeout=CONNECT_SECONDS):
            pass
    except OSError as error:
        reason = error.strerror or str(error) or type(error).__name__
        raise ConnectionError(f"cannot reach the Dask scheduler at {scheduler}: {reason} "
                              f"(waited at most {CONNECT_SECONDS:g} s)") from None


def _check_workers(workers):
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers should be a whole number of at least 1, got {workers!r}")
    return workers


def _check_stems(files):
    """ValueError when two different input files would write the same DIR/<stem>.* outputs."""
    seen = {}
    for path in files:
        name = job.stem(path)
        other = seen.setdefault(name, path)
        if os.path.abspath(other) != os.path.abspath(path):
            raise ValueError(f"input files {other} and {path} would both write {name}.* in the "
                             f"output folder: rename one of them")


def run_task(task, path, out_dir, blender, options):
    """Runs on a worker: the record of one file, never an exception.

    An exception would make the future fail (and, with retries, run the file again); a file
    that cannot be processed is a result, reported once.
    """
    start = time.perf_counter()
    try:
        return task(path, out_dir, blender, **options)
    except Exception as error:  # noqa: BLE001 -- any failure of one file is that file's record
        return {"file": path, "ok": False, "error": f"{path}: {type(error).__name__}: {error}",
                "seconds": round(time.perf_counter() - start, 3)}


class Progress:
    """The client's progress bar on a stream: files done, failed, remaining and the rate.

    On a terminal one line redrawn in place; otherwise (a log file, a pipe) one line per
    finished file, so the log stays readable.
    """

    WIDTH = 30

    def __init__(self, total, stream=None):
        self.total = total
        self.stream = sys.stderr if stream is None else stream
        self.done = 0
        self.failed = 0
        self.start = time.perf_counter()
        self.redraw = bool(getattr(self.stream, "isatty", lambda: False)())

    def line(self):
        elapsed = max(time.perf_counter() - self.start, 1e-9)
        filled = self.WIDTH * self.done // self.total if self.total else self.WIDTH
        bar = "#" * filled + "-" * (self.WIDTH - filled)
        return (f"[{bar}] {self.done}/{self.total} done, {self.failed} failed, "
                f"{self.total - self.done} remaining, {60.0 * self.done / elapsed:.1f} files/min")

    def update(self, record):
        self.done += 1
        self.failed += 0 if record["ok"] else 1
        if self.redraw:
            self.stream.write("\r" + self.line())
        else:
            self.stream.write(self.line() + "\n")
        self.stream.flush()

    def close(self):
        if self.redraw:
            self.stream.write("\n")
            self.stream.flush()


def _lost_record(path, error):
    """The record of a file whose task did not return (workers lost, worker-side errors)."""
    from distributed.scheduler import KilledWorker

    if isinstance(error, KilledWorker):
        text = (f"{path}: its task was running on {error.allowed_failures + 1} workers that "
                f"were lost (allowed-failures is {error.allowed_failures})")
    else:
        text = f"{path}: the task failed on the worker: {type(error).__name__}: {error}"
    return {"file": path, "ok": False, "error": text, "seconds": 0.0}


def _remove_scratch(files, out_dir):
    """Removes scratch folders that workers lost mid-file left in the output folder: once every
    task of the batch has finished, none of these stems' is in use."""
    for path in files:
        job.remove_stale_scratch(path, out_dir)


def _connect(scheduler, workers):
    """(client, local cluster or None) for an existing scheduler or N local worker processes."""
    if scheduler is not None:
        _probe(scheduler)  # before importing distributed, which takes seconds
    import dask
    from distributed import Client, LocalCluster

    if scheduler is not None:
        try:
            return Client(scheduler, timeout=f"{CONNECT_SECONDS}s", set_as_default=False), None
        except (OSError, TimeoutError) as error:
            raise ConnectionError(f"cannot connect to the Dask scheduler at {scheduler}: "
                                  f"{error}") from None
    # One file per worker at a time: files take seconds to minutes, so none should wait
    # behind another on a busy worker while a different worker is idle.
    config = {"distributed.scheduler.allowed-failures": ALLOWED_FAILURES,
              "distributed.scheduler.worker-saturation": 1.0}
    with dask.config.set(config):
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               host="127.0.0.1", scheduler_port=0, dashboard_address=None)
    try:
        return Client(cluster, set_as_default=False), cluster
    except BaseException:
        cluster.close()
        raise


def run_on_cluster(files, out_dir, blender, scheduler=None, workers=None, *, task=None,
                   options=None, progress=None):
    """Runs every input file as one Dask task and returns their records in the order of `files`.

    files      input paths (each as job.run_file takes it); stems must be distinct
    out_dir    existing output folder, the same path on every worker
    blender    the Blender executable, the same path on every worker
    scheduler  'tcp://HOST:PORT' of a running scheduler, or None for a local cluster
    workers    number of local worker processes (one thread each) when scheduler is None
    task       the per-file function, job.run_file unless a test injects another; it must be
               importable on the workers and return a job.run_file record
    options    keyword arguments for `task` (e.g. {"texture_size": 256})
    progress   stream for the progress bar (default: sys.stderr)
    Returns [{"file", "ok", "error", "seconds"}], one per entry of `files`.
    Raises ValueError for unusable arguments and ConnectionError when the scheduler cannot be
    reached (at once: within CONNECT_SECONDS) or is lost during the run.
    Cost: one Blender run per distinct file, spread over the workers.
    """
    files = list(files)
    if scheduler is None and workers is None:
        raise ValueError("run_on_cluster needs either a scheduler address or a number of workers")
    if scheduler is not None and workers is not None:
        raise ValueError("give either a scheduler address or a number of workers, not both")
    if scheduler is not None:
        scheduler_address(scheduler)
    else:
        _check_workers(workers)
    if not os.path.isdir(out_dir):
        raise ValueError(f"output folder {out_dir} does not exist")
    _check_stems(files)
    if not files:
        return []
    task = job.run_file if task is None else task
    options = dict(options or {})
    out_dir = os.path.abspath(out_dir)

    client, cluster = _connect(scheduler, workers)
    try:
        from distributed import as_completed

        futures = {}  # key -> future; a file listed twice is one task
        for path in files:
            key = task_key(path, out_dir)
            if key not in futures:
                futures[key] = client.submit(run_task, task, os.path.abspath(path), out_dir,
                                             blender, options, key=key, retries=0)
        original = {task_key(path, out_dir): path for path in files}
        records = {}  # key -> record
        bar = Progress(len(futures), progress)
        try:
            for future in as_completed(list(futures.values()), loop=client.loop):
                path = original[future.key]
                if future.status == "finished":
                    record = dict(future.result(), file=path)
                elif future.status == "cancelled":
                    raise ConnectionError(f"lost the Dask scheduler at "
                                          f"{scheduler or client.scheduler.address} mid-batch")
                else:
                    record = _lost_record(path, future.exception())
                records[future.key] = record
                # A result still held when its worker dies is recomputed: drop it at once, so a
                # lost worker re-runs only the file it was running.
                future.release()
                bar.update(record)
        finally:
            bar.close()
        _remove_scratch(files, out_dir)
        # Each entry keeps its own spelling of the path, as in a serial run.
        return [dict(records[task_key(path, out_dir)], file=path) for path in files]
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
