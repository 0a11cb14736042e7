// The certified sweep: cells and event slices alternate and cover the
// window, every sample lies strictly inside its cell, a cell's slice is the
// one `fineplan slice` prints at its sample, and the event slices hold the
// flush contacts exactly at their (rational or irrational) orientations.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>

#include "cspace/sweep.h"
#include "io/json_output.h"
#include "io/task_yaml.h"
#include "support/fixtures.h"
#include "support/names.h"
#include "support/shell.h"

namespace fineplan {
namespace {

ContactModel load(const std::string& name) {
  return ContactModel(load_task(testing_support::fixture_path(name).string()));
}

int compare_sample(const Orientation& s, const OrientationValue& v) {
  return compare(OrientationValue::of(s), v);
}

class SweepFixture : public ::testing::TestWithParam<std::string> {};

TEST_P(SweepFixture, CellsAndEventsCoverTheWindow) {
  ContactModel model = load(GetParam());
  std::size_t calls = 0;
  Sweep s = sweep(model, [&](std::size_t done, std::size_t total) {
    ++calls;
    EXPECT_LE(done, total);
  });
  ASSERT_FALSE(s.events.empty());
  EXPECT_EQ(calls, s.cells.size() + s.events.size());
  const bool whole = !model.task().orientation_window;
  // Whole circle: one more cell than finite events (the wrap through -inf);
  // a window: one fewer cell than events (both ends are events).
  EXPECT_EQ(s.cells.size(), whole ? s.events.size() : s.events.size() - 1);
  for (std::size_t i = 0; i < s.cells.size(); ++i) {
    const Cell& c = s.cells[i];
    if (!c.from_minus_infinity) {
      EXPECT_GT(compare_sample(c.sample, c.lo), 0);
    }
    EXPECT_LT(compare_sample(c.sample, c.hi), 0);
    EXPECT_FALSE(c.sample.is_infinite());
    // Consecutive: each cell ends where the next event is.
    const std::size_t next_event = whole ? i : i + 1;
    ASSERT_LT(next_event, s.events.size());
    EXPECT_EQ(compare(c.hi, s.events[next_event].event.at), 0);
  }
  for (const EventSlice& e : s.events) EXPECT_NE(e.rational.has_value(), e.algebraic.has_value());
}

// The check, end to end: `fineplan slice TASK t=SAMPLE` prints the
// cell's slice.
TEST_P(SweepFixture, CellSliceEqualsTheCommandLineSlice) {
  ContactModel model = load(GetParam());
  Sweep s = sweep(model);
  const std::filesystem::path task = testing_support::fixture_path(GetParam());
  for (std::size_t i = 0; i < s.cells.size(); i += std::max<std::size_t>(1, s.cells.size() / 4)) {
    const Cell& c = s.cells[i];
    std::string cmd = std::string(FINEPLAN_BINARY_DIR) + "/apps/fineplan slice " + task.string() +
                      " t=" + c.sample.t_string();
    const std::string out = testing_support::shell(cmd).out;
    ASSERT_FALSE(out.empty()) << cmd;
    EXPECT_EQ(nlohmann::json::parse(out), slice_json(model, c.slice)) << cmd;
  }
}

// Under the sanitizers (ten to thirty times slower) without u_shaped_part,
// whose 70 slices take minutes there; the release suite runs it.
#ifdef __SANITIZE_ADDRESS__
INSTANTIATE_TEST_SUITE_P(Fixtures, SweepFixture,
                         ::testing::Values("block_corner", "flush_rational", "flush_irrational",
                                           "phi_180", "vertex_on_vertex"));
#else
INSTANTIATE_TEST_SUITE_P(Fixtures, SweepFixture,
                         ::testing::Values("block_corner", "flush_rational", "flush_irrational",
                                           "phi_180", "vertex_on_vertex", "u_shaped_part"));
#endif

std::vector<std::string> names(const ContactModel& m, const std::vector<int>& ids) {
  return testing_support::contact_names(m, ids);
}

// The block's bottom is flush with the floor only at t = 0: there the event
// slice has an edge with both bottom vertices on the floor, and no cell has.
TEST(Sweep, FlushContactsOnlyAtTheirEvent) {
  ContactModel model = load("block_corner");
  Sweep s = sweep(model);
  const std::vector<std::string> flush{"v0/corner.e2", "v1/corner.e2"};
  bool at_event = false;
  for (const EventSlice& e : s.events) {
    if (!e.rational || e.event.at.infinite || e.event.at.t.compare(Rational(0)) != 0) continue;
    for (const auto& edge : e.rational->edges) at_event |= names(model, edge.contacts) == flush;
  }
  EXPECT_TRUE(at_event);
  for (const Cell& c : s.cells)
    for (const auto& edge : c.slice.edges) EXPECT_NE(names(model, edge.contacts), flush);
}

TEST(Sweep, IrrationalFlushEventSlice) {
  ContactModel model = load("flush_irrational");
  Sweep s = sweep(model);
  bool found = false;
  for (const EventSlice& e : s.events) {
    if (!e.algebraic) continue;
    if (e.event.at.t.sign_at(std::vector<Rational>{-1, 4, 1}) != 0) continue;
    for (const auto& v : e.algebraic->vertices)
      if (v.at.x.sign() == 0 && v.at.y.sign() == 0 && v.contacts.size() == 6) found = true;
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace fineplan
