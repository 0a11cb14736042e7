// The C-vertices of the topology (cspace/primary_states.h: the states of
// dim 0 and order 3) against an independent brute force over every unordered
// triple of basic contacts (issue 3, item 7): on every fixture the two sets of
// (contact set, exact orientation, exact coordinates) are equal.
//
// The brute force uses nothing of slice, sweep, critical_orientations or
// primary_states: only the C-surface forms of the contact model, root
// isolation (kernel/algebraic.h), arithmetic in Q(t*) (kernel/root_number.h)
// and the classification of one configuration (cspace/classify.h).
//
// For three contacts, times (1 + t^2) with t = tan(phi/2), the lines
// a_i x + b_i y + c_i = 0 of their C-surfaces at phi have coefficients that are
// polynomials of degree <= 2 in t; three lines through one point make
// det[a b c] (degree <= 6) vanish. At every root in the window (t = inf, phi =
// 180 deg, when the coefficient of t^6 vanishes: the lines there are the t^2
// coefficients) the common point comes from two of the lines by Cramer's rule,
// and it is a C-vertex iff classify says contact of order 3 (thesis 5.2:
// order = rank of the C-surface gradients in (x, y, q)). Two shortcuts, both
// exact and conservative (see each): triples with two contacts that cannot
// occur together (a rigid-motion distance bound) are skipped, and roots whose
// point is off a patch are dropped before the classification, with signs
// decided by certified intervals first and exactly when those cannot.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "backend/interval.h"
#include "cspace/classify.h"
#include "cspace/contact_model.h"
#include "cspace/primary_states.h"
#include "cspace/sweep.h"
#include "io/task_yaml.h"
#include "kernel/algebraic.h"
#include "kernel/root_number.h"
#include "kernel/task.h"
#include "tests/support/c_vertex_brute.h"
#include "tests/support/fixtures.h"

