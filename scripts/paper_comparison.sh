#!/usr/bin/env bash
# The paper comparison (issue 4 item 8; docs/paper-comparison.md): the paper's Table 1 cables
# (6 m and 0.5 m, with their buoy) from the twelve Table 2 tow points on AFF-8 at 4 m/s in the
# built-in SUBOFF flow: straight with and without the propeller, at angles of attack 3°, 5°, 8°,
# in turns at rudder 2°, 5°, 8°, 12°, and straight at 8° drift (the paper's §4.4 rotating-fluid
# assumption amounts to that), each run to steady state. One `towline sweep` per
# cable and case (one flow field each). Then scripts/paper_comparison_table.py makes the tables.
#
#     bash scripts/paper_comparison.sh [OUT]        (default out/paper-comparison; ~2 min)
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-out/paper-comparison}
cargo build --release -q -p towline
T=target/release/towline
mkdir -p "$OUT"
cases=(
  "straight-propeller|"
  "straight-no-propeller|--set flow.propeller=false"
  "aoa-3|--set vehicle.motion.type=angle-of-attack --set vehicle.motion.angle_of_attack_deg=3"
  "aoa-5|--set vehicle.motion.type=angle-of-attack --set vehicle.motion.angle_of_attack_deg=5"
  "aoa-8|--set vehicle.motion.type=angle-of-attack --set vehicle.motion.angle_of_attack_deg=8"
  "rudder-2|--set vehicle.motion.type=turn --set vehicle.motion.rudder_deg=2"
  "rudder-5|--set vehicle.motion.type=turn --set vehicle.motion.rudder_deg=5"
  "rudder-8|--set vehicle.motion.type=turn --set vehicle.motion.rudder_deg=8"
  "rudder-12|--set vehicle.motion.type=turn --set vehicle.motion.rudder_deg=12"
  "drift-8|--set vehicle.motion.type=angle-of-attack --set vehicle.motion.drift_deg=8"
)
cables=(
  "6m|"
  "0.5m|--set cable.length=0.5 --set cable.segments=20"
)
for c in "${cables[@]}"; do
  cname=${c%%|*}; cset=${c#*|}
  for k in "${cases[@]}"; do
    name=${k%%|*}; kset=${k#*|}
    rm -rf "$OUT/$cname/$name"
    # shellcheck disable=SC2086
    $T sweep --quiet --out "$OUT/$cname/$name" --set simulation.vtk=false $cset $kset || echo "sweep $cname/$name: some runs stopped early (see its sweep.csv)"
  done
done
python3 scripts/paper_comparison_table.py "$OUT"
