find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable; sources mirror src/ (tests/model for src/model, ...).
add_executable(gaitlab_tests
  model/parameters_test.cpp
  model/kinematics_test.cpp
  model/dynamics_test.cpp
  model/link_trig_test.cpp
  model/leg_swap_test.cpp
  model/joint_angles_test.cpp
  model/ground_reaction_test.cpp
  trajectory/trajectory_test.cpp
  trajectory/sample_motion_test.cpp
  trajectory/quintic_fourier_test.cpp
  trajectory/quadrature_test.cpp
  trajectory/measured_record_test.cpp
  optim/nlopt_solver_test.cpp
  optim/adaptive_nelder_mead_test.cpp
  optim/penalty_continuation_test.cpp
  optim/kirk_problem_test.cpp
  optim/first_step_problem_test.cpp
  optim/problem_presets_test.cpp
  optim/first_step_solution_test.cpp
  optim/speed_sweep_test.cpp
  signal/butterworth_test.cpp
  signal/differentiation_test.cpp
  signal/noise_test.cpp
  signal/smoothing_spline_test.cpp
  integrators/ode_integrator_test.cpp
  integrators/sundials_handles_test.cpp
  integrators/walker_ode_test.cpp
  integrators/torque_input_test.cpp
  integrators/cubic_b_splines_test.cpp
  integrators/recent_by_time_test.cpp
  integrators/simulation_test.cpp
  integrators/replay_test.cpp
  integrators/sensitivity_test.cpp
  integrators/serial_vector_ops_test.cpp
  integrators/linear_propagation_test.cpp
  integrators/feedback_test.cpp
  integrators/deviation_ode_test.cpp
  experiments/study_test.cpp
  options/study_file_test.cpp
  experiments/linear_prediction_test.cpp
  experiments/gain_scan_test.cpp
  results/study_directory_test.cpp
  experiments/reproduction_test.cpp
  report/report_test.cpp
  report/recorded_settings_test.cpp
  io/atomic_file_test.cpp
  io/result_record_test.cpp
  io/result_directory_test.cpp
  io/output_path_test.cpp
  io/number_lists_test.cpp
  util/named_values_test.cpp
  parallel/ordered_parallel_for_test.cpp
  options/option_values_test.cpp
  io/file_bytes_test.cpp
  io/numeric_csv_test.cpp
  io/trajectory_csv_test.cpp
  options/parameter_file_test.cpp
  io/opensim_files_test.cpp
  cli/cli_test.cpp
  cli/reliability_test.cpp
  cli/output_safety_test.cpp
  cli/input_safety_test.cpp
  cli/opensim_cli_test.cpp
  cli/sensitivity_cli_test.cpp
  cli/feedback_cli_test.cpp)
target_include_directories(gaitlab_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitlab_tests PRIVATE gaitlab_core GTest::gtest_main)
# The CLI tests run the real executable.
add_dependencies(gaitlab_tests gaitlab)
target_compile_definitions(gaitlab_tests PRIVATE
  GAITLAB_EXECUTABLE="$<TARGET_FILE:gaitlab>"
  GAITLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# PRE_TEST: discovery runs the binary at test time, not build time, so
# sanitizer builds and slow starts do not break the build.
gtest_discover_tests(gaitlab_tests DISCOVERY_MODE PRE_TEST)

# The reliability campaign's cases (issue 35) through the real executable.
add_test(NAME Reliability.CampaignCases
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/campaign_cases.sh $<TARGET_FILE:gaitlab>
                 ${CMAKE_SOURCE_DIR})

# The dependency rule of docs/architecture.md, on every source's includes.
add_test(NAME Architecture.IncludesFollowTheLayerRule
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.cmake)

# ... and the rule fails where it should: a tree whose sources include a
# higher layer and Boost.Program_options below src/options.
add_test(NAME Architecture.TheLayerRuleNamesEachViolation
         COMMAND ${CMAKE_COMMAND} -DCHECKER=${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.cmake
                 -DTREE=${CMAKE_CURRENT_SOURCE_DIR}/architecture/violating_tree
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers_fails.cmake)

# The fuzz harnesses' corpus and regressions, replayed as tests.
add_subdirectory(fuzz)

# The Python module's pytest suite (tests/python), against the executable.
if(GAITLAB_PYTHON)
  add_test(NAME Python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(Python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;GAITLAB_EXECUTABLE=$<TARGET_FILE:gaitlab>;GAITLAB_SOURCE_DIR=${CMAKE_SOURCE_DIR};MPLBACKEND=Agg"
    TIMEOUT 600)
endif()
