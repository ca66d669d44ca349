# The layer rule fails where it should: check_layers.cmake on
# violating_tree/ must exit non-zero and name each of its four violations.
# Run as: cmake -DCHECKER=... -DTREE=... -P check_layers_fails.cmake
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${TREE} -P ${CHECKER}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
# CMake wraps long messages: compare with the line breaks and indents gone.
string(REGEX REPLACE "[ \n]+" " " text "${out}${err}")
if(status EQUAL 0)
  message(FATAL_ERROR "the checker passed a tree that breaks the rule")
endif()
foreach(expected
    "src/results/reads_options.cpp: results may not use Boost.Program_options"
    "src/results/reads_options.cpp: results may not include cli"
    "experiments/parses_command_line.hpp: experiments may not use Boost.Program_options"
    "experiments/parses_command_line.hpp: experiments may not include options"
    "4 include(s) break the layer rule")
  string(FIND "${text}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the checker did not say: ${expected}\n${text}")
  endif()
endforeach()
