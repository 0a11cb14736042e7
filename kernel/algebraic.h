// Real algebraic numbers: the critical orientations t of the sweep (DESIGN §2, §4).
//
// An AlgebraicReal is a real root of an integer polynomial, held as CGAL's
// Algebraic_kernel_d_1<CORE::BigInt>::Algebraic_real_1 (a squarefree defining
// polynomial and a rational isolating interval) behind this header; CGAL is
// only included by kernel/algebraic.cpp. Every comparison and sign is exact.
//
// Copies share one representation, which comparisons refine in place: the
// class is not safe for concurrent use of one number (or its copies) from
// several threads; distinct numbers may be used from distinct threads.
//
// Polynomials are coefficient vectors c0, c1, ..., cn meaning sum c_i t^i.
#pragma once

#include <compare>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "kernel/rational.h"

namespace fineplan {

class AlgebraicReal {
 public:
  AlgebraicReal();  // zero
  explicit AlgebraicReal(const Rational& q);

  // The distinct real roots of the polynomial, in increasing order (a multiple
  // root once). Throws std::invalid_argument for the zero polynomial.
  static std::vector<AlgebraicReal> real_roots(const std::vector<Integer>& coefficients);
  static std::vector<AlgebraicReal> real_roots(const std::vector<Rational>& coefficients);
  // The distinct real roots in the closed interval [lo, hi], increasing.
  static std::vector<AlgebraicReal> real_roots_in(const std::vector<Integer>& coefficients,
                                                  const Rational& lo, const Rational& hi);
  static std::vector<AlgebraicReal> real_roots_in(const std::vector<Rational>& coefficients,
                                                  const Rational& lo, const Rational& hi);
  // The only root of the polynomial in the open interval (lo, hi) (the
  // INTERFACE §3 form {"poly", "interval"}). Throws std::invalid_argument when
  // there is not exactly one distinct root there.
  static AlgebraicReal from_isolating_interval(const std::vector<Integer>& coefficients,
                                               const Rational& lo, const Rational& hi);

  // The exact sign (-1, 0, +1) of the polynomial at this number.
  int sign_at(const std::vector<Rational>& polynomial) const;
  int sign_at(const std::vector<Integer>& polynomial) const;

  // Exact comparison: -1, 0, +1.
  int compare(const AlgebraicReal& other) const;
  int compare(const Rational& q) const;

  // Whether the number is rational (decided exactly; see algebraic.cpp).
  bool is_rational() const;
  std::optional<Rational> rational_value() const;

  // A primitive squarefree integer polynomial with positive leading
  // coefficient having this number as a root: b t - a for a rational a / b,
  // otherwise the squarefree factor the root was isolated with (it is not
  // factored further into irreducibles over Q). Computed once and kept: the
  // reference is valid until the next call on this number or on a copy of it.
  const std::vector<Integer>& defining_polynomial() const;
  // Rationals lo < hi such that this number is the only root of
  // defining_polynomial() in the open interval (lo, hi), and neither end is a
  // root. For a rational number a the interval is (a - 1, a + 1).
  std::pair<Rational, Rational> isolating_interval() const;
  // Refines the isolating interval until hi - lo <= width (width > 0).
  void refine(const Rational& width) const;
  // Closed rational bounds lo <= x <= hi with hi - lo <= width (lo = hi = x for
  // a rational).
  std::pair<Rational, Rational> bounds(const Rational& width) const;

  // A decimal with at least `digits` correct significant digits: exact for a
  // rational (fineplan::to_decimal), otherwise truncated toward zero after
  // digits + 2 significant digits, each of which is certified.
  std::string to_decimal(int digits = 32) const;
  // The orientation phi = 2 atan(t) of this t in degrees, with at least
  // `digits` certified significant digits (as Orientation::degrees_decimal;
  // kernel/degrees.cpp).
  std::string degrees_decimal(int digits = 32) const;
  // A short isolating interval for people and files (INTERFACE §3): decimal
  // ends lo < hi, 10^-k apart for the least k that isolates this number as
  // the only root of defining_polynomial() in (lo, hi) (kernel/degrees.cpp).
  std::pair<Rational, Rational> decimal_isolating_interval() const;

  friend bool operator==(const AlgebraicReal& a, const AlgebraicReal& b) {
    return a.compare(b) == 0;
  }
  friend std::strong_ordering operator<=>(const AlgebraicReal& a, const AlgebraicReal& b) {
    return a.compare(b) <=> 0;
  }
  friend bool operator==(const AlgebraicReal& a, const Rational& q) { return a.compare(q) == 0; }
  friend std::strong_ordering operator<=>(const AlgebraicReal& a, const Rational& q) {
    return a.compare(q) <=> 0;
  }

  struct Impl;

 private:
  explicit AlgebraicReal(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}
  // Doubles lo <= value <= hi of an irrational value, after one refinement
  // (the interval filter of sign_at).
  std::pair<double, double> box() const;
  std::shared_ptr<Impl> impl_;
};

// The simplest rational strictly between a < b: the smallest denominator, then
// the smallest absolute value (a sample orientation of a cell between two
// critical ones). Throws std::invalid_argument unless a < b.
Rational rational_between(const AlgebraicReal& a, const AlgebraicReal& b);

}  // namespace fineplan
