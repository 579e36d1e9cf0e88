#!/usr/bin/env bash
# The short fuzz runs on their own, without the normal build: a clang build of fuzz/ in build/fuzz
# (libFuzzer, AddressSanitizer, UndefinedBehaviorSanitizer) and its ctests, each target 20000 runs
# from its seed corpus (fuzz/run_fuzz.cmake; the normal suite runs the same as the ctest
# Fuzz.FileReadersSurviveShortFuzzRuns). Needs clang, libfuzzer-14-dev, libclang-rt-14-dev and
# libomp-dev (scripts/common.sh installs them).
source "$(dirname "$0")/common.sh"
wb_install_deps
cmake -DWB_SOURCE_DIR="$WB_ROOT" -DWB_FUZZ_BUILD="$WB_BUILD/fuzz" -DWB_CLANGXX="$(command -v clang++)" \
      -DWB_JOBS="$WB_JOBS" -P "$WB_ROOT/fuzz/run_fuzz.cmake"
