// The operator sets (states/operators.h, STATES.md S17-S21):
//  - split_range covers a range with sub-ranges of the asked width;
//  - group B's phase 2 (the nearest point of a cone in the metric of the
//    velocity ellipsoid) agrees with CGAL's exact quadratic-programming solver
//    on random cones, directions and errors;
//  - deviated worlds: at real contact configurations, with the real normals
//    and friction cones computed exactly, every direction whose real outcome
//    is to stay (the applied force balanced by the real reaction cone), to
//    lose contact (positive along every real C-surface normal), or to reach or
//    leave a contiguous contact set (the frictionless damped motion, t
//    projected on the tangent space of the kept contacts, computed directly;
//    at a vertex on a vertex, the rate of each kept contact's along
//    coordinate from its own form, decision 0024) is in the model's set, in phase 1 and, with a
//    velocity of the ellipsoid in its place, in phase 2. Zero misses.
#include <CGAL/Gmpq.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "kernel/task_validate.h"
#include "states/observation.h"
#include "states/operators.h"
#include "states/wrench.h"
#include "tests/support/deviated_world.h"
#include "tests/support/fixtures.h"
#include "tests/support/state_draws.h"

#include "tests/support/sanitized.h"

namespace fineplan {
namespace {

using testing_support::Fixture;
using testing_support::frac;
using testing_support::ParamName;
using testing_support::Sampler;

#ifdef FINEPLAN_SANITIZED
constexpr int kWorlds = 2, kDrawsPerWorld = 30, kDirections = 6, kFloatGrid = 1, kFloatDepth = 2;
#else
constexpr int kWorlds = 8, kDrawsPerWorld = 100, kDirections = 12, kFloatGrid = 3, kFloatDepth = 3;
#endif

TEST(SplitRange, SubRangesAreContiguousNarrowAndCoverTheRange) {
  const Rational step(1, 8);
  const double width = 2 * std::atan(0.125);
  const TurnRange whole{{}, {}, true};
  std::vector<TurnRange> subs = split_range(whole, step);
  double total = 0;
  for (std::size_t i = 0; i < subs.size(); ++i) {
    double e = subs[i].to.radians() - subs[i].from.radians();
    if (e < 0) e += 2 * std::numbers::pi;
    EXPECT_LE(e, width + 1e-12);
    total += e;
    if (i > 0) {
      EXPECT_EQ(subs[i].from.cos(), subs[i - 1].to.cos());
    }
  }
  EXPECT_NEAR(total, 2 * std::numbers::pi, 1e-9);
  // 100 degrees from -20 degrees.
  const TurnRange r{Turn::of(Orientation::from_degrees(Rational(-20))),
                    Turn::of(Orientation::from_degrees(Rational(80))), false};
  subs = split_range(r, step);
  ASSERT_EQ(subs.size(), 8U);  // 100 / 14.25 -> 8 sub-ranges
  // The ends moved outward (to short rationals) by at most 2e-6 rad.
  EXPECT_TRUE(turn_in(subs.front(), r.from));
  EXPECT_TRUE(turn_in(subs.back(), r.to));
  EXPECT_LT(r.from.radians() - subs.front().from.radians(), 3e-6);
  EXPECT_LT(subs.back().to.radians() - r.to.radians(), 3e-6);
  // An event: one sub-range.
  EXPECT_EQ(split_range({r.from, r.from, false}, step).size(), 1U);
}

// min over lambda >= 0 of sum_i (-(G lambda)_i - t_i)^2 / p_i^2 <= |t|^2, by
// CGAL's exact QP solver (Gmpq): the independent check of
// some_velocity_balanced.
bool qp_balanced(const std::vector<Vec3>& gens, const Vec3& t, const VelocityUncertainty& p) {
  using Program = CGAL::Quadratic_program<CGAL::Gmpq>;
  Program qp(CGAL::SMALLER, true, 0, false, 0);
  const Vec3 w{1 / (p.p_x * p.p_x), 1 / (p.p_y * p.p_y), 1 / (p.p_q * p.p_q)};
  auto q = [](const Rational& r) { return CGAL::Gmpq(r.get_mpq_t()); };
  const int n = static_cast<int>(gens.size());
  auto g = [&](int j, int i) {
    return gens[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)];
  };
  // objective: lambda^T (G^T W G) lambda + 2 (G^T W t)^T lambda + t^T W t
  for (int a = 0; a < n; ++a) {
    Rational c = 0;
    for (int i = 0; i < 3; ++i)
      c += 2 * g(a, i) * w[static_cast<std::size_t>(i)] * t[static_cast<std::size_t>(i)];
    qp.set_c(a, q(c));
    for (int b = 0; b <= a; ++b) {
      Rational d = 0;
      for (int i = 0; i < 3; ++i) d += g(a, i) * w[static_cast<std::size_t>(i)] * g(b, i);
      qp.set_d(a, b, q(2 * d));
    }
  }
  Rational c0 = 0;
  for (int i = 0; i < 3; ++i)
    c0 += w[static_cast<std::size_t>(i)] * t[static_cast<std::size_t>(i)] *
          t[static_cast<std::size_t>(i)];
  qp.set_c0(q(c0));
  const auto s = CGAL::solve_quadratic_program(qp, CGAL::Gmpq());
  EXPECT_TRUE(s.is_optimal());
  const auto v = s.objective_value();
  const Rational value(Rational(v.numerator().mpq()) / Rational(v.denominator().mpq()));
  return value <= dot3(t, t);
}

TEST(GroupB, PhaseTwoAgreesWithTheQuadraticProgram) {
  std::mt19937_64 rng(2024);
  std::uniform_int_distribution<long> d(-5, 5), count(1, 6), pe(1, 6);
  long in = 0, out = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Vec3> gens;
    const long n = count(rng);
    for (long i = 0; i < n; ++i)
      gens.push_back({Rational(d(rng)), Rational(d(rng)), Rational(d(rng))});
    if (trial % 5 == 0) gens.push_back(negate3(gens.front()));  // a line
    const Cone cone = Cone::from_generators(gens);
    if (cone.is_zero()) continue;
    VelocityUncertainty p{frac(pe(rng), 10), frac(pe(rng), 10), frac(pe(rng), 10)};
    for (int k = 0; k < 20; ++k) {
      const Vec3 t{Rational(d(rng)), Rational(d(rng)), Rational(d(rng))};
      if (sgn(t[0]) == 0 && sgn(t[1]) == 0 && sgn(t[2]) == 0) continue;
      const bool ours = some_velocity_balanced(cone, t, p);
      ASSERT_EQ(ours, qp_balanced(cone.generators(), t, p))
          << "trial " << trial << ", t = " << to_string(t);
      (ours ? in : out) += 1;
    }
  }
  std::cout << "[ group B  ] phase 2: " << in << " in, " << out << " out, each checked by the QP\n";
  EXPECT_GT(in, 300);
  EXPECT_GT(out, 300);
}

