# windborne_plugin: the Bullet extension (plates, wind fields, force models, aerodynamics plugin).
# It uses fluid/ (the wind solver as a WindField); fluid/ knows nothing of Bullet.
file(GLOB WB_PLUGIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(windborne_plugin ${WB_PLUGIN_SOURCES})
add_library(windborne::plugin ALIAS windborne_plugin)
target_include_directories(windborne_plugin PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# PUBLIC: consumers get BT_USE_DOUBLE_PRECISION too.
target_link_libraries(windborne_plugin PUBLIC Bullet64::Bullet windborne::fluid OpenMP::OpenMP_CXX)
