// The whole text of a file, for the tests that read what a command wrote (one
// helper in place of a stream loop in each test).
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace fineplan::testing_support {

// The bytes of `path`; std::runtime_error naming the file when it cannot be
// opened, so a missing output fails with its name instead of as "".
inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace fineplan::testing_support
