// The forward bound of one commanded motion (planner/forward.h, decision
// 0025):
//  - the lemma's key step, <V, v> >= |v|^2, on the exact solutions of random
//    planar Coulomb contact problems under the damper (a point on a line,
//    pushed by V: free, sticking or sliding, each solved in closed form);
//  - reach_box against brute force: for random boxes, commands and
//    velocities V of the ellipsoid E(t) (4.50), every c of `to` with
//    <V, c - p> >= 0 for some drawn p of `from` lies in the box it returns,
//    and a box it refuses holds none; both kinds occur;
//  - velocity_box holds E(t), and snap_outward and box_intersection keep and
//    cut what they should.
#include <gtest/gtest.h>

#include <array>
#include <optional>

#include "kernel/certified.h"
#include "planner/forward.h"
#include "tests/support/default_world.h"
#include "tests/support/deviated_world.h"

namespace fineplan {
namespace {

using testing_support::Sampler;
using Index = std::size_t;
using testing_support::draw_in;

Rational dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Rational small(Sampler& s, long range) {
  return Rational(s.below(2 * range * 8 + 1) - range * 8, 8);
}

// A point on the line y = 0 (normal n = (0, 1), tangent (1, 0)), friction mu,
// under the damper b (V - v) + r = 0 with b = 1: the quasi-static velocity.
std::array<Rational, 2> point_on_line(const std::array<Rational, 2>& V, const Rational& mu) {
  if (sgn(V[1]) >= 0) return V;   // leaves the line or slides with no normal force: r = 0
  const Rational lambda = -V[1];  // the normal force that keeps v_y = 0
  if (abs(V[0]) <= mu * lambda) return {Rational(0), Rational(0)};  // sticks: r = -V
  // Slides: friction mu lambda against the motion, whose sign is V_x's.
  const Rational f = sgn(V[0]) > 0 ? Rational(-mu * lambda) : Rational(mu * lambda);
  return {V[0] + f, Rational(0)};
}

TEST(Forward, DamperVelocityMakesNoObtuseAngleWithTheCommand) {
  Sampler s(0xf0e1ULL);
  long sliding = 0, sticking = 0, free = 0;
  for (int k = 0; k < 4000; ++k) {
    const std::array<Rational, 2> V{small(s, 4), small(s, 4)};
    const Rational mu = Rational(s.below(9), 8);
    const auto v = point_on_line(V, mu);
    const Rational vv = v[0] * v[0] + v[1] * v[1];
    const Rational Vv = V[0] * v[0] + V[1] * v[1];
    EXPECT_GE(Vv, vv) << "V (" << V[0] << ", " << V[1] << ") mu " << mu;
    // The reaction r = v - V does no positive work.
    EXPECT_LE((v[0] - V[0]) * v[0] + (v[1] - V[1]) * v[1], 0);
    if (sgn(vv) == 0)
      ++sticking;
    else if (sgn(v[1]) == 0 && sgn(V[1]) < 0)
      ++sliding;
    else
      ++free;
  }
  EXPECT_GT(sliding, 100);
  EXPECT_GT(sticking, 100);
  EXPECT_GT(free, 100);
}

ConfigBox draw_box(Sampler& s) {
  ConfigBox b;
  for (Index i = 0; i < 3; ++i) {
    b.lo[i] = small(s, 10);
    b.hi[i] = b.lo[i] + Rational(s.below(41), 4);
  }
  return b;
}

TEST(Forward, ReachBoxHoldsEveryConfigurationThePotentialAllows) {
  Sampler s(0xf0e2ULL);
  long reachable = 0, refused_boxes = 0, kept_boxes = 0, checked = 0;
  for (int k = 0; k < 600; ++k) {
    const ConfigBox from = draw_box(s), to = draw_box(s);
    Vec3 t{small(s, 3), small(s, 3), small(s, 3)};
    if (sgn(dot(t, t)) == 0) t[0] = 1;
    const VelocityUncertainty p{Rational(s.below(3), 20), Rational(s.below(3), 20),
                                Rational(s.below(3), 20)};
    const VelocityBox vb = velocity_box(t, p);
    const std::optional<ConfigBox> r = reach_box(from, to, vb);
    (r ? kept_boxes : refused_boxes) += 1;
    // |t| from below, so t + P u |t|_lo (|u| <= 1) lies in E(t).
    const Rational n_lo = sqrt_bounds(dot(t, t), Rational(1, 1000000)).lo;
    for (int j = 0; j < 40; ++j) {
      Vec3 u{s.signed_unit(), s.signed_unit(), s.signed_unit()};
      if (dot(u, u) > 1) u = {u[0] / 2, u[1] / 2, u[2] / 2};
      if (dot(u, u) > 1) continue;
      const std::array<Rational, 3> rel{p.p_x, p.p_y, p.p_q};
      Vec3 V;
      for (Index i = 0; i < 3; ++i) {
        V[i] = t[i] + rel[i] * u[i] * n_lo;
        ASSERT_LE(vb[i][0], V[i]);
        ASSERT_LE(V[i], vb[i][1]);
      }
      const Vec3 pt = draw_in(from, s), c = draw_in(to, s);
      Vec3 d;
      for (Index i = 0; i < 3; ++i) d[i] = c[i] - pt[i];
      if (sgn(dot(V, d)) < 0) continue;
      ++reachable;
      ASSERT_TRUE(r) << "refused a reachable configuration";
      ++checked;
      for (Index i = 0; i < 3; ++i) {
        EXPECT_LE(r->lo[i], c[i]);
        EXPECT_LE(c[i], r->hi[i]);
      }
    }
    if (r)
      for (Index i = 0; i < 3; ++i) {
        EXPECT_LE(to.lo[i], r->lo[i]);
        EXPECT_LE(r->hi[i], to.hi[i]);
      }
  }
  EXPECT_GT(reachable, 1000);
  EXPECT_GT(refused_boxes, 20);
  EXPECT_GT(kept_boxes, 20);
  RecordProperty("checked", static_cast<int>(checked));
}

TEST(Forward, ReachBoxCutsWhatTheMotionCannotReach) {
  // Commanded along +x with 5 % errors: a box 90 mm behind is out of reach,
  // one ahead is kept, and one beside it is cut where <V, c - p> < 0.
  const VelocityBox vb =
      velocity_box({Rational(1), Rational(0), Rational(0)},
                   VelocityUncertainty{Rational(1, 20), Rational(1, 20), Rational(1, 20)});
  ConfigBox from;
  from.lo = {Rational(100), Rational(0), Rational(0)};
  from.hi = {Rational(110), Rational(1), Rational(1)};
  ConfigBox behind = from, ahead = from, wide = from;
  behind.lo[0] = 0;
  behind.hi[0] = 10;
  ahead.lo[0] = 200;
  ahead.hi[0] = 210;
  wide.lo[0] = 0;
  wide.hi[0] = 300;
  EXPECT_FALSE(reach_box(from, behind, vb));
  ASSERT_TRUE(reach_box(from, ahead, vb));
  const auto cut = reach_box(from, wide, vb);
  ASSERT_TRUE(cut);
  EXPECT_GT(cut->lo[0], 90);  // c_x >= 100 - (0.05 + 0.05) / 0.95 > 99.8
  EXPECT_LT(cut->lo[0], 100);
  EXPECT_EQ(cut->hi[0], 300);
}

TEST(Forward, BoxHelpers) {
  ConfigBox a;
  a.lo = {Rational(1, 3), Rational(-7, 4), Rational(0)};
  a.hi = {Rational(5, 3), Rational(1, 4), Rational(2)};
  const ConfigBox g = snap_outward(a, Integer(2));
  for (Index i = 0; i < 3; ++i) {
    EXPECT_LE(g.lo[i], a.lo[i]);
    EXPECT_GE(g.hi[i], a.hi[i]);
    EXPECT_LT(a.lo[i] - g.lo[i], Rational(1, 2));
    EXPECT_EQ(Rational(g.lo[i] * 2).get_den(), 1);
    EXPECT_EQ(Rational(g.hi[i] * 2).get_den(), 1);
  }
  ConfigBox b = a;
  b.lo[0] = 2;
  b.hi[0] = 3;
  EXPECT_FALSE(box_intersection(a, b));
  b.lo[0] = 1;
  const auto i = box_intersection(a, b);
  ASSERT_TRUE(i);
  EXPECT_EQ(i->lo[0], 1);
  EXPECT_EQ(i->hi[0], Rational(5, 3));
  EXPECT_TRUE(a.meets(b));
  EXPECT_TRUE(a.contains(Vec3{Rational(1), Rational(0), Rational(1)}));
  EXPECT_FALSE(a.contains(Vec3{Rational(2), Rational(0), Rational(1)}));
}

}  // namespace
}  // namespace fineplan
