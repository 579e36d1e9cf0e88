#!/bin/bash
# Meshes and runs a case written by make_case.py, then turns the sixDoF log into trajectory.csv
# (parse_log.py).
#   run_case.sh DIR [--np 1|2] [--resume]
# --resume continues a run from its latest written time (the mesh is kept); each solver start
# logs to a log.overPimpleDyMFoam.<k> of its own and the parser reads them in order.
# Needs the Debian openfoam package (v1912) on PATH. Logs go to DIR/log.*; the wall time of each
# solver start goes to DIR/wall.txt.
set -euo pipefail
DIR=${1:?usage: run_case.sh DIR [--np 1|2] [--resume]}
shift
NP=1
RESUME=0
while [ $# -gt 0 ]; do
	case "$1" in
	--np) NP=${2:?--np needs a value}; shift 2 ;;
	--resume) RESUME=1; shift ;;
	*) echo "run_case.sh: unknown option '$1'" >&2; exit 2 ;;
	esac
done
[ "$NP" = 1 ] || [ "$NP" = 2 ] || { echo "run_case.sh: --np = $NP is out of range: must be 1 or 2" >&2; exit 2; }
command -v overPimpleDyMFoam >/dev/null || { echo "run_case.sh: overPimpleDyMFoam is not on PATH (apt-get install openfoam)" >&2; exit 2; }
[ -f "$DIR/case.txt" ] || { echo "run_case.sh: $DIR/case.txt is missing: write the case with make_case.py first" >&2; exit 2; }
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
# the MPI build of the decomposition libraries before the serial stubs (third_party_notes/openfoam.md)
export LD_LIBRARY_PATH=/usr/lib/openmpi-system${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
HERE=$(cd "$(dirname "$0")" && pwd)
cd "$DIR"
# each utility logs to log.<name>; a failure names its log
step() { local name=$1; shift; "$name" "$@" > "log.$name" 2>&1 || { echo "run_case.sh: $name failed, see $DIR/log.$name" >&2; exit 1; }; }
if [ "$RESUME" = 0 ]; then
	rm -rf constant/polyMesh component/constant/polyMesh processor* log.* wall.txt
	# time directories (names that are numbers only; 0.orig stays)
	for t in *; do [[ "$t" =~ ^[0-9]+(\.[0-9]+)?(e[-+]?[0-9]+)?$ ]] && rm -rf "$t"; done
	(cd component && step blockMesh)
	step blockMesh
	step mergeMeshes . component -overwrite
	step topoSet
	rm -rf 0 && cp -r 0.orig 0
	step setFields
	step checkMesh
	[ "$NP" = 1 ] || step decomposePar -force
fi
K=0
while [ -e "log.overPimpleDyMFoam.$K" ]; do K=$((K + 1)); done
LOG=log.overPimpleDyMFoam.$K
T0=$(date +%s.%N)
if [ "$NP" = 2 ]; then
	[ -d processor0 ] || step decomposePar -force
	mpirun --allow-run-as-root --oversubscribe -np 2 overPimpleDyMFoam -parallel > "$LOG" 2>&1 || ST=$?
else
	overPimpleDyMFoam > "$LOG" 2>&1 || ST=$?
fi
T1=$(date +%s.%N)
echo "$LOG np $NP wall_s $(awk -v a="$T0" -v b="$T1" 'BEGIN { printf "%.1f", b - a }')" >> wall.txt
[ "${ST:-0}" = 0 ] || { echo "run_case.sh: overPimpleDyMFoam failed, see $DIR/$LOG" >&2; exit 1; }
"$HERE/parse_log.py" . trajectory.csv
