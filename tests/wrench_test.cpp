// Forces in C3 (states/wrench.h, STATES.md F1-F5, D2, D3) against direct
// geometry: on every corpus task and the default task, at random rational
// configurations (explicit seeds), for every basic contact:
//   - the C-surface gradient from the CForm (c_surface_normal) equals the
//     generalized force W_h(n) of the contact's normal force computed from the
//     polygons (contact_frame): STATES.md D2, thesis 2.114 / 2.131;
//   - power: <W_h(f), V> = f . (velocity of the contact point under the twist V)
//     (F1), for random forces and twists;
//   - the friction cone's edges make exactly the angle atan(mu) with the
//     normal, one on each side (F3), and W_h(n) x m is parallel to
//     (h_y, -h_x, rho), the rotation about the contact point (D3, L1329);
//   - the thesis's (2.118) friction vector fails that parallelism whenever
//     h . n != 0 (pinned: the case occurs on the corpus);
//   - the gripper frame keeps the torque and inverts the world frame.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "cspace/contact_model.h"
#include "io/task_yaml.h"
#include "states/cone.h"
#include "states/wrench.h"
#include "tests/support/fixtures.h"
#include "tests/support/rationals.h"

namespace fineplan {
namespace {

using testing_support::Fixture;
using testing_support::frac;
using testing_support::ParamName;

Rational draw(std::mt19937_64& rng, long range, long den) {
  std::uniform_int_distribution<long> d(-range * den, range * den);
  return frac(d(rng), den);
}

bool parallel(const Vec3& a, const Vec3& b) {
  const Vec3 c = cross3(a, b);
  return sgn(c[0]) == 0 && sgn(c[1]) == 0 && sgn(c[2]) == 0;
}

class Wrench : public ::testing::TestWithParam<Fixture> {};

TEST_P(Wrench, IdentitiesOnEveryContact) {
  Task task = load_task(GetParam().task.string());
  if (sgn(task.friction) == 0) task.friction = frac(3, 10);  // the cone must open
  const ContactModel model(task);
  const Rational& rho = task.rho;
  const Rational& mu = task.friction;
  std::mt19937_64 rng(std::hash<std::string>{}(GetParam().name));
  long configurations = 0, lever_along_normal = 0, thesis_2_118_fails = 0;
  for (int k = 0; k < 200; ++k) {
    const Rational x = draw(rng, 200, 7), y = draw(rng, 200, 11);
    const Orientation phi = Orientation::from_t(draw(rng, 3, 13));
    ++configurations;
    for (const BasicContact& c : model.contacts()) {
      const ContactFrame f = contact_frame(model, c, x, y, phi);
      const Vec3 grad = c_surface_normal(c, x, y, phi, rho);
      ASSERT_EQ(grad, wrench(f.lever, f.normal, rho))
          << c.name << " at " << to_string(x) << ", " << to_string(y) << ", t=" << phi.t_string();
      // Power of a random force at z under a random twist (vx, vy, omega).
      const Point2 force{draw(rng, 5, 3), draw(rng, 5, 3)};
      const Rational vx = draw(rng, 5, 7), vy = draw(rng, 5, 7), omega = draw(rng, 1, 9);
      const Point2 vz{vx - omega * f.lever.y, vy + omega * f.lever.x};
      const Vec3 g = wrench(f.lever, force, rho);
      EXPECT_EQ(dot3(g, {vx, vy, rho * omega}), force.x * vz.x + force.y * vz.y) << c.name;

      const FrictionCone fc = friction_cone(f, mu, rho);
      EXPECT_EQ(fc.normal, grad);
      // (e x n) / (e . n) = -+mu for the planar force of each edge (F3).
      const Point2& n = f.normal;
      for (int side = 0; side < 2; ++side) {
        const Point2 e{fc.edges[side][0], fc.edges[side][1]};
        ASSERT_GT(sgn(e.x * n.x + e.y * n.y), 0);
        EXPECT_EQ(cross(e, n) / (e.x * n.x + e.y * n.y), side == 0 ? mu : Rational(-mu)) << c.name;
        // The edge is the force e acting at z: its torque about P_r is rho g_tau.
        EXPECT_EQ(cross(f.lever, e), rho * fc.edges[side][2]);
      }
      const Vec3 rotation{f.lever.y, -f.lever.x, rho};
      EXPECT_TRUE(parallel(cross3(fc.normal, fc.friction), rotation)) << c.name;
      const Rational h_dot_n = f.lever.x * n.x + f.lever.y * n.y;
      const Vec3 thesis_m{-n.y, n.x, -h_dot_n / rho};  // (2.118) with r = -h
      if (sgn(h_dot_n) != 0) {
        ++lever_along_normal;
        if (!parallel(cross3(fc.normal, thesis_m), rotation)) ++thesis_2_118_fails;
      }
      // Frames.
      const Vec3 gb = to_gripper_frame(g, phi);
      EXPECT_EQ(gb[2], g[2]);
      EXPECT_EQ(to_world_frame(gb, phi), g);
      EXPECT_EQ(gb[0] * gb[0] + gb[1] * gb[1], g[0] * g[0] + g[1] * g[1]);
    }
  }
  std::cout << "[ wrench   ] " << GetParam().name << ": " << configurations << " configurations x "
            << model.contacts().size() << " contacts; h.n != 0 in " << lever_along_normal
            << ", where (2.118) fails " << thesis_2_118_fails << "\n";
  EXPECT_EQ(thesis_2_118_fails, lever_along_normal);
  EXPECT_GT(lever_along_normal, 0);
}

INSTANTIATE_TEST_SUITE_P(Corpus, Wrench, ::testing::ValuesIn(testing_support::fixtures()),
                         ParamName());

// At a type-1 contact the gripper-frame force edges are R(-phi)(nu_a -+ mu J nu_a)
// at the fixed vertex b: the torque is b x f whatever the orientation.
TEST(Wrench, GripperFrameOfTheDefaultTask) {
  const ContactModel model(parse_task(default_task_text(), "default"));
  const Task& task = model.task();
  const Orientation phi = Orientation::from_t(frac(1, 7));
  for (const BasicContact& c : model.contacts()) {
    if (c.type != ContactType::VertexOnEdge) continue;
    const ContactFrame f = contact_frame(model, c, frac(10, 1), frac(-3, 1), phi);
    const FrictionCone fc = friction_cone(f, task.friction, task.rho);
    const Point2& b = task.moving.vertices[static_cast<std::size_t>(c.moving)];
    for (const Vec3& e : fc.edges) {
      const Vec3 gb = to_gripper_frame(e, phi);
      EXPECT_EQ(gb[2] * task.rho, cross(b, {gb[0], gb[1]})) << c.name;
    }
  }
}

}  // namespace
}  // namespace fineplan
