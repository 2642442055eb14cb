"""The batch as a Slurm job array: one input file per array task, then a merge writing batch.json.

    PYTHONPATH=addon /usr/bin/python3 -m manifold_uv.batch.slurm submit --out DIR \
        [--blender PATH] [--partition P] [--time LIMIT] [--max-parallel K] FILE...

writes the job folder DIR/.slurm/ (files.txt, array.sbatch, merge.sbatch, logs/, records/) and
submits `sbatch --array=0-(N-1)` whose task i runs job.run_file on line i+1 of files.txt (the
same per-file run as a serial or a Dask batch, so the outputs are the same), then the merge job
with --dependency=afterany on the array, which writes DIR/batch.json from the tasks' records.
`script` writes the same files and prints the two sbatch commands instead of running them.
Array tasks are --requeue'd: Slurm re-runs the task of a node that fails. No bpy here.
"""
import argparse
import json
import os
import shlex
import subprocess
import sys
import time

from . import job, summary

JOB_FOLDER = ".slurm"
FILE_LIST = "files.txt"
ARRAY_SCRIPT = "array.sbatch"
MERGE_SCRIPT = "merge.sbatch"
ADDON_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def job_folder(out_dir):
    """DIR/.slurm: the file list, the two scripts, the tasks' logs and records."""
    return os.path.join(os.path.abspath(out_dir), JOB_FOLDER)


def record_path(out_dir, index):
    return os.path.join(job_folder(out_dir), "records", f"{index}.json")


