# Fuzz harnesses of the readers (docs/reliability.md). Two builds of each:
#  - in every build, fuzz_NAME_replay: the harness over corpus/NAME and
#    regressions/NAME as a CTest, so the seeds and every crash found stay
#    tests of the GCC and sanitizer builds;
#  - with clang and GAITLAB_FUZZ=ON (the sanitizer build of make sanitize),
#    also a libFuzzer executable fuzz_NAME, built by target gaitlab_fuzzers
#    (make fuzz runs each for FUZZ_SECONDS on corpus/NAME).
set(GAITLAB_FUZZ_TARGETS csv ini parameter_file plan_file trials_csv opensim)
set(GAITLAB_FUZZ_LIBRARY_csv gaitlab_io)
set(GAITLAB_FUZZ_LIBRARY_ini gaitlab_options)
set(GAITLAB_FUZZ_LIBRARY_parameter_file gaitlab_options)
set(GAITLAB_FUZZ_LIBRARY_plan_file gaitlab_io)
set(GAITLAB_FUZZ_LIBRARY_trials_csv gaitlab_results)
set(GAITLAB_FUZZ_LIBRARY_opensim gaitlab_io)

set(fuzzers)
foreach(name IN LISTS GAITLAB_FUZZ_TARGETS)
  set(library ${GAITLAB_FUZZ_LIBRARY_${name}})
  add_executable(fuzz_${name}_replay fuzz_${name}.cpp replay_main.cpp)
  target_link_libraries(fuzz_${name}_replay PRIVATE ${library})
  add_test(NAME Fuzz.${name}.CorpusAndRegressionsAreReadOrRefusedCleanly
           COMMAND fuzz_${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  if(GAITLAB_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${library})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${name} PROPERTIES EXCLUDE_FROM_ALL ON)
    list(APPEND fuzzers fuzz_${name})
  endif()
endforeach()
if(GAITLAB_FUZZ)
  add_custom_target(gaitlab_fuzzers DEPENDS ${fuzzers})
endif()
