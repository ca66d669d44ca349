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

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(SUNDIALS 6.4 REQUIRED CONFIG
  COMPONENTS cvode arkode nvecserial sunlinsoldense sunmatrixdense sunnonlinsolfixedpoint)
find_package(NLopt 2.7 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED)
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
if(GAITLAB_SANITIZE)
  target_compile_options(gaitlab_warnings INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(gaitlab_warnings INTERFACE -fsanitize=address,undefined)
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

function(gaitlab_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC gaitlab_warnings)
endfunction()

gaitlab_library(gaitlab_model
  src/model/parameters.cpp
  src/model/five_link_model.cpp
  src/model/link_trig.cpp
  src/model/kinematics.cpp
  src/model/dynamics.cpp
  src/model/leg_swap.cpp)
target_link_libraries(gaitlab_model PUBLIC Eigen3::Eigen)

gaitlab_library(gaitlab_trajectory
  src/trajectory/trajectory.cpp
  src/trajectory/sample_motion.cpp
  src/trajectory/quintic_fourier.cpp
  src/trajectory/planned_motion.cpp
  src/trajectory/measured_record.cpp
  src/trajectory/quadrature.cpp)
target_link_libraries(gaitlab_trajectory PUBLIC gaitlab_model)



# Filters, differentiators and noise for measured kinematics and torques.
gaitlab_library(gaitlab_signal
  src/signal/butterworth.cpp
  src/signal/differentiation.cpp
  src/signal/noise.cpp
  src/signal/smoothing_spline.cpp)
target_link_libraries(gaitlab_signal PUBLIC Eigen3::Eigen)

gaitlab_library(gaitlab_optim
  src/optim/nlp_problem.cpp
  src/optim/nlopt_solver.cpp
  src/optim/starts.cpp
  src/optim/coordinate_weights.cpp
  src/optim/step_segment.cpp
  src/optim/first_step_problem.cpp
  src/optim/problem_presets.cpp
  src/optim/kirk_problem.cpp
  src/optim/first_step_solution.cpp
  src/optim/speed_sweep.cpp)
target_link_libraries(gaitlab_optim PUBLIC gaitlab_trajectory PRIVATE ${GAITLAB_NLOPT})



# Direct dynamics: the integrators (ARKODE ERKStep, CVODE), torque inputs, events, replay.
gaitlab_library(gaitlab_integrators
  integrators/sundials_handles.cpp
  integrators/ode_integrator.cpp
  integrators/cvode_integrator.cpp
  integrators/erk_integrator.cpp
  integrators/torque_input.cpp
  integrators/walker_ode.cpp
  integrators/simulation.cpp
  integrators/replay.cpp)
target_link_libraries(gaitlab_integrators PUBLIC gaitlab_trajectory
                      PRIVATE SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::nvecserial SUNDIALS::sunlinsoldense
                              SUNDIALS::sunmatrixdense SUNDIALS::sunnonlinsolfixedpoint
                              Boost::headers)

gaitlab_library(gaitlab_io
  src/io/atomic_file.cpp
  src/io/numeric_csv.cpp
  src/io/trajectory_csv.cpp
  src/io/parameter_file.cpp
  src/io/json_file.cpp
  src/io/first_step_summary.cpp
  src/io/plan_file.cpp
  src/io/simulation_files.cpp
  src/io/text_csv.cpp)
target_link_libraries(gaitlab_io PUBLIC gaitlab_trajectory gaitlab_optim gaitlab_integrators
                      nlohmann_json::nlohmann_json
                      PRIVATE Boost::program_options)

# Sensitivity studies: perturbations, trials, Monte Carlo, summaries, files.
gaitlab_library(gaitlab_experiments
  experiments/study.cpp
  experiments/trial.cpp
  experiments/study_runner.cpp
  experiments/study_files.cpp
  experiments/reproduction.cpp)
target_link_libraries(gaitlab_experiments PUBLIC gaitlab_integrators gaitlab_signal gaitlab_io)



# Tables and figures from result files.
gaitlab_library(gaitlab_report
  src/report/table.cpp
  src/report/result_tables.cpp
  src/report/figures.cpp)
target_link_libraries(gaitlab_report PUBLIC gaitlab_experiments gaitlab_io)

# Everything the executable, tests and benchmarks build on.
add_library(gaitlab_core INTERFACE)
target_link_libraries(gaitlab_core INTERFACE gaitlab_model gaitlab_trajectory gaitlab_io gaitlab_optim
                      gaitlab_integrators gaitlab_signal gaitlab_experiments gaitlab_report)

add_executable(gaitlab
  src/cli/main.cpp
  src/cli/config_file.cpp
  src/cli/model_options.cpp
  src/cli/differentiation_options.cpp
  src/cli/inverse_command.cpp
  src/cli/sample_command.cpp
  src/cli/first_step_options.cpp
  src/cli/optimize_command.cpp
  src/cli/sweep_command.cpp
  src/cli/reproduce_command.cpp
  src/cli/integrator_options.cpp
  src/cli/simulate_command.cpp
  src/cli/replay_command.cpp
  src/cli/study_command.cpp
  src/cli/merge_command.cpp
  src/cli/tables_command.cpp
  src/cli/plot_command.cpp)
add_dependencies(gaitlab gaitlab_version)
target_include_directories(gaitlab PRIVATE ${GAITLAB_GENERATED})
target_link_libraries(gaitlab PRIVATE gaitlab_core Boost::program_options)

enable_testing()
add_subdirectory(tests)
if(GAITLAB_BENCHMARKS)
  add_subdirectory(bench)
endif()
