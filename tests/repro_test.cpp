// The reproductions of ../shared/repro/ (inputs on which fineplan answered
// wrongly or badly when tried as a new user would), each a named test with
// its right answer, run through the command line as the user ran them
// (tests/data/repro/ holds the task files). Where an answer is exact, a
// second, independent check confirms it: the plane-geometry contact oracle
// of tests/support/contact_oracle.h, or the same task at another scale or
// place.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>

#include "io/task_yaml.h"
#include "kernel/task.h"
#include "tests/support/contact_oracle.h"
#include "tests/support/files.h"
#include "tests/support/shell.h"

namespace {

namespace fs = std::filesystem;
using fineplan::testing_support::describe_contacts;

const fs::path kRepro = fs::path(FINEPLAN_TEST_DATA) / "repro";

struct Outcome {
  int status;
  std::string out, err;
};

Outcome run(const std::string& args) {
  const fs::path err = fs::temp_directory_path() / ("fineplan_repro_" + std::to_string(::getpid()));
  const std::string cmd =
      std::string(FINEPLAN_BINARY_DIR) + "/apps/fineplan " + args + " 2>" + err.string();
  const fineplan::testing_support::ShellOutcome r = fineplan::testing_support::shell(cmd);
  std::string text;
  std::array<char, 4096> buf{};
  if (FILE* f = std::fopen(err.c_str(), "r")) {
    while (std::size_t n = std::fread(buf.data(), 1, buf.size(), f)) text.append(buf.data(), n);
    std::fclose(f);
  }
  fs::remove(err);
  return {r.status, r.out, text};
}

std::string task(const std::string& name) {
  return (kRepro / (name + ".yaml")).string();
}

// classify's answer and the oracle's at the same configuration.
void expect_classify(const std::string& name, const std::string& x, const std::string& y,
                     const std::string& want) {
  const Outcome r = run("classify " + task(name) + " " + x + " " + y + " 0");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  fineplan::testing_support::Answer got;
  got.kind = j.at("class") == "free"      ? fineplan::ConfigClass::Free
             : j.at("class") == "contact" ? fineplan::ConfigClass::Contact
                                          : fineplan::ConfigClass::Obstacle;
  for (const auto& c : j.at("contacts")) got.contacts.push_back(c.get<std::string>());
  EXPECT_EQ(describe_contacts(got), want);
  const fineplan::Task t = fineplan::load_task(task(name));
  const auto oracle = fineplan::testing_support::oracle(
      t, {*fineplan::parse_rational(x), *fineplan::parse_rational(y)},
      *fineplan::parse_orientation("0"));
  EXPECT_EQ(describe_contacts(oracle), want) << "the oracle disagrees";
}

// A coefficient of 1e-315 (subnormal as a double) times x = 5e119: the
// classify filter's relative error bound does not hold for subnormal inputs.
TEST(Repro, S1SubnormalCoefficientIsDecidedExactly) {
  expect_classify("s1_subnormal", "5e119", "5e-316", "contact [v0/wedge.e0]");
  expect_classify("s1_subnormal", "5e119", "5.00000000000001e-316", "obstacle []");
}

size_t edges_of_slice(const std::string& name) {
  const Outcome r = run("slice " + task(name) + " t=0");
  EXPECT_EQ(r.status, 0) << r.err;
  return r.status == 0 ? nlohmann::json::parse(r.out).at("edges").size() : 0;
}

// An edge component of 2e308 > DBL_MAX: to_interval must enclose it as
// [DBL_MAX, inf], not give the point [inf, inf].
TEST(Repro, S2OverflowingIntervalKeepsEveryEdge) {
  EXPECT_EQ(edges_of_slice("s2_overflow_interval"), 6u);
}

// The default task scaled by 8e305 has the default task's slice (15 edges at
// t = 0), and scaled by 1e310 (beyond double's range) its whole topology.
TEST(Repro, ScaledDefaultTaskHasTheDefaultSliceAndTopology) {
  EXPECT_EQ(edges_of_slice("scale_8e305"), 15u);
  const Outcome def = run("slice default t=0");
  ASSERT_EQ(def.status, 0);
  EXPECT_EQ(nlohmann::json::parse(def.out).at("edges").size(), 15u);

  auto states = [](const std::string& path) {
    const Outcome r = run("cspace " + path);
    EXPECT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    std::multiset<std::string> sets;
    for (const auto& s : j.at("states")) sets.insert(s.at("contacts").dump());
    return std::pair{sets, j.at("adjacency").size()};
  };
  const auto [scaled, scaled_adjacency] = states(task("scale_1e310"));
  const auto [nominal, nominal_adjacency] = states("default");
  EXPECT_EQ(scaled.size(), 64u);
  EXPECT_EQ(scaled_adjacency, 148u);
  EXPECT_EQ(scaled, nominal);
  EXPECT_EQ(scaled_adjacency, nominal_adjacency);
}

// A slot of zero clearance at the origin and translated by (1e12, 1e12): the
// envelopes must not depend on where the scene is (jammed_at decided with
// double tolerances before).
TEST(Repro, U1EnvelopesDoNotDependOnWhereTheSceneIs) {
  const std::string d = "1759320880178932919939964114341";
  const Outcome origin = run("member " + task("u1_slot_origin") + " v0/floor.e2 " +
                             "83797933702731339154011127494050/" + d + " " +
                             "51482399229081833788426888248275/" + d + " 5");
  const Outcome moved = run("member " + task("u1_slot_1e12") + " v0/floor.e2 " +
                            "1759320880262730853642695453495011127494050/" + d + " " +
                            "1759320880230415319169045948129426888248275/" + d + " 5");
  ASSERT_EQ(origin.status, 0) << origin.err;
  ASSERT_EQ(moved.status, 0) << moved.err;
  const auto a = nlohmann::json::parse(origin.out), b = nlohmann::json::parse(moved.out);
  EXPECT_EQ(a.at("CU"), true);
  EXPECT_EQ(a.at("CU"), b.at("CU"));
  EXPECT_EQ(a.at("CUr"), b.at("CUr"));
}

// A moving part of size 1e19: the envelope's reach was cast to long.
TEST(Repro, U2HugePartGetsAnAnswer) {
  const Outcome r = run("member " + task("u2_moving_1e19") + " v0/floor.e0 0 0 0");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.at("CU").is_boolean());
  EXPECT_TRUE(j.at("CUr").is_boolean());
}

