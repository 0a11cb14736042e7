# The `fineplan` command line (policy from FINEPLAN_ARITHMETIC) and
# `fineplan-float`, the same code with the floating-point policy: main.cpp,
# the shared arguments and outputs of cli/, one file per command in commands/.
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
set(FINEPLAN_APP_SOURCES
  main.cpp
  cli/args.cpp
  cli/engine.cpp
  cli/output.cpp
  cli/plan_file.cpp
  commands/registry.cpp
  commands/classify.cpp
  commands/slice.cpp
  commands/cspace.cpp
  commands/locate.cpp
  commands/range.cpp
  commands/curve.cpp
  commands/uncertainty.cpp
  commands/member.cpp
  commands/partition.cpp
  commands/motion.cpp
  commands/states.cpp
  commands/estimate.cpp
  commands/outcomes.cpp
  commands/operators.cpp
  commands/plan.cpp
  commands/verify.cpp
  commands/view.cpp)
function(fineplan_app name policy)
  add_executable(${name} ${FINEPLAN_APP_SOURCES})
  target_link_libraries(${name} PRIVATE fineplan::io CLI11::CLI11 Threads::Threads)
  target_compile_definitions(${name} PRIVATE FINEPLAN_POLICY=${policy})
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()
if(FINEPLAN_ARITHMETIC STREQUAL "float")
  fineplan_app(fineplan FloatPolicy)
else()
  fineplan_app(fineplan ExactPolicy)
endif()
fineplan_app(fineplan-float FloatPolicy)
install(TARGETS fineplan fineplan-float RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
