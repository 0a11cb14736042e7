// The command line as a user meets it: exit statuses, JSON, files written
// whole or not at all (INTERFACE §1, §4).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "tests/support/files.h"
#include "tests/support/sanitized.h"
#include "tests/support/shell.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;

using Outcome = fineplan::testing_support::ShellOutcome;
using fineplan::testing_support::shell;

// stderr: where the program's standard error goes ("2>&1": with the output).
Outcome run(const std::string& binary, const std::string& args,
            const std::string& stderr_to = "2>&1") {
  return shell(std::string(FINEPLAN_BINARY_DIR) + "/apps/" + binary + " " + args + " " + stderr_to);
}

fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("fineplan_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

using fineplan::testing_support::read_text;

std::string read_default_task() {
  return read_text(fs::path(FINEPLAN_EXAMPLES) / "block_corner.yaml");
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

const char* kClockwise = R"(format: 1
static:
  - name: floor
    vertices: [[0, 0], [100, 0], [100, -10], [0, -10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
)";

TEST(Cli, ClassifyGoalOfDefaultTask) {
  Outcome r = run("fineplan", "classify default 50 25 0");
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["class"], "contact");
  EXPECT_EQ(j["order"], 3);
  EXPECT_EQ(j["contacts"], nlohmann::json::parse(R"(["e0/corner.v3","e3/corner.v3",
    "v0/corner.e2","v0/corner.e3","v1/corner.e2","v3/corner.e3"])"));
  EXPECT_EQ(j["orientation"]["t"], "0");
}

TEST(Cli, NegativeNumbersArePositionalValues) {
  Outcome r = run("fineplan", "classify default -10 -20 -30");
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["class"], "obstacle");
  // -30 degrees became a rational t; the output names it.
  EXPECT_NE(j["orientation"]["t"].get<std::string>().find('/'), std::string::npos);
}

TEST(Cli, FloatBuildAnswersTheSameOnTheGoal) {
  Outcome r = run("fineplan-float", "classify default 50 25 0");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out)["class"], "contact");
}

TEST(Cli, BadNumbersAreRefusedWithStatus2) {
  EXPECT_EQ(run("fineplan", "classify default 1x 2 3").status, 2);
  EXPECT_EQ(run("fineplan", "classify default 1 2 t=1/0").status, 2);
  EXPECT_EQ(run("fineplan", "classify default 1 2").status, 2);
  EXPECT_EQ(run("fineplan", "frobnicate").status, 2);
}

TEST(Cli, MissingTaskFileIsRefused) {
  Outcome r = run("fineplan", "classify /nonexistent/task.yaml 1 2 3");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("/nonexistent/task.yaml"), std::string::npos) << r.out;
}

TEST(Cli, RefusedTaskWritesNothing) {
  fs::path d = temp_dir();
  write(d / "cw.yaml", kClockwise);
  fs::path json = d / "out.json", svg = d / "out.svg";
  Outcome r = run("fineplan", "slice " + (d / "cw.yaml").string() + " 0 --json " + json.string() +
                                  " --svg " + svg.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("cw.yaml:4:"), std::string::npos) << r.out;  // file:line of vertices
  EXPECT_FALSE(fs::exists(json));
  EXPECT_FALSE(fs::exists(svg));
  fs::remove_all(d);
}

TEST(Cli, StartThatIsNotFreeIsRefused) {
  fs::path d = temp_dir();
  write(d / "start.yaml", std::string(R"(format: 1
static:
  - name: floor
    vertices: [[0, -10], [100, -10], [100, 0], [0, 0]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
start: {configuration: [50, 5, 0]}
)"));
  Outcome r = run("fineplan", "classify " + (d / "start.yaml").string() + " 50 20 0");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("start"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(":8:"), std::string::npos) << r.out;
  fs::remove_all(d);
}

TEST(Cli, SliceWritesJsonAndSvg) {
  fs::path d = temp_dir();
  fs::path json = d / "s.json", svg = d / "s.svg";
  Outcome r = run("fineplan", "slice default t=1/7 --json " + json.string() + " --svg " +
                                  svg.string() + " --at 60 40");
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(json);
  auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["orientation"]["t"], "1/7");
  EXPECT_GT(j["edges"].size(), 0u);
  EXPECT_GT(j["vertices"].size(), 0u);
  for (const auto& v : j["vertices"]) {
    EXPECT_EQ(v["at"].size(), 2u);
    EXPECT_GE(v["contacts"].size(), 2u);  // a point between edges has more contacts
  }
  const std::string text = read_text(svg);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  fs::remove_all(d);
}

TEST(Cli, SliceAtPhi180) {
  Outcome r = run("fineplan", "slice default t=inf");
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["orientation"]["t"], "inf");
  EXPECT_EQ(j["orientation"]["deg"], "180");
}

// Runs a command with its standard error discarded: the JSON alone.
Outcome run_json(const std::string& binary, const std::string& args) {
  return run(binary, args, "2>/dev/null");
}

std::size_t files_in(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file();
  return n;
}

