"""Shared fixtures: the fsq command line and the source tree, from CTest's environment
(python/CMakeLists.txt); a test that needs them is skipped when run outside CTest without them."""

import json
import os
import pathlib
import subprocess
import tempfile

import pytest


@pytest.fixture(scope="session")
def source_dir():
    return pathlib.Path(os.environ.get("FSQ_SOURCE_DIR", pathlib.Path(__file__).parents[2]))


@pytest.fixture(scope="session")
def fsq_eval():
    """Runs `fsq eval` on a scene (a dict): (exit code, parsed stdout or None, stderr)."""
    binary = os.environ.get("FSQ_BINARY")
    if not binary or not os.path.exists(binary):
        pytest.skip("FSQ_BINARY (the fsq command line) is not set")

    def run(scene):
        with tempfile.TemporaryDirectory() as d:
            path = pathlib.Path(d) / "scene.json"
            path.write_text(json.dumps(scene))
            r = subprocess.run([binary, "eval", str(path)], capture_output=True, text=True,
                               check=False)
        return r.returncode, json.loads(r.stdout) if r.stdout else None, r.stderr
    return run
