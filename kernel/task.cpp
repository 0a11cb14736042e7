// TaskError: the one message of a refused task file.
#include "kernel/task.h"

#include <string>
#include <utility>

namespace fineplan {

namespace {

std::string compose_message(const std::string& file, SourceLocation where, const std::string& key,
                            const std::string& problem, const std::string& fix) {
  // Appended piece by piece: `":" + std::to_string(...)` here trips GCC 12's
  // -Wrestrict false positive once this is its own translation unit.
  std::string message = file;
  if (where.line > 0) {
    message += ':';
    message += std::to_string(where.line);
    message += ':';
    message += std::to_string(where.column);
  }
  message += ": ";
  if (!key.empty()) {
    message += key;
    message += ": ";
  }
  message += problem;
  if (!fix.empty()) {
    message += "; ";
    message += fix;
  }
  return message;
}

}  // namespace

TaskError::TaskError(std::string file, SourceLocation where, std::string key, std::string problem,
                     std::string fix)
    : std::runtime_error(compose_message(file, where, key, problem, fix)),
      file_(std::move(file)),
      where_(where),
      key_(std::move(key)),
      problem_(std::move(problem)),
      fix_(std::move(fix)) {}

}  // namespace fineplan
