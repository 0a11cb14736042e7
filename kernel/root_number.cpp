#include "kernel/root_number.h"

#include <optional>
#include <stdexcept>

#include "kernel/certified.h"
#include "kernel/polynomial.h"

namespace fineplan {
namespace {

using Poly = RootNumber::Poly;

using qpoly::add;
using qpoly::divmod;
using qpoly::mul;
using qpoly::sub;
using qpoly::trim;

// a mod m (m of degree >= 1 with nonzero leading coefficient).
Poly reduce(Poly a, const std::vector<Integer>& m) {
  const std::size_t dm = m.size() - 1;
  while (a.size() > dm) {
    Rational f = a.back() / Rational(m.back());
    const std::size_t shift = a.size() - 1 - dm;
    for (std::size_t i = 0; i <= dm; ++i) a[shift + i] -= f * Rational(m[i]);
    a.pop_back();
    trim(a);
  }
  return a;
}

// The inverse of a modulo m when gcd(a, m) = 1 (extended Euclid over Q).
std::optional<Poly> inverse_mod(const Poly& a, const Poly& m) {
  Poly r0 = m, r1 = a, s0, s1{Rational(1)};
  while (!r1.empty()) {
    auto [q, r] = divmod(r0, r1);
    Poly s2 = sub(s0, mul(q, s1));
    r0 = std::move(r1);
    r1 = std::move(r);
    s0 = std::move(s1);
    s1 = std::move(s2);
  }
  if (r0.size() != 1) return std::nullopt;  // a common factor
  for (Rational& c : s0) c /= r0[0];
  return s0;
}

// Rational interval enclosure of p over [lo, hi] (Horner, exact endpoints).
std::pair<Rational, Rational> enclose(const Poly& p, const Rational& lo, const Rational& hi) {
  Rational a = 0, b = 0;
  for (std::size_t k = p.size(); k-- > 0;) {
    // [a, b] * [lo, hi] + p[k]
    Rational c1 = a * lo, c2 = a * hi, c3 = b * lo, c4 = b * hi;
    Rational mn = std::min({c1, c2, c3, c4}), mx = std::max({c1, c2, c3, c4});
    a = mn + p[k];
    b = mx + p[k];
  }
  return {a, b};
}

}  // namespace

RootNumber::RootNumber(const Rational& q) {
  if (q != 0) num_ = {q};
}

RootNumber RootNumber::generator(std::shared_ptr<const AlgebraicReal> theta) {
  return ratio(std::move(theta), {Rational(0), Rational(1)}, {Rational(1)});
}

RootNumber RootNumber::ratio(std::shared_ptr<const AlgebraicReal> theta, Poly p, Poly q) {
  RootNumber r;
  r.theta_ = std::move(theta);
  trim(p);
  trim(q);
  r.num_ = std::move(p);
  r.den_ = std::move(q);
  r.normalize();
  if (r.theta_ ? r.theta_->sign_at(r.den_) == 0 : r.den_.empty())
    throw std::domain_error("RootNumber: zero denominator at the root");
  return r;
}

void RootNumber::normalize() {
  if (theta_) {
    const std::vector<Integer>& m = theta_->defining_polynomial();
    if (m.size() >= 2) {
      num_ = reduce(std::move(num_), m);
      den_ = reduce(std::move(den_), m);
      // A polynomial in theta when the denominator is invertible modulo m
      // (always when m is irreducible): num * den^-1 mod m, denominator 1.
      if (den_.size() > 1) {
        Poly mq(m.begin(), m.end());
        if (auto inv = inverse_mod(den_, mq)) {
          num_ = reduce(mul(num_, *inv), m);
          den_ = {Rational(1)};
        }
      }
    }
  }
  // Scale so that the denominator's leading coefficient is 1.
  if (!den_.empty() && den_.back() != 1) {
    Rational f = den_.back();
    for (Rational& c : num_) c /= f;
    for (Rational& c : den_) c /= f;
  }
}

int RootNumber::sign() const {
  if (num_.empty()) return 0;
  if (num_.size() == 1 && den_.size() == 1) return sgn(num_[0]) * sgn(den_[0]);
  return theta_->sign_at(num_) * theta_->sign_at(den_);
}

static const std::shared_ptr<const AlgebraicReal>& pick(const RootNumber& a, const RootNumber& b) {
  return a.theta() ? a.theta() : b.theta();
}

RootNumber operator+(const RootNumber& a, const RootNumber& b) {
  if (a.den_ == b.den_) return RootNumber::ratio(pick(a, b), add(a.num_, b.num_), a.den_);
  return RootNumber::ratio(pick(a, b), add(mul(a.num_, b.den_), mul(b.num_, a.den_)),
                           mul(a.den_, b.den_));
}

RootNumber operator-(const RootNumber& a, const RootNumber& b) {
  if (a.den_ == b.den_) return RootNumber::ratio(pick(a, b), sub(a.num_, b.num_), a.den_);
  return RootNumber::ratio(pick(a, b), sub(mul(a.num_, b.den_), mul(b.num_, a.den_)),
                           mul(a.den_, b.den_));
}

RootNumber operator*(const RootNumber& a, const RootNumber& b) {
  return RootNumber::ratio(pick(a, b), mul(a.num_, b.num_), mul(a.den_, b.den_));
}

RootNumber operator/(const RootNumber& a, const RootNumber& b) {
  if (b.sign() == 0) throw std::domain_error("RootNumber: division by zero");
  return RootNumber::ratio(pick(a, b), mul(a.num_, b.den_), mul(a.den_, b.num_));
}

RootNumber RootNumber::operator-() const {
  RootNumber r = *this;
  for (Rational& c : r.num_) c = -c;
  return r;
}

std::optional<Rational> RootNumber::rational_value() const {
  if (num_.empty()) return Rational(0);
  if (num_.size() == 1 && den_.size() == 1) return Rational(num_[0] / den_[0]);
  return std::nullopt;
}

std::pair<Rational, Rational> RootNumber::bounds(const Rational& width) const {
  if (auto q = rational_value()) return {*q, *q};
  if (sign() == 0) return {0, 0};
  // The denominator is bounded away from zero once theta's interval is
  // narrow enough; refine until the quotient's enclosure is narrow.
  Rational w = Rational(1, 1 << 20);
  for (int round = 0; round < 200; ++round) {
    auto [tl, th] = theta_->bounds(w);
    auto [nl, nh] = enclose(num_, tl, th);
    auto [dl, dh] = enclose(den_, tl, th);
    if (sgn(dl) * sgn(dh) > 0) {
      Rational c1 = nl / dl, c2 = nl / dh, c3 = nh / dl, c4 = nh / dh;
      Rational lo = std::min({c1, c2, c3, c4}), hi = std::max({c1, c2, c3, c4});
      if (hi - lo <= width) return {lo, hi};
    }
    w /= 1 << 16;
  }
  throw std::runtime_error("RootNumber::bounds: no convergence");
}

double RootNumber::approx() const {
  if (auto q = rational_value()) return q->get_d();
  auto [lo, hi] = bounds(Rational(1, 1 << 30));
  // Refine relative to the magnitude.
  Rational mag = abs(lo) > abs(hi) ? abs(lo) : abs(hi);
  if (mag != 0) std::tie(lo, hi) = bounds(mag * Rational(1, Integer(1) << 60));
  return Rational((lo + hi) / 2).get_d();
}

std::string RootNumber::to_decimal(int digits) const {
  if (auto q = rational_value()) return fineplan::to_decimal(*q, digits);
  if (sign() == 0) return "0";
  Rational width(1, 1 << 20);
  for (int round = 0; round < 60; ++round) {
    auto [lo, hi] = bounds(width);
    // The value is not zero; once lo and hi share a sign and their truncated
    // decimals agree, every printed digit is certified.
    if (sgn(lo) * sgn(hi) > 0) {
      if (auto common = common_decimal(lo, hi, digits)) return *common;
      std::string a = fineplan::to_decimal(lo, digits), b = fineplan::to_decimal(hi, digits);
      // The value may be exactly a decimal (a rational the representation
      // does not show): then the truncation of the bound on the side of zero
      // is that decimal (b above zero, a below it) and is the answer.
      for (const std::string* text : {&a, &b})
        if (auto d = parse_rational(*text); d && (*this - RootNumber(*d)).sign() == 0)
          return fineplan::to_decimal(*d, digits);
    }
    width /= Integer(1) << 64;
  }
  throw std::runtime_error("RootNumber::to_decimal: no convergence");
}

}  // namespace fineplan
