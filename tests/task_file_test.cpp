// Task files (INTERFACE §1): exact values of accepted files, and every refusal
// with its line, column and key. The refusals are named data files in
// tests/data/refusals/, each starting with `# expect: LINE:COLUMN KEY`,
// replayed by one parameterized test per file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "io/task_yaml.h"
#include "kernel/task.h"
#include "kernel/task_validate.h"
#include "tests/support/fixtures.h"

namespace fineplan {
namespace {

Rational Q(const char* text) {
  return Rational(text);
}

// Parses `text` and returns the refusal; fails the test if it is accepted.
TaskError refusal(const std::string& text, const std::string& file = "inline.yaml") {
  try {
    parse_task(text, file);
  } catch (const TaskError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return TaskError(file, {}, "", "accepted", "");
}

const std::string kBase =
    "format: 1\n"
    "static:\n"
    "  - name: table\n"
    "    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]\n"
    "moving:\n"
    "  name: block\n"
    "  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]\n";

// ---------------------------------------------------------------------------
// Refusal data files.

struct RefusalCase {
  std::string name, path;
  int line = 0, column = 0;
  std::string key;
};

// gtest prints a case by its file name (found by ADL).
void PrintTo(const RefusalCase& c, std::ostream* os) {
  *os << c.name;
}

std::vector<RefusalCase> refusal_cases() {
  std::vector<RefusalCase> cases;
  const std::filesystem::path dir = std::filesystem::path(FINEPLAN_TEST_DATA) / "refusals";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    std::ifstream in(entry.path());
    std::string first;
    std::getline(in, first);
    RefusalCase c;
    c.name = entry.path().stem().string();
    c.path = entry.path().string();
    // "# expect: LINE:COLUMN KEY"
    const std::string prefix = "# expect: ";
    if (first.rfind(prefix, 0) == 0) {
      std::istringstream fields(first.substr(prefix.size()));
      std::string location;
      fields >> location;
      std::getline(fields >> std::ws, c.key);
      const auto colon = location.find(':');
      if (colon != std::string::npos) {
        c.line = std::stoi(location.substr(0, colon));
        c.column = std::stoi(location.substr(colon + 1));
      }
    }
    cases.push_back(c);
  }
  std::sort(cases.begin(), cases.end(),
            [](const RefusalCase& a, const RefusalCase& b) { return a.name < b.name; });
  return cases;
}

class Refusal : public ::testing::TestWithParam<RefusalCase> {};

TEST_P(Refusal, NamesFileLineColumnKeyAndFix) {
  const RefusalCase& c = GetParam();
  ASSERT_GT(c.line, 0) << c.path << " has no `# expect: LINE:COLUMN KEY` first line";
  try {
    load_task(c.path);
    FAIL() << c.path << " was accepted";
  } catch (const TaskError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.where().line, c.line) << what;
    EXPECT_EQ(e.where().column, c.column) << what;
    EXPECT_EQ(e.key(), c.key) << what;
    EXPECT_EQ(e.file(), c.path);
    const std::string head = c.path + ":" + std::to_string(c.line) + ":" +
                             std::to_string(c.column) + ": " + c.key + ": ";
    EXPECT_EQ(what.rfind(head, 0), 0u) << what;
    EXPECT_FALSE(e.problem().empty());
    EXPECT_FALSE(e.fix().empty()) << what;
    EXPECT_NE(what.find("; " + e.fix()), std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(DataFiles, Refusal, ::testing::ValuesIn(refusal_cases()),
                         testing_support::ParamName());

TEST(RefusalDataFiles, AreAllFound) {
  EXPECT_GE(refusal_cases().size(), 70u);
}

// ---------------------------------------------------------------------------
// Accepted files and exact values.

TEST(TaskFile, BlockCornerExactValues) {
  const Task task = load_task(std::string(FINEPLAN_EXAMPLES) + "/block_corner.yaml");
  ASSERT_EQ(task.statics.size(), 1u);
  const StaticObject& corner = task.statics[0];
  EXPECT_EQ(corner.name, "corner");
  const Polygon expected_corner = {{Q("-50"), Q("-50")}, {Q("200"), Q("-50")},
                                   {Q("200"), Q("0")},   {Q("0"), Q("0")},
                                   {Q("0"), Q("150")},   {Q("-50"), Q("150")}};
  EXPECT_EQ(corner.vertices, expected_corner);
  EXPECT_EQ(corner.where.line, 6);
  EXPECT_EQ(corner.where.column, 5);
  EXPECT_EQ(task.moving.name, "block");
  const Polygon expected_block = {
      {Q("-50"), Q("-25")}, {Q("50"), Q("-25")}, {Q("50"), Q("25")}, {Q("-50"), Q("25")}};
  EXPECT_EQ(task.moving.vertices, expected_block);
  ASSERT_TRUE(task.orientation_window.has_value());
  EXPECT_EQ((*task.orientation_window)[0], Orientation::from_degrees(Q("-60")));
  EXPECT_EQ((*task.orientation_window)[1], Orientation::from_degrees(Q("60")));
  EXPECT_EQ(task.friction, Q("1/4"));
  EXPECT_EQ(task.rho, Q("50"));
  EXPECT_TRUE(task.rho_given);
  const Uncertainty& u = task.uncertainty;
  EXPECT_EQ(u.moving_shape, Q("1/20"));
  EXPECT_EQ(u.moving_feeder, Q("1/5"));
  EXPECT_EQ(u.grasp_slip, Q("1/20"));
  EXPECT_EQ(u.grasp_slip_angle, Q("1/10"));
  EXPECT_EQ(u.robot_position, Q("1/20"));
  EXPECT_EQ(u.robot_orientation, Q("1/20"));
  EXPECT_EQ(u.static_shape, Q("1/20"));
  EXPECT_EQ(u.static_placement, Q("1/10"));
  EXPECT_FALSE(u.static_measurement.has_value());
  EXPECT_EQ(u.force[0], Q("1/5"));
  EXPECT_EQ(u.force[1], Q("1/5"));
  EXPECT_EQ(u.force[2], Q("5"));
  EXPECT_EQ(u.force_threshold[0], Q("1"));
  EXPECT_EQ(u.force_threshold[1], Q("20"));
  for (const Rational& p : u.velocity) EXPECT_EQ(p, Q("1/20"));
  // Per-object entries fall back to the global ones.
  EXPECT_EQ(corner.uncertainty.shape, Q("1/20"));
  EXPECT_EQ(corner.uncertainty.placement, Q("1/10"));
  EXPECT_FALSE(corner.uncertainty.measurement.has_value());
  ASSERT_TRUE(task.start.has_value());
  EXPECT_EQ(task.start->x, Q("90"));
  EXPECT_EQ(task.start->y, Q("70"));
  EXPECT_EQ(task.start->phi, Orientation::from_degrees(Q("-15")));
  ASSERT_TRUE(task.goal.has_value());
  ASSERT_TRUE(task.goal->configuration.has_value());
  EXPECT_EQ(task.goal->configuration->x, Q("50"));
  EXPECT_EQ(task.goal->configuration->y, Q("25"));
  EXPECT_EQ(task.goal->configuration->phi, Orientation());
  EXPECT_TRUE(task.goal->contacts.empty());
}

TEST(TaskFile, DefaultTaskTextParses) {
  const Task task = parse_task(default_task_text(), "default");
  EXPECT_EQ(task.file, "default");
  ASSERT_EQ(task.statics.size(), 1u);
  EXPECT_EQ(task.statics[0].name, "corner");
  EXPECT_EQ(task.moving.vertices.size(), 4u);
  EXPECT_EQ(task.uncertainty.grasp_slip, Q("1/20"));
  EXPECT_TRUE(task.start.has_value());
  EXPECT_TRUE(task.goal.has_value());
}

TEST(TaskFile, DecimalsAndFractionsAreExact) {
  const Task task = parse_task(
      "format: 1\n"
      "static:\n"
      "  - name: table\n"
      "    vertices: [[0, 0], [143.3, 0], [143.3, 1/3], ['0', \"1/3\"]]\n"
      "moving:\n"
      "  name: block\n"
      "  vertices: [[-.5, -5], [+5, -5], [5, 5e0], [-5, 0.5E1]]\n"
      "friction: 0.1\n"
      "uncertainty: {moving_shape: 1.5e-3, grasp_slip: 1/3}\n",
      "exact.yaml");
  EXPECT_EQ(task.statics[0].vertices[1].x, Rational(1433, 10));
  EXPECT_EQ(task.statics[0].vertices[2].y, Rational(1, 3));
  EXPECT_EQ(task.statics[0].vertices[3].y, Rational(1, 3));
  EXPECT_EQ(task.moving.vertices[0].x, Rational(-1, 2));
  EXPECT_EQ(task.moving.vertices[3].y, Rational(5));
  EXPECT_EQ(task.friction, Rational(1, 10));  // not 0.1000000000000000055511...
  EXPECT_EQ(task.uncertainty.moving_shape, Rational(3, 2000));
  EXPECT_EQ(task.uncertainty.grasp_slip, Rational(1, 3));
}

TEST(TaskFile, DefaultsWhenOptionalKeysAreAbsent) {
  const Task task = parse_task(kBase, "base.yaml");
  EXPECT_EQ(task.friction, 0);
  EXPECT_EQ(task.rho, 1);
  EXPECT_FALSE(task.rho_given);
  EXPECT_FALSE(task.orientation_window.has_value());
  EXPECT_FALSE(task.start.has_value());
  EXPECT_FALSE(task.goal.has_value());
  EXPECT_EQ(task.uncertainty.moving_shape, 0);
  EXPECT_EQ(task.statics[0].uncertainty.shape, 0);
  EXPECT_EQ(task.statics[0].where.line, 3);
  EXPECT_EQ(task.moving.where.line, 6);
  // An empty uncertainty block is all defaults.
  EXPECT_EQ(parse_task(kBase + "uncertainty:\n", "u.yaml").uncertainty.grasp_slip, 0);
}

TEST(TaskFile, JsonFlowInput) {
  const std::string json = R"({
  "format": 1,
  "static": [
    {"name": "table", "vertices": [[0, 0], [100, 0], [100, 10], [0, 10]],
     "uncertainty": {"static_shape": 0.01}}
  ],
  "moving": {"name": "block", "vertices": [[-5, -5], [5, -5], [5, 5], [-5, 5]]},
  "orientation_window": ["t=-1/3", "t=1/3"],
  "friction": 0.3,
  "rho": 1e1,
  "uncertainty": {"moving_shape": 0.05, "static_measurement": null, "force": [0.1, 0.1, 5]},
  "start": {"configuration": [0, 50, "t=1/7"]},
  "goal": {"contacts": ["v0/table.e2", "e3/table.v1"]}
})";
  const Task task = parse_task(json, "task.json");
  EXPECT_EQ(task.statics[0].uncertainty.shape, Rational(1, 100));
  EXPECT_EQ(task.friction, Rational(3, 10));
  EXPECT_EQ(task.rho, 10);
  EXPECT_TRUE(task.rho_given);
  EXPECT_EQ((*task.orientation_window)[0], Orientation::from_t(Rational(-1, 3)));
  EXPECT_EQ((*task.orientation_window)[1], Orientation::from_t(Rational(1, 3)));
  EXPECT_EQ(task.start->phi, Orientation::from_t(Rational(1, 7)));
  EXPECT_FALSE(task.uncertainty.static_measurement.has_value());
  EXPECT_EQ(task.uncertainty.force[2], 5);
  ASSERT_TRUE(task.goal.has_value());
  EXPECT_FALSE(task.goal->configuration.has_value());
  EXPECT_EQ(task.goal->contacts, (std::vector<std::string>{"v0/table.e2", "e3/table.v1"}));
}

TEST(TaskFile, JsonRefusalHasLineAndColumn) {
  const std::string json =
      "{\"format\": 1,\n"
      " \"static\": [{\"name\": \"table\",\n"
      "              \"vertices\": [[0, 0], [0, 10], [100, 10], [100, 0]]}],\n"
      " \"moving\": {\"name\": \"block\", \"vertices\": [[0, 0], [1, 0], [0, 1]]}}\n";
  const TaskError e = refusal(json, "task.json");
  EXPECT_EQ(e.key(), "static[0].vertices");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 27);
  EXPECT_NE(std::string(e.what()).find("task.json:3:27: static[0].vertices: "), std::string::npos);
}

TEST(TaskFile, OrientationSyntaxes) {
  const Task task = parse_task(kBase +
                                   "orientation_window: [t=-1, t=inf]\n"
                                   "start: {configuration: [0, 50, t=0]}\n",
                               "o.yaml");
  EXPECT_EQ((*task.orientation_window)[0], Orientation::from_t(Rational(-1)));
  EXPECT_EQ((*task.orientation_window)[1], Orientation::infinity());
  EXPECT_EQ(task.start->phi, Orientation());
  // Degrees go through from_degrees: 90 deg is t = 1 exactly.
  const Task deg = parse_task(kBase + "orientation_window: [-90, 180]\n", "d.yaml");
  EXPECT_EQ((*deg.orientation_window)[0], Orientation::from_t(Rational(-1)));
  EXPECT_EQ((*deg.orientation_window)[1], Orientation::infinity());
}

TEST(TaskFile, PerObjectOverridesAreResolved) {
  const Task task = parse_task(
      "format: 1\n"
      "static:\n"
      "  - name: a\n"
      "    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]\n"
      "    uncertainty: {static_shape: 0.01, static_measurement: null}\n"
      "  - name: b\n"
      "    vertices: [[0, 10], [100, 10], [100, 20], [0, 20]]\n"
      "    uncertainty: {static_placement: 0}\n"
      "  - name: c\n"
      "    vertices: [[0, 20], [100, 20], [100, 30], [0, 30]]\n"
      "    uncertainty: {static_measurement: 1/8}\n"
      "moving:\n"
      "  name: block\n"
      "  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]\n"
      "uncertainty:\n"
      "  static_shape: 0.05\n"
      "  static_placement: 0.1\n"
      "  static_measurement: 0.2\n",
      "o.yaml");
  ASSERT_EQ(task.statics.size(), 3u);  // a, b, c are stacked flush: allowed
  const StaticUncertainty& a = task.statics[0].uncertainty;
  EXPECT_EQ(a.shape, Rational(1, 100));
  EXPECT_EQ(a.placement, Rational(1, 10));
  EXPECT_FALSE(a.measurement.has_value());
  const StaticUncertainty& b = task.statics[1].uncertainty;
  EXPECT_EQ(b.shape, Rational(1, 20));
  EXPECT_EQ(b.placement, 0);
  EXPECT_EQ(b.measurement, Rational(1, 5));
  const StaticUncertainty& c = task.statics[2].uncertainty;
  EXPECT_EQ(c.measurement, Rational(1, 8));
  EXPECT_EQ(task.uncertainty.static_measurement, Rational(1, 5));
}

TEST(TaskFile, TouchingStaticObjectsAndStraightVerticesAreAccepted) {
  const Task task = parse_task(
      "format: 1\n"
      "static:\n"
      "  - name: floor\n"
      "    vertices: [[0, 0], [50, 0], [100, 0], [100, 10], [0, 10]]\n"  // straight vertex 1
      "  - name: post\n"
      "    vertices: [[100, 10], [110, 10], [110, 50], [100, 50]]\n"  // vertex on vertex
      "  - name: step\n"
      "    vertices: [[20, 10], [40, 10], [40, 20], [20, 20]]\n"  // flush on the floor
      "moving:\n"
      "  name: block\n"
      "  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]\n",
      "touch.yaml");
  EXPECT_EQ(task.statics.size(), 3u);
}

TEST(TaskFile, ToleranceAgainstEdgeLengthIsExact) {
  // The block's edges are 10 long: 2 eps must be strictly shorter.
  EXPECT_NO_THROW(
      parse_task(kBase + "uncertainty: {moving_shape: 4.999999999999999999999999}\n", "ok.yaml"));
  EXPECT_EQ(refusal(kBase + "uncertainty: {moving_shape: 5}\n").key(), "uncertainty.moving_shape");
  // A triangle with an edge of length sqrt(2): (2 eps)^2 >= 2 iff eps >= 0.70710678...
  const std::string triangle =
      "format: 1\n"
      "static:\n"
      "  - name: table\n"
      "    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]\n"
      "moving:\n"
      "  name: wedge\n"
      "  vertices: [[0, 0], [10, 0], [1, 1]]\n";  // edge 2 is sqrt(2) long
  EXPECT_NO_THROW(parse_task(triangle + "uncertainty: {moving_shape: 0.7071067811}\n", "ok.yaml"));
  const TaskError e = refusal(triangle + "uncertainty: {moving_shape: 0.7071067812}\n");
  EXPECT_EQ(e.key(), "uncertainty.moving_shape");
  EXPECT_NE(std::string(e.what()).find("edge 2 "), std::string::npos) << e.what();
  // static_shape applies to the static edges only, moving_shape to the moving ones.
  EXPECT_NO_THROW(parse_task(triangle + "uncertainty: {static_shape: 4.9}\n", "ok.yaml"));
  EXPECT_NO_THROW(
      parse_task(kBase + "uncertainty: {moving_shape: 4.9, static_placement: 100}\n", "ok.yaml"));
}

TEST(TaskFile, GoalContactsWithinRange) {
  const Task task =
      parse_task(kBase + "goal: {contacts: [v3/table.e3, e0/table.v0, e3/table.v3]}\n", "g.yaml");
  EXPECT_EQ(task.goal->contacts.size(), 3u);
  EXPECT_EQ(task.goal->where.line, 8);
}

// The reader and validate apart (io/task_yaml.h, kernel/task_validate.h):
// read_task_yaml takes a clockwise part, validate refuses it with the message
// of parse_task, at the place the source map recorded.
TEST(TaskFile, ReadThenValidate) {
  const std::string clockwise =
      "format: 1\n"
      "static:\n"
      "  - name: table\n"
      "    vertices: [[0, 0], [100, 0], [100, 10], [0, 10]]\n"
      "moving:\n"
      "  name: block\n"
      "  vertices: [[-5, -5], [-5, 5], [5, 5], [5, -5]]\n";
  const TaskSource read = read_task_yaml(clockwise, "cw.yaml");
  EXPECT_EQ(read.task.moving.vertices.size(), 4u);
  EXPECT_EQ(read.source.at("moving.vertices").line, 7);
  EXPECT_EQ(read.source.at("moving.vertices").column, 13);
  EXPECT_EQ(read.source.at("static[0].vertices[1]").line, 4);
  EXPECT_EQ(read.source.at("static[0].vertices[1]").column, 24);
  EXPECT_FALSE(read.source.contains("uncertainty.moving_shape"));
  EXPECT_EQ(read.source.at("uncertainty.moving_shape").line, 0);
  const TaskError direct = refusal(clockwise, "cw.yaml");
  EXPECT_EQ(direct.key(), "moving.vertices");
  try {
    validate(read.task, read.source);
    FAIL() << "validate accepted a clockwise part";
  } catch (const TaskError& e) {
    EXPECT_STREQ(e.what(), direct.what());
  }
}

TEST(TaskFile, UnreadableFileIsRefusedWithoutLine) {
  const std::string path = std::string(FINEPLAN_TEST_DATA) + "/refusals/does_not_exist.yaml";
  try {
    load_task(path);
    FAIL() << "accepted a missing file";
  } catch (const TaskError& e) {
    EXPECT_EQ(e.where().line, 0);
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
  }
  EXPECT_THROW(load_task(FINEPLAN_TEST_DATA), TaskError);  // a directory
}

TEST(TaskFile, MessageFormat) {
  const TaskError e("task.yaml", {4, 15}, "static[0].vertices", "the polygon is clockwise",
                    "list its vertices counter-clockwise");
  EXPECT_STREQ(e.what(),
               "task.yaml:4:15: static[0].vertices: the polygon is clockwise; list its vertices "
               "counter-clockwise");
  EXPECT_EQ(e.key(), "static[0].vertices");
  EXPECT_EQ(e.where().column, 15);
}

}  // namespace

