// Confusable states (states/confusable.h, thesis 5.5.3, STATES.md S16, A23).
//
// 1. force_overlap on random cones and boxes: a reported witness is in both
//    sums cone ⊕ box by CGAL's exact LP and outside the cylinder; a pair
//    reported not confusable has no significant point of a fixed rational
//    grid in both sums (by the LP).
// 2. On the small fixtures (tests/support/fixtures.h, with the tolerances of
//    deviated_world.h):
//    - states joined in G-Nom (contiguous) are config-confusable (L2870);
//    - every reported witness is checked again: the configuration with
//      envelope_contains per contact of both states, the force with the LP
//      against the generators of both pieces' DGr and the threshold written
//      out here, the joint pair with both and the observation window;
//    - a pair of pieces of a pair reported not force-confusable has no
//      significant force in both DGs on a fixed grid of rational forces
//      (the grid's points in both by the H-representations, each confirmed
//      by the LP).
#include <gtest/gtest.h>

#include <array>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "states/confusable.h"
#include "tests/support/cone_lp.h"
#include "tests/support/deviated_world.h"
#include "tests/support/fixtures.h"
#include "tests/support/rationals.h"

#include "tests/support/sanitized.h"

namespace fineplan {
namespace {

using testing_support::Fixture;
using testing_support::frac;
using testing_support::lp_in_sum;
using testing_support::ParamName;

#ifdef FINEPLAN_SANITIZED
constexpr int kGridPiecePairs = 8, kRandomTrials = 40;
#else
constexpr int kGridPiecePairs = 40, kRandomTrials = 200;
#endif

// Outside the threshold cylinder (5.1, 5.2 with A16), written out again.
bool outside_cylinder(const Task& t, const Vec3& g) {
  const Rational hf = t.uncertainty.force_threshold[0], ht = t.uncertainty.force_threshold[1];
  return g[0] * g[0] + g[1] * g[1] > hf * hf || abs(g[2]) * t.rho > ht;
}

Vec3 eps_of(const ForceUncertainty& u) {
  return {u.eps_fx, u.eps_fy, u.eps_ftau};
}

// The fixed grid: f_x, f_y in [-2 H_f, 2 H_f] and tau / rho in
// [-2 H_tau / rho, 2 H_tau / rho], 9 values each; the points outside Cyl.
std::vector<Vec3> grid(const Task& t) {
  std::vector<Vec3> out;
  // (Unit steps where a threshold is 0: every nonzero force is significant.)
  Rational hf = t.uncertainty.force_threshold[0];
  Rational ht = t.uncertainty.force_threshold[1] / t.rho;
  if (sgn(hf) == 0) hf = 1;
  if (sgn(ht) == 0) ht = 1;
  for (int a = -4; a <= 4; ++a)
    for (int b = -4; b <= 4; ++b)
      for (int c = -4; c <= 4; ++c) {
        const Vec3 g{hf * a / 2, hf * b / 2, ht * c / 2};
        if (outside_cylinder(t, g)) out.push_back(g);
      }
  return out;
}

Vec3 vec(long a, long b, long c) {
  return {Rational(a), Rational(b), Rational(c)};
}

TEST(ForceOverlap, WitnessesByTheLinearProgramAndNoSignificantGridPointOtherwise) {
  Task t = parse_task(default_task_text(), "default");
  t.uncertainty.force_threshold = {Rational(2), Rational(10)};
  t.rho = 5;  // H_tau / rho = 2
  std::mt19937_64 rng(1993);
  std::uniform_int_distribution<long> d(-4, 4), e(1, 3), count(1, 4);
  const std::vector<Vec3> points = grid(t);
  long yes = 0, no = 0, unbounded = 0;
  std::array<long, 5> paths{};
  for (int trial = 0; trial < kRandomTrials; ++trial) {
    ForceUncertainty u;
    u.eps_fx = frac(e(rng), 2);
    u.eps_fy = frac(e(rng), 2);
    u.eps_ftau = frac(e(rng), 2);
    std::vector<Vec3> gens[2];
    Cone cones[2];
    for (int s = 0; s < 2; ++s) {
      const long n = count(rng);
      for (long i = 0; i < n; ++i) gens[s].push_back(vec(d(rng), d(rng), d(rng)));
      cones[s] = Cone::from_generators(gens[s]);
    }
    const ForceDomain a = force_domain(cones[0], u), b = force_domain(cones[1], u);
    const ForceOverlap ov = force_overlap(t, a, b);
    // The recession cone from the reaction cones gives the same answer.
    const ForceOverlap by_cones = force_overlap(t, a, b, &cones[0], &cones[1]);
    EXPECT_EQ(ov.confusable, by_cones.confusable) << trial;
    EXPECT_EQ(ov.unbounded, by_cones.unbounded) << trial;
    ++paths[static_cast<std::size_t>(by_cones.path)];
    const Vec3 eps = eps_of(u);
    if (ov.confusable) {
      ASSERT_TRUE(ov.witness);
      EXPECT_TRUE(outside_cylinder(t, *ov.witness)) << to_string(*ov.witness);
      EXPECT_TRUE(lp_in_sum(cones[0].generators(), eps, *ov.witness)) << trial;
      EXPECT_TRUE(lp_in_sum(cones[1].generators(), eps, *ov.witness)) << trial;
      ++yes;
      unbounded += ov.unbounded ? 1 : 0;
    } else {
      for (const Vec3& g : points)
        if (a.contains(g) && b.contains(g))
          ADD_FAILURE() << "trial " << trial << ": " << to_string(g) << " significant in both ("
                        << lp_in_sum(cones[0].generators(), eps, g) << ", "
                        << lp_in_sum(cones[1].generators(), eps, g) << " by the LP)";
      ++no;
    }
  }
  std::cout << "[ force    ] " << yes << " confusable (" << unbounded << " unbounded), " << no
            << " not; decided by: box " << paths[0] << ", unbounded " << paths[1]
            << ", float vertex " << paths[2] << ", duality bounds " << paths[3] << ", enumeration "
            << paths[4] << "\n";
  EXPECT_GT(yes - unbounded - paths[0], 0);
  EXPECT_GT(no, 0);
}

// ---------------------------------------------------------------------------
// The fixtures.

struct World {
  Task task;
  ContactModel model;
  Topology topo;
  StateModel states;
  Confusable confusable;
  explicit World(const Fixture& f)
      : task(testing_support::with_tolerances(load_task(f.task.string()))),
        model(task),
        topo(topology(model)),
        states(model, topo),
        confusable(confusable_states(states)) {}
};

// One world per fixture for the tests below (built once).
const World& world(const Fixture& f) {
  static std::map<std::string, std::unique_ptr<World>> cache;
  auto& w = cache[f.name];
  if (!w) w = std::make_unique<World>(f);
  return *w;
}

class ConfusableStates : public ::testing::TestWithParam<Fixture> {};

TEST_P(ConfusableStates, ContiguousStatesAreConfigConfusable) {
  const World& w = world(GetParam());
  std::map<std::pair<int, int>, const ConfusablePair*> by;
  for (const ConfusablePair& p : w.confusable.pairs) by[{p.i, p.j}] = &p;
  long witnessed = 0;
  for (const auto& e : w.topo.states.graph.edges()) {
    const auto it = by.find({e[0], e[1]});
    ASSERT_TRUE(it != by.end() && it->second->config)
        << "G-Nom joins " << e[0] << " and " << e[1] << " (L2870)";
    witnessed += it->second->config_witness ? 1 : 0;
  }
  const ConfusableStats& st = w.confusable.stats;
  std::cout << "[ confuse  ] " << GetParam().name << ": " << w.topo.states.states.size()
            << " states, " << w.topo.states.graph.num_edges() << " G-Nom edges (" << witnessed
            << " witnessed), " << w.confusable.pairs.size() << " confusable pairs of " << st.pairs
            << "; cells " << st.cells << " / " << st.cells_after_bbox << " / " << st.cells_nonempty
            << ", " << st.regions << " regions, " << st.piece_pairs << " piece pairs (box "
            << st.force_paths[0] << ", unbounded " << st.force_paths[1] << ", float vertex "
            << st.force_paths[2] << ", duality " << st.force_paths[3] << ", enumeration "
            << st.force_paths[4] << "); unwitnessed " << st.config_unwitnessed << " config, "
            << st.joint_unwitnessed << " joint\n";
  // The witnesses are sought within a budget per pair (the flag is then an
  // outer answer): most contiguous pairs get one.
  EXPECT_GT(witnessed, 0);
}

TEST_P(ConfusableStates, EveryWitnessHoldsIndependently) {
  const World& w = world(GetParam());
  const Vec3 eps = eps_of(w.states.force_uncertainty());
  const Envelopes& cu = w.states.cu();
  auto config_holds = [&](const ConfusablePair& p, const ConfigWitness& c) {
    for (int s : {p.i, p.j})
      for (int h : w.topo.states.states[static_cast<std::size_t>(s)].contacts)
        if (!envelope_contains(w.model, cu.contacts[static_cast<std::size_t>(h)], c.x, c.y, c.phi))
          return false;
    return true;
  };
  auto force_holds = [&](const ConfusablePair& p, const ForceWitness& f) {
    const auto& a = w.states.states()[static_cast<std::size_t>(p.i)];
    const auto& b = w.states.states()[static_cast<std::size_t>(p.j)];
    const auto& ra = a.reaction[static_cast<std::size_t>(f.piece_i)];
    const auto& rb = b.reaction[static_cast<std::size_t>(f.piece_j)];
    return outside_cylinder(w.task, f.g) &&
           windows_meet(ra.piece.range, rb.piece.range, w.states.observation_tau()) &&
           lp_in_sum(ra.cone.generators(), eps, f.g) && lp_in_sum(rb.cone.generators(), eps, f.g);
  };
  long configs = 0, forces = 0, joints = 0;
  for (const ConfusablePair& p : w.confusable.pairs) {
    EXPECT_LT(p.i, p.j);
    if (p.config_witness) {
      EXPECT_TRUE(p.config);
      EXPECT_TRUE(config_holds(p, *p.config_witness)) << p.i << " " << p.j;
      ++configs;
    }
    if (p.force) {
      ASSERT_TRUE(p.force_witness) << p.i << " " << p.j;
      EXPECT_TRUE(force_holds(p, *p.force_witness)) << p.i << " " << p.j;
      ++forces;
    }
    if (p.joint_config) {
      ASSERT_TRUE(p.joint_force);
      EXPECT_TRUE(p.joint && p.config && p.force);
      EXPECT_TRUE(config_holds(p, *p.joint_config));
      EXPECT_TRUE(force_holds(p, *p.joint_force));
      EXPECT_TRUE(w.states.force_observable(p.i, p.joint_config->phi, p.joint_force->g));
      EXPECT_TRUE(w.states.force_observable(p.j, p.joint_config->phi, p.joint_force->g));
      // Both pieces seen from the window of the witness's observed orientation.
      const Turn at = Turn::of(p.joint_config->phi);
      const Rational& tau = w.states.observation_tau();
      const TurnRange window{at.turned(-tau), at.turned(tau), false};
      const auto& a = w.states.states()[static_cast<std::size_t>(p.i)];
      const auto& b = w.states.states()[static_cast<std::size_t>(p.j)];
      EXPECT_TRUE(windows_meet(
          window, a.reaction[static_cast<std::size_t>(p.joint_force->piece_i)].piece.range, 0));
      EXPECT_TRUE(windows_meet(
          window, b.reaction[static_cast<std::size_t>(p.joint_force->piece_j)].piece.range, 0));
      ++joints;
    }
  }
  std::cout << "[ witness  ] " << GetParam().name << ": " << configs << " configurations, "
            << forces << " forces, " << joints << " joint pairs checked\n";
}

TEST_P(ConfusableStates, NoSignificantCommonForceWhereNoneIsReported) {
  const World& w = world(GetParam());
  const Vec3 eps = eps_of(w.states.force_uncertainty());
  std::set<std::pair<int, int>> force;
  for (const ConfusablePair& p : w.confusable.pairs)
    if (p.force) force.insert({p.i, p.j});
  const std::vector<Vec3> points = grid(w.task);
  const Rational& tau = w.states.observation_tau();
  const int n = static_cast<int>(w.states.states().size());
  long piece_pairs = 0, in_both = 0;
  for (int i = 0; i < n && piece_pairs < kGridPiecePairs; ++i)
    for (int j = i + 1; j < n && piece_pairs < kGridPiecePairs; ++j) {
      if (force.count({i, j})) continue;
      const auto& a = w.states.states()[static_cast<std::size_t>(i)];
      const auto& b = w.states.states()[static_cast<std::size_t>(j)];
      for (std::size_t k = 0; k < a.reaction.size(); ++k)
        for (std::size_t l = 0; l < b.reaction.size(); ++l) {
          if (!windows_meet(a.reaction[k].piece.range, b.reaction[l].piece.range, tau)) continue;
          ++piece_pairs;
          for (const Vec3& g : points) {
            if (!a.force[k].contains(g) || !b.force[l].contains(g)) continue;
            ++in_both;
            ADD_FAILURE() << "states " << i << ", " << j << ": " << to_string(g)
                          << " is significant and in both DGs (LP: "
                          << lp_in_sum(a.reaction[k].cone.generators(), eps, g) << ", "
                          << lp_in_sum(b.reaction[l].cone.generators(), eps, g) << ")";
          }
        }
    }
  std::cout << "[ grid     ] " << GetParam().name << ": " << piece_pairs
            << " pairs of pieces of states not force-confusable, " << points.size()
            << " grid forces outside Cyl each, " << in_both << " in both DGs\n";
}

// The small fixtures: every pair of states is examined, and the larger corpus
// tasks take minutes (under the sanitizers, more).
std::vector<Fixture> small_fixtures() {
  std::vector<Fixture> out;
  for (const Fixture& f : testing_support::split_long(testing_support::fixtures(), false))
    if (f.name == "block_corner" || f.name == "flush_rational") out.push_back(f);
#ifdef FINEPLAN_SANITIZED
  out.resize(1);  // block_corner only: minutes a fixture under the sanitizers
#endif
  return out;
}
INSTANTIATE_TEST_SUITE_P(Corpus, ConfusableStates, ::testing::ValuesIn(small_fixtures()),
                         ParamName());

}  // namespace
}  // namespace fineplan
