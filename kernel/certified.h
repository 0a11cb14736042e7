// Certified rounding of irrational quantities to rational bounds (DESIGN §2).
//
// Quantities the thesis defines through square roots or transcendental functions
// (|b|, |b| ± eps, arcsin(2 eps / l), tolerance angles) are replaced by rational
// bounds lo <= true <= hi computed with MPFR directed rounding (MPFR_RNDD for
// lo, MPFR_RNDU for hi), so that a stored uncertainty set built from the outer
// bound contains the true one and a guaranteed set built from the inner bound is
// contained in it. Each function takes the slack it may use: on return
// hi - lo <= slack (the precision is raised until it is). Never is a bound
// rounded in the unsafe direction; kernel/certified.cpp says why for each one.
//
// All functions throw std::invalid_argument when slack <= 0 and
// std::domain_error when the argument is outside the function's domain.
#pragma once

#include <optional>
#include <string>

#include "kernel/geometry.h"
#include "kernel/rational.h"

namespace fineplan {

// A closed rational enclosure [lo, hi] of a real quantity.
struct RationalBounds {
  Rational lo, hi;

  Rational width() const { return hi - lo; }
  bool contains(const Rational& x) const { return lo <= x && x <= hi; }
  // For a radius-like quantity: the outward rounding (a set that must contain
  // the true one is built with it) ...
  const Rational& outer() const { return hi; }
  // ... and the inward rounding (a set that must be contained in the true one).
  const Rational& inner() const { return lo; }
};

// The default slack of a certified bound: 1e-30 (in the quantity's unit, mm or
// radians), far below any tolerance (DESIGN §2 asks for <= 1e-12 mm).
const Rational& default_slack();

// sqrt(x), x >= 0.
RationalBounds sqrt_bounds(const Rational& x, const Rational& slack = default_slack());
// |(dx, dy)| = sqrt(dx^2 + dy^2).
RationalBounds norm_bounds(const Rational& dx, const Rational& dy,
                           const Rational& slack = default_slack());
// |b - a|.
RationalBounds distance_bounds(const Point2& a, const Point2& b,
                               const Rational& slack = default_slack());

// pi.
RationalBounds pi_bounds(const Rational& slack = default_slack());
// arcsin(x) in radians, in [-pi/2, pi/2]; |x| <= 1.
RationalBounds arcsin_bounds(const Rational& x, const Rational& slack = default_slack());
// arccos(x) in radians, in [0, pi]; |x| <= 1.
RationalBounds arccos_bounds(const Rational& x, const Rational& slack = default_slack());
// deg * pi / 180.
RationalBounds degrees_to_radians_bounds(const Rational& degrees,
                                         const Rational& slack = default_slack());
// rad * 180 / pi.
RationalBounds radians_to_degrees_bounds(const Rational& radians,
                                         const Rational& slack = default_slack());
// cos and sin of an angle in radians.
RationalBounds cos_bounds(const Rational& radians, const Rational& slack = default_slack());
RationalBounds sin_bounds(const Rational& radians, const Rational& slack = default_slack());
// atan2(y, x) in radians, in (-pi, pi] (pi for y = 0 > x); (x, y) != (0, 0).
RationalBounds atan2_bounds(const Rational& y, const Rational& x,
                            const Rational& slack = default_slack());
// atan2(y, x) in degrees, in (-180, 180]; (x, y) != (0, 0).
RationalBounds atan2_degrees_bounds(const Rational& y, const Rational& x,
                                    const Rational& slack = default_slack());
// tan(phi / 2) for phi in degrees, taken exactly modulo 360 into (-180, 180];
// phi = 180 (mod 360) is a domain error (t = inf).
RationalBounds tan_half_degrees_bounds(const Rational& degrees,
                                       const Rational& slack = default_slack());

// phi reduced exactly modulo 360 into (-180, 180].
Rational reduce_degrees(const Rational& degrees);

// The rational with the smallest denominator in the closed interval [lo, hi]
// (among those, the one of smallest absolute value): the Stern–Brocot /
// continued-fraction simplest rational. Requires lo <= hi.
Rational simplest_rational(const Rational& lo, const Rational& hi);

// The decimal string shared by every real in [lo, hi]: each x there, truncated
// toward zero after `digits` + 2 significant digits (the convention of
// fineplan::to_decimal), gives the same digits. Returns nullopt when the
// enclosure is too wide to decide them (refine and retry). When lo == hi the
// result is to_decimal(lo, digits).
std::optional<std::string> common_decimal(const Rational& lo, const Rational& hi, int digits);

}  // namespace fineplan