TEST(Cli, CspaceWritesJsonSlicesAndGNom) {
  fs::path d = temp_dir();
  fs::path json = d / "c.json", svg = d / "svg", dot = d / "g.dot";
  Outcome r = run("fineplan", "cspace default --json " + json.string() + " --svg " + svg.string() +
                                  " --dot " + dot.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("primary states:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("critical orientations:"), std::string::npos) << r.out;
  std::ifstream in(json);
  auto j = nlohmann::json::parse(in);
  ASSERT_TRUE(j.contains("critical_orientations") && j.contains("cells") && j.contains("states") &&
              j.contains("adjacency"));
  const std::size_t events = j["critical_orientations"].size(), cells = j["cells"].size();
  EXPECT_GE(events, 2u);  // at least the window ends
  EXPECT_EQ(cells + 1, events);
  for (const auto& c : j["cells"]) {
    EXPECT_EQ(c["interval"].size(), 2u);
    EXPECT_TRUE(c["sample"].contains("t"));
    EXPECT_TRUE(c["slice"].contains("edges"));
  }
  bool goal = false;
  for (const auto& s : j["states"]) {
    for (const char* key : {"id", "contacts", "order", "dim", "orientations", "sample"})
      EXPECT_TRUE(s.contains(key)) << key;
    EXPECT_TRUE(s["sample"].contains("x") && s["sample"].contains("y") &&
                s["sample"].contains("orientation"));
    goal |= s["dim"] == 0 && s["sample"]["x"] == "50" && s["sample"]["y"] == "25";
  }
  EXPECT_TRUE(goal) << "the goal C-vertex (50, 25, 0)";
  for (const auto& a : j["adjacency"]) EXPECT_LT(a[0].get<int>(), a[1].get<int>());
  EXPECT_EQ(files_in(svg), cells + events);
  const std::string text = read_text(dot);
  EXPECT_NE(text.find("graph GNom"), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "g.svg")) << "Graphviz draws G-Nom";
  fs::remove_all(d);
}

TEST(Cli, CspaceRangeDrawsOnlyWhatMeetsIt) {
  fs::path d = temp_dir();
  Outcome all = run_json("fineplan", "cspace default");
  ASSERT_EQ(all.status, 0) << all.out;
  auto j = nlohmann::json::parse(all.out);
  Outcome r = run("fineplan", "cspace default --svg " + (d / "svg").string() +
                                  " --range -10 10 --json " + (d / "c.json").string());
  ASSERT_EQ(r.status, 0) << r.out;
  // The events inside [-10, 10] deg and the cells meeting it, counted from the JSON.
  std::size_t expect = 0;
  auto deg = [](const nlohmann::json& o) { return std::stod(o["deg"].get<std::string>()); };
  for (const auto& e : j["critical_orientations"]) expect += deg(e) >= -10 && deg(e) <= 10;
  for (const auto& c : j["cells"])
    expect += deg(c["interval"][0]) < 10 && deg(c["interval"][1]) > -10;
  EXPECT_EQ(files_in(d / "svg"), expect);
  EXPECT_LT(expect, j["cells"].size() + j["critical_orientations"].size());
  fs::remove_all(d);
}

TEST(Cli, CspaceOfARefusedTaskWritesNothing) {
  fs::path d = temp_dir();
  write(d / "bad.yaml", kClockwise);
  Outcome r = run("fineplan", "cspace " + (d / "bad.yaml").string() + " --json " +
                                  (d / "c.json").string() + " --svg " + (d / "svg").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_FALSE(fs::exists(d / "c.json"));
  EXPECT_FALSE(fs::exists(d / "svg"));
  fs::remove_all(d);
}

TEST(Cli, StatesListsEveryPrimaryStateWithItsNominalReactionCones) {
  // One run of the states (minutes under the sanitizers): the JSON in a
  // file, the table on standard output.
  fs::path d = temp_dir();
  Outcome c = run_json("fineplan", "cspace default");
  Outcome table = run("fineplan", "states default --json " + (d / "states.json").string());
  ASSERT_EQ(c.status, 0) << c.out;
  ASSERT_EQ(table.status, 0) << table.out;
  auto topo = nlohmann::json::parse(c.out), j = nlohmann::json::parse(read_text(d / "states.json"));
  EXPECT_EQ(j["frame"], "gripper");
  // The primary states first, then the complementary ones (STATES.md S2),
  // ids continuing.
  ASSERT_GT(j["states"].size(), topo["states"].size());
  for (std::size_t k = 0; k < j["states"].size(); ++k) {
    const auto& s = j["states"][k];
    EXPECT_EQ(s["id"].get<std::size_t>(), k);
    EXPECT_EQ(s["kind"], k < topo["states"].size() ? "primary" : "complementary") << k;
    if (k < topo["states"].size()) continue;
    EXPECT_GE(s["contacts"].size(), 1u);
    EXPECT_LE(s["contacts"].size(), 5u);
    EXPECT_GE(s["pieces"].size(), 1u);
    for (const auto& p : s["pieces"]) {
      EXPECT_TRUE(p.contains("cell"));
      EXPECT_EQ(p["orientations"].size(), 2u);
    }
    EXPECT_TRUE(s["sample"].is_null() || s["sample"].contains("x")) << s;
  }
  // The goal (50, 25, 0): the block flush in the corner. The floor pushes up
  // along the block's bottom edge and the wall pushes right along its left
  // edge, so (0, 1, 0) and (1, 0, 0) are reaction directions there; nothing
  // pulls, so (0, -1, 0) is not.
  Outcome goal = run_json("fineplan", "locate default 50 25 0");
  const int id = nlohmann::json::parse(goal.out)["state"]["id"].get<int>();
  const auto& s = j["states"][static_cast<std::size_t>(id)];
  EXPECT_EQ(s["kind"], "primary");
  EXPECT_EQ(s["contacts"], topo["states"][static_cast<std::size_t>(id)]["contacts"]);
  ASSERT_GE(s["pieces"].size(), 1u);
  auto inside = [](const nlohmann::json& cone, std::array<long, 3> x) {
    for (const auto& a : cone["normals"]) {
      long dot = 0;
      for (std::size_t i = 0; i < 3; ++i) dot += std::stol(a[i].get<std::string>()) * x[i];
      if (dot < 0) return false;
    }
    return true;
  };
  for (const auto& p : s["pieces"]) {
    const auto& cone = p["reaction_nominal"];
    EXPECT_TRUE(p.contains("cell") || p.contains("event"));
    EXPECT_EQ(p["orientations"].size(), 2u);
    EXPECT_TRUE(inside(cone, {0, 1, 0})) << cone;
    EXPECT_TRUE(inside(cone, {1, 0, 0})) << cone;
    EXPECT_FALSE(inside(cone, {0, -1, 0})) << cone;
    EXPECT_TRUE(cone["pointed"].get<bool>());
  }
  // Possible contiguity: the nominal pairs are G-Nom's edges (cspace's
  // "adjacency"), each with the smaller contact set first.
  std::set<std::pair<int, int>> adjacency, nominal;
  for (const auto& e : topo["adjacency"])
    adjacency.insert(std::minmax(e[0].get<int>(), e[1].get<int>()));
  for (const auto& p : j["contiguity"]) {
    const int lo = p["states"][0].get<int>(), up = p["states"][1].get<int>();
    EXPECT_LT(j["states"][static_cast<std::size_t>(lo)]["contacts"].size(),
              j["states"][static_cast<std::size_t>(up)]["contacts"].size());
    if (p["nominal"].get<bool>()) nominal.insert(std::minmax(lo, up));
  }
  EXPECT_EQ(nominal, adjacency);
  EXPECT_NE(table.out.find("DGr_n"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("complementary states"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("possibly contiguous pairs"), std::string::npos) << table.out;
  write(d / "bad.yaml", kClockwise);
  Outcome bad =
      run("fineplan", "states " + (d / "bad.yaml").string() + " --json " + (d / "s.json").string());
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_FALSE(fs::exists(d / "s.json"));
  fs::remove_all(d);
}

TEST(Cli, EstimateAtTheGoalAndInABatch) {
  // At the goal (50, 25, 0) the floor pushes up and the wall right: the
  // flush C-vertex state is a candidate. A pull (0, -5 N) is no reaction of
  // any state there; no force leaves free space possible.
  Outcome goal = run_json("fineplan", "locate default 50 25 0");
  const auto goal_state = nlohmann::json::parse(goal.out)["state"];
  Outcome push = run_json("fineplan", "estimate default 50 25 0 3 5 0");
  ASSERT_EQ(push.status, 0) << push.out;
  const auto j = nlohmann::json::parse(push.out);
  EXPECT_TRUE(j["significant"].get<bool>());
  EXPECT_FALSE(j["free_possible"].get<bool>());
  // The primary states first, then the complementary ones (ids after the
  // primary states' 64).
  bool found = false, complementary = false;
  for (const auto& c : j["candidates"]) {
    const bool primary = c["state"].get<int>() < 64;
    EXPECT_EQ(c["kind"], primary ? "primary" : "complementary") << c;
    EXPECT_TRUE(!complementary || !primary) << push.out;
    complementary = complementary || !primary;
    found |= c["state"] == goal_state["id"] && c["contacts"] == goal_state["contacts"];
  }
  EXPECT_TRUE(found) << push.out;
  EXPECT_TRUE(complementary) << push.out;
  // --batch: one line a query, the model built once (each run builds it, which
  // takes minutes under the sanitizers, so the other queries are asked here
  // only); its first line is the separate run's answer.
  fs::path d = temp_dir();
  write(d / "q.txt", "50 25 0 3 5 0\n# a comment\n50 25 0 0 -5 0\n50 25 0 0 0 0\n");
  Outcome batch = run_json("fineplan", "estimate default --batch " + (d / "q.txt").string());
  ASSERT_EQ(batch.status, 0) << batch.out;
  std::istringstream lines(batch.out);
  std::string a, b, c;
  std::getline(lines, a);
  std::getline(lines, b);
  std::getline(lines, c);
  EXPECT_EQ(nlohmann::json::parse(a), j);
  const auto pull = nlohmann::json::parse(b), none = nlohmann::json::parse(c);
  EXPECT_TRUE(pull["candidates"].empty()) << pull;
  EXPECT_FALSE(none["significant"].get<bool>());
  EXPECT_TRUE(none["free_possible"].get<bool>());
  Outcome bad = run("fineplan", "estimate default 50 25 0 0 5 1x");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("TAU"), std::string::npos) << bad.out;
  // The float build answers the same here for the primary states (it does not
  // list the complementary ones), and says it is the float build.
  Outcome flt = run_json("fineplan-float", "estimate default --batch " + (d / "q.txt").string());
  ASSERT_EQ(flt.status, 0) << flt.out;
  std::istringstream float_lines(flt.out);
  for (const nlohmann::json* exact : {&j, &pull, &none}) {
    std::string line;
    std::getline(float_lines, line);
    nlohmann::json f = nlohmann::json::parse(line);
    EXPECT_EQ(f["arithmetic"], "float");
    f.erase("arithmetic");
    nlohmann::json primary = *exact;
    primary["candidates"] = nlohmann::json::array();
    for (const auto& c : (*exact)["candidates"])
      if (c["kind"] == "primary") primary["candidates"].push_back(c);
    EXPECT_EQ(f, primary);
  }
  Outcome exact_only = run("fineplan-float", "operators default 50 25 0");
  EXPECT_EQ(exact_only.status, 2) << exact_only.out;
  EXPECT_NE(exact_only.out.find("operators is a query of the exact build"), std::string::npos)
      << exact_only.out;
  fs::remove_all(d);
}

TEST(Cli, OutcomesAtTheGoalAndInABatch) {
  // At the goal (50, 25, 0) the block sits on the floor against the wall: a
  // push into the corner (-1, -1, 0) is balanced (self) and cannot lose
  // contact; a pull away (1, 1, 0) loses contact and cannot stay; a slide
  // along the floor away from the wall (1, 0, 0) can leave for a state with
  // fewer contacts.
  Outcome goal = run_json("fineplan", "locate default 50 25 0");
  const auto goal_state = nlohmann::json::parse(goal.out)["state"];
  auto has = [](const nlohmann::json& list, const char* what) {
    return std::find(list.begin(), list.end(), nlohmann::json(what)) != list.end();
  };
  // --batch: one line a query, the model built once.
  fs::path d = temp_dir();
  write(d / "q.txt", "50 25 0 -1 -1 0\n# a comment\n50 25 0 1 1 0\n50 25 0 1 0 0\n");
  Outcome batch = run_json("fineplan", "outcomes default --batch " + (d / "q.txt").string());
  ASSERT_EQ(batch.status, 0) << batch.out;
  std::istringstream lines(batch.out);
  std::string a, b, c;
  std::getline(lines, a);
  std::getline(lines, b);
  std::getline(lines, c);
  const auto j = nlohmann::json::parse(a), pull = nlohmann::json::parse(b),
             slide = nlohmann::json::parse(c);
  EXPECT_EQ(j["state"]["id"], goal_state["id"]);
  EXPECT_EQ(j["state"]["contacts"], goal_state["contacts"]);
  EXPECT_TRUE(has(j["outcomes"], "self")) << a;
  EXPECT_FALSE(has(j["outcomes"], "free")) << a;
  EXPECT_TRUE(has(pull["outcomes"], "free")) << b;
  EXPECT_FALSE(has(pull["outcomes"], "self")) << b;
  bool fewer = false;
  for (const auto& o : slide["outcomes"]) {
    if (!o.is_object()) continue;
    bool subset = o["contacts"].size() < goal_state["contacts"].size();
    for (const auto& k : o["contacts"])
      subset = subset && std::find(goal_state["contacts"].begin(), goal_state["contacts"].end(),
                                   k) != goal_state["contacts"].end();
    fewer = fewer || subset;
  }
  EXPECT_TRUE(fewer) << c;
  // A single query gives the batch's line.
  Outcome push = run_json("fineplan", "outcomes default 50 25 0 -1 -1 0");
  ASSERT_EQ(push.status, 0) << push.out;
  EXPECT_EQ(nlohmann::json::parse(push.out), j);
  // Bad input: a zero direction, a free configuration, a bad number.
  Outcome zero = run("fineplan", "outcomes default 50 25 0 0 0 0");
  EXPECT_EQ(zero.status, 2) << zero.out;
  EXPECT_NE(zero.out.find("zero"), std::string::npos) << zero.out;
  Outcome free = run("fineplan", "outcomes default 70 40 0 1 0 0");
  EXPECT_EQ(free.status, 2) << free.out;
  EXPECT_NE(free.out.find("not in contact"), std::string::npos) << free.out;
  Outcome bad = run("fineplan", "outcomes default 50 25 0 1 0 q");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("TQ"), std::string::npos) << bad.out;
  // The float build answers the same three, and says it is the float build.
  Outcome flt = run_json("fineplan-float", "outcomes default --batch " + (d / "q.txt").string());
  ASSERT_EQ(flt.status, 0) << flt.out;
  std::istringstream float_lines(flt.out);
  for (const nlohmann::json* exact : {&j, &pull, &slide}) {
    std::string line;
    std::getline(float_lines, line);
    nlohmann::json f = nlohmann::json::parse(line);
    EXPECT_EQ(f["arithmetic"], "float");
    f.erase("arithmetic");
    EXPECT_EQ(f, *exact);
  }
  fs::remove_all(d);
}

TEST(Cli, OperatorsPartitionsTheDirectionsOfTheGoalState) {
  fs::path d = temp_dir();
  const std::string json = (d / "ops.json").string(), svg = (d / "ops.svg").string();
  Outcome r =
      run("fineplan", "operators default 50 25 0 --depth 2 --json " + json + " --svg " + svg);
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["depth"], 2);
  std::size_t triangles = 0;
  double area = 0;
  bool self = false, free = false;
  for (const auto& region : j["regions"]) {
    triangles += region["triangles"].size();
    area += region["area_fraction"].get<double>();
    for (const auto& o : region["outcomes"]) {
      self = self || o == "self";
      free = free || o == "free";
    }
  }
  EXPECT_EQ(triangles, 128U);
  EXPECT_NEAR(area, 1.0, 1e-9);
  EXPECT_TRUE(self && free);
  EXPECT_GE(j["regions"].size(), 2U);
  std::ifstream pic(svg);
  std::string head;
  std::getline(pic, head);
  EXPECT_NE(head.find("<svg"), std::string::npos);
  // Bad input: a depth out of range, a free configuration; nothing written.
  fs::remove(json);
  Outcome deep = run("fineplan", "operators default 50 25 0 --depth 9 --json " + json);
  EXPECT_EQ(deep.status, 2) << deep.out;
  Outcome free_c = run("fineplan", "operators default 70 40 0 --json " + json);
  EXPECT_EQ(free_c.status, 2) << free_c.out;
  EXPECT_NE(free_c.out.find("not in contact"), std::string::npos) << free_c.out;
  EXPECT_FALSE(fs::exists(json));
  fs::remove_all(d);
}

TEST(Cli, PlanAndVerifyOnTheDefaultTask) {
  fs::path d = temp_dir();
  // A goal that leaves the configuration free is refused before any work,
  // and nothing is written.
  const fs::path flat = d / "flat.yaml";
  {
    std::string text = read_default_task();
    write(flat,
          text.substr(0, text.find("goal:")) + "goal: {contacts: [v0/corner.e2, v1/corner.e2]}\n");
  }
  const std::string json = (d / "plan.json").string(), dot = (d / "plan.dot").string();
  Outcome refused = run("fineplan", "plan " + flat.string() + " --json " + json);
  EXPECT_EQ(refused.status, 2) << refused.out;
  EXPECT_NE(refused.out.find("does not determine the configuration"), std::string::npos)
      << refused.out;
  EXPECT_FALSE(fs::exists(json));
#ifdef FINEPLAN_SANITIZED
  GTEST_SKIP() << "the plan of the default task takes minutes under the sanitizers "
                  "(tests/plan_test.cpp runs the planner there)";
#endif
  // No complete plan with the thesis's operator sets: exit 3, every node
  // listed with what blocks it, the plan file and its graph written.
  Outcome r = run("fineplan", "plan default --depth 1 --json " + json + " --dot " + dot);
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_NE(r.out.find("no complete plan"), std::string::npos) << r.out;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["format"], "fineplan-plan 1");
  EXPECT_FALSE(j["complete"].get<bool>());
  EXPECT_EQ(j["goal_nodes"], nlohmann::json::array({27}));
  EXPECT_FALSE(j["uncovered"].empty());
  EXPECT_FALSE(j["approach"]["first_states"].empty());
  EXPECT_EQ(j["dgnom"].size(), 64U);
  EXPECT_TRUE(fs::exists(dot));
  // The float build plans with labels decided in double, says so, and finds
  // the same approach; exact verify reads its file like any other.
  const std::string fjson = (d / "plan_float.json").string();
  Outcome fr = run("fineplan-float", "plan default --depth 1 --json " + fjson);
  EXPECT_EQ(fr.status, 3) << fr.out;
  EXPECT_NE(fr.out.find("float build"), std::string::npos) << fr.out;
  std::ifstream fin(fjson);
  const auto fj = nlohmann::json::parse(fin);
  EXPECT_EQ(fj["arithmetic"], "float");
  EXPECT_FALSE(j.contains("arithmetic"));
  EXPECT_EQ(fj["approach"], j["approach"]);
  EXPECT_EQ(fj["complete"], j["complete"]);
  Outcome fv = run("fineplan", "verify default " + fjson, "2>/dev/null");
  EXPECT_EQ(fv.status, 3) << fv.out;
  // verify: the incomplete plan is invalid (exit 3) with its first false
  // claim; a file that is not JSON is bad input (exit 2).
  Outcome v = run("fineplan", "verify default " + json, "2>/dev/null");
  EXPECT_EQ(v.status, 3) << v.out;
  const auto vj = nlohmann::json::parse(v.out);
  EXPECT_FALSE(vj["valid"].get<bool>());
  EXPECT_NE(vj["first_false_claim"].get<std::string>().find("lies in no node"), std::string::npos)
      << v.out;
  write(d / "junk.json", "{ not json");
  Outcome junk = run("fineplan", "verify default " + (d / "junk.json").string());
  EXPECT_EQ(junk.status, 2) << junk.out;
  EXPECT_NE(junk.out.find("not JSON"), std::string::npos) << junk.out;
  fs::remove_all(d);
}

