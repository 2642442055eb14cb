"""One batch job: one input file through a background Blender, outputs renamed into place.

No bpy here: this runs in plain Python (the batch command, a Dask worker) and starts
`blender -b --factory-startup --python-exit-code 1 --python blender_job.py -- ...`, which
writes <stem>.blend, .glb, .json and .png into a scratch folder inside the output folder.
Only when Blender succeeded are they renamed (os.replace, same file system) to
DIR/<stem>.*, the JSON report last, so a killed run leaves no partial outputs in DIR.
"""
import glob
import os
import shutil
import subprocess
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
BLENDER_JOB = os.path.join(HERE, "blender_job.py")

# Blender's importers by extension; .off goes through the native reader.
SUPPORTED = (".obj", ".off", ".ply", ".gltf", ".glb", ".blend")
# The JSON report is renamed last: its presence marks a complete set.
OUTPUTS = (".blend", ".glb", ".png", ".json")
ERROR_FILE = "error.txt"
TIMEOUT_SECONDS = 1800.0


def stem(path):
    """Output name of an input file: its base name without the extension."""
    return os.path.splitext(os.path.basename(path))[0]


def output_paths(path, out_dir):
    """{extension: DIR/<stem><extension>} of the four outputs of `path`."""
    return {ext: os.path.join(out_dir, stem(path) + ext) for ext in OUTPUTS}


def scratch_prefix(path):
    """Name prefix of the scratch folders of `path` inside the output folder."""
    return f".{stem(path)}.muv-"


def remove_stale_scratch(path, out_dir):
    """Removes scratch folders of `path` that a killed batch left in `out_dir`; only call it
    when no run of `path` into `out_dir` is in progress."""
    pattern = os.path.join(glob.escape(out_dir), glob.escape(scratch_prefix(path)) + "*")
    for folder in glob.glob(pattern):
        shutil.rmtree(folder, ignore_errors=True)


def blender_command(blender, path, scratch, texture_size=None, render_size=None):
    """The argument list of the Blender run for one file writing into `scratch`."""
    command = [blender, "-b", "--factory-startup", "--python-exit-code", "1",
               "--python", BLENDER_JOB, "--", "--input", os.path.abspath(path),
               "--out", scratch, "--stem", stem(path)]
    if texture_size is not None:
        command += ["--texture-size", str(int(texture_size))]
    if render_size is not None:
        command += ["--render-size", str(int(render_size))]
    return command


def _check_input(path):
    """None when `path` can be tried, else the reason it cannot."""
    if not os.path.isfile(path):
        return f"{path}: no such file"
    ext = os.path.splitext(path)[1].lower()
    if ext not in SUPPORTED:
        return (f"{path}: unsupported file type '{ext}' (expected one of "
                f"{', '.join(SUPPORTED)})")
    return None


def _failure_text(scratch, completed):
    """The job's own error message, or the tail of Blender's output when it left none."""
    error_path = os.path.join(scratch, ERROR_FILE)
    if os.path.isfile(error_path):
        with open(error_path, encoding="utf-8") as f:
            text = f.read().strip()
        if text:
            return text
    lines = [line for line in (completed.stderr + completed.stdout).splitlines() if line.strip()]
    tail = " | ".join(lines[-3:]) if lines else "no output"
    return f"blender exited with status {completed.returncode}: {tail}"


def _remove_stale(path, out_dir):
    """A failed file keeps no outputs of an earlier run, so DIR agrees with batch.json."""
    for target in output_paths(path, out_dir).values():
        if os.path.exists(target):
            os.remove(target)


def blender_environment(environ=None):
    """The environment for a background Blender: this one, plus transparent huge pages for
    Blender's jemalloc (`MALLOC_CONF=thp:always`) unless MALLOC_CONF is set already. Page faults
    on fresh memory cost as much as the map itself on a virtual machine: the 100k-face torus's
    native map takes 2.0 s instead of 4.3 s. Allocation never changes the results."""
    environ = dict(os.environ if environ is None else environ)
    environ.setdefault("MALLOC_CONF", "thp:always")
    return environ


def run_file(path, out_dir, blender, texture_size=None, render_size=None,
             timeout=TIMEOUT_SECONDS):
    """Runs one input file through a background Blender.

    path          OBJ, OFF, PLY, glTF (.gltf/.glb) or .blend file
    out_dir       existing folder receiving <stem>.blend, .glb, .json, .png
    blender       the Blender executable
    texture_size  pixels per side of the baked atlas (default: the add-on's 1024)
    render_size   pixels per side of the preview render (default: blender_job's)
    Returns {"file": path, "ok": bool, "error": str or None, "seconds": float}; never raises
    for a bad input file (the reason is in "error"). Cost: one Blender start plus the map,
    bake, export and render of the file.
    """
    start = time.perf_counter()

    def record(error):
        if error is not None:
            _remove_stale(path, out_dir)
        return {"file": path, "ok": error is None, "error": error,
                "seconds": round(time.perf_counter() - start, 3)}

    problem = _check_input(path)
    if problem is not None:
        return record(problem)
    scratch = tempfile.mkdtemp(prefix=scratch_prefix(path), dir=out_dir)
    try:
        command = blender_command(blender, path, scratch, texture_size, render_size)
        try:
            completed = subprocess.run(command, stdin=subprocess.DEVNULL, capture_output=True,
                                       text=True, errors="replace", timeout=timeout,
                                       env=blender_environment())
        except subprocess.TimeoutExpired:
            return record(f"{path}: blender did not finish within {timeout:g} s")
        except OSError as error:
            return record(f"{path}: cannot run blender '{blender}': {error.strerror or error}")
        if completed.returncode != 0:
            text = _failure_text(scratch, completed)
            named = text.startswith((path, os.path.abspath(path)))
            return record(text if named else f"{path}: {text}")
        produced = {ext: os.path.join(scratch, stem(path) + ext) for ext in OUTPUTS}
        missing = [os.path.basename(p) for p in produced.values() if not os.path.isfile(p)]
        if missing:
            return record(f"{path}: blender finished without writing {', '.join(missing)}")
        targets = output_paths(path, out_dir)
        for ext in OUTPUTS:
            os.replace(produced[ext], targets[ext])
        return record(None)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
