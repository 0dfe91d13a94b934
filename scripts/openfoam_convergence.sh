#!/usr/bin/env bash
# OpenFOAM grid convergence and symmetry (issue 13 item 5; a documented run, not in CI):
# AFF-8 straight at 4 m/s without the propeller on four resolutions (120k, 250k, the
# validation's 500k and 1M target cells of the whole domain, each solved on the half y >= 0 with a
# symmetry plane), the 120k case once more on the whole domain (--full-mesh) to show the side
# force the steady solution takes there, and AFF-1 at about 1 M cells at the tow-tank speeds 3.05 and 5.14 m/s in the tank's fresh
# water at 15 °C (rho = 999.1 kg/m3, nu = 1.1386e-6 m2/s, ITTC; the scenario default is sea
# water). Then
# scripts/openfoam_convergence_report.py writes OUT/convergence.md: resistance, side force
# over resistance, iterations, the Richardson estimate from the three AFF-8 grids, and AFF-1
# against the tank. Re-running resumes finished cases. About 1 h on this machine's 2 cores.
#
#     bash scripts/openfoam_convergence.sh [OUT] [NP]
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-out/foam-validation}; NP=${2:-2}
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
[ -n "${NO_BUILD:-}" ] || cargo build --release -q -p towline
T=target/release/towline
mkdir -p "$OUT"
run_case() { # name, cells, then more options
  local name=$1 cells=$2; shift 2
  if [ ! -f "$OUT/$name/towline-case.json" ]; then
    $T foam case --out "$OUT/$name" --cells "$cells" --np "$NP" "$@"
  fi
  $T foam run "$OUT/$name" --np "$NP" 2>&1 | tee "$OUT/$name.log" | tail -1
}
aff8=(--set flow.propeller=false)
run_case aff8-4-no-propeller-120k 120000 "${aff8[@]}"
run_case aff8-4-no-propeller-120k-whole 120000 --full-mesh "${aff8[@]}"
run_case aff8-4-no-propeller-250k 250000 "${aff8[@]}"
# The validation run's own AFF-8 case (scripts/openfoam_validation.sh), and one finer.
run_case aff8-4-no-propeller 500000 "${aff8[@]}"
run_case aff8-4-no-propeller-1m 1000000 "${aff8[@]}"
tank=(--set vehicle.model=suboff-aff1 --set flow.propeller=false --set environment.density=999.1 --set environment.kinematic_viscosity=1.1386e-6)
run_case aff1-3.05-1m 1000000 --set vehicle.speed=3.0455 "${tank[@]}"
run_case aff1-5.14-1m 1000000 --set vehicle.speed=5.1444 "${tank[@]}"
python3 scripts/openfoam_convergence_report.py "$OUT"
