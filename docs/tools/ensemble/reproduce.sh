#!/bin/bash
# Reproduces the pictures and figures of docs/tools/ensemble.md: the example ensemble at 2000
# flights (about 12 CPU s), the same on 2 MPI ranks (flights.csv byte for byte the same), and the
# benchmark at 20000 flights (about 3 CPU min with its MPI and CFD parts).
#
#   docs/tools/ensemble/reproduce.sh OUT [BIN]
set -euo pipefail
OUT=${1:?usage: reproduce.sh OUT [BIN]}
BIN=${2:-build/bin}
HERE=$(cd "$(dirname "$0")" && pwd)
CONFIG="$HERE/../../../examples/ensemble.toml"
mkdir -p "$OUT"
"$BIN/wb_ensemble" --config "$CONFIG" --flights 2000 --threads 2 --out "$OUT/one"
if "$BIN/wb_ensemble" --version | grep -q "MPI: Open MPI"; then
	OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
		mpirun --oversubscribe -np 2 "$BIN/wb_ensemble" --config "$CONFIG" --flights 2000 --threads 1 --out "$OUT/two"
	cmp "$OUT/one/flights.csv" "$OUT/two/flights.csv" && echo "1 rank x 2 threads and 2 ranks x 1 thread: the same flights.csv"
fi
"$BIN/bench_ensemble" --flights 20000 --mpi-flights 2000 --cfd-flights 6 | tee "$OUT/bench.txt"
