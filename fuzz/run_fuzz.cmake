# cmake -P: configures fuzz/ with clang in its own build tree, builds the three fuzz targets and
# runs their ctests (each WB_FUZZ_RUNS libFuzzer runs from its seed corpus). The normal suite runs
# it as the ctest Fuzz.FileReadersSurviveShortFuzzRuns; scripts/fuzz.sh runs it without one.
#   -DWB_SOURCE_DIR=... -DWB_FUZZ_BUILD=... -DWB_CLANGXX=... [-DWB_JOBS=2]
if(NOT WB_JOBS)
  set(WB_JOBS 2)
endif()

include("${CMAKE_CURRENT_LIST_DIR}/../cmake/WbRunChecked.cmake")

# clang without its runtimes (Debian's clang only recommends libclang-rt-14-dev) fails at the link:
# say so before the build
execute_process(COMMAND "${WB_CLANGXX}" -print-resource-dir OUTPUT_VARIABLE resource OUTPUT_STRIP_TRAILING_WHITESPACE)
cmake_host_system_information(RESULT arch QUERY OS_PLATFORM)
set(runtime "${resource}/lib/linux/libclang_rt.fuzzer-${arch}.a")
if(NOT EXISTS "${runtime}")
  message(FATAL_ERROR "fuzz runs: ${WB_CLANGXX} has no libFuzzer runtime (${runtime} is missing): "
                      "install Debian's libclang-rt-14-dev (scripts/common.sh lists it)")
endif()

wb_run_checked("fuzz runs" ${CMAKE_COMMAND} -S "${WB_SOURCE_DIR}" -B "${WB_FUZZ_BUILD}" -DCMAKE_BUILD_TYPE=Release
    "-DCMAKE_CXX_COMPILER=${WB_CLANGXX}" -DWB_FUZZ=ON -DWB_BUILD_DEMOS=OFF -DWB_BUILD_TESTS=OFF
    -DWB_BUILD_BENCH=OFF -DWB_BUILD_PYTHON=OFF)
wb_run_checked("fuzz runs" ${CMAKE_COMMAND} --build "${WB_FUZZ_BUILD}" -j ${WB_JOBS}
    --target fuzz_coefficient_table fuzz_config_file fuzz_csv_table)
wb_run_checked("fuzz runs" ${CMAKE_CTEST_COMMAND} --test-dir "${WB_FUZZ_BUILD}" --output-on-failure -L validation)
