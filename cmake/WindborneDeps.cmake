# Third-party dependencies, all from Debian 12 packages (see third_party_notes/).

# Bullet, double precision. Debian's BulletConfig.cmake is broken (relative include dir, and it
# lists BulletInverseDynamics from -extras) and CMake's FindBullet silently gives the
# single-precision libraries (bullet-notes section 3). pkg-config bullet-float64 is correct and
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
  find_package(CLI11 2.1 REQUIRED CONFIG)  # command lines of wb_flight and wb_sweep (header-only)
  find_package(tomlplusplus 3 REQUIRED CONFIG)  # configuration files (demos/common/config_file.cpp)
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
