// The force observation domain and the estimator (states/observation.h,
// thesis 5.5, STATES.md S12, S14-S16, P7).
//
// 1. DGr ⊕ Ug(0) by its H-representation against CGAL's exact LP
//    "G lambda + s = g, lambda >= 0, |s_i| <= eps_i" on random cones (the
//    degenerate shapes included) and boxes: the same answer on every point.
// 2. Deviated worlds (tests/support/deviated_world.h): a real world drawn
//    within the task's bounds, a real contact configuration in it (a basic
//    contact of a nominal state put on the real geometry at a real orientation
//    inside or near the state's cells), its real contact set by exact
//    classification in the real model, a real reaction (a random nonnegative
//    combination of the real friction-cone edges of every real contact, in the
//    gripper frame, large enough to be significant), the sensor's noise inside
//    Ug and the robot's inside eps_pr, eps_phi_r (a fraction of both on the
//    bounds). The estimate of the observation must list a state with the real
//    contact set: zero misses. Real contact sets that no nominal primary state
//    has are complementary states: counted and reported here (their estimate:
//    tests/complementary_test.cpp). The float build (estimate_float) answers
//    the same observations; its disagreements are counted and printed, and on
//    block_corner (generic geometry) there are none.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "cspace/classify.h"
#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "kernel/task_validate.h"
#include "states/observation.h"
#include "tests/support/cone_lp.h"
#include "tests/support/deviated_world.h"
#include "tests/support/fixtures.h"
#include "tests/support/rationals.h"
#include "tests/support/state_draws.h"

#include "tests/support/sanitized.h"

