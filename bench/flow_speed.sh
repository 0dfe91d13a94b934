#!/usr/bin/env bash
# Speed of the built-in SUBOFF flow model: build time of one state's field on the machine's cores
# (RAYON_NUM_THREADS sets how many) with where it goes, and the sampling rate on one core.
#   bash bench/flow_speed.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cargo run --release -q -p towline-flow --example flow_speed
