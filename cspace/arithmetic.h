// The arithmetic of the topology over orientation (DESIGN §2, §9,
// docs/decisions/0007): the event search, the sweep and the primary states
// (cspace/critical_orientations.h, sweep.h, primary_states.h) are written
// once over one of these two, and instantiated for both:
//
//   ExactArithmetic  polynomial coefficients in Q, an orientation t a real
//                    algebraic number (isolated exactly), event slices in
//                    Q(t*): every decision is exact. This is `fineplan`.
//   FloatArithmetic  coefficients in double, each carrying the magnitude of
//                    the terms it was computed from (its rounding scale); t
//                    a double found numerically (companion matrix); every
//                    decision taken with a stated tolerance. This is
//                    `fineplan-float`: it exists to be benchmarked against the
//                    exact build and to show where floating point goes wrong,
//                    and since the algorithm is the same, its disagreements
//                    and its time ratios measure arithmetic only.
//
// An arithmetic A provides the types
//   A::Policy       the slice and classification policy (cspace/policy.h)
//                   of cells and of events at a rational t;
//   A::EventPolicy  the slice policy at an event whose t is not rational;
//   A::Coef         a coefficient of a polynomial in t (ring operations,
//                   construction from an int, A::from_rational);
//   A::Root         a value of t (an event's orientation);
// and the operations on them below. Signs and comparisons of Coef and Root go
// through A, never through operator< or ==.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cspace/policy.h"
#include "kernel/algebraic.h"

namespace fineplan {

struct ExactArithmetic {
  using Policy = ExactPolicy;
  using EventPolicy = RootPolicy;
  using Coef = Rational;
  using Root = AlgebraicReal;
  static constexpr bool exact = true;

  static Rational from_rational(const Rational& q) { return q; }
  static int sign(const Rational& c) { return sgn(c); }
  static bool less(const Rational& a, const Rational& b) { return a < b; }

  static AlgebraicReal root(const Rational& q) { return AlgebraicReal(q); }
  static int compare(const AlgebraicReal& a, const AlgebraicReal& b) { return a.compare(b); }
  // The order of sorts (the exact one).
  static bool root_less(const AlgebraicReal& a, const AlgebraicReal& b) { return a.compare(b) < 0; }
  static int compare_to(const AlgebraicReal& a, const Rational& q) { return a.compare(q); }
  static int sign_at(const AlgebraicReal& r, const std::vector<Rational>& p) {
    return r.sign_at(p);
  }
  static std::vector<AlgebraicReal> real_roots(const std::vector<Rational>& p) {
    return AlgebraicReal::real_roots(p);
  }
  // The roots in the closed interval [lo, hi].
  static std::vector<AlgebraicReal> real_roots_in(const std::vector<Rational>& p,
                                                  const Rational& lo, const Rational& hi) {
    return AlgebraicReal::real_roots_in(p, lo, hi);
  }
  // Closed rational bounds lo <= r <= hi, hi - lo <= width.
  static std::pair<Rational, Rational> bounds(const AlgebraicReal& r, const Rational& width) {
    return r.bounds(width);
  }
  static std::optional<Rational> rational_value(const AlgebraicReal& r) {
    return r.rational_value();
  }
  // A rational strictly between a < b.
  static Rational between(const AlgebraicReal& a, const AlgebraicReal& b) {
    return rational_between(a, b);
  }
  static std::string to_string(const AlgebraicReal& r, int digits) { return r.to_decimal(digits); }
  static double to_double(const AlgebraicReal& r);
};

// A double with the sum of the absolute values of the terms it was computed
// from (`scale`): the rounding error of v is a small multiple of 2^-53 scale,
// so |v| <= 1e-12 scale is cancellation noise and counts as zero
// (FloatArithmetic::sign). Products multiply the scales, sums add them.
struct ScaledDouble {
  double v = 0, scale = 0;
  ScaledDouble() = default;
  ScaledDouble(int k) : v(k), scale(k < 0 ? -k : k) {}  // NOLINT(google-explicit-constructor)
  ScaledDouble(long k)                                  // NOLINT(google-explicit-constructor)
      : v(static_cast<double>(k)), scale(static_cast<double>(k < 0 ? -k : k)) {}
  static ScaledDouble of(double x) {
    ScaledDouble s;
    s.v = x;
    s.scale = x < 0 ? -x : x;
    return s;
  }
  ScaledDouble operator-() const {
    ScaledDouble r = *this;
    r.v = -v;
    return r;
  }
  ScaledDouble& operator+=(const ScaledDouble& o) {
    v += o.v;
    scale += o.scale;
    return *this;
  }
  ScaledDouble& operator-=(const ScaledDouble& o) {
    v -= o.v;
    scale += o.scale;
    return *this;
  }
  ScaledDouble& operator*=(const ScaledDouble& o) {
    v *= o.v;
    scale *= o.scale;
    return *this;
  }
  // The quotient's scale: the scale of the dividend over |divisor| (the
  // divisor taken as exact; it is a nonzero coefficient wherever we divide).
  ScaledDouble& operator/=(const ScaledDouble& o) {
    const double d = o.v < 0 ? -o.v : o.v;
    v /= o.v;
    scale /= d;
    return *this;
  }
  friend ScaledDouble operator+(ScaledDouble a, const ScaledDouble& b) { return a += b; }
  friend ScaledDouble operator-(ScaledDouble a, const ScaledDouble& b) { return a -= b; }
  friend ScaledDouble operator*(ScaledDouble a, const ScaledDouble& b) { return a *= b; }
  friend ScaledDouble operator/(ScaledDouble a, const ScaledDouble& b) { return a /= b; }
};

// The tolerances of the float build (docs/decisions/0007):
struct FloatTolerances {
  static constexpr double coefficient = 1e-12;  // |c| <= this x scale: c = 0
  static constexpr double value = 1e-9;         // |p(t)| <= this x scale of p at t: 0
  static constexpr double merge = 1e-7;         // t1 = t2 within this x max(1, |t|)
  static constexpr double imaginary = 1e-7;     // root real if |Im| <= this x max(1, |Re|)
  static constexpr double at_infinity = 1e9;    // |t| beyond: no finite root (t = inf)
};

struct FloatArithmetic {
  using Policy = FloatPolicy;
  using EventPolicy = FloatPolicy;
  using Coef = ScaledDouble;
  using Root = double;
  static constexpr bool exact = false;

