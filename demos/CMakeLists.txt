# Shared demo support (CLI parsing, JSON, atomic file output, PNG canvas and plots, scenes).
file(GLOB WB_DEMO_COMMON CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp)
list(FILTER WB_DEMO_COMMON EXCLUDE REGEX "/view_[^/]*\\.cpp$")  # the viewer's, below
add_library(windborne_demo_common ${WB_DEMO_COMMON})
target_include_directories(windborne_demo_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(windborne_demo_common PUBLIC windborne::cfd ZLIB::ZLIB CLI11::CLI11)
# toml++ is read in config_file.cpp only; no header of ours includes it
target_link_libraries(windborne_demo_common PRIVATE tomlplusplus::tomlplusplus)
# nlohmann/json is read in json.cpp only; json.h does not include it
target_link_libraries(windborne_demo_common PRIVATE nlohmann_json::nlohmann_json)

# The version the tools print (--version) and record in their summaries: `git describe --always
# --dirty`, refreshed at every build (the header changes only when the text does), or the project
# version outside a git tree.
find_package(Git QUIET)
set(WB_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/wb_version.h)
set(WB_VERSION_ARGS -DWB_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DWB_FALLBACK_VERSION=${PROJECT_VERSION}
                    -DWB_VERSION_HEADER=${WB_VERSION_HEADER} -DWB_GIT=${GIT_EXECUTABLE})
execute_process(COMMAND ${CMAKE_COMMAND} ${WB_VERSION_ARGS} -P ${PROJECT_SOURCE_DIR}/cmake/WbVersion.cmake)
add_custom_target(wb_version
                  COMMAND ${CMAKE_COMMAND} ${WB_VERSION_ARGS} -P ${PROJECT_SOURCE_DIR}/cmake/WbVersion.cmake
                  BYPRODUCTS ${WB_VERSION_HEADER} VERBATIM)
add_dependencies(windborne_demo_common wb_version)
target_include_directories(windborne_demo_common PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# One executable per demos/wb_*.cpp.
file(GLOB WB_DEMO_MAINS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/wb_*.cpp)
if(NOT WB_VIEWER)
  list(FILTER WB_DEMO_MAINS EXCLUDE REGEX "/wb_view\\.cpp$")
endif()
foreach(src ${WB_DEMO_MAINS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE windborne_demo_common windborne::fluid)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()

# wb_fluid's validation cases register themselves (demos/fluid_cases/*.cpp); they are compiled
# straight into the executable so that their static registrars are always linked.
file(GLOB WB_FLUID_CASES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fluid_cases/*.cpp)
if(TARGET wb_fluid)
  target_sources(wb_fluid PRIVATE ${WB_FLUID_CASES})
  target_include_directories(wb_fluid PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fluid_cases)
endif()

# wb_view: the 3D viewer (demos/common/view_*.cpp: replay, renderer, GLFW window, EGL offscreen
# context, animated PNG), built when GLFW, GL and EGL are found (cmake/WindborneDeps.cmake).
if(WB_VIEWER)
  file(GLOB WB_VIEW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/view_*.cpp)
  add_library(windborne_view ${WB_VIEW_SOURCES})
  target_link_libraries(windborne_view PUBLIC windborne_demo_common PRIVATE glfw OpenGL::OpenGL OpenGL::EGL ZLIB::ZLIB)
  target_link_libraries(wb_view PRIVATE windborne_view)
endif()

# wb_ensemble with MPI when it is found (cmake/WindborneDeps.cmake); one process otherwise.
if(TARGET wb_ensemble AND MPI_CXX_FOUND)
  target_link_libraries(wb_ensemble PRIVATE MPI::MPI_CXX)
  target_compile_definitions(wb_ensemble PRIVATE WB_HAVE_MPI=1)
endif()