def _write_atomically(path, text):
    part = path + f".part{os.getpid()}"
    with open(part, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(part, path)


def _check(files, out_dir, max_parallel):
    if not files:
        raise ValueError("a Slurm batch needs at least one input file")
    for path in files:
        if "\n" in path or "\r" in path:
            raise ValueError(f"input file {path!r} has a line break in its name, which the "
                             f"one-path-a-line file list cannot hold")
    seen = {}
    for path in files:
        other = seen.setdefault(job.stem(path), path)
        if other != path:
            raise ValueError(f"input files {other} and {path} would both write "
                             f"{job.stem(path)}.* in the output folder: rename one of them")
    if not os.path.isdir(out_dir):
        raise ValueError(f"output folder {out_dir} does not exist")
    if max_parallel is not None and (isinstance(max_parallel, bool)
                                     or not isinstance(max_parallel, int) or max_parallel < 1):
        raise ValueError(f"max_parallel should be a whole number of at least 1, "
                         f"got {max_parallel!r}")


def _header(name, output, partition, time_limit, extra):
    lines = ["#!/bin/bash", f"#SBATCH --job-name={name}", f"#SBATCH --output={output}",
             "#SBATCH --ntasks=1", "#SBATCH --cpus-per-task=1"]
    if partition:
        lines.append(f"#SBATCH --partition={partition}")
    if time_limit:
        lines.append(f"#SBATCH --time={time_limit}")
    return lines + extra


def _command(python, args, shell_tail=""):
    """The shell lines running `python -m manifold_uv.batch.slurm ARGS` with the add-on on the
    path; `shell_tail` is appended unquoted (shell expansions). exec: the task's exit status is
    the command's."""
    quoted = " ".join(shlex.quote(str(a)) for a in args)
    return (f"export PYTHONPATH={shlex.quote(ADDON_DIR)}${{PYTHONPATH:+:$PYTHONPATH}}\n"
            f"exec {shlex.quote(python)} -m manifold_uv.batch.slurm {quoted}{shell_tail}")


def array_script(count, out_dir, blender, python=sys.executable, partition=None,
                 time_limit=None, max_parallel=None, options=None):
    """Text of the `sbatch --array` script over `count` files listed in DIR/.slurm/files.txt.

    Task i (SLURM_ARRAY_TASK_ID) runs job.run_file on line i+1 and stores its record in
    DIR/.slurm/records/i.json; it exits 1 when its file failed. `options` are job.run_file's
    texture_size and render_size.
    """
    folder = job_folder(out_dir)
    array = f"0-{count - 1}" + (f"%{max_parallel}" if max_parallel else "")
    lines = _header("manifold_uv", os.path.join(folder, "logs", "%A_%a.out"), partition,
                    time_limit, [f"#SBATCH --array={array}", "#SBATCH --requeue"])
    lines += ["# One input file per array task: line SLURM_ARRAY_TASK_ID + 1 of files.txt.",
              "set -euo pipefail",
              _command(python, ["task", "--out", os.path.abspath(out_dir), "--blender", blender,
                                *_size_arguments(options)],
                       ' --index "$SLURM_ARRAY_TASK_ID"')]
    return "\n".join(lines) + "\n"


def _size_arguments(options):
    arguments = []
    for name, value in sorted((options or {}).items()):
        if name not in ("texture_size", "render_size"):
            raise ValueError(f"unknown job option {name!r} (expected texture_size, render_size)")
        if isinstance(value, bool) or not isinstance(value, int) or not 1 <= value <= 16384:
            raise ValueError(f"{name} should be a whole number from 1 to 16384, got {value!r}")
        arguments += ["--" + name.replace("_", "-"), str(value)]
    return arguments


def merge_script(out_dir, python=sys.executable, partition=None):
    """Text of the job run after the array (any outcome) that writes DIR/batch.json."""
    folder = job_folder(out_dir)
    lines = _header("manifold_uv-merge", os.path.join(folder, "logs", "merge_%j.out"),
                    partition, "0:10:00", [])
    lines += ["set -euo pipefail", _command(python, ["merge", "--out", os.path.abspath(out_dir)])]
    return "\n".join(lines) + "\n"


def write_job(files, out_dir, blender, python=sys.executable, partition=None, time_limit=None,
              max_parallel=None, options=None):
    """Writes DIR/.slurm/{files.txt, array.sbatch, merge.sbatch}; returns the two script paths.

    Input paths are made absolute (array tasks start in the submit folder, maybe elsewhere).
    """
    files = [os.path.abspath(p) for p in files]
    _check(files, out_dir, max_parallel)
    _size_arguments(options)  # refused before anything is written
    folder = job_folder(out_dir)
    for sub in ("logs", "records"):
        os.makedirs(os.path.join(folder, sub), exist_ok=True)
    for name in os.listdir(os.path.join(folder, "records")):  # an earlier submission's
        os.remove(os.path.join(folder, "records", name))
    _write_atomically(os.path.join(folder, FILE_LIST), "".join(p + "\n" for p in files))
    array = os.path.join(folder, ARRAY_SCRIPT)
    merge = os.path.join(folder, MERGE_SCRIPT)
    _write_atomically(array, array_script(len(files), out_dir, blender, python, partition,
                                          time_limit, max_parallel, options))
    _write_atomically(merge, merge_script(out_dir, python, partition))
    return array, merge


def listed_files(out_dir):
    """The input paths of the job in DIR, in array-index order."""
    with open(os.path.join(job_folder(out_dir), FILE_LIST), encoding="utf-8") as f:
        return [line.rstrip("\n") for line in f if line.strip()]


def run_task(out_dir, blender, index, options=None):
    """Inside array task `index`: runs its file and stores the record; returns the record."""
    files = listed_files(out_dir)
    if not 0 <= index < len(files):
        raise ValueError(f"array index {index} is outside the file list of {len(files)} files")
    started = time.time()
    record = job.run_file(files[index], os.path.abspath(out_dir), blender, **(options or {}))
    stored = {"record": record, "started": started, "finished": time.time()}
    _write_atomically(record_path(out_dir, index), json.dumps(stored, sort_keys=True))
    return record


def merge(out_dir):
    """After the array: writes DIR/batch.json from the records; returns its content.

    A task that left no record (cancelled, out of time, its node lost without requeue) is a
    failed file pointing at its log.
    """
    records, spans = [], []
    for index, path in enumerate(listed_files(out_dir)):
        try:
            with open(record_path(out_dir, index), encoding="utf-8") as f:
                stored = json.load(f)
        except FileNotFoundError:
            log = os.path.join(job_folder(out_dir), "logs", f"*_{index}.out")
            records.append({"file": path, "ok": False, "seconds": 0.0,
                            "error": f"{path}: array task {index} left no record (see {log})"})
            continue
        records.append(stored["record"])
        spans.append((stored["started"], stored["finished"]))
    seconds = max(f for _, f in spans) - min(s for s, _ in spans) if spans else 0.0
    return summary.write_summary(records, os.path.abspath(out_dir), seconds)


def job_id(sbatch_output):
    """The job id in `sbatch --parsable` output ('123' or '123;cluster')."""
    text = sbatch_output.strip().split(";")[0]
    if not text.isdigit():
        raise ValueError(f"sbatch printed {sbatch_output.strip()!r} where a job id was expected")
    return text


def submit_commands(array, merge_path):
    """The shell lines submitting the array, then the merge after it (what submit() runs)."""
    return [f"ARRAY=$(sbatch --parsable {shlex.quote(array)} | cut -d';' -f1)",
            f"sbatch --parsable --dependency=afterany:$ARRAY {shlex.quote(merge_path)}"]


def submit(array, merge_path, sbatch="sbatch"):
    """Submits the array, then the merge after it; returns (array job id, merge job id)."""
    def run(*args):
        done = subprocess.run([sbatch, "--parsable", *args], capture_output=True, text=True)
        if done.returncode != 0:
            raise ConnectionError(f"sbatch failed with status {done.returncode}: "
                                  f"{done.stderr.strip() or done.stdout.strip()}")
        return job_id(done.stdout)

    array_id = run(array)
    return array_id, run(f"--dependency=afterany:{array_id}", merge_path)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m manifold_uv.batch.slurm",
                                     description=__doc__.split("\n\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    for name in ("submit", "script", "task"):
        p = commands.add_parser(name)
        p.add_argument("--out", required=True)
        p.add_argument("--blender", default="blender")
        p.add_argument("--texture-size", type=int)
        p.add_argument("--render-size", type=int)
        if name == "task":
            p.add_argument("--index", type=int, required=True)
            continue
        p.add_argument("--partition")
        p.add_argument("--time", dest="time_limit")
        p.add_argument("--max-parallel", type=int)
        p.add_argument("files", nargs="+")
    commands.add_parser("merge").add_argument("--out", required=True)
    args = parser.parse_args(argv)
    try:
        options = {name: getattr(args, name) for name in ("texture_size", "render_size")
                   if getattr(args, name, None) is not None}
        if args.command == "task":
            return 0 if run_task(args.out, args.blender, args.index, options)["ok"] else 1
        if args.command == "merge":
            return 0 if not merge(args.out)["failed"] else 1
        array, merge_path = write_job(args.files, args.out, args.blender, sys.executable,
                                      args.partition, args.time_limit, args.max_parallel,
                                      options)
        if args.command == "script":
            print("\n".join(submit_commands(array, merge_path)))
            return 0
        array_id, merge_id = submit(array, merge_path)
        print(f"submitted array job {array_id} and merge job {merge_id}")
        return 0
    except (ValueError, ConnectionError, OSError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
