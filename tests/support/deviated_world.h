// A model of reality for the tests (thesis chapter 3, STATES.md S3): an exact
// rational deviation δ of a task within its uncertainty bounds, and the
// deviated ("real") task it makes, with the nominal task's numbering so that
// every basic-contact name stays the same. ContactModel and topology() on the
// deviated task then give the contact space of that world (R_δ of every state
// at once, Def 5.3). Header-only; factored out of
// tests/envelope_containment_test.cpp, which checks the position envelopes of
// chapter 4 against it.
//
// The model, independently of the library's compositions (uncertainty/):
// * every static vertex within eps_a of its nominal place (3.24: static_shape +
//   static_placement, or 3.25: static_measurement when the object is
//   measured), each vertex on its own: a placement and a shape deviation
//   together move no vertex further than that;
// * every part vertex within eps_v (3.8, moving_shape) of its nominal place in
//   the gripper frame;
// * the part displaced in the gripper by a rotation about P_r (the gripper
//   frame's origin) of at most eps_phi_g (3.30: robot_orientation +
//   grasp_slip_angle) and then a translation of at most eps_pg (3.29:
//   robot_position + moving_feeder + grasp_slip): the real part vertex of b is
//   R(θ_g)(b + δ_v) + δ_pg;
// * the robot observed within eps_pr (3.10) and eps_phi_r (3.11) of its real
//   pose: bounds only (DeviationBounds), drawn by the callers that observe.
// Deviations are exact rationals: rotations are rational Turns (tan(θ/2)
// rational, so rotated rational points stay rational), certified against the
// bounds (tan_half_below); every draw takes an explicit seed (Sampler), and a
// fraction of the draws lie exactly on a bound.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cspace/classify.h"
#include "cspace/contact_model.h"
#include "cspace/policy.h"
#include "kernel/certified.h"
#include "kernel/geometry.h"
#include "kernel/orientation.h"
#include "kernel/rational.h"
#include "kernel/task.h"
#include "tests/support/rationals.h"
#include "uncertainty/swept_arc.h"

