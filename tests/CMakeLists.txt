include(GoogleTest)

# tests/plugin: one executable, discovered test by test.
file(GLOB WB_PLUGIN_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plugin/*.cpp)
add_executable(plugin_tests ${WB_PLUGIN_TESTS})
target_include_directories(plugin_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(plugin_tests PRIVATE windborne::plugin GTest::gtest GTest::gtest_main)
gtest_discover_tests(plugin_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS plugin)

# tests/cfd: the coupled CFD force model.
file(GLOB WB_CFD_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cfd/*.cpp)
add_executable(cfd_tests ${WB_CFD_TESTS})
target_include_directories(cfd_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(cfd_tests PRIVATE windborne::cfd GTest::gtest GTest::gtest_main)
gtest_discover_tests(cfd_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cfd)

file(GLOB WB_FLUID_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fluid/*.cpp)
if(WB_FLUID_TESTS)
  add_executable(fluid_tests ${WB_FLUID_TESTS})
  target_link_libraries(fluid_tests PRIVATE windborne::fluid GTest::gtest GTest::gtest_main)
  gtest_discover_tests(fluid_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fluid)
endif()

# tests/demos: the command-line tools, run as a user would (paths passed in by CMake).
file(GLOB WB_DEMO_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/demos/*.cpp)
list(FILTER WB_DEMO_TESTS EXCLUDE REGEX "/view_[^/]*\\.cpp$")  # view_tests, below
if(WB_DEMO_TESTS AND WB_BUILD_DEMOS)
  add_executable(demo_tests ${WB_DEMO_TESTS})
  target_link_libraries(demo_tests PRIVATE windborne_demo_common GTest::gtest GTest::gtest_main)
  target_compile_definitions(demo_tests PRIVATE WB_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                                                WB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # the tests run these tools as a user would
  foreach(tool wb_flight wb_sweep wb_scene wb_fluid wb_seedfigs wb_plotcsv wb_ensemble)
    if(TARGET ${tool})
      add_dependencies(demo_tests ${tool})
    endif()
  endforeach()
  gtest_discover_tests(demo_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS demos)
endif()

# tests/demos/view_*: wb_view's renderer (offscreen EGL), replay, animated PNG and command line,
# built with the viewer (demos/CMakeLists.txt).
if(TARGET windborne_view)
  file(GLOB WB_VIEW_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/demos/view_*.cpp)
  add_executable(view_tests ${WB_VIEW_TESTS})
  target_link_libraries(view_tests PRIVATE windborne_view ZLIB::ZLIB GTest::gtest GTest::gtest_main)
  target_compile_definitions(view_tests PRIVATE WB_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  add_dependencies(view_tests wb_view wb_scene wb_flight)
  gtest_discover_tests(view_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS demos)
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
  set_tests_properties(ensemble_mpi_two_ranks_match_one PROPERTIES LABELS demos
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endif()
