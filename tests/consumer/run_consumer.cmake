# cmake -P: installs the build's libraries into WB_WORK/prefix, then configures, builds and runs
# tests/consumer against that install tree (only find_package(windborne) and CMAKE_PREFIX_PATH).
#   -DWB_BUILD_DIR=... -DWB_CONSUMER_SOURCE=... -DWB_WORK=... -DWB_CXX_COMPILER=... -DWB_LIBDIR=lib
#   [-DWB_CXX_FLAGS=... -DWB_LINK_FLAGS=...] (a sanitizer build passes its flags on)
file(REMOVE_RECURSE "${WB_WORK}")
set(prefix "${WB_WORK}/prefix")

include("${CMAKE_CURRENT_LIST_DIR}/../../cmake/WbRunChecked.cmake")

wb_run_checked("consumer test" ${CMAKE_COMMAND} --install "${WB_BUILD_DIR}" --prefix "${prefix}" --component Development)
foreach(f ${WB_LIBDIR}/cmake/windborne/windborneConfig.cmake ${WB_LIBDIR}/cmake/windborne/windborneConfigVersion.cmake
          include/windborne/aero_plugin.h include/windborne/fluid/solver.h include/windborne/cfd/cfd_model.h)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "consumer test: the install tree lacks ${f}")
  endif()
endforeach()
wb_run_checked("consumer test" ${CMAKE_COMMAND} -S "${WB_CONSUMER_SOURCE}" -B "${WB_WORK}/build" -DCMAKE_BUILD_TYPE=Release
    "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_CXX_COMPILER=${WB_CXX_COMPILER}"
    "-DCMAKE_CXX_FLAGS=${WB_CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${WB_LINK_FLAGS}")
wb_run_checked("consumer test" ${CMAKE_COMMAND} --build "${WB_WORK}/build")
wb_run_checked("consumer test" "${WB_WORK}/build/consumer")
