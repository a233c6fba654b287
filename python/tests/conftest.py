# Paths of this build's scenes and rfem executable (set by ctest; defaults for a manual run
# from the repository: PYTHONPATH=build/python python3 -m pytest python/tests).
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def scenes():
    return pathlib.Path(os.environ.get("RFEM_SCENES_DIR", ROOT / "scenes"))


@pytest.fixture(scope="session")
def rfem_binary():
    path = os.environ.get("RFEM_BINARY", str(ROOT / "build" / "bin" / "rfem"))
    if not os.path.exists(path):
        pytest.skip("no rfem executable in this build")
    return path
