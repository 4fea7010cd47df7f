# Benchmarks (Google Benchmark, Debian package libbenchmark-dev). scripts/run-benchmarks.sh builds
# the target, runs it pinned to one core, and compares it with NumPy and Octave (benchmarks/peers/).
find_package(benchmark REQUIRED)

add_executable(tremor_benchmarks response_benchmark.cpp peak_flops.cpp)
target_link_libraries(tremor_benchmarks PRIVATE tremor_report tremor_io benchmark::benchmark)
target_compile_options(tremor_benchmarks PRIVATE -Wall -Wextra -Wpedantic)
# The default model is found relative to the source tree when no --model is given.
target_compile_definitions(tremor_benchmarks PRIVATE TREMOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Optimiser layer: evaluations per second and the wall time of the default problem's search.
add_executable(tremor_optimise_benchmarks optimise_benchmark.cpp)
target_link_libraries(tremor_optimise_benchmarks PRIVATE tremor_report tremor_io benchmark::benchmark)
target_compile_definitions(tremor_optimise_benchmarks PRIVATE TREMOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Virtual populations: one subject-evaluation, the robust objective over 1,000 subjects, and the
# whole population ranking of problems/population_default.json on 1 and 2 threads.
add_executable(tremor_population_benchmarks population_benchmark.cpp)
target_link_libraries(tremor_population_benchmarks PRIVATE tremor_report tremor_io benchmark::benchmark)
target_compile_definitions(tremor_population_benchmarks PRIVATE TREMOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
