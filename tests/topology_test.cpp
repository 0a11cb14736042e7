// The queries on the topology (cspace/topology.h, issue 3 item 4): `locate`
// agrees with `classify` at 10^4 configurations per fixture (random ones and
// points on the slices' elements, inside cells and at rational events); the
// range query agrees with the states' orientation spans (a different
// computation: element maps against spans); C-edge curves lie on both
// C-surfaces exactly and pass through the slices' vertices. And on every
// fixture: Proposition 5.3 for G-Nom's edges, and every C-edge ends in
// C-vertices or at the window.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <set>

#include "cspace/c_edge_curve.h"
#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "kernel/task.h"
#include "support/fixtures.h"
#include "support/names.h"
#include "support/rationals.h"
#include "support/vertex_pair.h"

namespace fineplan {
namespace {

using testing_support::Fixture;
using testing_support::frac;

std::vector<std::string> names(const ContactModel& m, const std::vector<int>& ids) {
  return testing_support::contact_names(m, ids);
}

std::vector<Fixture> topology_fixtures() {
  std::vector<Fixture> out = testing_support::fixtures();
#ifdef __SANITIZE_ADDRESS__
  // Ten to thirty times slower under the sanitizers: the three smallest.
  std::erase_if(out, [](const Fixture& f) {
    return f.name != "flush_rational" && f.name != "vertex_on_vertex" && f.name != "phi_180";
  });
#endif
  return out;
}

struct Computed {
  std::unique_ptr<ContactModel> model;
  Topology topo;
};

// One topology per fixture for the whole test program.
const Computed& computed(const Fixture& f) {
  static std::map<std::string, Computed> cache;
  auto it = cache.find(f.name);
  if (it == cache.end()) {
    Computed c;
    c.model = std::make_unique<ContactModel>(load_task(f.task.string()));
    c.topo = topology(*c.model);
    it = cache.emplace(f.name, std::move(c)).first;
  }
  return it->second;
}

// A random rational in (lo, hi), lo < hi, with denominators up to 2^20.
Rational between(std::mt19937_64& rng, const Rational& lo, const Rational& hi) {
  std::uniform_int_distribution<long> k(1, (1L << 20) - 1);
  return lo + (hi - lo) * frac(k(rng), 1L << 20);
}

// A rational strictly inside the open interval of a cell.
Rational inside_cell(std::mt19937_64& rng, const Cell& c) {
  const Rational w(1, Integer(1) << 40);
  Rational lo = c.from_minus_infinity ? c.sample.t() - 1000 : Rational(c.lo.t.bounds(w).second);
  Rational hi = c.hi.infinite ? c.sample.t() + 1000 : Rational(c.hi.t.bounds(w).first);
  if (c.from_minus_infinity && !c.hi.infinite) lo = hi - 1000;
  if (!c.from_minus_infinity && c.hi.infinite) hi = lo + 1000;
  if (!(lo < hi)) return c.sample.t();  // a cell narrower than 2^-40
  return between(rng, lo, hi);
}

// phi inside the state's orientation span (closed; circular when it wraps).
bool span_contains(const PrimaryState& s, const OrientationValue& v) {
  if (s.whole_circle) return true;
  const bool above_lo = s.lo_from_minus_infinity || compare(s.lo, v) <= 0;
  const bool below_hi = compare(v, s.hi) <= 0;
  return s.wraps ? (above_lo || below_hi) : (above_lo && below_hi);
}

class Topo : public ::testing::TestWithParam<Fixture> {};

template <class FT>
Pt<Rational> on_edge(std::mt19937_64& rng, const Pt<FT>& a, const Pt<FT>& b) {
  Rational k = between(rng, 0, 1);
  return {a.x + k * (b.x - a.x), a.y + k * (b.y - a.y)};
}

void LocateAgreesWithClassify(const Fixture& fixture) {
  const Computed& c = computed(fixture);
  const ContactModel& model = *c.model;
  const Topology& topo = c.topo;
  std::mt19937_64 rng(20261214);
  // A box around everything the slices reach.
  Rational xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  for (const Cell& cell : topo.sweep.cells)
    for (const auto& v : cell.slice.vertices) {
      xmin = std::min(xmin, v.at.x);
      xmax = std::max(xmax, v.at.x);
      ymin = std::min(ymin, v.at.y);
      ymax = std::max(ymax, v.at.y);
    }
  xmin -= 10;
  ymin -= 10;
  xmax += 10;
  ymax += 10;
  // The rational orientations to probe: inside cells and the rational events.
  struct Probe {
    Orientation phi;
    int cell, event;
  };
  std::vector<Probe> rational_events;
  for (std::size_t k = 0; k < topo.sweep.events.size(); ++k)
    if (topo.sweep.events[k].rational)
      rational_events.push_back(
          {topo.sweep.events[k].rational->orientation, -1, static_cast<int>(k)});
  std::size_t total = 0, contacts = 0, free = 0, obstacle = 0;
  std::map<int, int> dims;
  auto check = [&](const Rational& x, const Rational& y, const Probe& p, int expect_dim) {
    ++total;
    ConfigurationLocation loc = locate(model, topo, x, y, p.phi);
    Classification cl = classify<ExactPolicy>(model, x, y, p.phi);
    const std::string where =
        "at (" + to_string(x) + ", " + to_string(y) + ", t = " + p.phi.t_string() + ")";
    ASSERT_EQ(loc.classification.kind, cl.kind) << where;
    EXPECT_EQ(loc.cell, p.cell) << where;
    EXPECT_EQ(loc.event, p.event) << where;
    if (cl.kind == ConfigClass::Free) ++free;
    if (cl.kind == ConfigClass::Obstacle) ++obstacle;
    if (cl.kind != ConfigClass::Contact) {
      EXPECT_EQ(loc.state, -1) << where;
      return;
    }
    ++contacts;
    ASSERT_GE(loc.state, 0) << where;
    const PrimaryState& s = topo.states.states[loc.state];
    EXPECT_EQ(s.contacts, cl.contacts) << where;
    EXPECT_TRUE(span_contains(s, OrientationValue::of(p.phi))) << where << ": state " << s.id;
    if (expect_dim >= 0) {
      EXPECT_EQ(s.dim, expect_dim) << where << ": state " << s.id;
    }
    ++dims[s.dim];
  };
  for (int round = 0; round < 250; ++round) {
    Probe p;
    if (!rational_events.empty() && round % 5 == 4) {
      p = rational_events[round / 5 % rational_events.size()];
    } else {
      const int cell = static_cast<int>(rng() % topo.sweep.cells.size());
      p = {Orientation::from_t(inside_cell(rng, topo.sweep.cells[cell])), cell, -1};
    }
    // The slice at phi, computed directly: its vertices and edges give the
    // contact configurations to probe. Inside a cell a slice vertex lies on a
    // C-edge (dimension 1) and an edge point on a C-face (2).
    Slice<ExactPolicy> sl = compute_slice<ExactPolicy>(model, p.phi);
    const bool at_event = p.event >= 0;
    for (int i = 0; i < 16; ++i) {  // random configurations: mostly free or obstacle
      check(between(rng, xmin, xmax), between(rng, ymin, ymax), p, -1);
      if (::testing::Test::HasFatalFailure()) return;
    }
    for (int i = 0; i < 12 && !sl.edges.empty(); ++i) {
      const auto& e = sl.edges[rng() % sl.edges.size()];
      Pt<Rational> q = on_edge(rng, e.from, e.to);
      check(q.x, q.y, p, at_event ? -1 : 2);
      if (::testing::Test::HasFatalFailure()) return;
    }
    for (int i = 0; i < 12 && !sl.vertices.empty(); ++i) {
      const auto& v = sl.vertices[rng() % sl.vertices.size()];
      check(v.at.x, v.at.y, p, at_event ? -1 : 1);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
  std::cout << fixture.name << ": " << total << " configurations, " << free << " free, " << obstacle
            << " obstacle, " << contacts << " contact (C-faces " << dims[2] << ", C-edges "
            << dims[1] << ", C-vertices " << dims[0] << ")\n";
  EXPECT_GE(total, 10000u);
  EXPECT_GT(free, 0u);
  EXPECT_GT(contacts, 1000u);
}

void LocateRefusesOrientationsOutsideTheWindow(const Fixture& fixture) {
  const Computed& c = computed(fixture);
  const auto& w = c.model->task().orientation_window;
  if (!w) return;  // the whole circle
  const Orientation beyond =
      Orientation::from_t((*w)[1].is_infinite() ? Rational(0) : (*w)[1].t() + 1);
  if (!((*w)[1] < beyond)) return;  // the window ends at 180 deg
  EXPECT_THROW(locate(*c.model, c.topo, 0, 0, beyond), std::out_of_range);
}

// The range query against the states' spans: a state is connected, so the
// orientations it meets form an interval (an arc on the whole circle), and
// the query (which looks at the elements cell by cell and event by event)
// must find exactly the states whose span meets the range.
void RangeQueryMatchesTheSpans(const Fixture& fixture) {
  const Computed& c = computed(fixture);
  const Topology& topo = c.topo;
  std::mt19937_64 rng(7);
  std::vector<Orientation> ends;
  for (const EventSlice& e : topo.sweep.events)
    if (e.rational) ends.push_back(e.rational->orientation);
  for (const Cell& cell : topo.sweep.cells) {
    ends.push_back(cell.sample);
    ends.push_back(Orientation::from_t(inside_cell(rng, cell)));
  }
  std::sort(ends.begin(), ends.end());
  int checked = 0;
  for (std::size_t i = 0; i < ends.size(); ++i)
    for (std::size_t j = i; j < ends.size(); ++j) {
      const OrientationValue a = OrientationValue::of(ends[i]), b = OrientationValue::of(ends[j]);
      std::vector<int> expect;
      for (const PrimaryState& s : topo.states.states) {
        bool meets;
        if (s.whole_circle) {
          meets = true;
        } else {
          const bool lo_below_b = s.lo_from_minus_infinity || compare(s.lo, b) <= 0;
          const bool hi_above_a = compare(a, s.hi) <= 0;
          // A wrapping span is [lo, 180] u [-180, hi].
          meets = s.wraps ? (compare(s.lo, b) <= 0 || hi_above_a) : (lo_below_b && hi_above_a);
        }
        // The closed span also holds the ends of the cells at its ends, which
        // the state itself need not reach: the query's answer is a subset, and
        // differs only by states whose span touches the range at an end.
        if (meets) expect.push_back(s.id);
      }
      std::vector<int> got = states_meeting(topo, ends[i], ends[j]);
      for (int id : got)
        EXPECT_TRUE(std::find(expect.begin(), expect.end(), id) != expect.end())
            << "state " << id << " reported for [" << ends[i].t_string() << ", "
            << ends[j].t_string() << "] outside its span";
      for (int id : expect) {
        if (std::find(got.begin(), got.end(), id) != got.end()) continue;
        const PrimaryState& s = topo.states.states[id];
        // Missing only when the span merely touches the range at an end that
        // is an open cell end of the state.
        const bool touches = (!s.whole_circle && (compare(s.hi, a) == 0 || compare(s.lo, b) == 0));
        EXPECT_TRUE(touches) << "state " << id << " not reported for [" << ends[i].t_string()
                             << ", " << ends[j].t_string() << "]";
      }
      ++checked;
    }
  EXPECT_GT(checked, 0);
}

// Every slice vertex of every cell sample lies on the C-edge curve of each
// pair of its contacts that is not parallel there, and the curve lies on both
// C-surfaces at any orientation (checked exactly at random rational t).
void CEdgeCurvesPassThroughTheVerticesAndLieOnBothSurfaces(const Fixture& fixture) {
  const Computed& c = computed(fixture);
  const ContactModel& model = *c.model;
  std::mt19937_64 rng(11);
  int curves = 0;
  for (const Cell& cell : c.topo.sweep.cells) {
    const Rational ts = cell.sample.t();
    for (const auto& v : cell.slice.vertices)
      for (std::size_t i = 0; i < v.contacts.size(); ++i)
        for (std::size_t j = i + 1; j < v.contacts.size(); ++j) {
          const BasicContact& p = model.contacts()[v.contacts[i]];
          const BasicContact& q = model.contacts()[v.contacts[j]];
          auto cv = c_edge_curve(p, q);
          if (!cv) continue;
          const Rational d = qpoly::eval(cv->d, ts);
          if (d == 0) continue;
          ++curves;
          EXPECT_EQ(qpoly::eval(cv->nx, ts) / d, v.at.x) << p.name << " x " << q.name;
          EXPECT_EQ(qpoly::eval(cv->ny, ts) / d, v.at.y) << p.name << " x " << q.name;
          for (int k = 0; k < 3; ++k) {
            const Rational t = between(rng, Rational(-3), Rational(3));
            const Rational dt = qpoly::eval(cv->d, t);
            if (dt == 0) continue;
            const Rational x = qpoly::eval(cv->nx, t) / dt, y = qpoly::eval(cv->ny, t) / dt;
            const Orientation o = Orientation::from_t(t);
            EXPECT_EQ(evaluate(p.surface.exact, x, y, o.cos(), o.sin()), 0) << p.name;
            EXPECT_EQ(evaluate(q.surface.exact, x, y, o.cos(), o.sin()), 0) << q.name;
          }
        }
  }
  EXPECT_GT(curves, 0);
}

// Proposition 5.3: adjacent primary states have different orders. Its proof
// shows that one contact set strictly contains the other; the order then
// grows unless the extra contacts are redundant (thesis fig. 2.10), which for
// polygons happens at a vertex on a vertex: the four basic contacts of that
// vertex pair have rank 2 together. So: strict nesting always, order of the
// larger >= order of the smaller, and equal orders only when the larger set
// holds all four contacts of some vertex pair.
using testing_support::holds_vertex_pair;

void AdjacentStatesHaveDifferentOrders(const Fixture& fixture) {
  const Computed& c = computed(fixture);
  const ContactModel& model = *c.model;
  const Sweep& sw = c.topo.sweep;
  const PrimaryStates& ps = c.topo.states;
  ASSERT_FALSE(ps.states.empty());
  int edges = 0, redundant = 0;
  for (auto [ia, ib] : ps.graph.edges()) {
    const auto* a = &ps.states[static_cast<std::size_t>(ia)];
    const auto* b = &ps.states[static_cast<std::size_t>(ib)];
    if (a->contacts.size() > b->contacts.size()) std::swap(a, b);  // b: the larger set
    EXPECT_TRUE(std::includes(
        b->contacts.begin(), b->contacts.end(), a->contacts.begin(), a->contacts.end(),
        [&](int x, int y) { return model.contacts()[x].name < model.contacts()[y].name; }))
        << fixture.name << ": " << testing::PrintToString(names(model, a->contacts)) << " ~ "
        << testing::PrintToString(names(model, b->contacts));
    EXPECT_LT(a->contacts.size(), b->contacts.size());
    EXPECT_GE(b->order, a->order);
    if (a->order == b->order) {
      ++redundant;
      EXPECT_TRUE(holds_vertex_pair(model, b->contacts))
          << fixture.name << ": equal orders without redundant contacts: "
          << testing::PrintToString(names(model, a->contacts)) << " ~ "
          << testing::PrintToString(names(model, b->contacts));
    }
    ++edges;
  }
  std::printf(
      "[ states   ] %s: %zu states, %d G-Nom edges, %d between equal orders (vertex on vertex)\n",
      fixture.name.c_str(), ps.states.size(), edges, redundant);
  EXPECT_GT(edges, 0);
  for (const auto& s : ps.states) {
    if (s.dim == 2) {
      EXPECT_EQ(s.order, 1) << testing::PrintToString(names(model, s.contacts));
    }
    EXPECT_GE(s.order, 1);
    EXPECT_LE(s.order, 3);
  }
  // Every element's state carries the element's contact set.
  for (std::size_t k = 0; k < sw.cells.size(); ++k)
    for (std::size_t j = 0; j < sw.cells[k].slice.edges.size(); ++j)
      EXPECT_EQ(ps.states[ps.cell_edge_state[k][j]].contacts, sw.cells[k].slice.edges[j].contacts);
}

// Every C-edge curve (a state of order 2 met by a cell) ends in C-vertices
// (states of order 3) or at the window: its G-Nom neighbours include an order-3
// state, or it reaches a window end.
void CEdgesEndInCVertices(const Fixture& fixture) {
  const Computed& c = computed(fixture);
  const ContactModel& model = *c.model;
  const PrimaryStates& ps = c.topo.states;
  for (const auto& s : ps.states) {
    if (s.order != 2 || s.dim != 1 || s.cell < 0) continue;
    bool ends = s.whole_circle;  // a closed C-edge around the whole circle has no end
    for (int n : ps.graph.neighbours(s.id))
      ends |= ps.states[static_cast<std::size_t>(n)].order == 3;
    if (model.task().orientation_window) {
      const auto& w = *model.task().orientation_window;
      ends |= compare(s.lo, OrientationValue::of(w[0])) == 0 ||
              compare(s.hi, OrientationValue::of(w[1])) == 0;
    }
    EXPECT_TRUE(ends) << fixture.name << ": " << testing::PrintToString(names(model, s.contacts));
  }
}

// One test per fixture (CTest runs each test in its own process, and the
// topology is computed once per process).
TEST_P(Topo, QueriesAndStructure) {
  {
    SCOPED_TRACE("LocateAgreesWithClassify");
    LocateAgreesWithClassify(GetParam());
    if (HasFatalFailure()) return;
  }
  {
    SCOPED_TRACE("LocateRefusesOrientationsOutsideTheWindow");
    LocateRefusesOrientationsOutsideTheWindow(GetParam());
    if (HasFatalFailure()) return;
  }
  {
    SCOPED_TRACE("RangeQueryMatchesTheSpans");
    RangeQueryMatchesTheSpans(GetParam());
    if (HasFatalFailure()) return;
  }
  {
    SCOPED_TRACE("CEdgeCurvesPassThroughTheVerticesAndLieOnBothSurfaces");
    CEdgeCurvesPassThroughTheVerticesAndLieOnBothSurfaces(GetParam());
    if (HasFatalFailure()) return;
  }
  {
    SCOPED_TRACE("AdjacentStatesHaveDifferentOrders");
    AdjacentStatesHaveDifferentOrders(GetParam());
    if (HasFatalFailure()) return;
  }
  {
    SCOPED_TRACE("CEdgesEndInCVertices");
    CEdgesEndInCVertices(GetParam());
    if (HasFatalFailure()) return;
  }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, Topo, ::testing::ValuesIn(topology_fixtures()),
                         testing_support::ParamName());

// A type-1 / type-2 C-edge curve (2.71-2.86) of the default task through its
// goal: v0 on corner.e2 and corner.v3 on e0 meet at (50, 25) at phi = 0.
TEST(CEdgeCurve, GoalOfTheDefaultTask) {
  ContactModel model(parse_task(default_task_text(), "default"));
  auto cv = c_edge_curve(model.contacts()[*model.find("v0/corner.e2")],
                         model.contacts()[*model.find("e0/corner.v3")]);
  ASSERT_TRUE(cv);
  const Rational d = qpoly::eval(cv->d, 0);
  EXPECT_EQ(qpoly::eval(cv->nx, 0) / d, 50);
  EXPECT_EQ(qpoly::eval(cv->ny, 0) / d, 25);
  // Two type-1 contacts on the same static edge: parallel for every t.
  EXPECT_FALSE(c_edge_curve(model.contacts()[*model.find("v0/corner.e2")],
                            model.contacts()[*model.find("v1/corner.e2")]));
}

}  // namespace
}  // namespace fineplan
