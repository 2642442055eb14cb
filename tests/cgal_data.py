"""CGAL's data/meshes/ from Debian's libcgal-demo, extracted once for the tests.

The meshes are not committed: they are unpacked from /usr/share/doc/libcgal-dev/data.tar.gz
into tests/data/cgal/ (git-ignored) on first use. The census beside shared/ is the ground
truth for their topology, computed independently of this project.
"""
import csv
import os
import shutil
import tarfile
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ARCHIVE = "/usr/share/doc/libcgal-dev/data.tar.gz"
TARGET = os.path.join(HERE, "data", "cgal")
CENSUS = os.path.join(HERE, "..", "..", "shared", "data", "cgal_meshes_census.tsv")


def meshes_dir(target=None):
    """Folder holding CGAL's meshes (extracting them into `target`, default TARGET, if needed)."""
    target = target or TARGET
    folder = os.path.join(target, "data", "meshes")
    if not os.path.isdir(folder):
        if not os.path.exists(ARCHIVE):
            raise RuntimeError(f"{ARCHIVE} is missing: install Debian's libcgal-demo")
        parent = os.path.dirname(folder)
        os.makedirs(parent, exist_ok=True)
        # Extracted beside the folder and renamed into place: test processes running side by
        # side (ctest -j2, pytest) never see a half-extracted folder.
        scratch = tempfile.mkdtemp(prefix=".meshes-", dir=parent)
        try:
            with tarfile.open(ARCHIVE) as tar:
                members = [m for m in tar.getmembers()
                           if m.name.startswith("data/meshes/") and m.isfile()]
                tar.extractall(scratch, members=members)
            try:
                os.rename(os.path.join(scratch, "data", "meshes"), folder)
            except OSError:
                if not os.path.isdir(folder):  # not another process that got there first
                    raise
        finally:
            shutil.rmtree(scratch, ignore_errors=True)
    return folder


def mesh_path(name):
    return os.path.join(meshes_dir(), name)


def census():
    """{file name: row} with ints where the census has numbers and None for '-'."""
    rows = {}
    with open(CENSUS) as f:
        lines = [line for line in f if not line.startswith("#") or line.startswith("# file")]
    reader = csv.reader(lines, delimiter="\t")
    header = [h.lstrip("# ").strip() for h in next(reader)]
    for values in reader:
        row = dict(zip(header, values))
        for key, value in row.items():
            if key != "file":
                row[key] = None if value == "-" else int(value)
        rows[row["file"]] = row
    return rows