TEST(Cli, LocateTheGoal) {
  Outcome r = run_json("fineplan", "locate default 50 25 0");
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["class"], "contact");
  EXPECT_EQ(j["state"]["dim"], 0);
  EXPECT_EQ(j["state"]["order"], 3);
  EXPECT_EQ(j["state"]["contacts"], j["contacts"]);
  Outcome free = run_json("fineplan", "locate default 150 150 0");
  ASSERT_EQ(free.status, 0) << free.out;
  EXPECT_TRUE(nlohmann::json::parse(free.out)["state"].is_null());
}

TEST(Cli, LocateOutsideTheWindowIsRefused) {
  Outcome r = run("fineplan", "locate default 50 25 70");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("outside the orientation window"), std::string::npos) << r.out;
}

TEST(Cli, RangeListsTheStatesMeetingIt) {
  Outcome r = run_json("fineplan", "range default -1 1");
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["states"].size(), 0u);
  Outcome wrong = run("fineplan", "range default 10 -10");
  EXPECT_EQ(wrong.status, 2) << wrong.out;
}

TEST(Cli, CurveOfTwoContacts) {
  Outcome r = run_json("fineplan", "curve default v0/corner.e2 e0/corner.v3");
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["x"]["den"], j["y"]["den"]);
  EXPECT_GT(j["x"]["num"].size(), 0u);
  Outcome parallel = run("fineplan", "curve default v0/corner.e2 v1/corner.e2");
  EXPECT_EQ(parallel.status, 2) << parallel.out;
  EXPECT_NE(parallel.out.find("parallel at every orientation"), std::string::npos);
  Outcome unknown = run("fineplan", "curve default v9/corner.e2 v1/corner.e2");
  EXPECT_EQ(unknown.status, 2) << unknown.out;
  EXPECT_NE(unknown.out.find("is not a basic contact"), std::string::npos);
}

