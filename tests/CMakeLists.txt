include(GoogleTest)

# Under the sanitizers the test drivers compile at -O0, in a third of their -O1 time; the code
# they check (libraries and tools) keeps the build's -O1.
if(WB_SANITIZE)
  add_compile_options(-O0)
endif()

# Labels: every test carries its area (plugin, cfd, fluid, demos, package) and either `fast` or
# `validation`. `ctest -L fast` is the quick check (under two minutes on 2 cores); `validation`
# holds the heavy cases (3D flows, long flights); plain `ctest` runs both.
# wb_add_gtests(target area [VALIDATION pattern...]): discovers the target's tests; those matching
# one of the gtest patterns (Suite.Name, * allowed) are labelled validation, the others fast.
# The labels are set by a script ctest reads after the discovered tests (gtest_discover_tests'
# PROPERTIES cannot carry a list such as "plugin;fast").
function(wb_add_gtests target area)
  cmake_parse_arguments(ARG "" "" "VALIDATION" ${ARGN})
  if(ARG_VALIDATION)
    list(JOIN ARG_VALIDATION ":" heavy)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${heavy}" TEST_LIST ${target}_fast)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_FILTER "${heavy}" TEST_LIST ${target}_validation)
  else()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_LIST ${target}_fast)
  endif()
  set(script "${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake")
  file(WRITE "${script}" "")
  foreach(kind fast validation)
    file(APPEND "${script}" "if(${target}_${kind})\n  set_tests_properties(\${${target}_${kind}} PROPERTIES LABELS \"${area};${kind}\")\nendif()\n")
  endforeach()
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${script}")
endfunction()

# One test executable per area; sources are listed one per line (add a new file in alphabetical
# order, and a heavy test's name to its VALIDATION list).

