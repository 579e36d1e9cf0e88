# Benchmarks: each prints its baseline and a ratio in the same run. Never run by ctest.
# One executable per name, built from bench/<name>.cpp. A new bench: add its name here.
set(WB_BENCHES
  bench_aero
  bench_coupled
  bench_ensemble
  bench_fluid_cavity
  bench_fluid_rig
  bench_fluid_tgv
  bench_force_models
)
foreach(name ${WB_BENCHES})
  add_executable(${name} ${name}.cpp)
  wb_target_options(${name})
  target_link_libraries(${name} PRIVATE windborne::cfd benchmark::benchmark OpenMP::OpenMP_CXX)
  if(TARGET windborne_demo_common)
    target_link_libraries(${name} PRIVATE windborne_demo_common)
    # bench_fluid_rig and bench_coupled build wb_fluid's rig from its own set-up code (demos/fluid_cases/plate_rig.h)
    target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/demos/fluid_cases)
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()