TEST(Cli, FloatCspaceHasTheSameStatesOnTheDefaultTask) {
  Outcome exact = run_json("fineplan", "cspace default");
  Outcome flt = run_json("fineplan-float", "cspace default");
  ASSERT_EQ(exact.status, 0) << exact.out;
  ASSERT_EQ(flt.status, 0) << flt.out;
  auto e = nlohmann::json::parse(exact.out), f = nlohmann::json::parse(flt.out);
  EXPECT_EQ(e["states"].size(), f["states"].size());
  EXPECT_EQ(e["adjacency"].size(), f["adjacency"].size());
  EXPECT_EQ(e["critical_orientations"].size(), f["critical_orientations"].size());
}

TEST(Cli, UncertaintyWritesJsonAndPictures) {
  fs::path d = temp_dir();
  Outcome r = run("fineplan", "uncertainty default --json " + (d / "u.json").string() + " --svg " +
                                  (d / "svg").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("eps_prpgv (3.41) 0.4"), std::string::npos) << r.out;
  std::ifstream f(d / "u.json");
  auto j = nlohmann::json::parse(f);
  ASSERT_TRUE(j.contains("CU") && j.contains("CUr"));
  EXPECT_EQ(j["CU"]["contacts"].size(), 48u);
  EXPECT_EQ(j["CU"]["sources"]["moving"]["eps_prpgv"], "2/5");
  std::size_t regions = 0;
  for (const auto& c : j["CU"]["contacts"]) {
    EXPECT_EQ(c["r"], "11/20") << c["name"];  // eps_prpgv 0.4 + eps_a 0.15
    EXPECT_TRUE(c.contains("cells") && c.contains("spans") && c.contains("slack"));
    for (const auto& cell : c["cells"]) {
      ASSERT_TRUE(cell.contains("region")) << c["name"];
      EXPECT_GE(cell["region"]["polygons"].get<int>(), 1) << c["name"];
      EXPECT_GT(cell["region"]["arcs"].get<int>(), 0) << c["name"];
      // Within the requested slack (0.0005 mm), on top of tau's rounding.
      EXPECT_LE(std::stod(cell["region"]["slack_mm"].get<std::string>()), 0.0005) << c["name"];
      ++regions;
    }
  }
  EXPECT_GT(regions, 100u);
  for (const char* name :
       {"partition.svg", "partition_zoom.svg", "cut_v0_corner.e2.svg", "section_v0_corner.e2.svg",
        "uv_b0.svg", "ul_e0.svg", "region_v0_corner.e2.svg", "region_e0_corner.v1.svg"}) {
    std::ifstream svg(d / "svg" / name);
    std::string head(4, ' ');
    svg.read(head.data(), 4);
    EXPECT_EQ(head, "<svg") << name;
  }
  // Without the regions: no "region" in the JSON.
  Outcome quick =
      run("fineplan", "uncertainty default --no-regions --json " + (d / "q.json").string());
  ASSERT_EQ(quick.status, 0) << quick.out;
  std::ifstream qf(d / "q.json");
  auto q = nlohmann::json::parse(qf);
  EXPECT_FALSE(q["CU"]["contacts"][0]["cells"][0].contains("region"));
  fs::remove_all(d);
}