# tests/plugin: the Bullet extension.
add_executable(plugin_tests
  plugin/aero_plugin_bookkeeping_test.cpp
  plugin/aero_plugin_test.cpp
  plugin/coefficients_test.cpp
  plugin/debris_test.cpp
  plugin/determinism_test.cpp
  plugin/dimensionless_test.cpp
  plugin/errors_test.cpp
  plugin/flight_mode_test.cpp
  plugin/force_model_test.cpp
  plugin/gyroscopic_test.cpp
  plugin/impact_test.cpp
  plugin/plate_test.cpp
  plugin/qs1_model_test.cpp
  plugin/qs2_model_test.cpp
  plugin/qs3d_model_test.cpp
  plugin/readme_example_test.cpp
  plugin/trajectory_test.cpp
  plugin/wind_field_test.cpp
  plugin/wind_profile_test.cpp
)
wb_target_options(plugin_tests)
target_include_directories(plugin_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(plugin_tests PRIVATE windborne::plugin GTest::gtest GTest::gtest_main)
wb_add_gtests(plugin_tests plugin)

# tests/cfd: the coupled CFD force model.
add_executable(cfd_tests
  cfd/aitken_test.cpp
  cfd/box_follower_test.cpp
  cfd/building_wake_test.cpp
  cfd/cfd_model_test.cpp
  cfd/fluid_wind_field_test.cpp
  cfd/turbulent_wind_test.cpp
)
wb_target_options(cfd_tests)
target_include_directories(cfd_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(cfd_tests PRIVATE windborne::cfd GTest::gtest GTest::gtest_main OpenMP::OpenMP_CXX)
wb_add_gtests(cfd_tests cfd VALIDATION
  CfdFrames.*3d
)

# tests/fluid: the wind solver.
add_executable(fluid_tests
  fluid/advection_test.cpp
  fluid/body_surface_test.cpp
  fluid/boundary_test.cpp
  fluid/eddy_viscosity_hook_test.cpp
  fluid/forced_rotation_test.cpp
  fluid/ibm_solver_test.cpp
  fluid/ibm_test.cpp
  fluid/implicit_viscosity_test.cpp
  fluid/inflow_turbulence_test.cpp
  fluid/internal_fluid_test.cpp
  fluid/les_solver_test.cpp
  fluid/les_test.cpp
  fluid/projection_test.cpp
  fluid/pvd_series_test.cpp
  fluid/solver_test.cpp
  fluid/spectrum_test.cpp
  fluid/taylor_green_test.cpp
  fluid/volume_fraction_test.cpp
  fluid/vtk_test.cpp
)
wb_target_options(fluid_tests)
target_link_libraries(fluid_tests PRIVATE windborne::fluid GTest::gtest GTest::gtest_main OpenMP::OpenMP_CXX)
wb_add_gtests(fluid_tests fluid VALIDATION
  Checkpoint.RestartBitForBitThreaded
  ForcedRotation.StripAtL10CentralNoSlipDrivesAtOmegaStar04AndBrakesAt12
  IbmSolver.CoarseCylinderShedsAtTheRightStrouhalNumber
  InflowTurbulence.SampledStatisticsMatchTargets
  InflowTurbulenceInSolver.TurbulenceSurvivesDownstream
  InternalFluid.AcceleratedSphereGetsTheAddedMassForceInBothModes
)

# tests/demos: the command-line tools, run as a user would (paths passed in by CMake).
if(WB_BUILD_DEMOS)
  add_executable(demo_tests
    demos/body_outline_test.cpp
    demos/canvas_test.cpp
    demos/cfd_flight_cli_test.cpp
    demos/cli11_app_test.cpp
    demos/cli_test.cpp
    demos/config_file_test.cpp
    demos/coupled_cases_test.cpp
    demos/debug_draw_renderer_test.cpp
    demos/distributions_test.cpp
    demos/ensemble_cli_test.cpp
    demos/ensemble_config_test.cpp
    demos/ensemble_run_test.cpp
    demos/fig5_plot_test.cpp
    demos/flight_cli_test.cpp
    demos/flight_options_test.cpp
    demos/flight_wind_test.cpp
    demos/fluid_cli_test.cpp
    demos/hinged_rotation_test.cpp
    demos/json_test.cpp
    demos/openfoam_case_scripts_test.cpp
    demos/openfoam_falling_plate_test.cpp
    demos/paraview_output_test.cpp
    demos/plot_test.cpp
    demos/plotcsv_cli_test.cpp
    demos/roof_test.cpp
    demos/scene_cli_test.cpp
    demos/scene_config_test.cpp
    demos/scene_test.cpp
    demos/scene_wake_test.cpp
    demos/seedfigs_test.cpp
    demos/sweep_failures_test.cpp
    demos/sweep_test.cpp
    demos/tool_version_test.cpp
    demos/trajectory_csv_test.cpp
    demos/vorticity_snapshot_test.cpp
  )
  wb_target_options(demo_tests)
  target_link_libraries(demo_tests PRIVATE windborne_demo_common GTest::gtest GTest::gtest_main)
  target_compile_definitions(demo_tests PRIVATE WB_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                                                WB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # the tests run these tools as a user would
  foreach(tool wb_flight wb_sweep wb_scene wb_fluid wb_seedfigs wb_plotcsv wb_ensemble wb_turbulence wb_wake)
    if(TARGET ${tool})
      add_dependencies(demo_tests ${tool})
    endif()
  endforeach()
  wb_add_gtests(demo_tests demos VALIDATION
    CfdFlightCli.SigintWritesACheckpointAndTheRestartFinishesTheFlight
    CoupledCases.ExplicitCouplingDivergesOnTheSettlingSphereAtSixCellsPerDiameter
    CoupledCases.SettlingSphereAcceleratesBelowItsAddedMassBound
    FluidCli.ForcedRotation3d*
    FluidCli.FreeRotationMovesTowardsTheForcedZero
  )
endif()

# tests/demos/view_*: wb_view's renderer (offscreen EGL), replay, animated PNG and command line,
# built with the viewer (demos/CMakeLists.txt).
if(TARGET windborne_view)
  add_executable(view_tests
    demos/view_apng_test.cpp
    demos/view_cli_test.cpp
    demos/view_live_test.cpp
    demos/view_render_test.cpp
    demos/view_replay_test.cpp
  )
  wb_target_options(view_tests)
  target_link_libraries(view_tests PRIVATE windborne_view ZLIB::ZLIB GTest::gtest GTest::gtest_main)
  target_compile_definitions(view_tests PRIVATE WB_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  add_dependencies(view_tests wb_view wb_scene wb_flight)
  wb_add_gtests(view_tests demos)
endif()

# tests/python: the Python module, run by pytest with the module's Python.
if(WB_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# wb_ensemble on two MPI ranks against one rank, flights.csv byte for byte (needs an MPI build)
if(TARGET wb_ensemble AND MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME ensemble_mpi_two_ranks_match_one
           COMMAND ${CMAKE_COMMAND} -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DTOOL=$<TARGET_FILE:wb_ensemble>
                   -DCONFIG=${PROJECT_SOURCE_DIR}/examples/ensemble.toml -DWORK=${CMAKE_CURRENT_BINARY_DIR}/ensemble_mpi
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/demos/ensemble_mpi_test.cmake)
  set_tests_properties(ensemble_mpi_two_ranks_match_one PROPERTIES LABELS "demos;fast"
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endif()

# tests/consumer: a project built against `cmake --install` of this build (find_package(windborne)).
add_test(NAME Package.ConsumerBuildsAgainstInstallTree
         COMMAND ${CMAKE_COMMAND} -DWB_BUILD_DIR=${CMAKE_BINARY_DIR}
                 -DWB_CONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWB_WORK=${CMAKE_BINARY_DIR}/consumer -DWB_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DWB_LIBDIR=${CMAKE_INSTALL_LIBDIR} "-DWB_CXX_FLAGS=${WB_CONSUMER_FLAGS}"
                 "-DWB_LINK_FLAGS=${WB_CONSUMER_FLAGS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(Package.ConsumerBuildsAgainstInstallTree PROPERTIES LABELS "package;fast" TIMEOUT 300)

# fuzz/: a clang build of the fuzz targets in build/fuzz and their short runs (the normal build is
# g++; without clang++ the ctest is not added and configure says so)
find_program(WB_CLANGXX NAMES clang++ clang++-14)
if(NOT WB_CLANGXX)
  message(STATUS "windborne: clang++ not found, so the fuzz ctest is not added (scripts/common.sh installs clang)")
elseif(NOT WB_FUZZ)
  add_test(NAME Fuzz.FileReadersSurviveShortFuzzRuns
           COMMAND ${CMAKE_COMMAND} -DWB_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DWB_FUZZ_BUILD=${CMAKE_BINARY_DIR}/fuzz
                   -DWB_CLANGXX=${WB_CLANGXX} -DWB_JOBS=2 -P ${PROJECT_SOURCE_DIR}/fuzz/run_fuzz.cmake)
  set_tests_properties(Fuzz.FileReadersSurviveShortFuzzRuns PROPERTIES LABELS "fuzz;validation" TIMEOUT 1200)
endif()
