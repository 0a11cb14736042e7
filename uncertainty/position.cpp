#include "uncertainty/position.h"

#include <cstddef>
#include <stdexcept>

namespace fineplan {

Angle make_angle(const Rational& degrees, const Rational& slack) {
  Angle a;
  a.degrees = degrees;
  // Exact zero stays exact; otherwise deg * pi / 180 with pi rounded down for
  // lo and up for hi (kernel/certified.cpp): lo <= true <= hi.
  if (degrees == 0) {
    a.radians = {Rational(0), Rational(0)};
  } else {
    a.radians = degrees_to_radians_bounds(degrees, slack);
  }
  return a;
}

Rational max_vertex_distance2(const Polygon& polygon) {
  Rational best = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    for (std::size_t j = i + 1; j < polygon.size(); ++j) {
      const Rational dx = polygon[j].x - polygon[i].x;
      const Rational dy = polygon[j].y - polygon[i].y;
      const Rational d2 = dx * dx + dy * dy;
      if (d2 > best) best = d2;
    }
  }
  return best;
}

std::optional<RationalBounds> arcsin_over_length(const Rational& c, const Rational& length2,
                                                 const Rational& slack) {
  if (slack <= 0) throw std::invalid_argument("arcsin_over_length: slack <= 0");
  if (c < 0 || length2 <= 0) throw std::domain_error("arcsin_over_length: c < 0 or l^2 <= 0");
  if (c == 0) return RationalBounds{Rational(0), Rational(0)};
  if (c * c >= length2) return std::nullopt;  // c / l >= 1: no arcsine, no bound
  // arcsin is increasing. hi: at c / L.lo >= c / l, rounded up; lo: at
  // c / L.hi <= c / l, rounded down. Both within slack / 4 of arcsin at their
  // arguments; the square root is refined until the whole width is <= slack.
  Rational root_slack = slack / 4;
  for (;;) {
    const RationalBounds l = sqrt_bounds(length2, root_slack);
    if (l.lo > c) {
      const Rational x_hi = c / l.lo;  // < 1
      const Rational x_lo = c / l.hi;
      RationalBounds out{arcsin_bounds(x_lo, slack / 4).lo, arcsin_bounds(x_hi, slack / 4).hi};
      if (out.width() <= slack) return out;
    }
    root_slack /= Rational(1) << 64;
  }
}

namespace {

// arcsin(2 eps_pp / d_M) of 3.15.
std::optional<RationalBounds> feeder_orientation(const Rational& eps_pp, const Rational& d_max2,
                                                 const Rational& slack) {
  if (d_max2 <= 0) return std::nullopt;
  return arcsin_over_length(2 * eps_pp, d_max2, slack);
}

}  // namespace

MovingUncertainty moving_uncertainty(const Task& task, Variant variant, const Rational& slack) {
  const Uncertainty& u = task.uncertainty;
  MovingUncertainty m;
  m.variant = variant;
  m.eps_v = u.moving_shape;                             // (3.8)
  m.eps_pp = u.moving_feeder;                           // (3.14)
  m.eps_pd = u.grasp_slip;                              // (3.2.5)
  m.eps_phi_d = make_angle(u.grasp_slip_angle, slack);  // (3.2.5)
  // (3.10), (3.11): the robot's error, at grasp time and now.
  const Rational& eps_pr_grasp = u.robot_position;
  const Rational& eps_phi_r_grasp_deg = u.robot_orientation;
  // CUr (5.4.1): the current observation is exact.
  const bool observed = variant == Variant::CU;
  m.eps_pr = observed ? u.robot_position : Rational(0);
  m.eps_phi_r = make_angle(observed ? u.robot_orientation : Rational(0), slack);
  // (3.29) eps_pg = eps_pr + eps_pp + eps_pd (eps_pr at grasp time).
  m.eps_pg = eps_pr_grasp + m.eps_pp + m.eps_pd;
  // (3.30) eps_phi_g = eps_phi_r + eps_phi_d (eps_phi_r at grasp time); exact in
  // degrees, one certified conversion.
  m.eps_phi_g = make_angle(eps_phi_r_grasp_deg + m.eps_phi_d.degrees, slack);
  // (3.41) eps_prpgv = eps_pr + eps_pg + eps_v.
  m.eps_prpgv = m.eps_pr + m.eps_pg + m.eps_v;
  // (3.42) eps_phirphig = eps_phi_r + eps_phi_g; one conversion of the exact sum.
  m.eps_phirphig = make_angle(m.eps_phi_r.degrees + m.eps_phi_g.degrees, slack);
  // (3.15) with d_M of the moving part; outer = hi.
  m.d_max2 = max_vertex_distance2(task.moving.vertices);
  m.eps_phi_p = feeder_orientation(m.eps_pp, m.d_max2, slack);
  return m;
}

StaticSources static_sources(const StaticObject& object, const Rational& slack) {
  StaticSources s;
  s.eps_v = object.uncertainty.shape;        // (3.8)
  s.eps_pp = object.uncertainty.placement;   // (3.14)
  s.eps_m = object.uncertainty.measurement;  // (3.12)
  s.d_max2 = max_vertex_distance2(object.vertices);
  if (s.eps_m) {
    s.eps_a = *s.eps_m;  // (3.25): measured directly, shape and placement do not apply
  } else {
    s.eps_a = s.eps_v + s.eps_pp;                                 // (3.24)
    s.eps_phi_p = feeder_orientation(s.eps_pp, s.d_max2, slack);  // (3.15)
  }
  return s;
}

PositionUncertainty position_uncertainty(const Task& task, Variant variant, const Rational& slack) {
  PositionUncertainty p;
  p.moving = moving_uncertainty(task, variant, slack);
  p.statics.reserve(task.statics.size());
  for (const StaticObject& object : task.statics)
    p.statics.push_back(static_sources(object, slack));
  return p;
}

}  // namespace fineplan