TEST(Cli, MemberSeparatesCuFromCur) {
  // Above the floor at the goal: CU reaches 0.55 + 50 sin(0.2 deg) ~ 0.7245 mm,
  // CUr 0.5 + 50 sin(0.15 deg) ~ 0.6309 mm.
  auto member = [](const std::string& y) {
    Outcome r = run("fineplan", "member default v0/corner.e2 50 " + y + " 0");
    EXPECT_EQ(r.status, 0) << r.out;
    return nlohmann::json::parse(r.out.substr(r.out.find('{')));
  };
  auto in = member("25");
  EXPECT_TRUE(in["CU"]);
  EXPECT_TRUE(in["CUr"]);
  auto mid = member("25.7");
  EXPECT_TRUE(mid["CU"]);
  EXPECT_FALSE(mid["CUr"]);
  auto out = member("25.8");
  EXPECT_FALSE(out["CU"]);
  EXPECT_FALSE(out["CUr"]);
  Outcome bad = run("fineplan", "member default v9/corner.e2 50 25 0");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("is not a basic contact"), std::string::npos) << bad.out;
  Outcome flt = run("fineplan-float", "member default v0/corner.e2 50 25 0");
  EXPECT_EQ(flt.status, 2) << flt.out;
}

TEST(Cli, PartitionOfThreeConfigurations) {
  auto part = [](const std::string& args) {
    Outcome r = run("fineplan", "partition default " + args);
    EXPECT_EQ(r.status, 0) << r.out;
    return nlohmann::json::parse(r.out.substr(r.out.find('{')));
  };
  auto goal = part("50 25 0");
  EXPECT_EQ(goal["part"], "CcI");
  for (const char* c : {"e0/corner.v3", "e3/corner.v3", "v0/corner.e2", "v0/corner.e3",
                        "v1/corner.e2", "v3/corner.e3"}) {
    EXPECT_NE(std::find(goal["contacts"].begin(), goal["contacts"].end(), c),
              goal["contacts"].end())
        << c;
  }
  auto free = part("150 150 0");
  EXPECT_EQ(free["part"], "ClI");
  EXPECT_TRUE(free["contacts"].empty());
  auto inside = part("10 10 0");
  EXPECT_EQ(inside["part"], "CiI");
  Outcome outside = run("fineplan", "partition default 50 25 70");
  EXPECT_EQ(outside.status, 2) << outside.out;
}

