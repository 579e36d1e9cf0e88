# Compiler options of windborne's own targets (set per target, never globally, so that a project
# that add_subdirectory()s windborne keeps its own flags).
#   WB_WARNINGS_AS_ERRORS  treat warnings as errors (scripts/test.sh, hence CI, turns it on)
#   WB_SANITIZE            AddressSanitizer + UndefinedBehaviorSanitizer build (scripts/sanitize.sh)
option(WB_WARNINGS_AS_ERRORS "Treat compiler warnings as errors in windborne's targets" OFF)
option(WB_SANITIZE "Build with -fsanitize=address,undefined (GCC or Clang)" OFF)

# wb_target_options(target): the warning set (and -Werror on request) for one of our targets.
function(wb_target_options target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter)
    if(WB_WARNINGS_AS_ERRORS)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  elseif(MSVC)
    target_compile_options(${target} PRIVATE /W4)
    if(WB_WARNINGS_AS_ERRORS)
      target_compile_options(${target} PRIVATE /WX)
    endif()
  endif()
endfunction()

# the sanitizers must see every object and the link of every executable, so they are the one
# directory-wide setting (from here down: windborne's own tree only)
if(WB_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "WB_SANITIZE=ON needs GCC or Clang, not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  set(WB_SANITIZE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${WB_SANITIZE_FLAGS})
  add_link_options(${WB_SANITIZE_FLAGS})
  # the package test's consumer links our instrumented static libraries: it needs the runtime too
  list(JOIN WB_SANITIZE_FLAGS " " WB_CONSUMER_FLAGS)
endif()
