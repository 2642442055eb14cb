"""The batch command (no bpy):

    PYTHONPATH=addon /usr/bin/python3 -m manifold_uv.batch --out DIR \
        [--workers N | --scheduler tcp://HOST:PORT] [--blender PATH] \
        [--texture-size N] [--render-size N] FILE_OR_FOLDER...

Runs each input (a folder stands for its OBJ, OFF, PLY, glTF and .blend files, sorted by name)
through job.run_file: one after the other without --workers/--scheduler, else on Dask
(cluster.run_on_cluster). Writes DIR/<stem>.blend, .glb, .json, .png per file and
DIR/batch.json. Exit status 0 when every file succeeded, 1 when any failed, 2 for bad
arguments, no input files, a Blender that cannot be found or an unusable scheduler.
"""
import argparse
import os
import shutil
import sys
import time

from . import job, summary

EXIT_OK, EXIT_FAILED, EXIT_USAGE = 0, 1, 2


class UsageError(Exception):
    """Arguments the batch cannot run with (exit status 2)."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise UsageError(message)


def parser():
    p = _Parser(prog="python3 -m manifold_uv.batch",
                description="Parameterize, bake, export and render mesh files with Blender "
                "in background, one Blender run per file.")
    p.add_argument("inputs", nargs="*", metavar="FILE",
                   help="mesh files (" + ", ".join(job.SUPPORTED) + ") or folders of them")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder (created)")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, metavar="N",
                       help="run on N local Dask worker processes")
    where.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                       help="run on the Dask distributed cluster of this scheduler")
    p.add_argument("--blender", default=os.environ.get("MANIFOLD_UV_BLENDER", "blender"),
                   help="the Blender executable (default: $MANIFOLD_UV_BLENDER or blender "
                   "on PATH)")
    p.add_argument("--texture-size", type=int, metavar="N",
                   help="pixels per side of the baked atlas (default 1024)")
    p.add_argument("--render-size", type=int, metavar="N",
                   help="pixels per side of the preview render (default 512)")
    return p


def input_files(inputs):
    """The files to run: files as given, folders replaced by their supported files (sorted).
    Raises UsageError when there are none or two share a stem (they would share outputs)."""
    files = []
    for item in inputs:
        if os.path.isdir(item):
            files += [os.path.join(item, name) for name in sorted(os.listdir(item))
                      if os.path.splitext(name)[1].lower() in job.SUPPORTED
                      and os.path.isfile(os.path.join(item, name))]
        else:
            files.append(item)
    if not files:
        where = f" in {', '.join(inputs)}" if inputs else ""
        raise UsageError(f"no input files{where} (expected {', '.join(job.SUPPORTED)} files "
                         "or folders holding them)")
    seen = {}
    for path in files:
        other = seen.setdefault(job.stem(path), path)
        if other != path:
            raise UsageError(f"input files {other} and {path} would both write "
                             f"{job.stem(path)}.* in the output folder: rename one of them")
    return files


def resolve(args):
    """(files, out_dir, blender, options) from parsed arguments; raises UsageError."""
    files = input_files(args.inputs)
    blender = shutil.which(args.blender)
    if blender is None:
        raise UsageError(f"blender not found: '{args.blender}' is not an executable (give "
                         "--blender PATH or set MANIFOLD_UV_BLENDER)")
    if args.workers is not None and args.workers < 1:
        raise UsageError(f"--workers should be at least 1, got {args.workers}")
    for name in ("texture_size", "render_size"):
        value = getattr(args, name)
        if value is not None and not 1 <= value <= 16384:
            raise UsageError(f"--{name.replace('_', '-')} should be between 1 and 16384, "
                             f"got {value}")
    if os.path.exists(args.out) and not os.path.isdir(args.out):
        raise UsageError(f"--out {args.out} exists and is not a folder")
    try:
        os.makedirs(args.out, exist_ok=True)
    except OSError as error:
        raise UsageError(f"cannot create the output folder {args.out}: {error.strerror}")
    options = {name: getattr(args, name) for name in ("texture_size", "render_size")
               if getattr(args, name) is not None}
    return files, os.path.abspath(args.out), blender, options


def run_serial(files, out_dir, blender, options):
    records = []
    for index, path in enumerate(files):
        job.remove_stale_scratch(path, out_dir)  # left by a batch killed mid-file
        record = job.run_file(path, out_dir, blender, **options)
        state = "ok" if record["ok"] else "FAILED: " + record["error"]
        print(f"[{index + 1}/{len(files)}] {path}: {record['seconds']:.1f} s, {state}",
              file=sys.stderr, flush=True)
        records.append(record)
    return records


def main(argv=None):
    start = time.perf_counter()
    try:
        args = parser().parse_args(argv)
        files, out_dir, blender, options = resolve(args)
    except UsageError as error:
        print(f"error: {error}", file=sys.stderr)
        return EXIT_USAGE
    if args.workers is None and args.scheduler is None:
        records = run_serial(files, out_dir, blender, options)
    else:
        from .cluster import run_on_cluster
        try:
            records = run_on_cluster(files, out_dir, blender, scheduler=args.scheduler,
                                     workers=args.workers, options=options)
        except (ConnectionError, ValueError) as error:
            print(f"error: {error}", file=sys.stderr)
            return EXIT_USAGE
    document = summary.write_summary(records, out_dir, time.perf_counter() - start)
    print(f"{document['succeeded']} of {document['files']} files succeeded; outputs in "
          f"{out_dir} (summary: {os.path.join(out_dir, summary.SUMMARY)})")
    for failure in document["failed"]:
        print(f"failed: {failure['error']}", file=sys.stderr)
    return EXIT_OK if not document["failed"] else EXIT_FAILED


if __name__ == "__main__":
    sys.exit(main())
