# Shared demo support (CLI parsing, JSON, atomic file output, PNG canvas and plots, scenes).
# Sources are listed one per line (add a new file in alphabetical order); the viewer's
# (common/view_*.cpp) are below.
add_library(windborne_demo_common
  common/atomic_file.cpp
  common/body_outline.cpp
  common/body_row.cpp
  common/canvas.cpp
  common/cfd_flight_outputs.cpp
  common/cli.cpp
  common/cli11_app.cpp
  common/config_file.cpp
  common/csv_table.cpp
  common/debug_draw_renderer.cpp
  common/distributions.cpp
  common/ensemble_config.cpp
  common/ensemble_outputs.cpp
  common/ensemble_run.cpp
  common/fig5_plot.cpp
  common/flight.cpp
  common/flight_options.cpp
  common/flight_run.cpp
  common/flight_wind.cpp
  common/json.cpp
  common/mode_map.cpp
  common/option_table.cpp
  common/paraview_output.cpp
  common/phase_average.cpp
  common/plot.cpp
  common/provenance.cpp
  common/roof.cpp
  common/scene.cpp
  common/scene_config.cpp
  common/seed_figures.cpp
  common/sweep_flights.cpp
  common/trajectory_csv.cpp
  common/vorticity_snapshot.cpp
)
wb_target_options(windborne_demo_common)
target_include_directories(windborne_demo_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(windborne_demo_common PUBLIC windborne::cfd ZLIB::ZLIB CLI11::CLI11 OpenMP::OpenMP_CXX)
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

# The tools: one executable per name, built from demos/<name>.cpp into build/bin and installed
# to <prefix>/bin. A new tool: add its name here (alphabetical order). wb_view is added when the
# viewer's libraries are found (WB_VIEWER).
set(WB_TOOLS
  wb_ensemble
  wb_flight
  wb_fluid
  wb_plotcsv
  wb_scene
  wb_seedfigs
  wb_sweep
  wb_turbulence
  wb_wake
)
if(WB_VIEWER)
  list(APPEND WB_TOOLS wb_view)
endif()
foreach(name ${WB_TOOLS})
  add_executable(${name} ${name}.cpp)
  wb_target_options(${name})
  target_link_libraries(${name} PRIVATE windborne_demo_common windborne::fluid)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()
install(TARGETS ${WB_TOOLS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Tools)

# wb_fluid's validation cases register themselves; they are compiled straight into the executable
# so that their static registrars are always linked. A new case: add its file here.
target_sources(wb_fluid PRIVATE
  fluid_cases/cavity.cpp
  fluid_cases/cylinder.cpp
  fluid_cases/falling_plate.cpp
  fluid_cases/forced_rotation.cpp
  fluid_cases/plate.cpp
  fluid_cases/settling_sphere.cpp
  fluid_cases/taylor_green.cpp
)
target_include_directories(wb_fluid PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fluid_cases)

# wb_view: the 3D viewer (demos/common/view_*.cpp: replay, renderer, GLFW window, EGL offscreen
# context, animated PNG), built when GLFW, GL and EGL are found (cmake/WindborneDeps.cmake).
if(WB_VIEWER)
  add_library(windborne_view
    common/view_apng.cpp
    common/view_headless.cpp
    common/view_live.cpp
    common/view_render.cpp
    common/view_replay.cpp
    common/view_window.cpp
  )
  wb_target_options(windborne_view)
  target_link_libraries(windborne_view PUBLIC windborne_demo_common PRIVATE glfw OpenGL::OpenGL OpenGL::EGL ZLIB::ZLIB)
  target_link_libraries(wb_view PRIVATE windborne_view)
endif()

# wb_ensemble with MPI when it is found (cmake/WindborneDeps.cmake); one process otherwise.
if(MPI_CXX_FOUND)
  target_link_libraries(wb_ensemble PRIVATE MPI::MPI_CXX)
  target_compile_definitions(wb_ensemble PRIVATE WB_HAVE_MPI=1)
endif()
