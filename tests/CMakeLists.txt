# One GoogleTest executable per tests/*_test.cpp, discovered by CTest.
find_package(GTest REQUIRED)
file(WRITE ${PROJECT_BINARY_DIR}/fineplan_source_dir.txt "${PROJECT_SOURCE_DIR}\n")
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
  # The data and program paths are found at run time (tests/support/paths.h),
  # so the compile lines hold no absolute path and another checkout's build
  # (CI's clone) reuses these objects through ccache.
  target_compile_options(${name} PRIVATE -include tests/support/paths.h)
  target_compile_definitions(${name} PRIVATE
    FINEPLAN_TEST_DATA=::fineplan::testing_support::test_data_dir\(\)
    FINEPLAN_EXAMPLES=::fineplan::testing_support::examples_dir\(\)
    FINEPLAN_BINARY_DIR=::fineplan::testing_support::binary_dir\(\))
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endforeach()

# The command-line test runs the binaries.
if(TARGET cli_test)
  add_dependencies(cli_test fineplan fineplan-float)
endif()
# docs_test reads `fineplan --help`.
if(TARGET docs_test)
  add_dependencies(docs_test fineplan)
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