namespace fineplan {
namespace {

using namespace testing_support::brute;
using testing_support::Fixture;
using testing_support::holds_vertex_pair;

// ---- Tests ----------------------------------------------------------------------------

std::vector<Fixture> brute_fixtures() {
  std::vector<Fixture> out = testing_support::fixtures();
#ifdef __SANITIZE_ADDRESS__
  // The sanitizer build runs ten to thirty times slower: there the three
  // smallest fixtures, and flush_irrational for C-vertices in Q(t*).
  std::erase_if(out, [](const Fixture& f) {
    return f.name != "flush_rational" && f.name != "vertex_on_vertex" && f.name != "phi_180" &&
           f.name != "flush_irrational";
  });
#endif
  return out;
}

class CVertexBrute : public ::testing::TestWithParam<Fixture> {};

TEST_P(CVertexBrute, CVerticesEqualTheBruteForceOverTriples) {
  const Fixture& fx = GetParam();
  const ContactModel model(load_task(fx.task.string()));
  auto t0 = Clock::now();
  const Sweep sw = sweep(model);
  const double sweep_seconds = seconds_since(t0);
  t0 = Clock::now();
  const PrimaryStates ps = primary_states(model, sw);
  const double states_seconds = seconds_since(t0);

  BruteStats st;
  const std::vector<Found> brute = BruteForce(model).run(st);

  std::vector<TopoVertex> topo, redundant;
  for (const PrimaryState& s : ps.states) {
    if (s.dim != 0) continue;
    // A state of dim 0 is one vertex of one event slice.
    ASSERT_GE(s.event, 0);
    ASSERT_FALSE(s.on_edge);
    TopoVertex v = topo_vertex(sw, s);
    if (s.order == 3) {
      topo.push_back(std::move(v));
      continue;
    }
    // A state of dim 0 and order < 3 is a primary state (a component of one
    // contact set, definitions 5.1-5.2) but no C-vertex: its contacts hold
    // together at this point only, yet their gradients span a plane. Where
    // three of them have concurrent lines at t* with gradients of rank 2,
    // det'(t*) = 0 (Jacobi: det' = tr(adj M M'), adj M = k u v^T with
    // u = (x, y, 1), and v^T M' u = v . dF/dphi is, up to v's nonzero
    // component, the determinant of the gradients); so with every contact
    // inside its patch, the contacts either share a curve through the point
    // (det = 0 for all t) or are concurrent there by a multiple root of det
    // (a tangency). The corpus has neither: only a contact at the end of its
    // patch, i.e. a vertex on a vertex, whose four contacts then all occur
    // and are redundant (thesis fig. 2.10): the straight vertex of
    // collinear_edges on the other straight vertex, flush at t = 0, where the
    // flush C-edge crosses the vertex-on-vertex curve. So: order 2, with the
    // four contacts of a vertex pair (the equal-order adjacency of
    // Proposition 5.3 that primary_states_test allows); a failure names any
    // other for a closer look.
    EXPECT_EQ(s.order, 2) << fx.name << ": " << describe(model, v);
    EXPECT_TRUE(holds_vertex_pair(model, s.contacts))
        << fx.name << ": a state of dim 0 and order " << s.order
        << " without the four contacts of a vertex pair: " << describe(model, v);
    redundant.push_back(std::move(v));
  }

  std::size_t irrational = 0, at_infinity = 0;
  for (const Found& f : brute) {
    irrational += !f.at.infinite && !f.t;
    at_infinity += f.at.infinite;
  }
  std::vector<int> matched(topo.size(), 0);
  for (const Found& f : brute) {
    std::vector<std::size_t> hits;
    for (std::size_t k = 0; k < topo.size(); ++k)
      if (same_point(f, topo[k])) hits.push_back(k);
    if (hits.empty()) {
      ADD_FAILURE() << fx.name << ": brute-force C-vertex without a state: " << describe(model, f);
      continue;
    }
    if (hits.size() > 1) {
      std::string all;
      for (std::size_t k : hits) all += "\n  " + describe(model, topo[k]);
      ADD_FAILURE() << fx.name << ": brute-force C-vertex with " << hits.size()
                    << " states: " << describe(model, f) << all;
    }
    for (std::size_t k : hits) {
      ++matched[k];
      EXPECT_EQ(f.contacts, topo[k].contacts)
          << fx.name << ": contact sets differ: brute " << describe(model, f) << "; topology "
          << describe(model, topo[k]);
    }
  }
  for (std::size_t k = 0; k < topo.size(); ++k)
    if (matched[k] == 0)
      ADD_FAILURE() << fx.name << ": C-vertex state not found by the brute force: "
                    << describe(model, topo[k]);

  std::printf(
      "[ c-vertex ] %s: %zu contacts, %zu triples, %zu compatible, %zu with det != 0, %zu roots in "
      "the window, %zu on the three patches, %zu distinct points, %zu C-vertices (%zu at an "
      "irrational t, %zu at t = inf; brute %.2f s); %zu C-vertex states, %zu of dim 0 and order 2 "
      "(sweep %.2f s, states %.2f s)\n",
      fx.name.c_str(), model.contacts().size(), st.triples, st.compatible, st.nonzero, st.roots,
      st.on_patches, st.points, st.c_vertices, irrational, at_infinity, st.seconds, topo.size(),
      redundant.size(), sweep_seconds, states_seconds);

  if (fx.name == "block_corner") {
    // Not vacuous: the goal of the block in the corner is a C-vertex.
    EXPECT_GE(brute.size(), 1u);
    const std::vector<std::string> goal{"e0/corner.v3", "e3/corner.v3", "v0/corner.e2",
                                        "v0/corner.e3", "v1/corner.e2", "v3/corner.e3"};
    std::vector<int> ids;
    for (const std::string& g : goal) ids.push_back(model.find(g).value());
    model.sort_by_name(ids);
    int goals = 0;
    for (const Found& f : brute) {
      if (f.contacts != ids) continue;
      ++goals;
      ASSERT_TRUE(f.t.has_value());
      EXPECT_EQ(*f.t, 0);
      const auto [x, y] = coordinates(f, nullptr);
      EXPECT_EQ(*x.rational_value(), 50);
      EXPECT_EQ(*y.rational_value(), 25);
    }
    EXPECT_EQ(goals, 1);
  }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, CVertexBrute,
                         ::testing::ValuesIn(testing_support::split_long(brute_fixtures(), false)),
                         testing_support::ParamName());
INSTANTIATE_TEST_SUITE_P(Long, CVertexBrute,
                         ::testing::ValuesIn(testing_support::split_long(brute_fixtures(), true)),
                         testing_support::ParamName());

}  // namespace
}  // namespace fineplan