namespace fineplan::testing_support {

// ---------------------------------------------------------------------------
// Exact point arithmetic (in a namespace of its own: `using namespace
// testing_support::point_ops;` where wanted).

namespace point_ops {

inline Point2 add(const Point2& a, const Point2& b) {
  return {a.x + b.x, a.y + b.y};
}
inline Point2 sub(const Point2& a, const Point2& b) {
  return {a.x - b.x, a.y - b.y};
}
inline Point2 scale(const Rational& k, const Point2& a) {
  return {k * a.x, k * a.y};
}
inline Rational cross(const Point2& a, const Point2& b) {
  return a.x * b.y - a.y * b.x;
}
inline Rational norm2(const Point2& a) {
  return a.x * a.x + a.y * a.y;
}
// Vertex i of the polygon, i taken modulo its size (negative i too).
inline const Point2& at(const Polygon& poly, int i) {
  const auto n = static_cast<int>(poly.size());
  return poly[static_cast<std::size_t>(((i % n) + n) % n)];
}

}  // namespace point_ops

// "[[x0, y0], [x1, y1], ...]" with exact rationals.
inline std::string polygon_string(const Polygon& poly) {
  std::ostringstream out;
  out << "[";
  for (std::size_t i = 0; i < poly.size(); ++i)
    out << (i > 0 ? ", " : "") << "[" << to_string(poly[i].x) << ", " << to_string(poly[i].y)
        << "]";
  out << "]";
  return out.str();
}

// ---------------------------------------------------------------------------
// Tasks with tolerances.

// Does the task's uncertainty block give any position or orientation
// tolerance?
inline bool has_tolerances(const Task& t) {
  const Uncertainty& u = t.uncertainty;
  for (const Rational* x :
       {&u.moving_shape, &u.moving_feeder, &u.grasp_slip, &u.grasp_slip_angle, &u.robot_position,
        &u.robot_orientation, &u.static_shape, &u.static_placement})
    if (sign(*x) != 0) return true;
  return false;
}

// The least squared edge length of the polygon.
inline Rational min_edge2(const Polygon& poly) {
  using namespace point_ops;
  std::optional<Rational> m;
  for (int i = 0; i < static_cast<int>(poly.size()); ++i) {
    const Rational l2 = norm2(sub(at(poly, i + 1), at(poly, i)));
    if (!m || l2 < *m) m = l2;
  }
  return *m;
}

// The position tolerances (mm) multiplied by `length`, the angles by `angle`.
inline Task scaled_tolerances(Task t, const Rational& length, const Rational& angle) {
  Uncertainty& u = t.uncertainty;
  for (Rational* x : {&u.moving_shape, &u.moving_feeder, &u.grasp_slip, &u.robot_position,
                      &u.static_shape, &u.static_placement})
    *x *= length;
  if (u.static_measurement) *u.static_measurement *= length;
  u.grasp_slip_angle *= angle;
  u.robot_orientation *= angle;
  for (StaticObject& o : t.statics) {
    o.uncertainty.shape *= length;
    o.uncertainty.placement *= length;
    if (o.uncertainty.measurement) *o.uncertainty.measurement *= length;
  }
  return t;
}

// A task with tolerances: its own when it has some, else the values below,
// halved until 4 eps < every edge (4 eps_a for static, 4 eps_v for the part),
// so that a deviated edge keeps more than 2 eps (3.9) and the deviated task
// is still a valid one.
inline Task with_tolerances(Task t) {
  if (has_tolerances(t)) return t;
  Uncertainty& u = t.uncertainty;
  u.moving_shape = q("0.05");
  u.moving_feeder = q("0.1");
  u.grasp_slip = q("0.05");
  u.grasp_slip_angle = q("0.1");
  u.robot_position = q("0.05");
  u.robot_orientation = q("0.05");
  u.static_shape = q("0.05");
  u.static_placement = q("0.1");
  u.static_measurement.reset();
  for (StaticObject& o : t.statics) o.uncertainty = {u.static_shape, u.static_placement, {}};
  Rational f(1);
  auto fits = [&] {
    const Rational ev = f * u.moving_shape, ea = f * (u.static_shape + u.static_placement);
    if (16 * ev * ev >= min_edge2(t.moving.vertices)) return false;
    for (const StaticObject& o : t.statics)
      if (16 * ea * ea >= min_edge2(o.vertices)) return false;
    return true;
  };
  while (!fits()) f /= 2;
  return scaled_tolerances(std::move(t), f, 1);
}

// The task with every tolerance zero.
inline Task zero_tolerances(Task t) {
  t.uncertainty = Uncertainty{};
  for (StaticObject& o : t.statics) o.uncertainty = {};
  return t;
}

// ---------------------------------------------------------------------------
// Random exact numbers.

// A rational just below a certified lower bound of tan(eps / 2), eps in
// degrees (within 1e-9 of it): |t| <= it is a rotation by at most eps. 0 for
// eps <= 0.
inline Rational tan_half_below(const Rational& eps_deg) {
  if (sign(eps_deg) <= 0) return 0;
  const Rational lo = tan_half_degrees_bounds(eps_deg).lo;
  return simplest_rational(lo * (1 - pow10_inv(9)), lo);
}

// Every random draw of the tests that use this header, from one explicitly
// seeded std::mt19937_64 (the same seed draws the same numbers).
class Sampler {
 public:
  explicit Sampler(unsigned long seed) : rng_(seed) {}
  std::mt19937_64& rng() { return rng_; }
  long below(long n) { return static_cast<long>(rng_() % static_cast<unsigned long>(n)); }
  bool chance(long one_in) { return below(one_in) == 0; }
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  // A rational in [0, 1]; 0 and 1 each with probability ~1/8 (the bounds).
  Rational unit() {
    const long k = below(1200);
    if (k < 150) return 0;
    if (k < 300) return 1;
    return frac(k - 300, 900);
  }
  Rational signed_unit() { return chance(2) ? unit() : Rational(-unit()); }
  // A rational point of the closed disc of radius r about the origin. One in
  // four is on the circle in one of twelve fixed directions (axes and 3-4-5),
  // the extreme deviations; the others have a rational direction and radius
  // (on the circle too when the radius is drawn as 1, ~1/8 of them). No draw
  // for r = 0.
  Point2 in_disc(const Rational& r) {
    if (sign(r) == 0) return {Rational(0), Rational(0)};
    if (chance(4)) {
      static constexpr std::array<int, 24> kDirections{5, 0,  0,  5,  -5, 0, 0,  -5, 3, 4,  -3, 4,
                                                       3, -4, -3, -4, 4,  3, -4, 3,  4, -3, -4, -3};
      const auto d = static_cast<std::size_t>(2 * below(12));
      return {r * frac(kDirections[d], 5), r * frac(kDirections[d + 1], 5)};
    }
    const Rational t = frac(below(4001) - 2000, 997);
    const Rational m = r * unit();
    const Rational den = 1 + t * t;
    return {m * (1 - t * t) / den, m * 2 * t / den};
  }
  // tan(angle / 2) of a rotation by at most eps_deg degrees: |t| <= a rational
  // just below a certified lower bound of tan(eps / 2) (tan_half_below, cached).
  const Rational& t_max(const Rational& eps_deg) {
    auto it = t_max_.find(eps_deg);
    if (it == t_max_.end()) it = t_max_.emplace(eps_deg, tan_half_below(eps_deg)).first;
    return it->second;
  }
  // t_max(eps_deg) * signed_unit(): 0 and ±t_max each ~1/8 of the draws.
  Rational within_degrees(const Rational& eps_deg) { return t_max(eps_deg) * signed_unit(); }

