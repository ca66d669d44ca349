# The lab's dependency rule (docs/architecture.md), checked on the sources:
# every #include "LAYER/..." of a file must name its own layer or one the
# table below lets it use. CMake's link graph keeps the libraries in the same
# order; this check catches a header pulled in across the rule (which would
# compile without linking anything). Run as: cmake -DSOURCE_DIR=... -P check_layers.cmake
cmake_minimum_required(VERSION 3.25)

set(allowed_util "")
set(allowed_parallel "")
set(allowed_model "util")
set(allowed_trajectory "model;util;parallel")
set(allowed_io "trajectory;model;util;parallel")
set(allowed_signal "model;util;parallel")
set(allowed_optim "trajectory;model;util;parallel")
set(allowed_integrators "trajectory;model;util")
set(allowed_options "experiments;optim;integrators;signal;io;trajectory;model;util;parallel")
set(allowed_experiments "optim;integrators;signal;io;trajectory;model;util;parallel")
set(allowed_results "experiments;optim;integrators;signal;io;trajectory;model;util;parallel")
set(allowed_report "io;trajectory;model;util")
set(allowed_cli "results;report;experiments;options;optim;integrators;signal;io;trajectory;model;util;parallel")
# The Python module sits beside the CLI: the library up to its results.
set(allowed_python "results;experiments;options;optim;integrators;signal;io;trajectory;model;util;parallel")
set(layers util parallel model trajectory io signal optim integrators experiments options results
    report cli python)

file(GLOB_RECURSE sources RELATIVE "${SOURCE_DIR}"
     "${SOURCE_DIR}/src/*.cpp" "${SOURCE_DIR}/src/*.hpp"
     "${SOURCE_DIR}/integrators/*.cpp" "${SOURCE_DIR}/integrators/*.hpp"
     "${SOURCE_DIR}/experiments/*.cpp" "${SOURCE_DIR}/experiments/*.hpp")
set(violations 0)
foreach(source IN LISTS sources)
  if(source MATCHES "^src/([a-z_]+)/")
    set(layer "${CMAKE_MATCH_1}")
  elseif(source MATCHES "^(integrators|experiments)/")
    set(layer "${CMAKE_MATCH_1}")
  else()
    continue()
  endif()
  if(NOT layer IN_LIST layers)
    message(SEND_ERROR "${source}: folder '${layer}' has no row in the layer table")
    math(EXPR violations "${violations} + 1")
    continue()
  endif()
  # The command line's library stays at the top: the library below knows
  # no options (the Python module reads its keywords through src/options
  # until it builds its settings from keywords directly, issue 33).
  if(NOT layer MATCHES "^(options|cli|python)$")
    file(STRINGS "${SOURCE_DIR}/${source}" uses_program_options
         REGEX "(boost/program_options|boost::program_options|po::)")
    foreach(line IN LISTS uses_program_options)
      message(SEND_ERROR "${source}: ${layer} may not use Boost.Program_options (${line})")
      math(EXPR violations "${violations} + 1")
    endforeach()
  endif()
  file(STRINGS "${SOURCE_DIR}/${source}" includes REGEX "^#include \"[a-z_]+/")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^#include \"([a-z_]+)/.*" "\\1" used "${line}")
    if(used STREQUAL layer OR used IN_LIST allowed_${layer})
      continue()
    endif()
    message(SEND_ERROR "${source}: ${layer} may not include ${used} (${line})")
    math(EXPR violations "${violations} + 1")
  endforeach()
endforeach()
if(violations GREATER 0)
  message(FATAL_ERROR "${violations} include(s) break the layer rule (docs/architecture.md)")
endif()
list(LENGTH sources count)
message(STATUS "layers: ${count} sources follow the rule")
