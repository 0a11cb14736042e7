// The refusals of INTERFACE §1 that look at what a task says rather than how
// it is written: its polygons (3 vertices or more, none repeated, simple,
// counter-clockwise), its names (all different), every tolerance against the
// edges it moves (3.9, 3.15, 3.24), static objects that overlap, and the
// goal's contact names. The reader (io/task_yaml.h) reads the syntax and the
// scalar values and then calls validate(); the one refusal that needs contact
// geometry (a start configuration that is not free) is cspace/validate.h.
#pragma once

#include <cstddef>
#include <string>
#include <unordered_map>

#include "kernel/task.h"

namespace fineplan {

// Where each entry of a task file was written: its key path, in the form the
// messages print ("static[0].vertices[2]", "uncertainty.moving_shape",
// "goal.contacts[1]"), -> the 1-based line and column of its value.
class SourceMap {
 public:
  // The key path of entry `name` of the map at `parent` ("" is the top level)
  // and of item i of the list at `parent`.
  static std::string child(const std::string& parent, const std::string& name);
  static std::string index(const std::string& parent, std::size_t i);

  void set(const std::string& key, SourceLocation where) { where_[key] = where; }
  bool contains(const std::string& key) const { return where_.count(key) != 0; }
  // {} (line 0, "unknown") for a key that was not written.
  SourceLocation at(const std::string& key) const;

 private:
  std::unordered_map<std::string, SourceLocation> where_;
};

// The fix of a refused goal contact (INTERFACE §2); the reader's refusal of an
// entry that is not a name gives the same.
inline constexpr const char* kContactNameFix =
    "name a basic contact `vI/OBJ.eJ` (vertex I of the moving part on edge J of OBJ) or "
    "`eI/OBJ.vJ` (edge I of the moving part on vertex J of OBJ)";

// Throws a TaskError (task.file, the line and column from `source`) for the
// first refusal in the order the file is read: the moving part, then each
// static object, then the goal.
void validate(const Task& task, const SourceMap& source);

}  // namespace fineplan
