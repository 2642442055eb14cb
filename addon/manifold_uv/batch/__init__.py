"""The background batch: Blender runs once per input file and writes the parameterized .blend,
the .glb with the baked atlas, a JSON report and a preview PNG per file.

    PYTHONPATH=addon /usr/bin/python3 -m manifold_uv.batch --out DIR \
        [--workers N | --scheduler tcp://HOST:PORT] [--blender PATH] FILE...

Nothing in this package imports bpy except blender_job.py, which runs inside Blender.
job.run_file runs one file; cluster.run_on_cluster runs many on Dask workers.
"""
from .job import run_file  # noqa: F401
