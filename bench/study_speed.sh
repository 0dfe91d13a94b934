#!/usr/bin/env bash
# The bundled paper study (240 runs: 12 tow points × 10 conditions × 2 cables, built-in flow)
# against one default `towline run`, wall time on this machine, and where the study's time
# goes (printed by `towline study`). Target (issue 12 item 7): the study within 8 default runs.
#   bash bench/study_speed.sh
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
cd "$here/.."
cargo build --release -p towline >/dev/null
exe=target/release/towline
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
t0=$(date +%s.%N)
"$exe" run --quiet --out "$tmp/one" >/dev/null 2>&1
t1=$(date +%s.%N)
"$exe" study --out "$tmp/study" 2>&1 | grep -E "^towline study:|runs:" || true
t2=$(date +%s.%N)
python3 - "$t0" "$t1" "$t2" <<'PY'
import sys
t0, t1, t2 = map(float, sys.argv[1:])
one, study = t1 - t0, t2 - t1
print(f"one default run: {one:.1f} s; the paper study: {study:.1f} s = {study / one:.1f} default runs (target: 8)")
PY
