// The certified approach (planner/approach.h, thesis 6.1.2, fig. 6.3) checked
// in deviated worlds (tests/support/deviated_world.h): in each sampled world
// (deviated shapes, placements and grasp; an observed start in the start box,
// the real robot off its observation within eps_pr and eps_phi_r; a velocity
// of the ellipsoid 4.50, a quarter of them on its surface) the straight path
// is followed in the real geometry, in double, by marching and bisection,
// directly on the polygons (not through the library's C-surfaces); its first
// touch must come before the claimed travel and every vertex-edge pair
// touching there must be a claimed contact. And check_approach rejects each
// kind of false claim: a shorter travel, a contact left out, a first state
// left out. Without any tolerance (boxes of no size) the approach exists and
// the nominal path's first touch is claimed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "planner/approach.h"
#include "tests/support/contact_oracle.h"
#include "tests/support/deviated_world.h"
#include "tests/support/sanitized.h"

namespace fineplan {
namespace {

using testing_support::deviated_task;
using testing_support::deviation_bounds;
using testing_support::draw_deviation;
using testing_support::Sampler;

#ifdef FINEPLAN_SANITIZED
constexpr int kWorlds = 20;
#else
constexpr int kWorlds = 300;
#endif

struct P {
  double x, y;
};

double cross(P o, P a, P b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

bool proper_cross(P a, P b, P c, P d) {
  const double d1 = cross(a, b, c), d2 = cross(a, b, d), d3 = cross(c, d, a), d4 = cross(c, d, b);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

bool strictly_inside(const std::vector<P>& poly, P q) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const P a = poly[i], b = poly[j];
    if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

bool overlap(const std::vector<P>& a, const std::vector<P>& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      if (proper_cross(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return true;
  for (const P& q : a)
    if (strictly_inside(b, q)) return true;
  for (const P& q : b)
    if (strictly_inside(a, q)) return true;
  return false;
}

double segment_distance(P q, P a, P b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  double k = ((q.x - a.x) * dx + (q.y - a.y) * dy) / (dx * dx + dy * dy);
  k = std::clamp(k, 0.0, 1.0);
  return std::hypot(q.x - a.x - k * dx, q.y - a.y - k * dy);
}

std::vector<P> to_p(const Polygon& poly) {
  std::vector<P> out;
  for (const Point2& v : poly) out.push_back({v.x.get_d(), v.y.get_d()});
  return out;
}

struct Path {
  double x, y, phi;     // real pose at s = 0 (phi radians)
  double vx, vy, vphi;  // per unit s
};

std::vector<P> part_at(const std::vector<P>& part, const Path& p, double s) {
  const double phi = p.phi + s * p.vphi, c = std::cos(phi), sn = std::sin(phi);
  std::vector<P> out;
  for (const P& b : part)
    out.push_back({p.x + s * p.vx + c * b.x - sn * b.y, p.y + s * p.vy + sn * b.x + c * b.y});
  return out;
}

// The first touch of the straight path p in the real task: marching in steps
// of 0.005 up to twice `travel`, then 60 bisections; s < 0 when none. The
// vertex-edge pairs within 1e-6 mm there, by name.
struct Touch {
  bool started_free = true;
  double s = -1;
  std::vector<std::string> pairs;
};

Touch first_touch(const Task& real, const Path& p, double travel) {
  const std::vector<P> part = to_p(real.moving.vertices);
  std::vector<std::vector<P>> statics;
  for (const StaticObject& o : real.statics) statics.push_back(to_p(o.vertices));
  auto hits = [&](double s) {
    const std::vector<P> at = part_at(part, p, s);
    return std::any_of(statics.begin(), statics.end(),
                       [&](const std::vector<P>& o) { return overlap(at, o); });
  };
  Touch out;
  if (hits(0)) {
    out.started_free = false;
    return out;
  }
  double lo = 0, hi = -1;
  for (double s = 0.005; s <= 2 * travel; s += 0.005)
    if (hits(s)) {
      hi = s;
      break;
    } else {
      lo = s;
    }
  if (hi < 0) return out;
  for (int i = 0; i < 60; ++i) {
    const double mid = (lo + hi) / 2;
    (hits(mid) ? hi : lo) = mid;
  }
  out.s = hi;
  const std::vector<P> at = part_at(part, p, hi);
  for (std::size_t o = 0; o < statics.size(); ++o) {
    const std::vector<P>& A = statics[o];
    const std::string& obj = real.statics[o].name;
    for (std::size_t i = 0; i < at.size(); ++i)
      for (std::size_t j = 0; j < A.size(); ++j) {
        if (segment_distance(at[i], A[j], A[(j + 1) % A.size()]) < 1e-6)
          out.pairs.push_back(testing_support::contact_name('v', i, obj, 'e', j));
        if (segment_distance(A[j], at[i], at[(i + 1) % at.size()]) < 1e-6)
          out.pairs.push_back(testing_support::contact_name('e', i, obj, 'v', j));
      }
  }
  return out;
}

TEST(Approach, FirstContactsInDeviatedWorldsAreClaimedAndFalseClaimsAreRejected) {
  const ContactModel model{parse_task(default_task_text(), "default")};
  const Topology topo = topology(model);
  const Envelopes cu = envelopes(model, topo, Variant::CU, default_envelope_slack(model.task()));
  const Task& task = model.task();
  ASSERT_TRUE(task.start);
  std::string why;
  const auto a = best_approach(model, topo, cu, *task.start, task.goal->configuration, &why);
  ASSERT_TRUE(a) << why;
  ASSERT_FALSE(a->states.empty());
  std::set<std::string> claimed(a->contact_names.begin(), a->contact_names.end());
  std::cout << "approach (" << to_string(a->direction[0]) << ", " << to_string(a->direction[1])
            << ", " << to_string(a->direction[2]) << "), travel " << to_string(a->travel) << ", "
            << a->contacts.size() << " contacts, " << a->states.size() << " first states\n";
  EXPECT_EQ(check_approach(model, topo, cu, a->direction, a->travel, a->contacts, a->states), "");

  const auto bounds = deviation_bounds(task);
  Sampler sampler(20261221);
  const double deg = M_PI / 180, rho = task.rho.get_d();
  const double tx = a->direction[0].get_d(), ty = a->direction[1].get_d(),
               tq = a->direction[2].get_d();
  const double tn = std::sqrt(tx * tx + ty * ty + tq * tq);
  const double px = task.uncertainty.velocity[0].get_d(), py = task.uncertainty.velocity[1].get_d(),
               pq = task.uncertainty.velocity[2].get_d();
  const double r0 = task.uncertainty.robot_position.get_d(),
               e0 = task.uncertainty.robot_orientation.get_d() * deg;
  const double travel = a->travel.get_d();
  int touched = 0, on_surface = 0;
  for (int w = 0; w < kWorlds; ++w) {
    const auto d = draw_deviation(task, bounds, sampler, static_cast<int>(sampler.below(3)) - 1);
    const Task real = deviated_task(task, d);
    // The observed start in its box, the real pose off it.
    const Point2 off = sampler.in_disc(bounds.eps_pr);
    const double er = bounds.eps_phi_r_deg.get_d() * deg * sampler.uniform(-1, 1);
    Path p;
    p.x = task.start->x.get_d() + sampler.uniform(-r0, r0) + off.x.get_d();
    p.y = task.start->y.get_d() + sampler.uniform(-r0, r0) + off.y.get_d();
    const double phi0 = 2 * std::atan(task.start->phi.t().get_d());
    p.phi = phi0 + sampler.uniform(-e0, e0) + er;
    // A velocity of the ellipsoid: (V_i - t_i) / (p_i |t|) in the unit ball.
    double u[3];
    do {
      for (double& c : u) c = sampler.uniform(-1, 1);
    } while (u[0] * u[0] + u[1] * u[1] + u[2] * u[2] > 1);
    if (sampler.chance(4)) {
      const double m = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) * (1 + 1e-9);
      for (double& c : u) c /= m;
      ++on_surface;
    }
    p.vx = tx + px * tn * u[0];
    p.vy = ty + py * tn * u[1];
    p.vphi = (tq + pq * tn * u[2]) / rho;
    const Touch touch = first_touch(real, p, travel);
    ASSERT_TRUE(touch.started_free) << "world " << w << ": the start overlaps";
    ASSERT_GT(touch.s, 0) << "world " << w << ": no contact within twice the travel";
    EXPECT_LE(touch.s, travel) << "world " << w << ": first touch after the claimed travel";
    ++touched;
    const std::vector<std::string>& touching = touch.pairs;
    EXPECT_FALSE(touching.empty()) << "world " << w;
    for (const std::string& name : touching)
      EXPECT_TRUE(claimed.count(name))
          << "world " << w << ": first touch " << name << " is not claimed\n"
          << testing_support::deviation_string(task, d);
  }
  std::cout << touched << " worlds, " << on_surface
            << " velocities on the ellipsoid's surface: every first touch claimed\n";

  // False claims.
  EXPECT_NE(check_approach(model, topo, cu, a->direction, a->travel / 4, a->contacts, a->states),
            "");
  if (!a->contacts.empty()) {
    std::vector<int> fewer(a->contacts.begin() + 1, a->contacts.end());
    EXPECT_NE(check_approach(model, topo, cu, a->direction, a->travel, fewer, a->states)
                  .find("does not claim"),
              std::string::npos);
  }
  std::vector<int> no_states;
  EXPECT_NE(check_approach(model, topo, cu, a->direction, a->travel, a->contacts, no_states)
                .find("first state"),
            std::string::npos);
}

// Without any tolerance the boxes have no size (a point and a segment): the
// approach still exists, and the nominal path's first touch is claimed.
TEST(Approach, WithoutToleranceTheBoxesArePointsAndTheClaimHolds) {
  const Task task = testing_support::zero_tolerances(parse_task(default_task_text(), "default"));
  const ContactModel model{task};
  const Topology topo = topology(model);
  const Envelopes cu = envelopes(model, topo, Variant::CU, default_envelope_slack(task));
  std::string why;
  const auto a = best_approach(model, topo, cu, *task.start, task.goal->configuration, &why);
  ASSERT_TRUE(a) << why;
  EXPECT_EQ(check_approach(model, topo, cu, a->direction, a->travel, a->contacts, a->states), "");
  Path p;
  p.x = task.start->x.get_d();
  p.y = task.start->y.get_d();
  p.phi = 2 * std::atan(task.start->phi.t().get_d());
  p.vx = a->direction[0].get_d();
  p.vy = a->direction[1].get_d();
  p.vphi = a->direction[2].get_d() / task.rho.get_d();
  const Touch touch = first_touch(task, p, a->travel.get_d());
  ASSERT_GT(touch.s, 0);
  EXPECT_LE(touch.s, a->travel.get_d());
  ASSERT_FALSE(touch.pairs.empty());
  for (const std::string& name : touch.pairs)
    EXPECT_NE(std::find(a->contact_names.begin(), a->contact_names.end(), name),
              a->contact_names.end())
        << name;
}

}  // namespace
}  // namespace fineplan