// The default task's operator sets, built once for the tests below (lazily,
// state by state), and its goal state (50, 25, 0).
struct DefaultTask {
  Task task = parse_task(default_task_text(), "default");
  ContactModel model{task};
  Topology topo = topology(model);
  StateModel states{model, topo};
  OperatorModel ops{model, topo, states.cur()};
  int goal = locate(model, topo, Rational(50), Rational(25), Orientation::from_t(0)).state;
};

const DefaultTask& default_task() {
  static const DefaultTask d;
  return d;
}

TEST(OutcomeSphere, EveryDirectionOfATriangleHasItsOutcomesInTheLabel) {
  // The default task's goal state and its neighbours: the label of a triangle
  // holds the phase-2 outcomes of its vertices and of positive combinations of
  // them (exact membership, an independent path: OperatorModel::outcomes).
  const DefaultTask& d = default_task();
  const OperatorModel& ops = d.ops;
  const int goal = d.goal;
  ASSERT_GE(goal, 0);
  std::mt19937_64 rng(66);
  std::uniform_int_distribution<long> w(0, 4);
  std::set<std::vector<int>> labels;
  for (int state : {goal, 17, 40}) {
    const std::vector<SphereTriangle> tris = outcome_sphere(ops, state, 2);
    ASSERT_EQ(tris.size(), 8U * 16U);
    long checked = 0;
    for (const SphereTriangle& t : tris) {
      auto within = [&](const Outcomes& o) {
        if (o.self && !t.possible.self) return false;
        if (o.free && !t.possible.free) return false;
        return std::includes(t.possible.states.begin(), t.possible.states.end(), o.states.begin(),
                             o.states.end());
      };
      std::vector<Vec3> dirs(t.vertices.begin(), t.vertices.end());
      for (int k = 0; k < 3; ++k) {
        const long a = w(rng) + 1, b = w(rng), c = w(rng);
        dirs.push_back({a * t.vertices[0][0] + b * t.vertices[1][0] + c * t.vertices[2][0],
                        a * t.vertices[0][1] + b * t.vertices[1][1] + c * t.vertices[2][1],
                        a * t.vertices[0][2] + b * t.vertices[1][2] + c * t.vertices[2][2]});
      }
      for (const Vec3& d : dirs) {
        ASSERT_TRUE(within(ops.outcomes(state, d, Phase::Two)))
            << "state " << state << ", direction " << to_string(d);
        ++checked;
      }
      std::vector<int> l = t.possible.states;
      l.push_back(t.possible.self ? -2 : -3);
      l.push_back(t.possible.free ? -1 : -4);
      labels.insert(l);
    }
    EXPECT_EQ(checked, 128 * 6);
  }
  // At the goal, pushing into the corner and pulling away differ.
  EXPECT_GE(labels.size(), 3U);
}

