# windborne_cfd: the coupled CFD force model (the wind solver of fluid/ driving Bullet bodies
# through the plugin's ForceModel interface). Quasi-steady users link windborne::plugin only and
# never pull in FFTW; this target brings fluid/ in.
# Sources are listed one per line (add a new file in alphabetical order).
add_library(windborne_cfd
  src/body_box.cpp
  src/building_wake.cpp
  src/cfd_model.cpp
  src/fluid_wind_field.cpp
  src/options.cpp
  src/turbulent_wind.cpp
)
add_library(windborne::cfd ALIAS windborne_cfd)
set_target_properties(windborne_cfd PROPERTIES EXPORT_NAME cfd)
wb_target_options(windborne_cfd)
target_include_directories(windborne_cfd PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(windborne_cfd PUBLIC windborne::plugin windborne::fluid PRIVATE OpenMP::OpenMP_CXX)
