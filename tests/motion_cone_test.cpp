// The cone of a motion that keeps a state's contacts (planner/motion_cone.h,
// decision 0027):
//  - in deviated worlds, at real contact configurations of the states with
//    one or two contacts: every velocity V + u that the damper allows while
//    the real contacts are kept (V a point of the box of E(t), u a
//    nonnegative combination of the real friction edges with the real
//    C-surface velocities <n_k, v> = 0, solved exactly) lies in the motion
//    cone of a sub-piece holding the real orientation;
//  - cone_reaches against brute force: for random cones and boxes, a drawn
//    pair of configurations whose difference lies in the cone is reached,
//    and both answers occur;
//  - on the default task, a motion of v1 on the floor commanded along
//    (-1, -1, 0) only moves left: the floor's far end is out of its reach.
#include <gtest/gtest.h>

#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "io/task_yaml.h"
#include "kernel/task_validate.h"
#include "planner/motion_cone.h"
#include "states/observation.h"
#include "tests/support/deviated_world.h"
#include "tests/support/fixtures.h"
#include "tests/support/sanitized.h"
#include "tests/support/state_draws.h"

namespace fineplan {
namespace {

using testing_support::Fixture;
using testing_support::ParamName;
using testing_support::Sampler;
using Index = std::size_t;

constexpr int kWorlds = 6, kDrawsPerWorld = 60, kDirections = 4;

Vec3 add(const Vec3& a, const Vec3& b, const Rational& k) {
  return {a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2]};
}

// A point of the velocity box.
Vec3 point_of(const VelocityBox& v, Sampler& s) {
  Vec3 out;
  for (Index i = 0; i < 3; ++i) out[i] = v[i][0] + (v[i][1] - v[i][0]) * s.unit();
  return out;
}

// v = V + sum_k sigma_k r_k with <n_k, v> = 0 for every k and sigma >= 0, for
// one or two contacts (Cramer's rule, exact); nullopt when no such sigma.
std::optional<Vec3> kept_velocity(const Vec3& V, const std::vector<Vec3>& n,
                                  const std::vector<Vec3>& r) {
  if (n.size() == 1) {
    const Rational a = dot3(n[0], r[0]);
    if (sgn(a) == 0) return std::nullopt;
    const Rational sigma = -dot3(n[0], V) / a;
    if (sgn(sigma) < 0) return std::nullopt;
    return add(V, r[0], sigma);
  }
  const Rational a = dot3(n[0], r[0]), b = dot3(n[0], r[1]), c = dot3(n[1], r[0]),
                 d = dot3(n[1], r[1]), e = -dot3(n[0], V), f = -dot3(n[1], V);
  const Rational det = a * d - b * c;
  if (sgn(det) == 0) return std::nullopt;
  const Rational s0 = (e * d - b * f) / det, s1 = (a * f - e * c) / det;
  if (sgn(s0) < 0 || sgn(s1) < 0) return std::nullopt;
  return add(add(V, r[0], s0), r[1], s1);
}

class DeviatedWorlds : public ::testing::TestWithParam<Fixture> {};

TEST_P(DeviatedWorlds, HoldsEveryVelocityThatKeepsTheRealContacts) {
#ifdef FINEPLAN_SANITIZED
  GTEST_SKIP() << "the operator sets of a task take minutes under the sanitizers; "
                  "the release tests run this";
#endif
  const Task task = testing_support::with_tolerances(load_task(GetParam().task.string()));
  const ContactModel model(task);
  const Topology topo = topology(model);
  const StateModel states(model, topo);
  const OperatorModel ops(model, topo, states.cur());
  const VelocityUncertainty& p = ops.velocity();
  const auto b = testing_support::deviation_bounds(task);
  Sampler s(std::hash<std::string>{}(GetParam().name) ^ 0xc0de5ULL);
  const Rational reach = testing_support::tan_half_below(b.eps_phi_g_deg + b.eps_phi_r_deg + 1);
  long checked = 0, unbounded = 0, pieces = 0;
  const int worlds = testing_support::for_each_world(
      task, b, s, kWorlds, [&](const Task& real_task, const ContactModel& real) {
        for (int k = 0; k < kDrawsPerWorld; ++k) {
          const auto d = testing_support::draw_real(topo, task, real, real_task, s, reach);
          if (!d || d->real.kind != ConfigClass::Contact) continue;
          const std::vector<int>& cb = d->real.contacts;
          if (cb.size() > 2) continue;
          std::vector<int> here;
          for (const PrimaryState& ps : topo.states.states)
            if (ps.contacts == cb) here.push_back(ps.id);
          if (here.empty()) continue;
          const testing_support::RealContacts rc =
              testing_support::real_contacts(real, cb, *d, task.friction, task.rho);
          const Turn turn = Turn::of(d->phi);
          for (int j = 0; j < kDirections; ++j) {
            const Vec3 t{s.signed_unit() * 4, s.signed_unit() * 4, s.signed_unit() * 4};
            if (sgn(dot3(t, t)) == 0) continue;
            const VelocityBox box = velocity_box(t, p);
            const Vec3 V = point_of(box, s);
            std::vector<Vec3> r;
            for (const auto& e : rc.fc)
              r.push_back(add(add({0, 0, 0}, e[0], s.unit()), e[1], s.unit()));
            const std::optional<Vec3> v = kept_velocity(V, rc.normals, r);
            if (!v) continue;
            for (const Vec3& n : rc.normals) ASSERT_EQ(sgn(dot3(n, *v)), 0);
            bool held = false, any = false, bounded = false;
            for (int id : here)
              for (const OperatorPiece& piece : ops.state(id).pieces) {
                if (!turn_in(piece.range, turn)) continue;
                any = true;
                ++pieces;
                const std::optional<Cone> cone = motion_cone(piece, box);
                if (!cone) {
                  held = true;
                  continue;
                }
                bounded = true;
                held = held || cone->contains(*v);
              }
            if (!any)
              continue;  // outside every sub-piece (the operator sets' pieces are cut to DR)
            ++checked;
            unbounded += bounded ? 0 : 1;
            EXPECT_TRUE(held) << GetParam().name << ": velocity " << to_string(*v) << " for t "
                              << to_string(t) << " at (" << to_string(d->x) << ", "
                              << to_string(d->y) << ", t=" << d->phi.t_string()
                              << ") is in no motion cone";
          }
        }
      });
  std::cout << "[ motion   ] " << GetParam().name << ": " << checked << " kept velocities in "
            << worlds << " deviated worlds, " << pieces << " sub-pieces tried, " << unbounded
            << " without a bound\n";
  EXPECT_GT(checked - unbounded, 0);
}

std::vector<Fixture> motion_fixtures() {
  std::vector<Fixture> out;
  for (const Fixture& f : testing_support::fixtures())
    if (f.name == "block_corner") out.push_back(f);
  return out;
}
INSTANTIATE_TEST_SUITE_P(MotionCone, DeviatedWorlds, ::testing::ValuesIn(motion_fixtures()),
                         ParamName());

TEST(MotionCone, ConeReachesAgreesWithDrawnPairs) {
  Sampler s(0x4eac4ULL);
  long reached = 0, refused = 0, witnessed = 0;
  for (int k = 0; k < 400; ++k) {
    std::vector<Vec3> gens;
    for (int g = 0; g < 3; ++g)
      gens.push_back({s.signed_unit() * 4, s.signed_unit() * 4, s.signed_unit() * 4});
    const Cone cone = Cone::from_generators(gens);
    auto draw_box = [&] {
      ConfigBox out;
      for (Index i = 0; i < 3; ++i) {
        out.lo[i] = s.signed_unit() * 8;
        out.hi[i] = out.lo[i] + s.unit() * 2;
      }
      return out;
    };
    const ConfigBox from = draw_box(), to = draw_box();
    const bool says = cone_reaches(cone, from, to);
    (says ? reached : refused) += 1;
    bool witness = false;
    for (int m = 0; m < 200; ++m) {
      Vec3 a, c;
      for (Index i = 0; i < 3; ++i) {
        a[i] = from.lo[i] + (from.hi[i] - from.lo[i]) * s.unit();
        c[i] = to.lo[i] + (to.hi[i] - to.lo[i]) * s.unit();
      }
      const Vec3 diff{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      if (cone.contains(diff)) {
        EXPECT_TRUE(says) << "a drawn pair is in the cone";
        witness = true;
      }
    }
    witnessed += witness ? 1 : 0;
  }
  std::cout << "[ motion   ] cone_reaches: " << reached << " reached (" << witnessed
            << " with a drawn pair in the cone), " << refused << " refused\n";
  EXPECT_GT(witnessed, 0);
  EXPECT_GT(refused, 0);
}

TEST(MotionCone, OnTheFloorAMotionDownAndLeftOnlyMovesLeft) {
#ifdef FINEPLAN_SANITIZED
  GTEST_SKIP() << "the default task's operator sets take minutes under the sanitizers";
#endif
  const ContactModel model(parse_task(default_task_text(), "default"));
  const Topology topo = topology(model);
  const StateModel states(model, topo);
  const OperatorModel ops(model, topo, states.cur());
  int floor = -1;
  for (const PrimaryState& ps : topo.states.states)
    if (ps.contacts.size() == 1 &&
        model.contacts()[static_cast<Index>(ps.contacts[0])].name == "v1/corner.e2")
      floor = ps.id;
  ASSERT_GE(floor, 0);
  const VelocityBox box = velocity_box({Rational(-1), Rational(-1), Rational(0)}, ops.velocity());
  const std::optional<Cone> cone = state_motion_cone(ops, floor, box);
  ASSERT_TRUE(cone.has_value());
  // Every velocity of the cone moves left: -x is an inward facet normal's
  // direction up to the cone's other facets, i.e. (1, 0, 0) pairs negatively
  // with every generator.
  for (const Vec3& g : cone->generators()) EXPECT_LT(sgn(g[0]), 0) << to_string(g);
  // So the far end of the floor (x = 200, v1 at corner.v2) cannot be reached
  // from a start at x <= 90, whatever y and q.
  const ConfigBox from{{Rational(69), Rational(30), Rational(-20)},
                       {Rational(90), Rational(40), Rational(-5)}};
  const ConfigBox far{{Rational(140), Rational(-100), Rational(-100)},
                      {Rational(300), Rational(100), Rational(100)}};
  EXPECT_FALSE(cone_reaches(*cone, from, far));
  const ConfigBox near{{Rational(0), Rational(-100), Rational(-100)},
                       {Rational(60), Rational(100), Rational(100)}};
  EXPECT_TRUE(cone_reaches(*cone, from, near));
}

}  // namespace
}  // namespace fineplan