TEST(FloatBuild, OutcomesAgreeWithTheExactOnesOrAreCounted) {
  // OperatorModel::outcomes_float (the float build) against outcomes on the
  // default task's goal state and its contiguous states, both phases, every
  // direction with integer components in [-3, 3] and the vertices of the
  // outcome sphere's triangles of depth 3 ([-1, 1] and depth 2 under the
  // sanitizers; exact, many on facets of the
  // cones). Disagreements are counted and printed. Phase 1 on the integer
  // directions must agree: its tests are signs of dot products of small
  // integers with the cones' primitive integer vectors, exact in double
  // while those stay below 2^50; phase 2 rounds square roots and quotients,
  // and an exact tie (the ellipsoid E(t) touching a cone) can go either way.
  const DefaultTask& d = default_task();
  const OperatorModel& ops = d.ops;
  const int goal = d.goal;
  ASSERT_GE(goal, 0);
  std::vector<int> ids{goal};
  for (int n : d.topo.states.graph.neighbours(goal)) ids.push_back(n);
  std::vector<Vec3> grid, sphere;
  for (int x = -kFloatGrid; x <= kFloatGrid; ++x)
    for (int y = -kFloatGrid; y <= kFloatGrid; ++y)
      for (int q = -kFloatGrid; q <= kFloatGrid; ++q)
        if (x != 0 || y != 0 || q != 0) grid.push_back({Rational(x), Rational(y), Rational(q)});
  for (const SphereTriangle& t : outcome_sphere(ops, goal, kFloatDepth))
    sphere.insert(sphere.end(), t.vertices.begin(), t.vertices.end());
  long queries = 0;
  long wrong[2][2] = {{0, 0}, {0, 0}};  // [phase][grid, sphere]
  for (int id : ids)
    for (Phase phase : {Phase::One, Phase::Two})
      for (const auto* dirs : {&grid, &sphere})
        for (const Vec3& t : *dirs) {
          const Outcomes e = ops.outcomes(id, t, phase), f = ops.outcomes_float(id, t, phase);
          ++queries;
          if (e.self == f.self && e.free == f.free && e.states == f.states) continue;
          const int ph = phase == Phase::One ? 0 : 1;
          ++wrong[ph][dirs == &grid ? 0 : 1];
          if (ph == 0 && dirs == &grid)
            ADD_FAILURE() << "state " << id << ", t = " << to_string(t)
                          << ", phase 1: the float build differs: self " << e.self << "/" << f.self
                          << ", free " << e.free << "/" << f.free << ", states "
                          << testing::PrintToString(e.states) << "/"
                          << testing::PrintToString(f.states);
        }
  std::cout << "[ float    ] outcomes of " << ids.size() << " states: " << queries
            << " queries; the float build differs in phase 1 on " << wrong[0][0]
            << " integer directions and " << wrong[0][1] << " sphere vertices, in phase 2 on "
            << wrong[1][0] << " and " << wrong[1][1] << "\n";
  RecordProperty("queries", static_cast<int>(queries));
  RecordProperty("phase2_wrong", static_cast<int>(wrong[1][0] + wrong[1][1]));
  RecordProperty("sphere_wrong", static_cast<int>(wrong[0][1] + wrong[1][1]));
  EXPECT_GT(queries, 500);
}

