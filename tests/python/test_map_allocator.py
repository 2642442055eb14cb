"""The CLI's heap policy (huge_pages.h: huge pages, no mmapped blocks, no trimming) changes where
blocks lie, never what the map computes: the outputs are bit-identical with and without it."""
import json
import os
import subprocess

import cgal_data
import pytest
from batch_outputs import without_seconds


POLICIES = [
    {},
    {"MANIFOLD_UV_MALLOC_DEFAULTS": "1"},
    {"MANIFOLD_UV_NO_HUGE_PAGES": "1"},
    {"MANIFOLD_UV_NO_HUGE_PAGES": "1", "MANIFOLD_UV_MALLOC_DEFAULTS": "1"},
]


@pytest.mark.parametrize("name", ["mannequin-devil.off", "mushroom.off", "elk.off"])
def test_map_is_the_same_under_every_heap_policy(cli, tmp_path, name):
    path = cgal_data.mesh_path(name)
    runs = []
    for n, policy in enumerate(POLICIES):
        env = {k: v for k, v in os.environ.items()
               if k not in ("MANIFOLD_UV_MALLOC_DEFAULTS", "MANIFOLD_UV_NO_HUGE_PAGES", "GLIBC_TUNABLES")}
        p = subprocess.run([cli, "map", path, "--json", "--out", str(tmp_path / f"r{n}")],
                           capture_output=True, text=True, env={**env, **policy})
        assert p.returncode == 0, p.stderr
        report = json.loads(p.stdout)
        assert all(c["bijective"] and c["flipped_faces"] == 0 for c in report["components"])
        runs.append((without_seconds(report), (tmp_path / f"r{n}.obj").read_bytes()))
    for n in range(1, len(runs)):
        assert runs[n] == runs[0], f"policy {POLICIES[n]} changed the map"


def test_heap_policy_is_in_force_unless_turned_off(cli, tmp_path):
    """The policy is observable: with it, no block of the map is mmapped on its own, so the
    process maps no anonymous region of 32 MB or more; with glibc's defaults the 442k-triangle
    class of arrays would be. Checked on a mesh large enough to pass glibc's threshold."""
    import shutil
    if shutil.which("strace") is None:
        pytest.skip("strace is not installed")
    mesh = tmp_path / "grid.off"
    n = 180  # 64,800 triangles: the corner arrays pass 4 MB, the threshold once it has grown
    with open(mesh, "w") as f:
        f.write(f"OFF\n{(n + 1) ** 2} {2 * n * n} 0\n")
        for j in range(n + 1):
            for i in range(n + 1):
                f.write(f"{i / n} {j / n} {0.1 * (i / n) ** 2}\n")
        for j in range(n):
            for i in range(n):
                a = j * (n + 1) + i
                f.write(f"3 {a} {a + 1} {a + n + 2}\n3 {a} {a + n + 2} {a + n + 1}\n")

    def mmapped_blocks(policy):
        env = {k: v for k, v in os.environ.items()
               if k not in ("MANIFOLD_UV_MALLOC_DEFAULTS", "MANIFOLD_UV_NO_HUGE_PAGES", "GLIBC_TUNABLES")}
        trace = tmp_path / "trace.txt"
        p = subprocess.run(["strace", "-f", "-e", "trace=mmap", "-o", str(trace), cli, "map", str(mesh), "--json"],
                           capture_output=True, text=True, env={**env, "MANIFOLD_UV_NO_HUGE_PAGES": "1", **policy})
        assert p.returncode == 0, p.stderr
        count = 0
        for line in trace.read_text().splitlines():
            if "MAP_ANONYMOUS" in line and "PROT_READ|PROT_WRITE" in line and "mmap(NULL, " in line:
                size = int(line.split("mmap(NULL, ")[1].split(",")[0])
                count += size >= 1 << 20
        return count

    assert mmapped_blocks({}) == 0
    assert mmapped_blocks({"MANIFOLD_UV_MALLOC_DEFAULTS": "1"}) > 0
