#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a first result: installs what is missing, builds,
# and flies the seed's reference plate (QS2, alpha0 = 30 deg, 20 m/s) into out/.
source "$(dirname "$0")/common.sh"
wb_install_deps
# the test command's configuration (warnings as errors), so that it reuses this build
wb_build -DWB_WARNINGS_AS_ERRORS=ON
mkdir -p "$WB_ROOT/out"
"$WB_BUILD/bin/wb_flight" --out "$WB_ROOT/out/traj.csv" --summary "$WB_ROOT/out/summary.json" \
  --plot "$WB_ROOT/out/plot.png"
echo "windborne: wrote out/traj.csv, out/summary.json, out/plot.png"