TEST(FloatBuild, TriangleLabelsAgreeWithTheExactOnesOrAreCounted) {
  // OperatorModel::triangle_outcomes_float (the labels of `fineplan-float
  // plan`) against triangle_outcomes on every state of the default task, on
  // the triangles of depth 2 (1, and the goal's state and its neighbours,
  // under the sanitizers). Disagreements are
  // counted, split into the float label missing an exact outcome (unsound)
  // and holding one more (loose). The sets are the same and only the
  // three-vertex tests run in double, so they are rare: a vertex on a facet
  // of a cone, or a square root at a tie.
  const DefaultTask& d = default_task();
  const OperatorModel& ops = d.ops;
#ifdef FINEPLAN_SANITIZED
  const int depth = 1;
#else
  const int depth = 2;
#endif
  const auto tris = sphere_triangles(depth);
  long labels = 0, missing = 0, extra = 0;
  auto has = [](const Outcomes& o, const Outcomes& in) {
    return (!o.self || in.self) && (!o.free || in.free) &&
           std::includes(in.states.begin(), in.states.end(), o.states.begin(), o.states.end());
  };
  std::vector<int> ids;
#ifdef FINEPLAN_SANITIZED
  // The goal state and its contiguous states only (minutes under ASan).
  ids.push_back(d.goal);
  for (int n : d.topo.states.graph.neighbours(d.goal)) ids.push_back(n);
#else
  for (int s = 0; s < ops.size(); ++s) ids.push_back(s);
#endif
  for (int s : ids)
    for (const auto& tri : tris) {
      const Outcomes e = triangle_outcomes(ops, s, tri), f = ops.triangle_outcomes_float(s, tri);
      ++labels;
      if (!has(e, f)) ++missing;
      if (!has(f, e)) ++extra;
    }
  std::cout << "[ float    ] triangle labels of " << ids.size() << " states at depth " << depth
            << ": " << labels << " labels; the float build misses an exact outcome in " << missing
            << " and adds one in " << extra << "\n";
  RecordProperty("labels", static_cast<int>(labels));
  RecordProperty("missing", static_cast<int>(missing));
  RecordProperty("extra", static_cast<int>(extra));
  EXPECT_EQ(labels, static_cast<long>(ids.size()) * static_cast<long>(tris.size()));
}

// ---------------------------------------------------------------------------
// Deviated worlds.

// P_T t for T = the orthogonal complement of span(kept): by Gram-Schmidt
// (exact), the independent check of the cross-product generators.
Vec3 project(const Vec3& t, const std::vector<Vec3>& kept) {
  std::vector<Vec3> basis;
  for (Vec3 v : kept) {
    for (const Vec3& b : basis) {
      const Rational k = dot3(v, b) / dot3(b, b);
      for (std::size_t i = 0; i < 3; ++i) v[i] -= k * b[i];
    }
    if (sgn(dot3(v, v)) != 0) basis.push_back(v);
  }
  Vec3 p = t;
  for (const Vec3& b : basis) {
    const Rational k = dot3(p, b) / dot3(b, b);
    for (std::size_t i = 0; i < 3; ++i) p[i] -= k * b[i];
  }
  return p;
}

