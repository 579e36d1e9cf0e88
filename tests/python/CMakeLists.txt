# One ctest per tests/python/test_*.py, run by pytest with the Python the module is built for;
# the tests find the module, the tools and the sources through the environment, and leave no
# __pycache__ in the source tree.
file(GLOB WB_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test ${WB_PYTHON_TESTS})
  get_filename_component(stem ${test} NAME_WE)
  add_test(NAME python.${stem}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test})
  set_tests_properties(python.${stem} PROPERTIES LABELS "fast;python"
                       ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_BINARY_DIR}/python;WB_BIN_DIR=${CMAKE_BINARY_DIR}/bin;WB_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()
