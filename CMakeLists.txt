cmake_minimum_required(VERSION 3.25)
project(gaitlab VERSION 0.1.0 LANGUAGES C CXX)

# Dependency order, bottom up: model <- trajectory <- {optim, integrators} <- io <- cli. Each folder
# of src/ is one library; the executable, tests and benchmarks link them.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GAITLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GAITLAB_BENCHMARKS "Build the Google Benchmark executables" ON)
option(GAITLAB_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang only)" OFF)
option(GAITLAB_PYTHON "Build the Python module (src/python, pybind11) when pybind11 is found" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
# CVODES is CVODE with forward sensitivities (the same solver, a superset of its
# API); linked instead of CVODE, never beside it: the two define the same symbols.
find_package(SUNDIALS 6.4 REQUIRED CONFIG
  COMPONENTS cvodes arkode nvecserial sunlinsoldense sunmatrixdense sunnonlinsolfixedpoint)
find_package(NLopt 2.7 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED)
# SHA-1 of the input files a result records (libcrypto: ~10x the speed of
# Boost's internal sha1 on a 14 MB kinematics file).
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)
# The Python module links the same static libraries into a shared object, so
# they are built position-independent. Debian's interpreter, whose numpy and
# pytest scripts/install-deps installs, unless told otherwise.
if(GAITLAB_PYTHON AND NOT GAITLAB_FUZZ)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG)
  if(Python_FOUND AND pybind11_FOUND)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  else()
    message(STATUS "gaitlab: no pybind11 or Python headers; the Python module is not built")
    set(GAITLAB_PYTHON OFF)
  endif()
else()
  set(GAITLAB_PYTHON OFF)
endif()
# Debian ships two NLoptConfig.cmake files (toolchain notes); take whichever
# target was found, never both.
if(TARGET NLopt::nlopt)
  set(GAITLAB_NLOPT NLopt::nlopt)
else()
  set(GAITLAB_NLOPT NLopt::nlopt_cxx)
endif()

