#!/usr/bin/env bash
# The short fuzz runs: a clang build of fuzz/ in build/fuzz (libFuzzer, AddressSanitizer,
# UndefinedBehaviorSanitizer) and its ctests (label validation), each target 20000 runs from its
# seed corpus. Needs clang, libfuzzer-14-dev and libomp-dev (scripts/common.sh installs them).
source "$(dirname "$0")/common.sh"
wb_install_deps
FUZZ_BUILD="$WB_BUILD/fuzz"
cmake -S "$WB_ROOT" -B "$FUZZ_BUILD" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ -DWB_FUZZ=ON \
      -DWB_BUILD_DEMOS=OFF -DWB_BUILD_TESTS=OFF -DWB_BUILD_BENCH=OFF >/dev/null
cmake --build "$FUZZ_BUILD" -j "$WB_JOBS" --target fuzz_coefficient_table fuzz_config_file fuzz_csv_table
cd "$FUZZ_BUILD"
ctest --output-on-failure -L validation --timeout 300
