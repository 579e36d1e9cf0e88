#!/bin/bash
# The summary table of docs/validation/coupled/performance.md: bench_coupled at L/12 (the
# defaults) and L/16, the 3D reference flight to landing at L/16 on one thread, and the 2D sweep
# of 36 coupled flights at 16 cells per chord on two jobs.
#
#   reproduce_summary.sh OUT [BIN]
#
# OUT: a new folder; BIN: the folder of the tools (default build/bin). Cost: the bench a few
# minutes, the L/16 flight about 14 min, the 2D sweep about 9 min on two jobs.
set -euo pipefail
OUT=${1:?usage: reproduce_summary.sh OUT [BIN]}
BIN=${2:-build/bin}
mkdir -p "$OUT"
"$BIN/bench_coupled" | tee "$OUT/bench_coupled_n12.txt"
"$BIN/bench_coupled" --n 16 --hold 0.02 --steps 40 --block 20 --fft estimate | tee "$OUT/bench_coupled_n16.txt"
"$BIN/wb_flight" --model cfd --threads 1 --out "$OUT/flight_l16.csv" --summary "$OUT/flight_l16.json" --plot "$OUT/flight_l16.png"
"$BIN/wb_sweep" --model cfd --cfd-dim 2 --cells-per-length 16 --jobs 2 --threads 1 --out "$OUT/sweep_2d"