add_library(gaitlab_warnings INTERFACE)
target_compile_options(gaitlab_warnings INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 reports a false -Wrestrict inside libstdc++ for `"literal" + std::string`
# at -O2 and above (GCC PR 105329, fixed in 13); nothing in our code triggers it.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(gaitlab_warnings INTERFACE -Wno-restrict)
endif()
# -fsanitize=undefined leaves out the float checks: a float-to-int cast out
# of range (a count from a huge duration) is undefined behaviour we test for.
set(GAITLAB_SANITIZERS address,undefined,float-cast-overflow,float-divide-by-zero)
if(GAITLAB_SANITIZE OR GAITLAB_FUZZ)
  target_compile_options(gaitlab_warnings INTERFACE
    -fsanitize=${GAITLAB_SANITIZERS} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(gaitlab_warnings INTERFACE -fsanitize=${GAITLAB_SANITIZERS})
endif()
# The fuzzers share the sanitizer build (make sanitize, then make fuzz): the
# libraries carry libFuzzer's coverage hooks, which the tests, linked without
# libFuzzer, leave to the sanitizer runtime's empty defaults.
if(GAITLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GAITLAB_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  target_compile_options(gaitlab_warnings INTERFACE -fsanitize=fuzzer-no-link)
endif()

# The version header, regenerated at every build from `git describe`.
set(GAITLAB_GENERATED "${CMAKE_BINARY_DIR}/generated")
add_custom_target(gaitlab_version
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DINPUT=${CMAKE_SOURCE_DIR}/src/version.hpp.in
    -DOUTPUT=${GAITLAB_GENERATED}/version.hpp
    -DPROJECT_VERSION=${PROJECT_VERSION}
    -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${GAITLAB_GENERATED}/version.hpp
  COMMENT "version.hpp")

# One static library per folder, each linking only the layers below it
# (docs/architecture.md): model <- trajectory <- io <- {signal, optim,
# integrators} <- experiments <- {options, results} <- cli, and report <- io.
# tests/architecture_test.cmake checks that no source includes a header of a
# layer its library does not link.
function(gaitlab_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC gaitlab_warnings)
endfunction()

# The core: parameters, kinematics, dynamics; no I/O.
gaitlab_library(gaitlab_model
  src/model/parameters.cpp
  src/model/five_link_model.cpp
  src/model/link_trig.cpp
  src/model/kinematics.cpp
  src/model/dynamics.cpp
  src/model/leg_swap.cpp
  src/model/joint_angles.cpp
  src/model/ground_reaction.cpp)
target_link_libraries(gaitlab_model PUBLIC Eigen3::Eigen)

# Motions: sampled trajectories, quintic + Fourier plans, quadrature, records.
gaitlab_library(gaitlab_trajectory
  src/trajectory/trajectory.cpp
  src/trajectory/sample_motion.cpp
  src/trajectory/quintic_fourier.cpp
  src/trajectory/planned_motion.cpp
  src/trajectory/measured_record.cpp
  src/trajectory/quadrature.cpp)
target_link_libraries(gaitlab_trajectory PUBLIC gaitlab_model)

# File formats of the core types: CSV, JSON, INI parameter files, the
# trajectory schema, plans, number lists, the result record.
gaitlab_library(gaitlab_io
  src/io/atomic_file.cpp
  src/io/file_bytes.cpp
  src/io/numeric_csv.cpp
  src/io/text_csv.cpp
  src/io/number_lists.cpp
  src/io/trajectory_csv.cpp
  src/io/json_file.cpp
  src/io/plan_file.cpp
  src/io/result_record.cpp
  src/io/result_directory.cpp
  src/io/output_path.cpp
  src/io/input_file_check.cpp
  src/io/content_hash.cpp
  src/io/opensim_table.cpp
  src/io/opensim_files.cpp)
target_link_libraries(gaitlab_io PUBLIC gaitlab_trajectory nlohmann_json::nlohmann_json
                      PRIVATE Boost::headers OpenSSL::Crypto)

# Filters, differentiators and noise for measured kinematics and torques.
gaitlab_library(gaitlab_signal
  src/signal/butterworth.cpp
  src/signal/differentiation.cpp
  src/signal/noise.cpp
  src/signal/smoothing_spline.cpp)
target_link_libraries(gaitlab_signal PUBLIC gaitlab_model)

# The paper's optimizer: the first-step NLP, NLopt, multi-start, sweeps.
gaitlab_library(gaitlab_optim
  src/optim/nlp_problem.cpp
  src/optim/nlopt_solver.cpp
  src/optim/adaptive_nelder_mead.cpp
  src/optim/penalty_continuation.cpp
  src/optim/starts.cpp
  src/optim/coordinate_weights.cpp
  src/optim/step_segment.cpp
  src/optim/first_step_problem.cpp
  src/optim/problem_presets.cpp
  src/optim/kirk_problem.cpp
  src/optim/first_step_solution.cpp
  src/optim/plausibility.cpp
  src/optim/speed_sweep.cpp)
target_link_libraries(gaitlab_optim PUBLIC gaitlab_trajectory PRIVATE ${GAITLAB_NLOPT})

# Direct dynamics: the integrators (ARKODE ERKStep, CVODE), torque inputs, events, replay.
gaitlab_library(gaitlab_integrators
  integrators/serial_vector_ops.cpp
  integrators/sundials_handles.cpp
  integrators/sundials_integrator.cpp
  integrators/ode_integrator.cpp
  integrators/cvode_integrator.cpp
  integrators/erk_integrator.cpp
  integrators/torque_input.cpp
  integrators/cubic_b_splines.cpp
  integrators/feedback.cpp
  integrators/deviation_ode.cpp
  integrators/walker_ode.cpp
  integrators/simulation.cpp
  integrators/replay.cpp
  integrators/sensitivity.cpp)
target_link_libraries(gaitlab_integrators PUBLIC gaitlab_trajectory
                      PRIVATE SUNDIALS::cvodes SUNDIALS::arkode SUNDIALS::nvecserial SUNDIALS::sunlinsoldense
                              SUNDIALS::sunmatrixdense SUNDIALS::sunnonlinsolfixedpoint
                              Boost::headers)

# Experiments as library types: study definitions and files, trials, Monte
# Carlo, summaries; the reproduction study.
gaitlab_library(gaitlab_experiments
  experiments/study.cpp
  experiments/trial.cpp
  experiments/study_runner.cpp
  experiments/study_summary.cpp
  experiments/study_floors.cpp
  experiments/study_run.cpp
  experiments/study_plan.cpp
  experiments/first_step_analysis.cpp
  experiments/linear_prediction.cpp
  experiments/gain_scan.cpp
  experiments/sensitivity_report.cpp
  experiments/reproduction.cpp)
target_link_libraries(gaitlab_experiments PUBLIC gaitlab_optim gaitlab_integrators gaitlab_signal
                      gaitlab_io)

# Every setting as a named key with its default, for the command line, INI
# files and study files alike (the only library with Boost.Program_options:
# the library below it knows no command line).
gaitlab_library(gaitlab_options
  src/options/option_values.cpp
  src/options/ini_sections.cpp
  src/options/first_step_options.cpp
  src/options/integrator_options.cpp
  src/options/differentiation_options.cpp
  src/options/linear_options.cpp
  src/options/feedback_options.cpp
  src/options/option_error_text.cpp
  src/options/parameter_file.cpp
  src/options/study_file.cpp
  src/options/reproduction_options.cpp)
target_link_libraries(gaitlab_options PUBLIC gaitlab_experiments Boost::program_options)

# Every result a command writes: its files, written as a set, with its record.
gaitlab_library(gaitlab_results
  src/results/first_step_files.cpp
  src/results/sweep_files.cpp
  src/results/simulation_files.cpp
  src/results/inverse_files.cpp
  src/results/trials_csv.cpp
  src/results/summary_csv.cpp
  src/results/study_json.cpp
  src/results/study_directory.cpp
  src/results/study_merge.cpp
  src/results/gain_scan_files.cpp
  src/results/reproduction_files.cpp
  src/results/opensim_export.cpp
  src/results/sensitivity_files.cpp)
target_link_libraries(gaitlab_results PUBLIC gaitlab_experiments gaitlab_io)

# Tables and figures from result files: reads files only.
gaitlab_library(gaitlab_report
  src/report/table.cpp
  src/report/study_summary.cpp
  src/report/result_tables.cpp
  src/report/figures.cpp
  src/report/recorded_settings.cpp)
target_link_libraries(gaitlab_report PUBLIC gaitlab_io)

# Everything the executable, tests and benchmarks build on.
add_library(gaitlab_core INTERFACE)
target_link_libraries(gaitlab_core INTERFACE gaitlab_options gaitlab_results gaitlab_report)

add_executable(gaitlab
  src/cli/main.cpp
  src/cli/model_options.cpp
  src/cli/heap_for_tables.cpp
  src/cli/inverse_command.cpp
  src/cli/sample_command.cpp
  src/cli/optimize_command.cpp
  src/cli/sweep_command.cpp
  src/cli/reproduce_command.cpp
  src/cli/simulate_command.cpp
  src/cli/replay_command.cpp
  src/cli/study_command.cpp
  src/cli/merge_command.cpp
  src/cli/tables_command.cpp
  src/cli/plot_command.cpp
  src/cli/export_opensim_command.cpp
  src/cli/sensitivity_command.cpp
  src/cli/gain_scan_command.cpp
  src/cli/study_inputs.cpp)
add_dependencies(gaitlab gaitlab_version)
target_include_directories(gaitlab PRIVATE ${GAITLAB_GENERATED})
target_link_libraries(gaitlab PRIVATE gaitlab_core Boost::program_options)

if(GAITLAB_PYTHON)
  add_subdirectory(src/python)
endif()

enable_testing()
add_subdirectory(tests)  # with the fuzzers when GAITLAB_FUZZ (tests/fuzz)
if(GAITLAB_BENCHMARKS)
  add_subdirectory(bench)
endif()