TEST(Cli, MotionFineAndGross) {
  auto kind = [](const std::string& args) {
    Outcome r = run("fineplan", "motion default " + args);
    EXPECT_EQ(r.status, 0) << r.out;
    return nlohmann::json::parse(r.out.substr(r.out.find('{')))["kind"];
  };
  EXPECT_EQ(kind("50 40 0 50 25 0"), "fine");
  EXPECT_EQ(kind("120 100 0 130 90 0"), "gross");
  EXPECT_EQ(kind("120 100 -10 130 90 10"), "gross");
  EXPECT_EQ(kind("52 27 -5 50 25 0"), "fine");
  Outcome deep = run("fineplan", "motion default -20 -20 0 -21 -20 0");
  EXPECT_EQ(deep.status, 2) << deep.out;
  EXPECT_NE(deep.out.find("CiI"), std::string::npos) << deep.out;
}

// ---- Outputs written whole or not at all (reliability, item 3) ----

// The names in `dir` that are fineplan's temporaries.
std::vector<std::string> temporaries_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp-fineplan") != std::string::npos) out.push_back(name);
  }
  return out;
}

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

const std::string kBin = std::string(FINEPLAN_BINARY_DIR) + "/apps/fineplan";

TEST(Cli, JsonNamingADirectoryIsRefusedAndLeavesNoTemporary) {
  fs::path d = temp_dir();
  fs::create_directories(d / "adir");
  write(d / "adir" / "keep.txt", "keep");
  Outcome r = run("fineplan", "slice default 0 --json " + (d / "adir").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("is a directory"), std::string::npos) << r.out;
  EXPECT_TRUE(temporaries_in(d).empty());
  EXPECT_EQ(read_text(d / "adir" / "keep.txt"), "keep");
  fs::remove_all(d);
}

