find_package(benchmark REQUIRED)
add_executable(gaitlab_bench model_bench.cpp optim_bench.cpp integrators_bench.cpp
                             experiments_bench.cpp signal_bench.cpp sensitivity_bench.cpp
                             feedback_bench.cpp)
target_link_libraries(gaitlab_bench PRIVATE gaitlab_core benchmark::benchmark_main)
# The gain-scan benchmark runs the shipped experiments/feedback.ini.
target_compile_definitions(gaitlab_bench PRIVATE GAITLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
