# windborne_fluid: the finite-volume wind solver. It knows nothing of Bullet.
# Sources are listed one per line (add a new file in alphabetical order).
add_library(windborne_fluid
  src/bodies.cpp
  src/body_surface.cpp
  src/boundary.cpp
  src/checkpoint.cpp
  src/diagnostics.cpp
  src/grid.cpp
  src/ibm.cpp
  src/ibm_internal_fluid.cpp
  src/inflow_turbulence.cpp
  src/io.cpp
  src/les.cpp
  src/poisson.cpp
  src/predictor.cpp
  src/pvd_series.cpp
  src/solver.cpp
  src/spectrum.cpp
  src/stepping.cpp
  src/volume_fraction.cpp
  src/vtk.cpp
)
add_library(windborne::fluid ALIAS windborne_fluid)
set_target_properties(windborne_fluid PROPERTIES EXPORT_NAME fluid)
wb_target_options(windborne_fluid)
target_include_directories(windborne_fluid PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# PUBLIC: Eigen types are in the public headers; OpenMP and FFTW are used inside only
target_link_libraries(windborne_fluid PUBLIC Eigen3::Eigen
  PRIVATE OpenMP::OpenMP_CXX WbFFTW3::omp PkgConfig::FFTW3)
# floating-point operations may be evaluated speculatively and sqrt need not set errno (the
# selects of the QUICK face values and of the eddy viscosity then vectorise); no value changes:
# IEEE results are the same, only trap flags and errno are not kept
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(windborne_fluid PRIVATE -fno-trapping-math -fno-math-errno)
endif()
