#!/usr/bin/python3
"""Stands in for `blender -b ... --python blender_job.py -- --input F --out SCRATCH --stem S` in
the adapter tests that test the engines, not Blender: writes the four outputs job.run_file
expects, each derived from the input's bytes (so runs can be compared), and fails like
blender_job.py (error.txt, exit 1) on an input starting with BAD."""
import hashlib
import os
import sys

args = sys.argv[sys.argv.index("--") + 1:]
options = dict(zip(args[0::2], args[1::2]))
with open(options["--input"], "rb") as f:
    data = f.read()
scratch, stem = options["--out"], options["--stem"]
if data.startswith(b"BAD"):
    with open(os.path.join(scratch, "error.txt"), "w") as f:
        f.write(f"{options['--input']}: not a mesh")
    sys.exit(1)
for ext in (".blend", ".glb", ".png", ".json"):
    with open(os.path.join(scratch, stem + ext), "wb") as f:
        f.write(hashlib.sha256(ext.encode() + data).digest() + data)
