import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(REPO, "addon"))
sys.path.insert(0, os.path.join(REPO, "tests"))
sys.path.insert(0, HERE)

import pytest


@pytest.fixture(scope="session")
def cli():
    path = os.path.join(REPO, "build", "bin", "manifold-uv")
    if not os.path.exists(path):
        pytest.fail(f"{path} is missing: build first (see README)")
    return path
