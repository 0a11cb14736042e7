cmake_minimum_required(VERSION 3.25)
project(fineplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(FINEPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FINEPLAN_BUILD_TESTS "Build the GoogleTest suites" ON)
option(FINEPLAN_BUILD_BENCH "Build the Google Benchmark programs" ON)
# The Python module links the static libraries into a shared object, so they
# are compiled position-independent when it is on.
option(FINEPLAN_BUILD_PYTHON "Build the Python bindings (pybind11)" ON)
if(FINEPLAN_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
set(FINEPLAN_ARITHMETIC "exact" CACHE STRING "Arithmetic policy of the `fineplan` binary: exact or float")
set_property(CACHE FINEPLAN_ARITHMETIC PROPERTY STRINGS exact float)
# libFuzzer harnesses (fuzz/, docs/fuzzing.md): clang only, every library
# instrumented for coverage and built with ASan and UBSan. tools/fuzz.sh
# configures this in build/fuzz; the default gcc builds never turn it on.
option(FINEPLAN_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# CGAL 5.5 is header-only; its config brings GMP and MPFR (and -frounding-math).
find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
# Eigen (header-only): the companion-matrix root finder of the float build
# (FloatArithmetic, cspace/arithmetic.cpp).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

if(FINEPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FINEPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FINEPLAN_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # fuzzer-no-link: coverage instrumentation in the libraries; only the
  # harnesses link libFuzzer's main (fuzz/CMakeLists.txt).
  # -frounding-math: CGAL's Interval_nt and backend/interval.h compute under
  # rounding toward +inf, which clang must not constant-fold away (CGAL's
  # config adds the flag for gcc only).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -frounding-math)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# One function instead of copied blocks: a library target per top-level folder,
# warnings PRIVATE, the include root PUBLIC; each installed and exported as
# fineplan::NAME (docs/decisions/0022-the-cmake-package.md).
function(fineplan_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(fineplan_${name} STATIC ${ARG_SOURCES})
  add_library(fineplan::${name} ALIAS fineplan_${name})
  set_target_properties(fineplan_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(fineplan_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/fineplan>)
  target_link_libraries(fineplan_${name} PUBLIC ${ARG_DEPS})
  target_compile_options(fineplan_${name} PRIVATE -Wall -Wextra -Wpedantic)
  install(TARGETS fineplan_${name} EXPORT fineplanTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

add_subdirectory(kernel)
add_subdirectory(cspace)
add_subdirectory(uncertainty)
add_subdirectory(states)
add_subdirectory(planner)
add_subdirectory(io)
add_subdirectory(apps)
if(FINEPLAN_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# The CMake package: `cmake --install` puts the libraries, the public headers
# (no CGAL in them: backend/ stays private) and fineplanConfig.cmake under the
# prefix; tests/consumer builds against it (tools/test.sh).
install(DIRECTORY kernel cspace uncertainty states planner io
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fineplan FILES_MATCHING PATTERN "*.h")
install(EXPORT fineplanTargets NAMESPACE fineplan::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fineplan)
configure_package_config_file(cmake/fineplanConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/fineplanConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fineplan)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fineplanConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fineplanConfig.cmake
              ${PROJECT_BINARY_DIR}/fineplanConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fineplan)
if(FINEPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FINEPLAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FINEPLAN_FUZZ)
  add_subdirectory(fuzz)
endif()
