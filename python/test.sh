#!/usr/bin/env bash
# The Python package's tests (docs/python.md): builds the command line they compare with,
# makes a virtual environment (target/py-venv) with maturin, pytest, pandas and
# dask[distributed] from PyPI, installs the package into it with `pip install .` (built by
# that maturin), and runs pytest on python/tests.
set -euo pipefail
cd "$(dirname "$0")/.."
PY="${PYTHON:-python3}"
VENV="${TOWLINE_VENV:-$PWD/target/py-venv}"
cargo build --release -p towline --quiet
export TOWLINE_BIN="$PWD/target/release/towline"
if [ ! -x "$VENV/bin/python" ]; then
  "$PY" -m venv "$VENV"
fi
export PATH="$VENV/bin:$PATH"   # the venv's maturin builds the package
"$VENV/bin/python" -m pip install --quiet --upgrade pip
"$VENV/bin/python" -m pip install --quiet "maturin>=1.5,<2" numpy pytest pandas "dask[distributed]"
"$VENV/bin/python" -m pip install --quiet --no-build-isolation --force-reinstall --no-deps .
"$VENV/bin/python" -m pytest -q "$@"
