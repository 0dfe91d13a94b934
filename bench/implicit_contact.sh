#!/usr/bin/env bash
# The implicit integrator against RK4 on a cable in contact with the hull (bench/drape.toml):
# wall seconds per simulated second of each (median of 3 runs of the stepping, summary.json's
# wall_time_s), the ratio, and how far apart their final shapes are.
#   bash bench/implicit_contact.sh
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
cd "$here/.."
cargo build --release -p towline >/dev/null
exe=target/release/towline
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for integrator in implicit rk4; do
  for k in 1 2 3; do
    "$exe" run bench/drape.toml --quiet --out "$tmp/$integrator-$k" --set simulation.integrator=$integrator >/dev/null 2>&1 || true
  done
done
python3 - "$tmp" <<'PY'
import json, math, statistics, sys
tmp = sys.argv[1]
def load(name, k):
    with open(f"{tmp}/{name}-{k}/summary.json") as f:
        return json.load(f)
rows = {}
for name in ("implicit", "rk4"):
    runs = [load(name, k) for k in (1, 2, 3)]
    rows[name] = (statistics.median(r["wall_time_s"] for r in runs) / runs[0]["final_time"], runs[0])
im, rk = rows["implicit"], rows["rk4"]
d = math.dist(im[1]["end_position_body"], rk[1]["end_position_body"])
print(f"drape case (contact), {im[1]['final_time']:.0f} s simulated, median of 3")
print(f"{'integrator':<12}{'steps':>10}{'wall s / sim s':>16}")
print(f"{'implicit':<12}{im[1]['steps']:>10}{im[0]:>16.5f}   ({im[1]['rejected_steps']} rejected, smallest {im[1]['smallest_step']:.2e} s)")
print(f"{'rk4':<12}{rk[1]['steps']:>10}{rk[0]:>16.5f}")
print(f"implicit is {rk[0] / im[0]:.1f}x faster than RK4 per simulated second; ends {1e3 * d:.3f} mm apart")
PY
