// Where the test data, the examples and the build's programs are, found at
// run time (tests/CMakeLists.txt force-includes this header and defines
// FINEPLAN_TEST_DATA, FINEPLAN_EXAMPLES and FINEPLAN_BINARY_DIR as calls of
// these functions). Absolute paths compiled into the tests would make every
// test translation unit a ccache miss in another checkout (CI's clone).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace fineplan::testing_support {

// The build directory: the parent of the folder of this test program
// (BUILD/tests/NAME), or $FINEPLAN_BINARY_DIR.
inline std::string binary_dir() {
  if (const char* e = std::getenv("FINEPLAN_BINARY_DIR")) return e;
  return std::filesystem::canonical("/proc/self/exe").parent_path().parent_path().string();
}

// The source tree, as CMake recorded it in BUILD/fineplan_source_dir.txt, or
// $FINEPLAN_SOURCE_DIR.
inline std::string source_dir() {
  if (const char* e = std::getenv("FINEPLAN_SOURCE_DIR")) return e;
  static const std::string dir = [] {
    std::ifstream in(binary_dir() + "/fineplan_source_dir.txt");
    std::string line;
    std::getline(in, line);
    if (line.empty())
      throw std::runtime_error("fineplan tests: no fineplan_source_dir.txt beside the build");
    return line;
  }();
  return dir;
}

inline std::string test_data_dir() {
  return source_dir() + "/tests/data";
}
inline std::string examples_dir() {
  return source_dir() + "/examples";
}

}  // namespace fineplan::testing_support
