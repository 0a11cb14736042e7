// The float build of the contact-space topology (cspace/topology_diff.h)
// against the exact one, on every fixture of tests/support/fixtures.h. The
// disagreements are counted and printed as a table (and recorded as test
// properties), not hidden; what must hold:
//   - compare_topologies of the exact topology against its own float form
//     (float_topology_from_exact) finds no disagreement (the comparison is
//     sound);
//   - on block_corner (generic geometry) the float build agrees exactly;
//   - float_topology never throws on the corpus, and its JSON has the
//     INTERFACE §4 shape.
#include "cspace/topology_diff.h"
#include "io/float_json.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "cspace/primary_states.h"
#include "cspace/sweep.h"
#include "io/task_yaml.h"
#include "kernel/task.h"
#include "tests/support/fixtures.h"

namespace fineplan {
namespace {

using testing_support::Fixture;

std::vector<Fixture> test_fixtures() {
  std::vector<Fixture> all = testing_support::fixtures();
#ifdef __SANITIZE_ADDRESS__
  // The sanitizer build runs ten to thirty times slower: the three smallest
  // fixtures only.
  std::erase_if(all, [](const Fixture& f) {
    return f.name != "flush_rational" && f.name != "vertex_on_vertex" && f.name != "phi_180";
  });
#endif
  return all;
}

struct Row {
  TopologyDiff diff;
  double exact_ms = 0, float_ms = 0;
};
std::map<std::string, Row>& rows() {
  static std::map<std::string, Row> r;
  return r;
}

std::string row_text(const std::string& name, const Row& r) {
  const TopologyDiff& d = r.diff;
  char line[400];
  std::snprintf(line, sizeof line,
                "| %-18s | %5zu | %5zu | %3zu | %3zu | %5zu | %5zu | %3zu | %3zu | %zu/%zu/%zu | "
                "%zu/%zu/%zu | %3zu | %3zu | %3zu | %8.1f | %7.1f |",
                name.c_str(), d.exact_events, d.float_events, d.events_missing, d.events_extra,
                d.exact_states, d.float_states, d.states_missing, d.states_extra,
                d.missing_by_dim[0], d.missing_by_dim[1], d.missing_by_dim[2], d.extra_by_dim[0],
                d.extra_by_dim[1], d.extra_by_dim[2], d.c_vertices_missing, d.c_vertices_extra,
                d.c_vertices_moved, r.exact_ms, r.float_ms);
  return line;
}
const char* kHeader =
    "| fixture            | ex.ev | fl.ev | mis | ext | ex.st | fl.st | mis | ext | mis by dim "
    "0/1/2 | ext by dim 0/1/2 | CV mis | CV ext | CV moved | exact ms | float ms |";

// Prints the whole table once every fixture has run.
class TableEnvironment : public ::testing::Environment {
 public:
  void TearDown() override {
    if (rows().empty()) return;
    std::cout << "\nfloat vs exact topology (compare_topologies):\n" << kHeader << "\n";
    for (const auto& [name, r] : rows()) std::cout << row_text(name, r) << "\n";
    std::cout << std::flush;
  }
};
const auto* const kEnv = ::testing::AddGlobalTestEnvironment(new TableEnvironment);

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The exact topology of these takes 37 s (pocket) and 52 s (nonconvex_pair)
// in the release build (2-core machine, 2026-12-14): by default only the
// float build runs on them (it must not throw); FINEPLAN_FLOAT_TOPOLOGY_ALL=1
// compares them too (bench/RESULTS.md has their counts).
bool exact_too_slow(const std::string& name) {
  if (const char* all = std::getenv("FINEPLAN_FLOAT_TOPOLOGY_ALL"); all && std::string(all) == "1")
    return false;
  return name == "pocket" || name == "nonconvex_pair";
}

class FloatTopologyTest : public ::testing::TestWithParam<Fixture> {};

TEST_P(FloatTopologyTest, NeverThrowsAndWritesTheInterfaceShape) {
  const Fixture& fx = GetParam();
  const ContactModel model(load_task(fx.task.string()));
  FloatTopology topo;
  ASSERT_NO_THROW(topo = float_topology(model)) << fx.name;
  EXPECT_FALSE(topo.events.empty());
  EXPECT_FALSE(topo.states.empty());
  // The JSON shape (INTERFACE §4 with doubles).
  const nlohmann::json j = float_topology_json(model, topo);
  ASSERT_TRUE(j.contains("critical_orientations"));
  ASSERT_TRUE(j.contains("cells"));
  ASSERT_TRUE(j.contains("states"));
  ASSERT_TRUE(j.contains("adjacency"));
  EXPECT_EQ(j["critical_orientations"].size(), topo.events.size());
  EXPECT_EQ(j["cells"].size(), topo.cells.size());
  EXPECT_EQ(j["states"].size(), topo.states.size());
  EXPECT_EQ(j["adjacency"].size(), topo.adjacency.size());
  for (const auto& e : j["critical_orientations"]) {
    ASSERT_TRUE(e.contains("t") && e.contains("deg") && e.contains("kinds"));
    EXPECT_TRUE(e["t"].is_number() || e["t"] == "inf");
  }
  for (const auto& c : j["cells"]) {
    ASSERT_EQ(c["interval"].size(), 2u);
    EXPECT_TRUE(c["sample"]["t"].is_number());
    EXPECT_EQ(c["slice"]["arithmetic"], "float");
  }
  for (const auto& s : j["states"]) {
    ASSERT_TRUE(s.contains("id") && s.contains("contacts") && s.contains("order") &&
                s.contains("dim") && s.contains("orientations") && s.contains("sample"));
    EXPECT_TRUE(s["sample"].contains("x") && s["sample"].contains("y") &&
                s["sample"].contains("orientation"));
  }
  EXPECT_NO_THROW((void)j.dump());
}

TEST_P(FloatTopologyTest, CountsDisagreementsWithTheExactTopology) {
  const Fixture& fx = GetParam();
  if (exact_too_slow(fx.name)) GTEST_SKIP() << "exact topology too slow for the default run";
  const ContactModel model(load_task(fx.task.string()));
  auto t0 = std::chrono::steady_clock::now();
  const Sweep exact = sweep(model);
  const PrimaryStates states = primary_states(model, exact);
  Row row;
  row.exact_ms = ms_since(t0);

  // The comparison is sound: the exact topology in float form agrees with
  // itself.
  const FloatTopology reference = float_topology_from_exact(model, exact, states);
  const TopologyDiff self = compare_topologies(model, exact, states, reference);
  EXPECT_EQ(self.disagreements(), 0u) << "compare_topologies(exact, float form of exact)";
  EXPECT_EQ(self.exact_events, self.float_events);
  EXPECT_EQ(self.exact_states, self.float_states);
  EXPECT_EQ(self.exact_adjacency, self.float_adjacency);

  FloatTopology topo;
  t0 = std::chrono::steady_clock::now();
  ASSERT_NO_THROW(topo = float_topology(model)) << fx.name;
  row.float_ms = ms_since(t0);
  row.diff = compare_topologies(model, exact, states, topo);
  rows()[fx.name] = row;

  const TopologyDiff& d = row.diff;
  std::cout << kHeader << "\n" << row_text(fx.name, row) << "\n";
  for (const std::string& line : d.details) std::cout << "  " << line << "\n";
  RecordProperty("exact_events", static_cast<int>(d.exact_events));
  RecordProperty("float_events", static_cast<int>(d.float_events));
  RecordProperty("events_missing", static_cast<int>(d.events_missing));
  RecordProperty("events_extra", static_cast<int>(d.events_extra));
  RecordProperty("exact_states", static_cast<int>(d.exact_states));
  RecordProperty("float_states", static_cast<int>(d.float_states));
  RecordProperty("states_missing", static_cast<int>(d.states_missing));
  RecordProperty("states_extra", static_cast<int>(d.states_extra));
  RecordProperty("c_vertices_missing", static_cast<int>(d.c_vertices_missing));
  RecordProperty("c_vertices_extra", static_cast<int>(d.c_vertices_extra));
  RecordProperty("c_vertices_moved", static_cast<int>(d.c_vertices_moved));

  // Generic geometry: the float build must agree.
  if (fx.name == "block_corner") {
    EXPECT_EQ(d.disagreements(), 0u) << row_text(fx.name, row);
    EXPECT_EQ(d.exact_adjacency, d.float_adjacency);
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, FloatTopologyTest, ::testing::ValuesIn(test_fixtures()),
                         testing_support::ParamName());

}  // namespace
}  // namespace fineplan
