// Numbers of the field Q(theta) for a real algebraic theta: the coordinates of
// an event slice at an irrational critical orientation theta = t (DESIGN §4).
//
// A RootNumber is num(theta) / den(theta) with rational polynomials and
// den(theta) != 0. Both are reduced modulo theta's squarefree defining
// polynomial (which vanishes at theta, so the value is unchanged); every sign
// and comparison is the exact sign of a polynomial at theta
// (AlgebraicReal::sign_at). Numbers of different thetas must not be mixed.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "kernel/algebraic.h"

namespace fineplan {

class RootNumber {
 public:
  using Poly = std::vector<Rational>;  // c0 + c1 t + ...

  RootNumber() = default;         // zero
  RootNumber(const Rational& q);  // NOLINT(google-explicit-constructor): constants mix freely
  RootNumber(int q) : RootNumber(Rational(q)) {}  // NOLINT(google-explicit-constructor)
  RootNumber(double) = delete;                    // never through double
  // theta itself.
  static RootNumber generator(std::shared_ptr<const AlgebraicReal> theta);
  // p(theta) / q(theta); throws std::domain_error when q(theta) = 0.
  static RootNumber ratio(std::shared_ptr<const AlgebraicReal> theta, Poly p, Poly q);

  int sign() const;
  friend int compare(const RootNumber& a, const RootNumber& b) { return (a - b).sign(); }

  friend RootNumber operator+(const RootNumber& a, const RootNumber& b);
  friend RootNumber operator-(const RootNumber& a, const RootNumber& b);
  friend RootNumber operator*(const RootNumber& a, const RootNumber& b);
  friend RootNumber operator/(const RootNumber& a, const RootNumber& b);  // domain_error on 0
  RootNumber operator-() const;
  RootNumber& operator+=(const RootNumber& b) { return *this = *this + b; }
  RootNumber& operator-=(const RootNumber& b) { return *this = *this - b; }
  RootNumber& operator*=(const RootNumber& b) { return *this = *this * b; }
  RootNumber& operator/=(const RootNumber& b) { return *this = *this / b; }
  friend bool operator<(const RootNumber& a, const RootNumber& b) { return compare(a, b) < 0; }

  // The value when it is a constant of the representation (num and den of
  // degree 0 after reduction); nullopt does not prove irrationality.
  std::optional<Rational> rational_value() const;
  // Certified closed bounds lo <= value <= hi with hi - lo <= width.
  std::pair<Rational, Rational> bounds(const Rational& width) const;
  // A double within a relative 1e-15 of the value (for pictures and boxes).
  double approx() const;
  // At least `digits` correct significant digits, truncated like to_decimal.
  std::string to_decimal(int digits = 32) const;

  const Poly& num() const { return num_; }
  const Poly& den() const { return den_; }
  const std::shared_ptr<const AlgebraicReal>& theta() const { return theta_; }

 private:
  void normalize();
  std::shared_ptr<const AlgebraicReal> theta_;
  Poly num_, den_{Rational(1)};
};

}  // namespace fineplan