// orientation_window: [-180, 180] is the whole circle: the same topology as
// the task without a window.
TEST(Repro, WindowOfMinus180To180IsTheWholeCircle) {
  const Outcome r = run("cspace " + task("window_full"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j.at("states").size(), 64u);
  const std::string text = fineplan::testing_support::read_text(task("window_full"));
  const fs::path no_window = fs::temp_directory_path() / "fineplan_repro_nowindow.yaml";
  {
    std::string without;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
      if (line.rfind("orientation_window", 0) != 0) without += line + "\n";
    std::ofstream(no_window) << without;
  }
  const Outcome w = run("cspace " + no_window.string());
  fs::remove(no_window);
  ASSERT_EQ(w.status, 0) << w.err;
  const auto k = nlohmann::json::parse(w.out);
  EXPECT_EQ(j.at("states"), k.at("states"));
  EXPECT_EQ(j.at("adjacency"), k.at("adjacency"));
}

// A window starting at -180 (= 180 modulo 360) is refused with the fix.
TEST(Repro, WindowStartingAtMinus180IsRefused) {
  const fs::path p = fs::temp_directory_path() / "fineplan_repro_w180.yaml";
  std::ofstream(p)
      << "format: 1\nstatic:\n  - name: a\n    vertices: [[0,0],[10,0],[10,10],[0,10]]\n"
         "moving:\n  name: b\n  vertices: [[0,0],[1,0],[0,1]]\n"
         "orientation_window: [-180, 0]\n";
  const Outcome r = run("classify " + p.string() + " 20 20 0");
  fs::remove(p);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(":8:22: orientation_window[0]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[-180, 180] for the whole circle"), std::string::npos) << r.err;
}

}  // namespace
