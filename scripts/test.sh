#!/usr/bin/env bash
# The full test suite: installs what is missing, builds, runs every test through ctest.
source "$(dirname "$0")/common.sh"
wb_install_deps
wb_build
cd "$WB_BUILD"
ctest --output-on-failure -j "$WB_JOBS" --timeout 900