  static ScaledDouble from_rational(const Rational& q) { return ScaledDouble::of(q.get_d()); }
  static int sign(const ScaledDouble& c) {
    const double a = c.v < 0 ? -c.v : c.v;
    if (a <= FloatTolerances::coefficient * c.scale) return 0;
    return c.v > 0 ? 1 : -1;
  }
  // A strict weak order (the values themselves).
  static bool less(const ScaledDouble& a, const ScaledDouble& b) { return a.v < b.v; }

  static double root(const Rational& q) { return q.get_d(); }
  // Equal within FloatTolerances::merge x max(1, |t|): not transitive, so
  // never the order of a sort (root_less is).
  static int compare(double a, double b);
  static bool root_less(double a, double b) { return a < b; }
  static int compare_to(double a, const Rational& q) { return compare(a, q.get_d()); }
  // The sign of p(r) with FloatTolerances::value relative to the scale of
  // its terms at r.
  static int sign_at(double r, const std::vector<ScaledDouble>& p);
  // Closed form for degree 1, otherwise the eigenvalues of the companion
  // matrix (Eigen's PolynomialSolver), accepted as real when |Im| <=
  // FloatTolerances::imaginary max(1, |Re|), polished by at most three Newton
  // steps while they reduce |p|, sorted, merged within the merge tolerance;
  // noise coefficients (sign 0) are dropped first, roots beyond
  // FloatTolerances::at_infinity are dropped.
  static std::vector<double> real_roots(const std::vector<ScaledDouble>& p);
  static std::vector<double> real_roots_in(const std::vector<ScaledDouble>& p,
                                           const ScaledDouble& lo, const ScaledDouble& hi);
  static std::pair<ScaledDouble, ScaledDouble> bounds(double r, const Rational& /*width*/) {
    return {ScaledDouble::of(r), ScaledDouble::of(r)};
  }
  // Events of a double t are never taken as rational (their slices are
  // computed at the double, converted exactly).
  static std::optional<Rational> rational_value(double /*r*/) { return std::nullopt; }
  static ScaledDouble between(double a, double b) { return ScaledDouble::of(a + (b - a) / 2); }
  static std::string to_string(double r, int digits);
  static double to_double(double r) { return r; }
};

}  // namespace fineplan
