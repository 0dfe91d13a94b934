#!/usr/bin/env bash
# The Python package's tests (docs/python.md): builds the command line they compare with,
# installs the package with `pip install .` into a virtual environment (target/py-venv) with
# pytest, pandas and dask[distributed] from PyPI, and runs pytest on python/tests.
set -euo pipefail
cd "$(dirname "$0")/.."
PY="${PYTHON:-python3}"
VENV="${TOWLINE_VENV:-target/py-venv}"
cargo build --release -p towline --quiet
export TOWLINE_BIN="$PWD/target/release/towline"
if [ ! -x "$VENV/bin/python" ]; then
  "$PY" -m venv "$VENV"
fi
"$VENV/bin/python" -m pip install --quiet --upgrade pip
"$VENV/bin/python" -m pip install --quiet pytest pandas "dask[distributed]"
"$VENV/bin/python" -m pip install --quiet --force-reinstall --no-deps .
"$VENV/bin/python" -m pytest -q "$@"
