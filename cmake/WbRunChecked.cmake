# For cmake -P scripts: wb_run_checked(WHAT COMMAND...) runs COMMAND and stops the script with
# "WHAT: 'COMMAND' failed (status)" when it exits non-zero.
function(wb_run_checked what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " line "${ARGN}")
    message(FATAL_ERROR "${what}: '${line}' failed (${rc})")
  endif()
endfunction()