 private:
  std::mt19937_64 rng_;
  std::map<Rational, Rational> t_max_;
};

// ---------------------------------------------------------------------------
// Reality: one draw of every deviation of chapter 3.

// The bounds of the deviations, read from the task's tolerances (thesis
// chapter 3), not from the library's compositions.
struct DeviationBounds {
  std::vector<Rational> eps_a;  // per static object: shape + placement (3.24), or measured (3.25)
  Rational eps_v;               // moving_shape (3.8)
  Rational eps_pg;              // robot_position + moving_feeder + grasp_slip (3.29)
  Rational eps_pr;              // robot_position (3.10): the observation only
  Rational eps_phi_g_deg;       // robot_orientation + grasp_slip_angle (3.30)
  Rational eps_phi_r_deg;       // robot_orientation (3.11): the observation only
};

inline DeviationBounds deviation_bounds(const Task& task) {
  const Uncertainty& u = task.uncertainty;
  DeviationBounds b;
  for (const StaticObject& o : task.statics) {
    const StaticUncertainty& s = o.uncertainty;
    b.eps_a.push_back(s.measurement ? *s.measurement : Rational(s.shape + s.placement));
  }
  b.eps_v = u.moving_shape;
  b.eps_pg = u.robot_position + u.moving_feeder + u.grasp_slip;
  b.eps_pr = u.robot_position;
  b.eps_phi_g_deg = u.robot_orientation + u.grasp_slip_angle;
  b.eps_phi_r_deg = u.robot_orientation;
  return b;
}

// One world δ: the deviation of every static vertex, of every part vertex and
// of the part in the gripper. The real static vertex is a + static_offsets,
// the real part vertex (gripper frame) R(grasp)(b + moving_offsets) +
// grasp_translation.
struct Deviation {
  std::vector<std::vector<Point2>> static_offsets;  // [object][vertex], each |.| <= eps_a[object]
  std::vector<Point2> moving_offsets;               // [vertex], each |.| <= eps_v
  Turn grasp;  // the part's rotation about P_r: tan(θ_g / 2) = u / w, |θ_g| <= eps_phi_g
  Point2 grasp_translation;  // |.| <= eps_pg
  // How the grasp rotation was drawn: +1 at +t_max(eps_phi_g), -1 at -t_max,
  // 0 drawn within the bound (draw_deviation's grasp_turn).
  int grasp_turn = 0;
};

// No deviation: every offset zero, the identity grasp.
inline Deviation nominal_deviation(const Task& task) {
  Deviation d;
  for (const StaticObject& o : task.statics)
    d.static_offsets.emplace_back(o.vertices.size(), Point2{Rational(0), Rational(0)});
  d.moving_offsets.assign(task.moving.vertices.size(), Point2{Rational(0), Rational(0)});
  d.grasp_translation = {Rational(0), Rational(0)};
  return d;
}

// One draw. grasp_turn: the part's rotation in the gripper at +eps_phi_g (1),
// -eps_phi_g (-1) (the rational t_max just below the bound) or drawn (0).
// The numbers are drawn in this order: the static offsets (object by object,
// vertex by vertex), the grasp rotation, the grasp translation, the part's
// vertex offsets; each through Sampler::in_disc / within_degrees, so about a
// third of the offsets (11/32) and an eighth of the drawn grasp rotations lie
// exactly on their bounds.
inline Deviation draw_deviation(const Task& task, const DeviationBounds& b, Sampler& s,
                                int grasp_turn = 0) {
  if (b.eps_a.size() != task.statics.size())
    throw std::invalid_argument("draw_deviation: the bounds are of another task");
  Deviation d;
  d.grasp_turn = grasp_turn;
  for (std::size_t o = 0; o < task.statics.size(); ++o) {
    std::vector<Point2> offsets;
    for (std::size_t i = 0; i < task.statics[o].vertices.size(); ++i)
      offsets.push_back(s.in_disc(b.eps_a[o]));
    d.static_offsets.push_back(std::move(offsets));
  }
  const Rational t_g = grasp_turn != 0 ? Rational(grasp_turn * s.t_max(b.eps_phi_g_deg))
                                       : s.within_degrees(b.eps_phi_g_deg);
  d.grasp = Turn::from_t(t_g);
  d.grasp_translation = s.in_disc(b.eps_pg);
  for (std::size_t i = 0; i < task.moving.vertices.size(); ++i)
    d.moving_offsets.push_back(s.in_disc(b.eps_v));
  return d;
}

// The real vertices of static object o.
inline Polygon deviated_static(const Task& nominal, const Deviation& d, std::size_t o) {
  using namespace point_ops;
  Polygon a = nominal.statics.at(o).vertices;
  const std::vector<Point2>& off = d.static_offsets.at(o);
  if (off.size() != a.size())
    throw std::invalid_argument("deviated_static: the deviation is of another task");
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = add(a[i], off[i]);
  return a;
}

// The real part vertices in the gripper frame: R(grasp)(b + δ_v) + δ_pg.
inline Polygon deviated_part(const Task& nominal, const Deviation& d) {
  using namespace point_ops;
  const Polygon& b = nominal.moving.vertices;
  if (d.moving_offsets.size() != b.size())
    throw std::invalid_argument("deviated_part: the deviation is of another task");
  Polygon part;
  for (std::size_t i = 0; i < b.size(); ++i)
    part.push_back(add(d.grasp.apply(add(b[i], d.moving_offsets[i])), d.grasp_translation));
  return part;
}

// The real task: the nominal one with the deviated vertices, the same objects,
// names, vertex numbering, window, friction and tolerances, so that
// ContactModel enumerates the same basic contacts under the same names.
inline Task deviated_task(const Task& nominal, const Deviation& d) {
  if (d.static_offsets.size() != nominal.statics.size())
    throw std::invalid_argument("deviated_task: the deviation is of another task");
  Task t = nominal;
  for (std::size_t o = 0; o < t.statics.size(); ++o)
    t.statics[o].vertices = deviated_static(nominal, d, o);
  t.moving.vertices = deviated_part(nominal, d);
  return t;
}

// The deviation's numbers and the real polygons, for failure messages.
inline std::string deviation_string(const Task& nominal, const Deviation& d) {
  std::ostringstream m;
  for (std::size_t o = 0; o < nominal.statics.size(); ++o)
    m << "  static " << nominal.statics[o].name << ": offsets "
      << polygon_string(d.static_offsets[o]) << "\n    real "
      << polygon_string(deviated_static(nominal, d, o)) << "\n";
  m << "  part " << nominal.moving.name << ": offsets " << polygon_string(d.moving_offsets)
    << "; grasp rotation t = " << to_string(d.grasp.u) << " / " << to_string(d.grasp.w)
    << " (grasp_turn " << d.grasp_turn << "), translation (" << to_string(d.grasp_translation.x)
    << ", " << to_string(d.grasp_translation.y) << ")\n    real (gripper frame) "
    << polygon_string(deviated_part(nominal, d)) << "\n";
  return m.str();
}

// ---------------------------------------------------------------------------
// Real contacts.

// The real robot position that puts basic contact c on the real task's
// geometry at the real orientation phi_r, k along the real edge (the static
// edge l_a for type 1, the part's edge l_b for type 2; k in [0, 1]).
inline Point2 contact_position(const BasicContact& c, const Task& real, const Turn& phi_r,
                               const Rational& k) {
  using namespace point_ops;
  const Polygon& A = real.statics.at(static_cast<std::size_t>(c.object)).vertices;
  const Polygon& B = real.moving.vertices;
  if (c.type == ContactType::VertexOnEdge) {
    const Point2& a1 = at(A, c.fixed);
    const Point2& a2 = at(A, c.fixed + 1);
    return sub(add(a1, scale(k, sub(a2, a1))), phi_r.apply(at(B, c.moving)));
  }
  const Point2& b1 = at(B, c.moving);
  const Point2& b2 = at(B, c.moving + 1);
  return sub(at(A, c.fixed), phi_r.apply(add(b1, scale(k, sub(b2, b1)))));
}

// Does contact number `contact` (the nominal model's `nominal_contact`) really
// occur at (p, phi) in the real model (of deviated_task)? Exact. Expects (a
// test failure otherwise) that the real model names the contact as the
// nominal one does.
inline bool really_occurs(const ContactModel& real, const BasicContact& nominal_contact,
                          int contact, const Point2& p, const Orientation& phi) {
  EXPECT_EQ(real.contacts()[static_cast<std::size_t>(contact)].name, nominal_contact.name);
  const Classification c = classify<ExactPolicy>(real, p.x, p.y, phi);
  return c.kind == ConfigClass::Contact &&
         std::find(c.contacts.begin(), c.contacts.end(), contact) != c.contacts.end();
}

}  // namespace fineplan::testing_support