// For a contact of a real configuration whose contact point is at an end of
// its edge (the along coordinate exactly 0 or the edge's length^2: a vertex on
// a vertex), the gradient of along in (x, y, q = rho phi) from the contact's
// own form (cspace/c_surface.h), signed so that a positive <toward, v> moves
// the point to that end: the independent reading of the along condition (the
// model bounds W_z(w) over deviations instead). nullopt inside the edge.
std::optional<Vec3> toward_end(const BasicContact& c, const testing_support::RealDraw& d,
                               const Rational& rho) {
  const Rational value = evaluate(c.along.exact, d.x, d.y, d.phi.cos(), d.phi.sin());
  const int end = sgn(value) == 0 ? -1 : (value == c.length2 ? 1 : 0);
  if (end == 0) return std::nullopt;
  const Vec3 g = form_gradient(c.along.exact, d.x, d.y, d.phi, rho);
  const Rational k(end);
  return Vec3{k * g[0], k * g[1], k * g[2]};
}

// A velocity of E(t): V = t + diag(p) w with |w| <= |t| (checked exactly).
std::optional<Vec3> velocity_of(const Vec3& t, const VelocityUncertainty& p, Sampler& s) {
  const Rational tt = dot3(t, t);
  const Rational a = abs(t[0]) + abs(t[1]) + abs(t[2]);
  const Vec3 w{a * s.signed_unit() / 2, a * s.signed_unit() / 2, a * s.signed_unit() / 2};
  if (dot3(w, w) > tt) return std::nullopt;
  return Vec3{t[0] + p.p_x * w[0], t[1] + p.p_y * w[1], t[2] + p.p_q * w[2]};
}

// For a velocity V with a real outcome, a commanded t whose ellipsoid holds V:
// t = V - diag(p) w, kept when sum (V_i - t_i)^2 / p_i^2 = |w|^2 <= |t|^2.
std::optional<Vec3> command_for(const Vec3& v, const VelocityUncertainty& p, Sampler& s) {
  const Rational a = abs(v[0]) + abs(v[1]) + abs(v[2]);
  const Vec3 w{a * s.signed_unit() / 4, a * s.signed_unit() / 4, a * s.signed_unit() / 4};
  const Vec3 t{v[0] - p.p_x * w[0], v[1] - p.p_y * w[1], v[2] - p.p_q * w[2]};
  if (sgn(t[0]) == 0 && sgn(t[1]) == 0 && sgn(t[2]) == 0) return std::nullopt;
  if (dot3(w, w) > dot3(t, t)) return std::nullopt;
  return t;
}

struct Counts {
  long real_contacts = 0, stay = 0, free = 0, approach = 0, leave = 0, phase2 = 0, misses = 0;
  long along = 0;  // transitions decided by the along condition (a vertex on a vertex)
};

class Operators : public ::testing::TestWithParam<Fixture> {};

