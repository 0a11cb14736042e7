# libFuzzer harnesses (docs/fuzzing.md), built only with FINEPLAN_FUZZ=ON and
# clang; tools/fuzz.sh configures, builds and runs them.
function(fineplan_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE fineplan::io)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
  # The harnesses alone link libFuzzer's main; the libraries are only
  # instrumented (fuzzer-no-link, top-level CMakeLists.txt).
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

fineplan_fuzzer(fuzz_task_reader)
fineplan_fuzzer(fuzz_cli_numbers)
fineplan_fuzzer(fuzz_geometry)
