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
blockMesh > log.blockMesh 2>&1
topoSet > log.topoSet 2>&1
createBaffles -overwrite > log.createBaffles 2>&1   # rewrites 0/: the fields come from 0.orig
rm -rf 0 && cp -r 0.orig 0
checkMesh > log.checkMesh 2>&1 || { echo "run_case.sh: checkMesh failed, see $DIR/log.checkMesh" >&2; exit 1; }
if [ "$NP" = 2 ]; then
	decomposePar -force > log.decomposePar 2>&1
	mpirun --allow-run-as-root --oversubscribe -np 2 pimpleFoam -parallel > log.pimpleFoam 2>&1
else
	pimpleFoam > log.pimpleFoam 2>&1
fi
"$HERE/reduce_loads.sh" .
