"""Shared fixtures: the footprint generator (examples/python/footprints.py) and the `sym`
binary for the CLI round trips (``$SYM_BIN``, else the repository's target/{release,debug})."""

import os
import shutil
import sys

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
EXAMPLES = os.path.join(ROOT, "examples", "python")
sys.path.insert(0, EXAMPLES)


@pytest.fixture(scope="session")
def sym_bin():
    cands = [os.environ.get("SYM_BIN")]
    cands += [os.path.join(ROOT, "target", p, "sym") for p in ("release", "debug")]
    cands.append(shutil.which("sym"))
    for c in cands:
        if c and os.path.isfile(c) and os.access(c, os.X_OK):
            return c
    pytest.fail("no sym binary: build it (cargo build -p symcli) or set SYM_BIN")
