# windborne_plugin: the Bullet extension (debris bodies, wind fields, force models, aerodynamics
# plugin). It needs Bullet only: the coupled CFD model lives in cfd/ (windborne::cfd).
# Sources are listed one per line (add a new file in alphabetical order).
add_library(windborne_plugin
  src/aero_plugin.cpp
  src/body_shape.cpp
  src/coefficients.cpp
  src/debris.cpp
  src/dimensionless.cpp
  src/errors.cpp
  src/flight_mode.cpp
  src/force_model.cpp
  src/plate.cpp
  src/precision.cpp
  src/qs1_model.cpp
  src/qs2_model.cpp
  src/qs3d_model.cpp
  src/qs_params.cpp
  src/rigid_motion.cpp
  src/wind_field.cpp
  src/wind_profile.cpp
)
add_library(windborne::plugin ALIAS windborne_plugin)
set_target_properties(windborne_plugin PROPERTIES EXPORT_NAME plugin)
wb_target_options(windborne_plugin)
target_include_directories(windborne_plugin PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# PUBLIC: consumers get BT_USE_DOUBLE_PRECISION too; OpenMP is used inside only.
target_link_libraries(windborne_plugin PUBLIC Bullet64::Bullet PRIVATE OpenMP::OpenMP_CXX)
