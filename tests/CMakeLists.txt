# One GoogleTest executable per tests/*_test.cpp, discovered by CTest.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(FINEPLAN_SANITIZE)
  # Golden outputs run the release binaries over every fixture (minutes under
  # the sanitizers, and the same bytes either way).
  list(FILTER TEST_SOURCES EXCLUDE REGEX "golden_test\\.cpp$")
endif()
foreach(src ${TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fineplan::io yaml-cpp GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_compile_definitions(${name} PRIVATE
    FINEPLAN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    FINEPLAN_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
    FINEPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endforeach()

# The command-line test runs the binaries.
if(TARGET cli_test)
  add_dependencies(cli_test fineplan fineplan-float)
endif()
if(TARGET repro_test)
  add_dependencies(repro_test fineplan)
endif()
if(TARGET golden_test)
  add_dependencies(golden_test fineplan)
endif()
if(TARGET sweep_test)
  add_dependencies(sweep_test fineplan)
endif()