TEST(Cli, StatesDrawsDrDcDgrAndDg) {
  fs::path d = temp_dir();
  // A --svg path in a missing folder: exit 2 and nothing written.
  Outcome bad = run("fineplan", "states default --json " + (d / "t.json").string() + " --svg " +
                                    (d / "missing" / "svg").string());
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_FALSE(fs::exists(d / "t.json"));
  EXPECT_FALSE(fs::exists(d / "missing"));
  // --svg naming a file: refused too.
  write(d / "afile", "keep");
  Outcome file = run("fineplan", "states default --svg " + (d / "afile").string());
  EXPECT_EQ(file.status, 2) << file.out;
  EXPECT_EQ(read_text(d / "afile"), "keep");
  EXPECT_TRUE(temporaries_in(d).empty());
#ifdef FINEPLAN_SANITIZED
  // The whole run takes minutes under the sanitizers, and Cli.States runs the
  // same command there; the refusals above are the part kept.
  fs::remove_all(d);
  GTEST_SKIP() << "the pictures of the default task's states are drawn in the release tests";
#endif
  Outcome r = run("fineplan", "states default --json " + (d / "s.json").string() + " --svg " +
                                  (d / "svg").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("pictures in"), std::string::npos) << r.out;
  std::ifstream f(d / "s.json");
  auto j = nlohmann::json::parse(f);
  const std::set<std::string> names = names_in(d / "svg");
  // One DR/DC picture per dimension of the states drawn, DGr and DG of every
  // state with a realization piece that is a cell.
  std::set<int> dims;
  std::size_t drawn = 0;
  for (const auto& s : j["states"]) {
    bool cell = false;
    for (const auto& p : s["realization_pieces"]) cell = cell || p.contains("cell");
    if (!cell) continue;
    ++drawn;
    dims.insert(s["dim"].get<int>());
    char dgr[32], dg[32];
    std::snprintf(dgr, sizeof dgr, "dgr_s%03d.svg", s["id"].get<int>());
    std::snprintf(dg, sizeof dg, "dg_s%03d.svg", s["id"].get<int>());
    EXPECT_TRUE(names.count(dgr)) << dgr;
    EXPECT_TRUE(names.count(dg)) << dg;
  }
  EXPECT_EQ(dims, (std::set<int>{0, 1, 2}));
  std::size_t dr_dc = 0;
  for (const std::string& name : names) dr_dc += name.rfind("dr_dc_s", 0) == 0;
  EXPECT_EQ(dr_dc, dims.size());
  EXPECT_EQ(names.size(), dr_dc + 2 * drawn);
  for (const std::string& name : names) {
    const std::string text = read_text(d / "svg" / name);
    EXPECT_EQ(text.rfind("<svg xmlns=", 0), 0u) << name;
    EXPECT_NE(text.find("</svg>"), std::string::npos) << name;
    EXPECT_GT(text.size(), 1000u) << name;
  }
  fs::remove_all(d);
}

TEST(Cli, AnOutputInAMissingFolderIsRefusedBeforeAnyIsWritten) {
  fs::path d = temp_dir();
  Outcome r = run("fineplan", "slice default 0 --svg " + (d / "ok.svg").string() + " --json " +
                                  (d / "missing" / "x.json").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("does not exist"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "ok.svg"));
  Outcome c = run("fineplan", "cspace default --svg " + (d / "svg").string() + " --json " +
                                  (d / "missing" / "x.json").string());
  EXPECT_EQ(c.status, 2) << c.out;
  EXPECT_FALSE(fs::exists(d / "svg"));
  EXPECT_TRUE(temporaries_in(d).empty());
  fs::remove_all(d);
}

TEST(Cli, JsonIsWrittenThroughASymbolicLink) {
  fs::path d = temp_dir();
  fs::create_directories(d / "real");
  write(d / "real" / "target.json", "old");
  fs::create_symlink("real/target.json", d / "link.json");
  Outcome r = run("fineplan", "slice default 0 --json " + (d / "link.json").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::is_symlink(d / "link.json"));
  auto j = nlohmann::json::parse(read_text(d / "real" / "target.json"));
  EXPECT_EQ(j["orientation"]["t"], "0");
  EXPECT_TRUE(temporaries_in(d).empty());
  EXPECT_TRUE(temporaries_in(d / "real").empty());
  fs::remove_all(d);
}

TEST(Cli, AnExistingSvgDirectoryIsReplacedWhole) {
  fs::path d = temp_dir();
  fs::create_directories(d / "svg");
  write(d / "svg" / "stale.svg", "old");
  Outcome r = run("fineplan", "cspace default --json " + (d / "c.json").string() + " --svg " +
                                  (d / "svg").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(fs::exists(d / "svg" / "stale.svg"));
  EXPECT_TRUE(fs::exists(d / "svg" / "cell_000.svg"));
  EXPECT_TRUE(temporaries_in(d).empty());
  fs::remove_all(d);
}

TEST(Cli, TimeoutStopsCspaceWithStatus4AndWritesNothing) {
  fs::path d = temp_dir();
  const auto t0 = std::chrono::steady_clock::now();
  Outcome r = run("fineplan", "cspace " + std::string(FINEPLAN_TEST_DATA) +
                                  "/corpus/nonconvex_pair.yaml --timeout 0.5 --json " +
                                  (d / "c.json").string() + " --svg " + (d / "svg").string());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.status, 4) << r.out;
  EXPECT_LT(s, 5.0);
  EXPECT_NE(r.out.find("--timeout 0.5 s passed while computing"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "c.json"));
  EXPECT_FALSE(fs::exists(d / "svg"));
  EXPECT_TRUE(temporaries_in(d).empty());
  EXPECT_EQ(run("fineplan", "cspace default --timeout soon").status, 2);
  fs::remove_all(d);
}

