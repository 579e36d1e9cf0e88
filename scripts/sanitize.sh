#!/usr/bin/env bash
# The fast tests (ctest -L fast) under AddressSanitizer and UndefinedBehaviorSanitizer, in their own
# build folder (build-sanitize, or $WB_SANITIZE_BUILD): any report fails the run. Its cost on 2 cores is in
# DEVELOPERS.md, "Sanitizer build".
WB_BUILD="${WB_SANITIZE_BUILD:-$(cd "$(dirname "$0")/.." && pwd)/build-sanitize}"
source "$(dirname "$0")/common.sh"
wb_install_deps
# The Python module, the viewer and MPI are left out: their runtimes (CPython, Mesa's EGL, Open MPI)
# are not built with the sanitizers and cannot host an instrumented library or report cleanly.
# -O1 -g1: line tables for the reports and assertions on (tests/ compiles its drivers at -O0). On
# 2 idle cores the build and the fast tests take 11.2 min, against 18.6 min with everything at
# RelWithDebInfo (-O2 -g); the tests' time is the same within the noise (111 s against 115 s).
wb_build -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g1" -DWB_SANITIZE=ON -DWB_BUILD_BENCH=OFF -DWB_BUILD_PYTHON=OFF \
  -DCMAKE_DISABLE_FIND_PACKAGE_glfw3=ON -DCMAKE_DISABLE_FIND_PACKAGE_MPI=ON
cd "$WB_BUILD"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
ctest --output-on-failure -j "$WB_JOBS" --timeout 900 -L fast
