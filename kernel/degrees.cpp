// Orientation <-> degrees (DESIGN §2, INTERFACE §3-4), with MPFR through
// kernel/certified.h; the degrees and the short isolating interval of an
// algebraic t (the critical orientations of the sweep).
#include <algorithm>
#include <stdexcept>

#include "kernel/algebraic.h"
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

std::string AlgebraicReal::degrees_decimal(int digits) const {
  if (auto q = rational_value()) return Orientation::from_t(*q).degrees_decimal(digits);
  // phi = 2 atan(t) is increasing in t: bounds of t give bounds of phi.
  Rational width(1, Integer(1) << 40);
  for (int round = 0; round < 40; ++round) {
    auto [lo, hi] = bounds(width);
    Rational dlo = 2 * atan2_degrees_bounds(lo, 1, width).lo;
    Rational dhi = 2 * atan2_degrees_bounds(hi, 1, width).hi;
    if (sgn(dlo) == sgn(dhi)) {
      if (auto common = common_decimal(dlo, dhi, digits)) return *common;
      std::string a = fineplan::to_decimal(dlo, digits);
      // phi may be a decimal itself (t = tan(15 deg) = 2 - sqrt(3) is phi = 30
      // deg): the truncations of the two bounds then differ forever. Once the
      // bounds are 10^-(digits + 2) apart relatively, either one has `digits`
      // correct significant digits; the lower one is written.
      Rational gap = (dhi - dlo) * Rational(Integer(10) * 10);
      Rational scale = abs(dlo);
      for (int i = 0; i < digits; ++i) gap *= 10;
      if (gap <= scale) return a;
    }
    width /= Integer(1) << 40;
  }
  throw std::runtime_error("AlgebraicReal::degrees_decimal: no convergence");
}

std::pair<Rational, Rational> AlgebraicReal::decimal_isolating_interval() const {
  const std::vector<Integer>& p = defining_polynomial();
  // Decimal ends of growing precision around t, accepted once t is the only
  // root of the polynomial inside.
  for (Integer scale = 10;; scale *= 10) {
    auto [l, h] = bounds(Rational(1, scale));
    Integer fl, ch;
    Rational ls = l * scale, hs = h * scale;
    mpz_fdiv_q(fl.get_mpz_t(), ls.get_num_mpz_t(), ls.get_den_mpz_t());
    mpz_cdiv_q(ch.get_mpz_t(), hs.get_num_mpz_t(), hs.get_den_mpz_t());
    Rational lo(fl - 1, scale), hi(ch + 1, scale);
    lo.canonicalize();
    hi.canonicalize();
    if (real_roots_in(p, lo, hi).size() == 1 && compare(lo) > 0 && compare(hi) < 0) return {lo, hi};
  }
}

}  // namespace fineplan
