// The arithmetic policy, chosen at compile time (DESIGN §2, §9).
//
// ExactPolicy: GMP rationals, every sign exact (filtered first where it pays).
// FloatPolicy: the same algorithms in `double` with an absolute epsilon; it
// exists to be benchmarked against and to show where floating point goes wrong.
#pragma once

#include <cmath>

#include "kernel/rational.h"
#include "kernel/root_number.h"

namespace fineplan {

struct ExactPolicy {
  using FT = Rational;
  static constexpr const char* name = "exact";
  static constexpr bool exact = true;
  static constexpr bool filtered = true;  // interval / semi-static filters first
  static int sign(const Rational& v) { return sgn(v); }
  static int compare(const Rational& a, const Rational& b) { return cmp(a, b); }
  // The order of sorts and ordered containers (here the exact one).
  static bool less(const Rational& a, const Rational& b) { return a < b; }
  static Rational from_rational(const Rational& q) { return q; }
  static Rational to_rational(const Rational& v) { return v; }
  static double to_double(const Rational& v) { return v.get_d(); }
};

struct FloatPolicy {
  using FT = double;
  static constexpr const char* name = "float";
  static constexpr bool exact = false;
  static constexpr bool filtered = false;
  // Values within eps of zero count as zero: an absolute tolerance on
  // quantities of the task's scale (millimetres, and their products).
  static constexpr double eps = 1e-9;
  static int sign(double v) { return v > eps ? 1 : (v < -eps ? -1 : 0); }
  // Three-way comparison within eps: not transitive, so never the order of a
  // sort, a std::map or std::min_element (undefined behaviour there) ...
  static int compare(double a, double b) { return sign(a - b); }
  // ... which use this strict weak order instead: values in one cell of the
  // eps grid, floor(v / eps), are equivalent (so most values within eps of
  // each other still meet as one key), the cells are ordered.
  static bool less(double a, double b) { return std::floor(a / eps) < std::floor(b / eps); }
  static double from_rational(const Rational& q) { return q.get_d(); }
  static Rational to_rational(double v) { return Rational(v); }
  static double to_double(double v) { return v; }
};

// Exact arithmetic in Q(t*) for a slice at an irrational critical orientation
// t* (an event slice, DESIGN §4): every sign is that of a polynomial at t*.
struct RootPolicy {
  using FT = RootNumber;
  static constexpr const char* name = "exact";
  static constexpr bool exact = true;
  static constexpr bool filtered = false;
  static int sign(const RootNumber& v) { return v.sign(); }
  static int compare(const RootNumber& a, const RootNumber& b) { return (a - b).sign(); }
  static bool less(const RootNumber& a, const RootNumber& b) { return compare(a, b) < 0; }
  static RootNumber from_rational(const Rational& q) { return RootNumber(q); }
  static double to_double(const RootNumber& v) { return v.approx(); }
};

}  // namespace fineplan
