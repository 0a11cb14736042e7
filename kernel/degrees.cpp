// Orientation <-> degrees (DESIGN §2, INTERFACE §3-4), with MPFR through
// kernel/certified.h.
#include <algorithm>

#include "kernel/certified.h"
#include "kernel/orientation.h"

namespace fineplan {
namespace {

Rational pow10_inverse(long k) {
  Integer p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(k));
  return Rational(Integer(1), p);
}

}  // namespace

Orientation Orientation::from_degrees(const Rational& degrees) {
  Rational phi = reduce_degrees(degrees);
  if (phi == 180) return infinity();
  if (phi == 0) return Orientation();
  // A certified enclosure lo <= tan(phi/2) <= hi of width <= 1e-50 ...
  static const Rational radius = pow10_inverse(30);
  static const Rational error = pow10_inverse(50);
  RationalBounds b = tan_half_degrees_bounds(phi, error);
  // ... and every q in [hi - r, lo + r] has q - t <= lo + r - t <= r and
  // t - q <= t - hi + r <= r: it is within r = 1e-30 of t = tan(phi/2) (the
  // radius effectively used about the computed value is r minus the MPFR error).
  // Equality |q - t| = r would make t rational, i.e. t in {0, +-1} (Niven),
  // where the simplest rational is t itself, so the distance is < 1e-30.
  return from_t(simplest_rational(Rational(b.hi - radius), Rational(b.lo + radius)));
}

std::string Orientation::degrees_decimal(int digits) const {
  if (is_infinite()) return "180";
  if (u_ == 0) return "0";
  if (abs(u_) == w_) return sgn(u_) > 0 ? "90" : "-90";
  // For every other rational t, phi = 2 atan(t) is irrational in degrees (a
  // rational angle in degrees has a rational tangent only when it is 0 or
  // +-1 at phi/2), so its decimal never terminates and a narrow enough
  // enclosure decides its digits (common_decimal).
  // Far from 0, phi = +-(180 - 2 atan(x)) deg with x = 1/|t|, and
  // 57 x <= 2 atan(x) deg <= 115 x for 0 < x <= 1 (2 * 180 / pi = 114.59...).
  // Decided here when that is narrow enough: MPFR would need about log2|t|
  // bits to round atan2 so close to 180 (seconds for |t| ~ 1e10000, minutes
  // beyond; docs/fuzzing.md).
  Integer big;
  mpz_ui_pow_ui(big.get_mpz_t(), 10, static_cast<unsigned long>(std::max(digits, 1)) + 8);
  if (abs(u_) > w_ * big) {
    const Rational x(w_, Integer(abs(u_)));
    const Rational lo = 180 - 115 * x, hi = 180 - 57 * x;
    const auto s = sgn(u_) > 0 ? common_decimal(lo, hi, digits) : common_decimal(-hi, -lo, digits);
    if (s) return *s;
  }
  Rational magnitude = std::min(Rational(abs(t())), Rational(1));
  Rational slack = magnitude * pow10_inverse(std::max(digits, 1) + 6);
  for (;;) {
    // phi = 2 atan2(u, w) deg, w > 0; doubling bounds doubles the width.
    RationalBounds half = atan2_degrees_bounds(Rational(u_), Rational(w_), slack);
    if (auto s = common_decimal(Rational(2 * half.lo), Rational(2 * half.hi), digits)) return *s;
    slack /= Rational(Integer(1) << 32);
  }
}

}  // namespace fineplan