TEST_P(Operators, EveryRealOutcomeIsListed) {
  const Task task = testing_support::with_tolerances(load_task(GetParam().task.string()));
  const ContactModel model(task);
  const Topology topo = topology(model);
  const StateModel states(model, topo);
  const OperatorModel ops(model, topo, states.cur());
  const VelocityUncertainty& p = ops.velocity();
  const auto b = testing_support::deviation_bounds(task);
  Sampler s(std::hash<std::string>{}(GetParam().name) ^ 0x0be7a7ULL);
  const Rational& mu = task.friction;
  const Rational& rho = task.rho;
  const Rational reach = testing_support::tan_half_below(b.eps_phi_g_deg + b.eps_phi_r_deg + 1);
  Counts n;
  auto with_set = [&](const std::vector<int>& contacts) {
    std::vector<int> out;
    for (const PrimaryState& ps : topo.states.states)
      if (ps.contacts == contacts) out.push_back(ps.id);
    return out;
  };
  auto miss = [&](const std::string& what, const std::vector<int>& contacts,
                  const testing_support::RealDraw& d, const Vec3& t) {
    ++n.misses;
    std::string names;
    for (int id : contacts) names += " " + model.contacts()[static_cast<std::size_t>(id)].name;
    ADD_FAILURE() << what << ": real contacts" << names << " at (" << to_string(d.x) << ", "
                  << to_string(d.y) << ", t=" << d.phi.t_string() << "), t = " << to_string(t);
  };
  testing_support::for_each_world(
      task, b, s, kWorlds, [&](const Task& real_task, const ContactModel& real) {
        for (int k = 0; k < kDrawsPerWorld; ++k) {
          const auto d = testing_support::draw_real(topo, task, real, real_task, s, reach);
          if (!d || d->real.kind != ConfigClass::Contact) continue;
          const std::vector<int>& cb = d->real.contacts;
          const std::vector<int> here = with_set(cb);
          if (here.empty()) continue;  // complementary: no primary state
          ++n.real_contacts;
          const testing_support::RealContacts rc =
              testing_support::real_contacts(real, cb, *d, mu, rho);
          for (int j = 0; j < kDirections; ++j) {
            // Stay: -t a nonnegative combination of the real friction edges.
            Vec3 r{0, 0, 0};
            for (const auto& e : rc.fc)
              for (const Vec3& edge : e) {
                const Rational w = s.unit();
                for (std::size_t i = 0; i < 3; ++i) r[i] += w * edge[i];
              }
            if (sgn(dot3(r, r)) != 0) {
              const Vec3 t = negate3(r);
              ++n.stay;
              bool one = false;
              for (int id : here) one = one || ops.stays(id, t, Phase::One);
              if (!one) miss("stay, phase 1", cb, *d, t);
              if (auto t2 = command_for(t, p, s)) {
                ++n.phase2;
                bool two = false;
                for (int id : here) two = two || ops.stays(id, *t2, Phase::Two);
                if (!two) miss("stay, phase 2 (t2 " + to_string(*t2) + ")", cb, *d, t);
              }
            }
            // A random direction: free, and the transitions of the real motion.
            const Vec3 t{s.signed_unit() * 4 - 1 + s.unit(), s.signed_unit() * 4,
                         s.signed_unit() * 4};
            if (sgn(dot3(t, t)) == 0) continue;
            const bool frees = std::all_of(rc.normals.begin(), rc.normals.end(),
                                           [&](const Vec3& nh) { return sgn(dot3(t, nh)) > 0; });
            if (frees) {
              ++n.free;
              bool one = false;
              for (int id : here) one = one || ops.frees(id, t, Phase::One);
              if (!one) miss("free, phase 1", cb, *d, t);
              if (auto t2 = command_for(t, p, s)) {
                ++n.phase2;
                bool two = false;
                for (int id : here) two = two || ops.frees(id, *t2, Phase::Two);
                if (!two) miss("free, phase 2", cb, *d, *t2);
              }
            }
            // Transitions between this contact set (upper) and every smaller one
            // of a primary state (lower), with the real normals.
            for (const PrimaryState& lower : topo.states.states) {
              const std::vector<int>& kc = lower.contacts;
              auto in = [](const std::vector<int>& v, int x) {
                return std::find(v.begin(), v.end(), x) != v.end();
              };
              if (kc.size() >= cb.size() ||
                  !std::all_of(kc.begin(), kc.end(), [&](int x) { return in(cb, x); }))
                continue;
              std::vector<Vec3> kept, made, ending;
              for (std::size_t i = 0; i < cb.size(); ++i) {
                (in(kc, cb[i]) ? kept : made).push_back(rc.normals[i]);
                if (!in(kc, cb[i])) continue;
                if (auto w = toward_end(real.contacts()[static_cast<std::size_t>(cb[i])], *d, rho))
                  ending.push_back(*w);
              }
              const Vec3 pt = project(t, kept);
              bool approach = false, leave = false;
              if (ending.empty()) {
                approach = std::any_of(made.begin(), made.end(),
                                       [&](const Vec3& nh) { return sgn(dot3(pt, nh)) < 0; });
                leave = std::all_of(made.begin(), made.end(),
                                    [&](const Vec3& nh) { return sgn(dot3(pt, nh)) > 0; });
              } else {
                // A kept contact at an end of its edge (a vertex on a vertex):
                // the motion comes from the lower set only if every such point
                // was inside its edge just before (moving toward its end), and
                // goes to it only if every one moves back inside. To first
                // order, strictly (a zero rate decides nothing).
                approach = std::all_of(ending.begin(), ending.end(),
                                       [&](const Vec3& w) { return sgn(dot3(pt, w)) > 0; });
                leave = std::all_of(ending.begin(), ending.end(),
                                    [&](const Vec3& w) { return sgn(dot3(pt, w)) < 0; });
                ++n.along;
              }
              auto listed = [&](int from, const std::vector<int>& to_states, const Vec3& dir,
                                Phase phase) {
                for (const Transition& tr : ops.state(from).transitions)
                  if (std::find(to_states.begin(), to_states.end(), tr.to) != to_states.end() &&
                      ops.moves(tr, dir, phase))
                    return true;
                return false;
              };
              const std::vector<int> lowers = with_set(kc);
              if (approach) {
                ++n.approach;
                bool one = false;
                for (int id : lowers) one = one || listed(id, here, t, Phase::One);
                if (!one)
                  miss("approach from " + std::to_string(lower.id) + ", phase 1", cb, *d, t);
              }
              if (leave) {
                ++n.leave;
                bool one = false;
                for (int id : here) one = one || listed(id, lowers, t, Phase::One);
                if (!one) miss("leave to " + std::to_string(lower.id) + ", phase 1", cb, *d, t);
              }
            }
          }
          // Phase 2 of a real free motion from a velocity of the ellipsoid.
          if (auto v = velocity_of({Rational(1), Rational(0), Rational(0)}, p, s)) {
            const bool frees = std::all_of(rc.normals.begin(), rc.normals.end(),
                                           [&](const Vec3& nh) { return sgn(dot3(*v, nh)) > 0; });
            bool two = false;
            for (int id : here) two = two || ops.frees(id, {Rational(1), 0, 0}, Phase::Two);
            if (frees && !two) miss("free (velocity of E(t)), phase 2", cb, *d, *v);
          }
        }
      });
  const OperatorModel::Stats& built = ops.stats();
  std::cout << "[ operators] " << GetParam().name << ": " << built.pieces << " pieces, "
            << built.transitions << " transitions (" << built.degenerate << " degenerate); "
            << n.real_contacts << " real contacts, " << n.stay << " stay, " << n.free << " free, "
            << n.approach << " approach, " << n.leave << " leave (" << n.along
            << " pairs at a vertex on a vertex), " << n.phase2 << " phase-2 draws, " << n.misses
            << " misses\n";
  EXPECT_EQ(n.misses, 0);
  EXPECT_GT(n.real_contacts, 0);
  EXPECT_GT(n.stay, 0);
  RecordProperty("along", static_cast<int>(n.along));
}

