// The task file (INTERFACE §1): what is static, what moves, the orientation
// window, friction, rho, the uncertainty block, start and goal. It is read
// by io/task_yaml.h (parse_task, load_task).
//
// Every number is an exact Rational read from its text; every orientation an
// exact Orientation (degrees turned into t = tan(phi/2) within 1e-30).
#pragma once

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernel/geometry.h"
#include "kernel/orientation.h"

namespace fineplan {

// 1-based line and column in the task file; 0 when unknown.
struct SourceLocation {
  int line = 0;
  int column = 0;
};

// A refused input. what() is the one message for the user:
//   "FILE:LINE:COLUMN: KEY: PROBLEM; FIX"
// e.g. "task.yaml:4:15: static[0].vertices: the polygon is clockwise; list its
// vertices counter-clockwise". Commands print it and exit with status 2.
class TaskError : public std::runtime_error {
 public:
  TaskError(std::string file, SourceLocation where, std::string key, std::string problem,
            std::string fix);
  const std::string& file() const { return file_; }
  SourceLocation where() const { return where_; }
  const std::string& key() const { return key_; }
  const std::string& problem() const { return problem_; }
  const std::string& fix() const { return fix_; }

 private:
  std::string file_;
  SourceLocation where_;
  std::string key_, problem_, fix_;
};

// The uncertainty block (thesis chapter 3 symbols); every entry defaults to 0.
struct Uncertainty {
  Rational moving_shape, moving_feeder, grasp_slip, grasp_slip_angle;  // mm, mm, mm, deg
  Rational robot_position, robot_orientation;                          // mm, deg
  Rational static_shape, static_placement;                             // mm
  std::optional<Rational> static_measurement;                          // mm, or absent (null)
  std::array<Rational, 3> force{};            // eps_fx, eps_fy (N), eps_tau (N mm)
  std::array<Rational, 2> force_threshold{};  // H_f (N), H_tau (N mm)
  std::array<Rational, 3> velocity{};         // p_x, p_y, p_q
};

// The static_* entries that apply to one static object after its overrides.
struct StaticUncertainty {
  Rational shape, placement;
  std::optional<Rational> measurement;
};

struct StaticObject {
  std::string name;
  Polygon vertices;  // world frame, counter-clockwise
  StaticUncertainty uncertainty;
  SourceLocation where;  // of the object's map in the file
};

struct MovingPart {
  std::string name;
  Polygon vertices;  // gripper frame (P_r = origin), counter-clockwise
  SourceLocation where;
};

struct Configuration {
  Rational x, y;
  Orientation phi;
};

struct Goal {
  std::optional<Configuration> configuration;
  std::vector<std::string> contacts;  // basic-contact names (INTERFACE §2), as written
  SourceLocation where;
};

struct Task {
  std::string file;  // the name used in messages
  std::vector<StaticObject> statics;
  MovingPart moving;
  // [lower, upper] in phi; absent means the whole circle.
  std::optional<std::array<Orientation, 2>> orientation_window;
  Rational friction;  // mu >= 0
  Rational rho{1};    // rho > 0
  bool rho_given = false;
  Uncertainty uncertainty;
  std::optional<Configuration> start;
  SourceLocation start_where;
  std::optional<Goal> goal;
};

// The embedded default task (examples/block_corner.yaml, compiled in).
const std::string& default_task_text();

}  // namespace fineplan
