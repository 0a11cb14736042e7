# Google Benchmark programs (DESIGN §9): exact vs float on the same fixtures.
#
#   cmake --build <dir> --target fineplan_bench
#   <dir>/bench/fineplan_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#
# The program has its own main: after the usual Google Benchmark output it
# prints an exact/float ratio table per benchmark family (bench/RESULTS.md).
find_package(benchmark REQUIRED)

add_executable(fineplan_bench cspace_bench.cpp)
target_link_libraries(fineplan_bench PRIVATE fineplan::cspace benchmark::benchmark)
target_compile_options(fineplan_bench PRIVATE -Wall -Wextra -Wpedantic)
