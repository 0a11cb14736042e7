// Primary states and G-Nom over the certified sweep (thesis 5.2-5.3.1).
#include <gtest/gtest.h>

#include <boost/graph/connected_components.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "cspace/primary_states.h"

namespace fineplan {
namespace {

namespace fs = std::filesystem;

ContactModel load(const std::string& name) {
  fs::path p = name == "block_corner" ? fs::path(FINEPLAN_EXAMPLES) / "block_corner.yaml"
                                      : fs::path(FINEPLAN_TEST_DATA) / "corpus" / (name + ".yaml");
  return ContactModel(load_task(p.string()));
}

std::vector<std::string> names(const ContactModel& m, const std::vector<int>& ids) {
  std::vector<std::string> out;
  for (int id : ids) out.push_back(m.contacts()[id].name);
  return out;
}

class States : public ::testing::TestWithParam<std::string> {};

// Proposition 5.3: adjacent primary states have different orders. Its proof
// shows that one contact set strictly contains the other; the order then
// grows unless the extra contacts are redundant (thesis fig. 2.10), which for
// polygons happens at a vertex on a vertex: the four basic contacts of that
// vertex pair have rank 2 together. So: strict nesting always, order of the
// larger >= order of the smaller, and equal orders only when the larger set
// holds all four contacts of some vertex pair.
bool holds_vertex_pair(const ContactModel& m, const std::vector<int>& set) {
  for (int id : set) {
    const BasicContact& c = m.contacts()[id];
    if (c.type != ContactType::VertexOnEdge) continue;
    const int na = static_cast<int>(m.task().statics[c.object].vertices.size());
    const int nb = static_cast<int>(m.task().moving.vertices.size());
    // The vertex pair (moving c.moving, static c.fixed): its four contacts.
    const std::string i = std::to_string(c.moving), j = std::to_string(c.fixed);
    const std::string ip = std::to_string((c.moving + nb - 1) % nb);
    const std::string jp = std::to_string((c.fixed + na - 1) % na);
    const std::string obj = m.task().statics[c.object].name;
    int found = 0;
    for (const std::string& name :
         {"v" + i + "/" + obj + ".e" + j, "v" + i + "/" + obj + ".e" + jp,
          "e" + i + "/" + obj + ".v" + j, "e" + ip + "/" + obj + ".v" + j})
      for (int k : set) found += m.contacts()[k].name == name;
    if (found == 4) return true;
  }
  return false;
}

TEST_P(States, AdjacentStatesHaveDifferentOrders) {
  ContactModel model = load(GetParam());
  Sweep sw = sweep(model);
  PrimaryStates ps = primary_states(model, sw);
  ASSERT_FALSE(ps.states.empty());
  auto [ei, ee] = boost::edges(ps.graph);
  int edges = 0, redundant = 0;
  for (auto it = ei; it != ee; ++it) {
    const auto* a = &ps.states[boost::source(*it, ps.graph)];
    const auto* b = &ps.states[boost::target(*it, ps.graph)];
    if (a->contacts.size() > b->contacts.size()) std::swap(a, b);  // b: the larger set
    EXPECT_TRUE(std::includes(
        b->contacts.begin(), b->contacts.end(), a->contacts.begin(), a->contacts.end(),
        [&](int x, int y) { return model.contacts()[x].name < model.contacts()[y].name; }))
        << GetParam() << ": " << testing::PrintToString(names(model, a->contacts)) << " ~ "
        << testing::PrintToString(names(model, b->contacts));
    EXPECT_LT(a->contacts.size(), b->contacts.size());
    EXPECT_GE(b->order, a->order);
    if (a->order == b->order) {
      ++redundant;
      EXPECT_TRUE(holds_vertex_pair(model, b->contacts))
          << GetParam() << ": equal orders without redundant contacts: "
          << testing::PrintToString(names(model, a->contacts)) << " ~ "
          << testing::PrintToString(names(model, b->contacts));
    }
    ++edges;
  }
  std::printf(
      "[ states   ] %s: %zu states, %d G-Nom edges, %d between equal orders (vertex on vertex)\n",
      GetParam().c_str(), ps.states.size(), edges, redundant);
  EXPECT_GT(edges, 0);
  for (const auto& s : ps.states) {
    if (s.dim == 2) {
      EXPECT_EQ(s.order, 1) << testing::PrintToString(names(model, s.contacts));
    }
    EXPECT_GE(s.order, 1);
    EXPECT_LE(s.order, 3);
  }
  // Every element's state carries the element's contact set.
  for (std::size_t c = 0; c < sw.cells.size(); ++c)
    for (std::size_t j = 0; j < sw.cells[c].slice.edges.size(); ++j)
      EXPECT_EQ(ps.states[ps.cell_edge_state[c][j]].contacts, sw.cells[c].slice.edges[j].contacts);
}

// Every C-edge curve (a state of order 2 met by a cell) ends in C-vertices
// (states of order 3) or at the window: its G-Nom neighbours include an order-3
// state, or it reaches a window end.
TEST_P(States, CEdgesEndInCVertices) {
  ContactModel model = load(GetParam());
  Sweep sw = sweep(model);
  PrimaryStates ps = primary_states(model, sw);
  for (const auto& s : ps.states) {
    if (s.order != 2 || s.dim != 1 || s.cell < 0) continue;
    bool ends = false;
    auto [ai, ae] = boost::adjacent_vertices(s.id, ps.graph);
    for (auto it = ai; it != ae; ++it) ends |= ps.states[*it].order == 3;
    if (model.task().orientation_window) {
      const auto& w = *model.task().orientation_window;
      ends |= compare(s.lo, OrientationValue::of(w[0])) == 0 ||
              compare(s.hi, OrientationValue::of(w[1])) == 0;
    }
    EXPECT_TRUE(ends) << GetParam() << ": " << testing::PrintToString(names(model, s.contacts));
  }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, States,
                         ::testing::Values("block_corner", "flush_rational", "flush_irrational",
                                           "vertex_on_vertex", "phi_180"));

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
  std::vector<int> component(boost::num_vertices(ps.graph));
  EXPECT_EQ(boost::connected_components(ps.graph, component.data()), 1);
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