// Starts fineplan with arguments, its output to /dev/null.
pid_t spawn(const std::vector<std::string>& args) {
  std::vector<std::string> all{kBin};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, kBin.c_str(), &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

// SIGINT or SIGTERM at random moments of a run of several seconds: the JSON
// and the SVG directory are each the old ones or the complete new ones.
TEST(Cli, KilledAtRandomMomentsLeavesOldOrCompleteOutputs) {
  fs::path d = temp_dir();
#ifdef __SANITIZE_ADDRESS__
  // pocket takes minutes under the sanitizers; this one seconds.
  const std::string task = std::string(FINEPLAN_TEST_DATA) + "/corpus/vertex_on_vertex.yaml";
#else
  const std::string task = std::string(FINEPLAN_TEST_DATA) + "/corpus/pocket.yaml";
#endif
  const fs::path ref_json = d / "ref.json", ref_svg = d / "ref_svg";
  const auto t0 = std::chrono::steady_clock::now();
  pid_t ref = spawn({"cspace", task, "--json", ref_json.string(), "--svg", ref_svg.string()});
  int status = 0;
  ASSERT_EQ(waitpid(ref, &status, 0), ref);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const double full = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string new_json = read_text(ref_json);
  const std::set<std::string> new_names = names_in(ref_svg);
  const fs::path out = d / "out.json", dir = d / "svg";
  std::mt19937 rng(20261218);
  std::uniform_real_distribution<double> when(0.0, full * 1.1);
  for (int k = 0; k < 4; ++k) {
    write(out, "old json");
    fs::remove_all(dir);
    fs::create_directories(dir);
    write(dir / "old.svg", "old");
    const double at = when(rng);
    pid_t pid = spawn({"cspace", task, "--json", out.string(), "--svg", dir.string()});
    std::this_thread::sleep_for(std::chrono::duration<double>(at));
    kill(pid, k % 2 ? SIGTERM : SIGINT);
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    SCOPED_TRACE("killed after " + std::to_string(at) + " s of " + std::to_string(full));
    const std::string got = read_text(out);
    EXPECT_TRUE(got == "old json" || got == new_json);
    if (got != "old json") {
      EXPECT_EQ(nlohmann::json::parse(got), nlohmann::json::parse(new_json));
    }
    const std::set<std::string> names = names_in(dir);
    EXPECT_TRUE(names == std::set<std::string>{"old.svg"} || names == new_names);
    EXPECT_EQ(got == new_json, names == new_names) << "the outputs are committed together";
    EXPECT_TRUE(temporaries_in(d).empty());
  }
  fs::remove_all(d);
}

TEST(Cli, AFailedWriteLeavesTheOldFile) {
  fs::path d = temp_dir();
  write(d / "c.json", "old json");
  // 8 blocks of 1 KiB: the JSON of the default task (about 120 KiB) does not fit.
  Outcome r = shell("ulimit -f 8; exec " + kBin + " cspace default --json " +
                    (d / "c.json").string() + " 2>&1");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("cannot write '" + (d / "c.json").string() + "'"), std::string::npos)
      << r.out;
  EXPECT_EQ(read_text(d / "c.json"), "old json");
  EXPECT_TRUE(temporaries_in(d).empty());
  fs::remove_all(d);
}

// ---- --batch ----

TEST(Cli, BatchOfMemberQueriesGivesTheLinesOfSeparateRuns) {
  fs::path d = temp_dir();
  const std::vector<std::string> queries{"v0/corner.e2 50 25 0", "v0/corner.e2 50 25.7 0",
                                         "v0/corner.e2 50 25.8 0", "e0/corner.v3 50 25 -1",
                                         "v1/corner.e2 -7/3 12.5 t=1/7"};
  std::string batch = "# member queries\n\n";
  std::string expect;
  for (const std::string& q : queries) {
    batch += q + "\n";
    Outcome one = run_json("fineplan", "member default " + q);
    ASSERT_EQ(one.status, 0) << one.out;
    expect += one.out;
  }
  write(d / "q.txt", batch);
  Outcome all = run_json("fineplan", "member default --batch " + (d / "q.txt").string());
  EXPECT_EQ(all.status, 0) << all.out;
  EXPECT_EQ(all.out, expect);
  // A malformed line answers with its number and the run goes on; status 2.
  write(d / "bad.txt",
        "v0/corner.e2 50 25 0\nv9/corner.e2 1 2 3\nv0/corner.e2 50 25\n" + queries[1] + "\n");
  Outcome bad = run_json("fineplan", "member default --batch " + (d / "bad.txt").string());
  EXPECT_EQ(bad.status, 2) << bad.out;
  std::istringstream lines(bad.out);
  std::vector<nlohmann::json> got;
  for (std::string l; std::getline(lines, l);) got.push_back(nlohmann::json::parse(l));
  ASSERT_EQ(got.size(), 4u) << bad.out;
  EXPECT_EQ(got[1]["line"], 2);
  EXPECT_NE(got[1]["error"].get<std::string>().find("is not a basic contact"), std::string::npos);
  EXPECT_EQ(got[2]["line"], 3);
  EXPECT_EQ(got[3]["CUr"], false);
  fs::remove_all(d);
}

TEST(Cli, BatchOnEveryQueryCommand) {
  fs::path d = temp_dir();
  write(d / "c.txt", "50 25 0\n150 150 0\n");
  write(d / "m.txt", "50 40 0 50 25 0\n");
  for (const char* cmd : {"classify", "locate", "partition"}) {
    Outcome r =
        run_json("fineplan", std::string(cmd) + " default --batch " + (d / "c.txt").string());
    EXPECT_EQ(r.status, 0) << cmd << r.out;
    Outcome one = run_json("fineplan", std::string(cmd) + " default 150 150 0");
    EXPECT_EQ(r.out.substr(r.out.find('\n') + 1), one.out) << cmd;
  }
  Outcome m = run_json("fineplan", "motion default --batch " + (d / "m.txt").string());
  EXPECT_EQ(m.status, 0) << m.out;
  EXPECT_EQ(m.out, run_json("fineplan", "motion default 50 40 0 50 25 0").out);
  EXPECT_EQ(run("fineplan", "member default v0/corner.e2 --batch " + (d / "c.txt").string()).status,
            2);
  fs::remove_all(d);
}

// ---- messages ----

TEST(Cli, MinusInfIsANumberThatIsRefused) {
  Outcome r = run("fineplan", "classify default -inf 25 0");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("X '-inf' is not a number"), std::string::npos) << r.out;
  Outcome phi = run("fineplan", "classify default 50 25 -inf");
  EXPECT_EQ(phi.status, 2) << phi.out;
  EXPECT_NE(phi.out.find("PHI '-inf' is not an orientation"), std::string::npos) << phi.out;
}

}  // namespace
