// The task file's reader (INTERFACE §1, YAML through yaml-cpp): text -> Task.
// It sits in io/ so that yaml-cpp stays out of the domain modules
// (docs/decisions/0012); the Task itself is kernel/task.h.
#pragma once

#include <cstdint>
#include <string>

#include "kernel/task.h"

namespace fineplan {

// Reads and validates a task file: every refusal of INTERFACE §1 except the
// one that needs contact geometry (a start configuration that is not free),
// which cspace/validate.h adds. Throws TaskError.
// The largest task file load_task reads (16 MiB): larger ones are refused
// before they are parsed.
inline constexpr std::uintmax_t kMaxTaskFileBytes = 16u << 20;
Task load_task(const std::string& path);
Task parse_task(const std::string& text, const std::string& file_name);

}  // namespace fineplan
