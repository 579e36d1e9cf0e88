# libFuzzer targets: the readers of files a user hands to windborne. Each runs briefly on its seed
# corpus (fuzz/corpus/<target>/) as a ctest labelled `validation`; a crash it finds becomes a
# regression test in the normal suite.
find_package(tomlplusplus 3 REQUIRED CONFIG)

set(WB_FUZZ_RUNS 20000 CACHE STRING "libFuzzer -runs of each fuzz ctest")

# the rotating-plate coefficient table (RotatingCoefficients::fromCsv)
add_executable(fuzz_coefficient_table fuzz_coefficient_table.cpp)
target_link_libraries(fuzz_coefficient_table PRIVATE windborne::plugin)

# the TOML configuration reader (parseConfigText, ConfigTable)
add_executable(fuzz_config_file fuzz_config_file.cpp ${PROJECT_SOURCE_DIR}/demos/common/config_file.cpp)
target_include_directories(fuzz_config_file PRIVATE ${PROJECT_SOURCE_DIR}/demos/common)
target_link_libraries(fuzz_config_file PRIVATE windborne::plugin tomlplusplus::tomlplusplus)

# wb_plotcsv's CSV reader (parseCsvTable)
add_executable(fuzz_csv_table fuzz_csv_table.cpp ${PROJECT_SOURCE_DIR}/demos/common/csv_table.cpp)
target_include_directories(fuzz_csv_table PRIVATE ${PROJECT_SOURCE_DIR}/demos/common)
target_link_libraries(fuzz_csv_table PRIVATE windborne::plugin)

foreach(target coefficient_table config_file csv_table)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  # new inputs go to a scratch corpus in the build tree; the seed corpus is read only
  set(scratch ${CMAKE_BINARY_DIR}/fuzz_corpus/${target})
  file(MAKE_DIRECTORY ${scratch})
  add_test(NAME fuzz_${target}
           COMMAND fuzz_${target} -runs=${WB_FUZZ_RUNS} -max_total_time=60 -max_len=4096 ${scratch}
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  set_tests_properties(fuzz_${target} PROPERTIES LABELS validation)
endforeach()