namespace fineplan {
namespace {

using testing_support::Fixture;
using testing_support::frac;
using testing_support::lp_in_sum;
using testing_support::ParamName;
using testing_support::Sampler;

#ifdef FINEPLAN_SANITIZED
constexpr int kWorlds = 3, kDrawsPerWorld = 40;
#else
constexpr int kWorlds = 12, kDrawsPerWorld = 150;
#endif

Vec3 vec(long a, long b, long c) {
  return {Rational(a), Rational(b), Rational(c)};
}

TEST(ForceDomain, MinkowskiSumOfConeAndBoxAgreesWithTheLinearProgram) {
  std::mt19937_64 rng(77);
  std::uniform_int_distribution<long> d(-4, 4), e(0, 3), count(0, 5);
  long inside = 0, outside = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Vec3> gens;
    const long n = count(rng);
    for (long i = 0; i < n; ++i) {
      Vec3 g = vec(d(rng), d(rng), d(rng));
      if (trial % 3 == 0) g[2] = 0;  // planar cones
      gens.push_back(g);
    }
    if (trial % 7 == 0 && !gens.empty()) gens.push_back(negate3(gens.front()));  // a line
    const Vec3 eps = vec(e(rng), e(rng), e(rng));
    ForceUncertainty u;
    u.eps_fx = eps[0];
    u.eps_fy = eps[1];
    u.eps_ftau = eps[2];
    const Cone cone = Cone::from_generators(gens);
    const ForceDomain dom = force_domain(cone, u);
    for (int k = 0; k < 40; ++k) {
      const Vec3 g = vec(3 * d(rng), 3 * d(rng), 3 * d(rng));
      const bool in = dom.contains(g);
      ASSERT_EQ(in, lp_in_sum(cone.generators(), eps, g))
          << "trial " << trial << ", g = " << to_string(g) << ", eps = " << to_string(eps);
      (in ? inside : outside) += 1;
    }
  }
  std::cout << "[ force    ] " << inside << " inside, " << outside
            << " outside cone ⊕ box, each checked by the LP\n";
  EXPECT_GT(inside, 1000);
  EXPECT_GT(outside, 1000);
}

TEST(ForceDomain, Threshold) {
  Task t = parse_task(default_task_text(), "default");
  // H_f = 1/2 N, H_tau = 10 N mm, rho = 50: tau / rho = 1/5 at the threshold.
  t.uncertainty.force_threshold = {frac(1, 2), Rational(10)};
  t.rho = 50;
  EXPECT_FALSE(significant(t, {frac(3, 10), frac(4, 10), frac(1, 5)}));  // on the cylinder
  EXPECT_TRUE(significant(t, {frac(3, 10), frac(41, 100), 0}));
  EXPECT_TRUE(significant(t, {0, 0, frac(21, 100)}));   // torque only (A16: or)
  EXPECT_TRUE(significant(t, {0, 0, frac(-21, 100)}));  // |tau|
  t.uncertainty.force = {frac(3, 10), frac(4, 10), Rational(10)};
  EXPECT_TRUE(box_inside_threshold(t));
  t.uncertainty.force = {frac(3, 10), frac(41, 100), Rational(10)};
  EXPECT_FALSE(box_inside_threshold(t));
}

// ---------------------------------------------------------------------------
// Deviated worlds.

using testing_support::draw_t;
using testing_support::in_window;
using testing_support::orientation_of;

struct Counts {
  long draws = 0, real_contacts = 0, significant = 0, found = 0, misses = 0, complementary = 0;
  long candidates = 0;  // summed sizes of the candidate sets
  // The float build (StateModel::estimate_float) on the same observations:
  // candidate sets that differ (a state missing, a state extra), and
  // different significance or free_possible answers.
  long float_differ = 0, float_missing = 0, float_extra = 0, float_flags = 0;
};

class Estimate : public ::testing::TestWithParam<Fixture> {};

TEST_P(Estimate, TheRealContactSetIsAmongTheCandidates) {
  const Task task = testing_support::with_tolerances(load_task(GetParam().task.string()));
  const ContactModel model(task);
  const Topology topo = topology(model);
  const StateModel states(model, topo);
  const auto b = testing_support::deviation_bounds(task);
  Sampler s(std::hash<std::string>{}(GetParam().name) ^ 0x5eedULL);
  std::set<std::vector<int>> primary_sets;
  for (const PrimaryState& ps : topo.states.states) primary_sets.insert(ps.contacts);
  const Rational& mu = task.friction;
  const Rational& rho = task.rho;
  const Rational reach = testing_support::tan_half_below(b.eps_phi_g_deg + b.eps_phi_r_deg + 1);
  Counts n;
  for (int world = 0; world < kWorlds; ++world) {
    const auto dev = draw_deviation(task, b, s, s.chance(2) ? 0 : (s.chance(2) ? 1 : -1));
    const Task real_task = deviated_task(task, dev);
    try {  // deviated static objects that overlap are not a valid world
      validate(real_task, SourceMap{});
    } catch (const TaskError&) {
      continue;
    }
    const ContactModel real(real_task);
    for (int k = 0; k < kDrawsPerWorld; ++k) {
      const PrimaryState& e = topo.states.states[static_cast<std::size_t>(
          s.below(static_cast<long>(topo.states.states.size())))];
      const std::vector<StatePiece> pieces = state_pieces(topo, e.id);
      const StatePiece& piece =
          pieces[static_cast<std::size_t>(s.below(static_cast<long>(pieces.size())))];
      Orientation phi_r;
      if (piece.cell >= 0) {
        phi_r = Orientation::from_t(
            draw_t(topo.sweep.cells[static_cast<std::size_t>(piece.cell)], s, reach));
      } else {
        phi_r = orientation_of(piece.range.from);
      }
      if (!in_window(task, phi_r)) continue;
      const int h =
          e.contacts[static_cast<std::size_t>(s.below(static_cast<long>(e.contacts.size())))];
      const BasicContact& c = real.contacts()[static_cast<std::size_t>(h)];
      const Turn r = Turn::of(phi_r);
      const Point2 p = testing_support::contact_position(c, real_task, r, s.unit());
      ++n.draws;
      const Classification real_class = classify<ExactPolicy>(real, p.x, p.y, phi_r);
      if (real_class.kind != ConfigClass::Contact) continue;
      ++n.real_contacts;
      // The real reaction: a nonnegative combination of the real edges.
      Vec3 g{0, 0, 0};
      for (int id : real_class.contacts) {
        const auto edges = gripper_friction_edges(
            real, real.contacts()[static_cast<std::size_t>(id)], p.x, p.y, phi_r, mu, rho);
        for (const Vec3& edge : edges) {
          const Rational w = s.unit();
          for (std::size_t i = 0; i < 3; ++i) g[i] += w * edge[i];
        }
      }
      if (sgn(g[0]) == 0 && sgn(g[1]) == 0 && sgn(g[2]) == 0) {
        const auto edges = gripper_friction_edges(
            real, real.contacts()[static_cast<std::size_t>(real_class.contacts.front())], p.x, p.y,
            phi_r, mu, rho);
        g = edges[0];
      }
      // Scaled up until the smallest significant size is passed with room for
      // the noise, then the sensor's noise: a point of the box Ug.
      const ForceUncertainty& fu = states.force_uncertainty();
      const Rational need = task.uncertainty.force_threshold[0] + fu.eps_fx + fu.eps_fy + 1;
      const Rational size2 = g[0] * g[0] + g[1] * g[1];
      Rational scale = 1;
      while (scale * scale * size2 <= need * need &&
             abs(g[2]) * scale * rho <= task.uncertainty.force_threshold[1] + fu.eps_tau + 1)
        scale *= 2;
      const Vec3 noise{fu.eps_fx * s.signed_unit(), fu.eps_fy * s.signed_unit(),
                       fu.eps_ftau * s.signed_unit()};
      const Vec3 g_o{g[0] * scale + noise[0], g[1] * scale + noise[1], g[2] * scale + noise[2]};
      const Point2 dp = s.in_disc(b.eps_pr);
      const Orientation phi_o = orientation_of(r.turned(s.within_degrees(b.eps_phi_r_deg)));
      if (!in_window(task, phi_o)) continue;
      const auto est = states.estimate(p.x + dp.x, p.y + dp.y, phi_o, g_o);
      ASSERT_TRUE(est.significant);
      {
        const auto fl = states.estimate_float(p.x + dp.x, p.y + dp.y, phi_o, g_o);
        std::vector<int> missing, extra;
        std::set_difference(est.candidates.begin(), est.candidates.end(), fl.candidates.begin(),
                            fl.candidates.end(), std::back_inserter(missing));
        std::set_difference(fl.candidates.begin(), fl.candidates.end(), est.candidates.begin(),
                            est.candidates.end(), std::back_inserter(extra));
        n.float_differ += missing.empty() && extra.empty() ? 0 : 1;
        n.float_missing += static_cast<long>(missing.size());
        n.float_extra += static_cast<long>(extra.size());
        n.float_flags +=
            fl.significant != est.significant || fl.free_possible != est.free_possible ? 1 : 0;
      }
      ++n.significant;
      n.candidates += static_cast<long>(est.candidates.size());
      if (!primary_sets.count(real_class.contacts)) {
        ++n.complementary;
        continue;
      }
      bool found = false;
      for (int id : est.candidates)
        found = found ||
                topo.states.states[static_cast<std::size_t>(id)].contacts == real_class.contacts;
      if (found) {
        ++n.found;
      } else {
        ++n.misses;
        std::string names;
        for (int id : real_class.contacts)
          names += " " + model.contacts()[static_cast<std::size_t>(id)].name;
        ADD_FAILURE() << "miss: real contacts" << names << " at (" << to_string(p.x) << ", "
                      << to_string(p.y) << ", t=" << phi_r.t_string() << "), g_o " << to_string(g_o)
                      << "; config observable in " <<
            [&] {
              std::string out;
              for (const PrimaryState& ps : topo.states.states)
                if (ps.contacts == real_class.contacts)
                  out +=
                      std::to_string(ps.id) + ":" +
                      (states.config_observable(ps.id, p.x + dp.x, p.y + dp.y, phi_o) ? "C" : "-") +
                      (states.force_observable(ps.id, phi_o, g_o) ? "G " : "- ");
              return out;
            }() << "\n"
                      << testing_support::deviation_string(task, dev);
      }
    }
  }
  std::cout << "[ estimate ] " << GetParam().name << ": " << n.draws << " draws, "
            << n.real_contacts << " real contacts, " << n.found
            << " found among the candidates (mean "
            << (n.significant
                    ? static_cast<double>(n.candidates) / static_cast<double>(n.significant)
                    : 0.0)
            << " candidates), " << n.misses << " misses, " << n.complementary
            << " real contact sets of no primary state (complementary: complementary_test)\n";
  std::cout << "[ estimate ] " << GetParam().name << ": float build: " << n.float_differ << " of "
            << n.significant << " candidate sets differ (" << n.float_missing << " states missing, "
            << n.float_extra << " extra), " << n.float_flags << " other answers differ\n";
  RecordProperty("float_differ", static_cast<int>(n.float_differ));
  RecordProperty("float_missing", static_cast<int>(n.float_missing));
  RecordProperty("float_extra", static_cast<int>(n.float_extra));
  // Generic geometry: the float build agrees on every observation drawn.
  if (GetParam().name == "block_corner") {
    EXPECT_EQ(n.float_differ + n.float_flags, 0);
  }
  EXPECT_EQ(n.misses, 0);
  EXPECT_GT(n.found, 0);
}

// The small corpus fixtures and the S1 fixtures (figs 5.1-5.4, their own
// uncertainty blocks).
std::vector<Fixture> estimate_fixtures() {
  std::vector<Fixture> all = testing_support::split_long(testing_support::fixtures(), false);
  for (const Fixture& f : testing_support::s1_fixtures()) all.push_back(f);
  return all;
}
INSTANTIATE_TEST_SUITE_P(Corpus, Estimate, ::testing::ValuesIn(estimate_fixtures()), ParamName());

}  // namespace
}  // namespace fineplan
