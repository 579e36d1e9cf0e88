#!/bin/bash
# Meshes and runs a case written by make_case.sh, then reduces its loads (reduce_loads.sh).
#   run_case.sh DIR [--np 1|2]
# Needs the Debian openfoam package (v1912) on PATH. Logs go to DIR/log.*.
set -euo pipefail
DIR=${1:?usage: run_case.sh DIR [--np 1|2]}
NP=2
[ "${2:-}" = "--np" ] && NP=${3:?--np needs a value}
[ "$NP" = 1 ] || [ "$NP" = 2 ] || { echo "run_case.sh: --np = $NP is out of range: must be 1 or 2" >&2; exit 2; }
command -v pimpleFoam >/dev/null || { echo "run_case.sh: pimpleFoam is not on PATH (apt-get install openfoam)" >&2; exit 2; }
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
HERE=$(cd "$(dirname "$0")" && pwd)
cd "$DIR"
# each utility logs to log.<name>; a failure names its log
step() { local name=$1; shift; "$name" "$@" > "log.$name" 2>&1 || { echo "run_case.sh: $name failed, see $DIR/log.$name" >&2; exit 1; }; }
step blockMesh
step topoSet
step createBaffles -overwrite   # rewrites 0/: the fields come from 0.orig
rm -rf 0 && cp -r 0.orig 0
step checkMesh
if [ "$NP" = 2 ]; then
	step decomposePar -force
	mpirun --allow-run-as-root --oversubscribe -np 2 pimpleFoam -parallel > log.pimpleFoam 2>&1 ||
		{ echo "run_case.sh: pimpleFoam failed, see $DIR/log.pimpleFoam" >&2; exit 1; }
else
	step pimpleFoam
fi
"$HERE/reduce_loads.sh" .
