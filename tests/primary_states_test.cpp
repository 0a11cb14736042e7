// Primary states and G-Nom over the certified sweep (thesis 5.2-5.3.1).
#include <gtest/gtest.h>

#include <filesystem>

#include "cspace/primary_states.h"
#include "io/task_yaml.h"
#include "support/fixtures.h"
#include "support/names.h"

namespace fineplan {
namespace {

ContactModel load(const std::string& name) {
  return ContactModel(load_task(testing_support::fixture_path(name).string()));
}

std::vector<std::string> names(const ContactModel& m, const std::vector<int>& ids) {
  return testing_support::contact_names(m, ids);
}

TEST(States, BlockInCornerGoalIsACVertexAndGNomIsConnected) {
  ContactModel model = load("block_corner");
  Sweep sw = sweep(model);
  PrimaryStates ps = primary_states(model, sw);
  const std::vector<std::string> goal{"e0/corner.v3", "e3/corner.v3", "v0/corner.e2",
                                      "v0/corner.e3", "v1/corner.e2", "v3/corner.e3"};
  int found = 0;
  for (const auto& s : ps.states)
    if (names(model, s.contacts) == goal) {
      ++found;
      EXPECT_EQ(s.order, 3);
      EXPECT_EQ(s.dim, 0);
      ASSERT_GE(s.event, 0);
      EXPECT_EQ(sw.events[s.event].event.at.t.compare(Rational(0)), 0);
      const auto& v = sw.events[s.event].rational->vertices[s.element];
      EXPECT_EQ(v.at.x, 50);
      EXPECT_EQ(v.at.y, 25);
    }
  EXPECT_EQ(found, 1);
  EXPECT_EQ(ps.graph.connected_components(), 1);
  // The flush C-edge (bottom on the floor) exists at exactly one orientation.
  const std::vector<std::string> flush{"v0/corner.e2", "v1/corner.e2"};
  int flush_states = 0;
  for (const auto& s : ps.states)
    if (names(model, s.contacts) == flush) {
      ++flush_states;
      EXPECT_EQ(s.dim, 1);
      EXPECT_EQ(s.order, 2);
      EXPECT_EQ(compare(s.lo, s.hi), 0);
    }
  EXPECT_EQ(flush_states, 1);
}

TEST(States, IrrationalFlushEdgeAtOneOrientation) {
  ContactModel model = load("flush_irrational");
  Sweep sw = sweep(model);
  PrimaryStates ps = primary_states(model, sw);
  int flush = 0;
  for (const auto& s : ps.states)
    if (names(model, s.contacts) == std::vector<std::string>{"v0/vee.e2", "v1/vee.e2"}) {
      ++flush;
      EXPECT_EQ(s.dim, 1);
      EXPECT_EQ(compare(s.lo, s.hi), 0);
      EXPECT_FALSE(s.lo.infinite);
      EXPECT_EQ(s.lo.t.sign_at(std::vector<Rational>{-1, 4, 1}), 0);
    }
  EXPECT_GE(flush, 1);
}

}  // namespace
}  // namespace fineplan