// A task file above kMaxTaskFileBytes is refused before it is parsed (a 50 MB
// file took 109 s and 6.3 GB in the YAML parser before its refusal).
TEST(TaskFile, OversizedFileIsRefusedBeforeParsing) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("fineplan_big_" + std::to_string(::getpid()));
  {
    std::ofstream out(p, std::ios::binary);
    out << "format: 1\n# ";
    const std::string line(1023, 'x');
    for (std::uintmax_t k = 0; k <= kMaxTaskFileBytes / 1024; ++k) out << line << "\n";
  }
  try {
    load_task(p.string());
    FAIL() << "accepted";
  } catch (const TaskError& e) {
    EXPECT_NE(std::string(e.what()).find("bytes, more than"), std::string::npos) << e.what();
  }
  std::filesystem::remove(p);
}

// Numbers beyond kMaxInputDigits are refused without computing them.
TEST(TaskFile, NumbersOfAbsurdSizeAreRefused) {
  bool too_large = false;
  EXPECT_FALSE(parse_input_number("1e10000", &too_large));
  EXPECT_TRUE(too_large);
  EXPECT_FALSE(parse_input_number("1e-99999999999999999999", &too_large));
  EXPECT_TRUE(too_large);
  EXPECT_FALSE(parse_input_number("1/" + std::string(2001, '7'), &too_large));
  EXPECT_TRUE(too_large);
  EXPECT_TRUE(parse_input_number("1e1999", &too_large));
  EXPECT_FALSE(too_large);
  EXPECT_TRUE(parse_input_number("0.000" + std::string(1990, '0') + "1", &too_large));
  EXPECT_FALSE(too_large);
  EXPECT_FALSE(parse_input_number("12x", &too_large));
  EXPECT_FALSE(too_large);
  // Leading zeros do not count; the value is exact.
  EXPECT_EQ(*parse_input_number(std::string(5000, '0') + "42"), Rational(42));
  // parse_rational itself has no limit (it reads fineplan's own output).
  EXPECT_TRUE(parse_rational("1e2500"));
}

}  // namespace fineplan
