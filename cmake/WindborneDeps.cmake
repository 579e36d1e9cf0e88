# Third-party dependencies, all from Debian 12 packages (see third_party_notes/).

# Bullet, double precision. Debian's BulletConfig.cmake is broken (relative include dir, and it
# lists BulletInverseDynamics from -extras) and CMake's FindBullet silently gives the
# single-precision libraries (third_party_notes/bullet.md). pkg-config bullet-float64 is correct and
# carries -DBT_USE_DOUBLE_PRECISION to every consumer through the imported target.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET64 REQUIRED IMPORTED_TARGET GLOBAL bullet-float64>=3.24)
if(NOT TARGET Bullet64::Bullet)
  add_library(Bullet64::Bullet ALIAS PkgConfig::BULLET64)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(ZLIB REQUIRED)  # PNG writer in demos/common
if(WB_BUILD_DEMOS)
  find_package(CLI11 2.1 REQUIRED CONFIG)  # command lines of the tools and benches (header-only)
  find_package(tomlplusplus 3 REQUIRED CONFIG)  # configuration files (demos/common/config_file.cpp)
  find_package(nlohmann_json 3 REQUIRED CONFIG)  # JSON text of demos/common/json.cpp (header-only)
endif()

# wb_view, the 3D viewer (optional): GLFW for its window, GL and EGL (glvnd + Mesa) for the window's
# context and the offscreen one of --headless. Without them the other tools build as before.
set(WB_VIEWER OFF)
if(WB_BUILD_DEMOS)
  find_package(glfw3 3.3 QUIET CONFIG)
  find_package(OpenGL QUIET COMPONENTS OpenGL EGL)
  if(glfw3_FOUND AND TARGET OpenGL::OpenGL AND TARGET OpenGL::EGL)
    set(WB_VIEWER ON)
  else()
    message(STATUS "windborne: wb_view not built (needs libglfw3-dev, libgl-dev, libegl-dev, libopengl-dev)")
  endif()
endif()

# FFTW3 (double + OpenMP) for the fluid solver's exact Poisson solve.
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET GLOBAL fftw3>=3.3)
find_library(FFTW3_OMP_LIBRARY NAMES fftw3_omp REQUIRED)
# as a target, so that the installed package names it (cmake/windborneConfig.cmake.in finds it again)
if(NOT TARGET WbFFTW3::omp)
  add_library(WbFFTW3::omp UNKNOWN IMPORTED GLOBAL)
  set_target_properties(WbFFTW3::omp PROPERTIES IMPORTED_LOCATION "${FFTW3_OMP_LIBRARY}")
endif()

if(WB_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(WB_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Python module (python/, third_party_notes/pybind11.md): pybind11 with the system Python 3, whose
# numpy the tests use (a python3 earlier on PATH, e.g. pyenv's, may lack it).
set(WB_PYTHON_FOUND OFF)
if(WB_TOP_LEVEL AND WB_BUILD_DEMOS)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python 3 of the windborne module and its tests")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development QUIET)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(WB_PYTHON_FOUND ON)
  endif()
endif()

# Open MPI (optional): wb_ensemble spreads its flights over ranks when MPI is found; without it
# the build makes a one-process wb_ensemble that says so (third_party_notes/openmpi.md).
if(WB_BUILD_DEMOS)
  find_package(MPI QUIET COMPONENTS CXX)
endif()
