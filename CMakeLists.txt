cmake_minimum_required(VERSION 3.18)
project(windborne VERSION 0.1.0 LANGUAGES CXX)

# windborne: plate-type windborne debris flight on Bullet (double precision).
# Layers: fluid/ (wind solver, no Bullet) and plugin/ (Bullet extension, no fluid) <- cfd/ (the
# coupled CFD force model) <- demos/.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Samples, tests and benchmarks only when windborne is the top-level project (Box2D's rule):
# consumers that add_subdirectory() us get just the libraries.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(WB_TOP_LEVEL ON)
else()
  set(WB_TOP_LEVEL OFF)
endif()
option(WB_BUILD_DEMOS "Build demos/" ${WB_TOP_LEVEL})
option(WB_BUILD_TESTS "Build tests/" ${WB_TOP_LEVEL})
option(WB_BUILD_BENCH "Build bench/" ${WB_TOP_LEVEL})
# libFuzzer targets (fuzz/, clang only): a separate build dir, see DEVELOPERS.md
option(WB_FUZZ "Build the fuzz targets of fuzz/ (needs clang)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(WindborneDeps)

# The Python module (python/): on when pybind11 and the Python headers are found (WindborneDeps).
option(WB_BUILD_PYTHON "Build the windborne Python module into build/python/" ${WB_PYTHON_FOUND})

# warnings per target (wb_target_options), WB_WARNINGS_AS_ERRORS, WB_SANITIZE
include(WbTargetOptions)

# fuzzing: every library is built with the fuzzer's coverage and the sanitizers
if(WB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "WB_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(fluid)
add_subdirectory(plugin)
add_subdirectory(cfd)
# cmake --install: libraries, public headers, windborneConfig.cmake (find_package(windborne))
include(WindborneInstall)
if(WB_BUILD_DEMOS)
  add_subdirectory(demos)
endif()
if(WB_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(WB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(WB_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
endif()
