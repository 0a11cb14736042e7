// The task file's reader (INTERFACE §1, YAML through yaml-cpp): text -> Task.
// It sits in io/ so that yaml-cpp stays out of the domain modules
// (docs/decisions/0012); the Task is kernel/task.h, and the refusals of what
// a task says are kernel/task_validate.h.
#pragma once

#include <cstdint>
#include <string>

#include "kernel/task.h"
#include "kernel/task_validate.h"

namespace fineplan {

// A task as read, before validate(), and where each of its entries was written.
struct TaskSource {
  Task task;
  SourceMap source;
};

// Reads a task file's text: refuses (TaskError) what is not the INTERFACE §1
// syntax, an unknown or missing key, a value of the wrong type, a number that
// is not one, a negative tolerance, friction or rho out of range, an
// orientation window that is not one. Does not call validate().
TaskSource read_task_yaml(const std::string& text, const std::string& file_name);

// Reads and validates a task file (read_task_yaml, then validate()): every
// refusal of INTERFACE §1 except the one that needs contact geometry (a start
// configuration that is not free), which cspace/validate.h adds. Throws
// TaskError.
Task parse_task(const std::string& text, const std::string& file_name);
// The largest task file load_task reads (16 MiB): larger ones are refused
// before they are parsed.
inline constexpr std::uintmax_t kMaxTaskFileBytes = 16u << 20;
Task load_task(const std::string& path);

}  // namespace fineplan
