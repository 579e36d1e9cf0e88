# cmake --install BUILD --prefix P: the libraries, their public headers and the CMake package
# (P/lib/cmake/windborne/windborneConfig.cmake) with the targets windborne::plugin,
# windborne::fluid and windborne::cfd. A consumer does find_package(windborne REQUIRED) and links
# one target. The libraries are static by default (BUILD_SHARED_LIBS=ON builds them shared): their
# private dependencies (OpenMP, FFTW) are then link-only items of the exported targets, and the
# package's config file finds them again, so the consumer never names them.
# Components: Development (all of the above) and Tools (the wb_* executables, demos/CMakeLists.txt).
include(CMakePackageConfigHelpers)

install(TARGETS windborne_plugin windborne_fluid windborne_cfd
        EXPORT windborneTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Development)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/plugin/include/ ${PROJECT_SOURCE_DIR}/fluid/include/
                  ${PROJECT_SOURCE_DIR}/cfd/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT Development FILES_MATCHING PATTERN "*.h")

set(WB_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/windborne)
install(EXPORT windborneTargets NAMESPACE windborne:: DESTINATION ${WB_INSTALL_CMAKEDIR} COMPONENT Development)
if(BUILD_SHARED_LIBS)
  set(WB_PACKAGE_STATIC OFF)
else()
  set(WB_PACKAGE_STATIC ON)
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/windborneConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/windborneConfig.cmake
                              INSTALL_DESTINATION ${WB_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the interface
write_basic_package_version_file(${PROJECT_BINARY_DIR}/windborneConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/windborneConfig.cmake ${PROJECT_BINARY_DIR}/windborneConfigVersion.cmake
        DESTINATION ${WB_INSTALL_CMAKEDIR} COMPONENT Development)
