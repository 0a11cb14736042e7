# Google Benchmark programs (DESIGN §9): exact vs float on the same fixtures.
#
#   cmake --build <dir> --target fineplan_bench
#   <dir>/bench/fineplan_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#
# The program has its own main: after the usual Google Benchmark output it
# prints an exact/float ratio table per benchmark family (bench/RESULTS.md).
find_package(benchmark REQUIRED)

add_executable(fineplan_bench cspace_bench.cpp)
target_link_libraries(fineplan_bench PRIVATE fineplan::io benchmark::benchmark)
target_compile_options(fineplan_bench PRIVATE -Wall -Wextra -Wpedantic)

# The topology over orientation, exact vs float (issue 3; bench/RESULTS.md):
#   <dir>/bench/fineplan_topology_bench [--all] [--repeat K] [--only NAME]
#   valgrind --tool=callgrind --collect-atstart=no \
#     <dir>/bench/fineplan_topology_bench --once block_corner exact
add_executable(fineplan_topology_bench topology_bench.cpp)
target_link_libraries(fineplan_topology_bench PRIVATE fineplan::io benchmark::benchmark)
target_compile_options(fineplan_topology_bench PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(fineplan_topology_bench PRIVATE
  FINEPLAN_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
  FINEPLAN_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")

# The position envelopes (issue 4; bench/RESULTS.md "Envelopes"):
#   <dir>/bench/fineplan_envelope_bench [benchmark flags]
add_executable(fineplan_envelope_bench envelope_bench.cpp)
target_link_libraries(fineplan_envelope_bench PRIVATE fineplan::io benchmark::benchmark)
target_compile_options(fineplan_envelope_bench PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(fineplan_envelope_bench PRIVATE
  FINEPLAN_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
  FINEPLAN_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")

# The states of chapter 5 (issue 12; bench/RESULTS.md "States"):
#   <dir>/bench/fineplan_states_bench [benchmark flags]
add_executable(fineplan_states_bench states_bench.cpp)
target_link_libraries(fineplan_states_bench PRIVATE fineplan::io benchmark::benchmark)
target_compile_options(fineplan_states_bench PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(fineplan_states_bench PRIVATE
  FINEPLAN_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")

# The planner of chapter 6 (issue 13; bench/RESULTS.md "Planner"):
#   <dir>/bench/fineplan_plan_bench [benchmark flags]
add_executable(fineplan_plan_bench plan_bench.cpp)
target_link_libraries(fineplan_plan_bench PRIVATE fineplan::io benchmark::benchmark)
target_compile_options(fineplan_plan_bench PRIVATE -Wall -Wextra -Wpedantic)
