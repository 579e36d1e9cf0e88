# The windborne Python module (docs/python.md): pybind11 bindings of the flight, the sweep, the
# scene and the force models' coefficients, built as build/python/windborne.<abi>.so so that
# `PYTHONPATH=build/python python3 -c "import windborne"` works from the top of the tree.
if(NOT WB_PYTHON_FOUND)
  message(FATAL_ERROR "WB_BUILD_PYTHON needs WB_BUILD_DEMOS, the Python 3 headers (python3-dev) and pybind11 (pybind11-dev)")
endif()

pybind11_add_module(windborne_python MODULE NO_EXTRAS
  src/coefficients_binding.cpp
  src/csv_columns.cpp
  src/flight_binding.cpp
  src/json_to_python.cpp
  src/keyword_options.cpp
  src/module.cpp
  src/python_signals.cpp
  src/scene_binding.cpp
)
set_target_properties(windborne_python PROPERTIES OUTPUT_NAME windborne
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(windborne_python PRIVATE windborne_demo_common OpenMP::OpenMP_CXX)
# the static libraries linked into the shared module need position-independent code
set_target_properties(windborne_demo_common windborne_plugin windborne_cfd windborne_fluid
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)
