#!/usr/bin/env bash
# The full test suite: installs what is missing, builds with warnings as errors, runs every test
# (labels fast and validation) through ctest.
source "$(dirname "$0")/common.sh"
wb_install_deps
wb_build -DWB_WARNINGS_AS_ERRORS=ON
cd "$WB_BUILD"
ctest --output-on-failure -j "$WB_JOBS" --timeout 900
