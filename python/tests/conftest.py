"""Shared fixtures: the command line to compare with, and scratch folders.

The package's promise is that Python and the command line are one program: the same
scenarios, results and messages. Several tests therefore run both and compare. The command
line is ``$TOWLINE_BIN`` or the repository's ``target/release/towline`` (python/test.sh builds
it); without it those tests fail, they do not skip.
"""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]

#: Short runs: the physics is verified in the Rust suites; here the front end is.
SHORT = {"simulation.duration": 2.0}


def towline_bin() -> Path:
    p = Path(os.environ.get("TOWLINE_BIN", REPO / "target" / "release" / "towline"))
    if not p.is_file():
        pytest.fail(f"the command line {p} is missing: build it with `cargo build --release -p towline` or set TOWLINE_BIN")
    return p


@pytest.fixture
def cli():
    """Runs the command line; returns the CompletedProcess (text)."""

    def call(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
        return subprocess.run([str(towline_bin()), *args], capture_output=True, text=True, cwd=cwd, timeout=600)

    return call


@pytest.fixture
def repo() -> Path:
    return REPO