// Under the sanitizers (ten minutes for a corpus task): the default task only.
// The operator sets of the three fixtures with the most states take 2-4 min
// each here (release): they run on demand, under "Long/" (`ctest --preset
// long`), like the brute forces of the largest fixtures.
bool long_for_operators(const Fixture& f) {
  return f.name == "two_static_objects" || f.name == "u_shaped_part" ||
         f.name == "touching_statics";
}

std::vector<Fixture> operator_fixtures(bool on_demand) {
  std::vector<Fixture> out;
  for (const Fixture& f : testing_support::split_long(testing_support::fixtures(), false))
    if (long_for_operators(f) == on_demand) out.push_back(f);
  if (!on_demand)
    for (const Fixture& f : testing_support::s1_fixtures()) out.push_back(f);
#ifdef FINEPLAN_SANITIZED
  std::erase_if(out, [](const Fixture& f) { return f.name != "block_corner"; });
#endif
  return out;
}
INSTANTIATE_TEST_SUITE_P(Corpus, Operators, ::testing::ValuesIn(operator_fixtures(false)),
                         ParamName());
INSTANTIATE_TEST_SUITE_P(Long, Operators, ::testing::ValuesIn(operator_fixtures(true)),
                         ParamName());

}  // namespace
}  // namespace fineplan
