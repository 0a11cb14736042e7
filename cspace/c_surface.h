// C-surface functions of the basic contacts, in the polynomial form of
// DESIGN §3 (thesis 2.3.3).
//
// Every function fineplan evaluates on a configuration c = (x, y, phi) is
//   f(c) = (a0 + cos(phi) a1 + sin(phi) a2) . p + (b0 + cos(phi) b1 + sin(phi) b2),
// p = (x, y): affine in p and in (cos, sin) with rational coefficients. The
// C-surface of a type-1 contact (2.13, 2.28) and of a type-2 contact (2.48,
// 2.53) are of this form up to a positive factor (we do not normalize by the
// edge length, so no square root appears). f > 0 is the outside. Times
// (1 + t^2), t = tan(phi/2), f is a polynomial of degree <= 2 in t.
#pragma once

#include <array>

#include "kernel/geometry.h"
#include "kernel/rational.h"

namespace fineplan {

template <class FT>
struct TrigAffine {
  std::array<FT, 3> ax{}, ay{}, b{};  // index 0: constant, 1: cos, 2: sin
};

// A line a x + b y + c = 0 in the (x, y) plane: a form at one orientation.
template <class FT>
struct Line {
  FT a{}, b{}, c{};
  FT at(const FT& x, const FT& y) const { return a * x + b * y + c; }
};

// A C-surface-type function with its exact coefficients and their doubles
// (the float policy, and the semi-static filter of the exact one).
struct CForm {
  TrigAffine<Rational> exact;
  TrigAffine<double> approx;
  // Upper bounds of sum |ax_i|, sum |ay_i|, sum |b_i| (for the error bound of
  // the double evaluation; |cos|, |sin| <= 1).
  double mag_x = 0, mag_y = 0, mag_b = 0;
  // Every double of `approx` is zero or normal, within a relative 2u of its
  // coefficient (u = 2^-53): the filter's error bound holds. A subnormal or
  // infinite double (a coefficient outside double's range) has no relative
  // bound, and the filter leaves such a form to the exact evaluation.
  bool filterable = false;

  static CForm from_exact(const TrigAffine<Rational>& f);
  // -f
  CForm negated() const;
};

// Type 1, vertex b of the moving part on the static edge a1 -> a2 (2.13):
// F = nu . (p + R b - a1), nu = (d_y, -d_x), d = a2 - a1.
TrigAffine<Rational> type1_surface(const Point2& b, const Point2& a1, const Point2& a2);
// Position of the moved vertex along the edge: d . (p + R b - a1); the vertex
// lies on the closed edge iff 0 <= this <= d . d (the range k in [0, 1], 2.9).
TrigAffine<Rational> type1_along(const Point2& b, const Point2& a1, const Point2& a2);

// Type 2, moving edge b1 -> b2 on the static vertex a (2.48):
// F = (R mu) . (a - p - R b1), mu = (g_y, -g_x), g = b2 - b1.
TrigAffine<Rational> type2_surface(const Point2& b1, const Point2& b2, const Point2& a);
// Position of a along the moved edge: (R g) . (a - p - R b1), in [0, g . g]
// iff a lies on the closed edge (k in [0, 1], 2.39).
TrigAffine<Rational> type2_along(const Point2& b1, const Point2& b2, const Point2& a);

// The form at the orientation (cos, sin): a line in (x, y).
template <class FT>
Line<FT> at_orientation(const TrigAffine<FT>& f, const FT& c, const FT& s) {
  return {f.ax[0] + c * f.ax[1] + s * f.ax[2], f.ay[0] + c * f.ay[1] + s * f.ay[2],
          f.b[0] + c * f.b[1] + s * f.b[2]};
}

// d f / d phi at the orientation (cos, sin): again a line in (x, y).
template <class FT>
Line<FT> phi_derivative(const TrigAffine<FT>& f, const FT& c, const FT& s) {
  return {c * f.ax[2] - s * f.ax[1], c * f.ay[2] - s * f.ay[1], c * f.b[2] - s * f.b[1]};
}

template <class FT>
FT evaluate(const TrigAffine<FT>& f, const FT& x, const FT& y, const FT& c, const FT& s) {
  return at_orientation(f, c, s).at(x, y);
}

}  // namespace fineplan
