// Real algebraic numbers with CGAL's Algebraic_kernel_d_1<CORE::BigInt> (the
// GMP-only configuration of Debian's CGAL 5.5.1; the Gmpz one would need MPFI).
// This is the only translation unit that includes the algebraic kernel.
#include "kernel/algebraic.h"

// GCC 12 reports a false -Wuse-after-free inside CGAL's reference-counted
// handles (Handle_with_policy.h) once they are inlined here.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
#pragma GCC diagnostic ignored "-Wuse-after-free"
#endif
#include <CGAL/Algebraic_kernel_d_1.h>
#include <CGAL/CORE_BigInt.h>
#include <CGAL/CORE_BigRat.h>

#include <algorithm>
#include <iterator>
#include <stdexcept>

#include "backend/interval.h"
#include "kernel/certified.h"
#include "kernel/predicate.h"

namespace fineplan {
namespace {

using Kernel = CGAL::Algebraic_kernel_d_1<CORE::BigInt>;
using Polynomial = Kernel::Polynomial_1;
using Root = Kernel::Algebraic_real_1;
using Bound = Kernel::Bound;  // CORE::BigRat

const Kernel& kernel() {
  static const Kernel k;
  return k;
}

Bound to_bound(const Rational& q) {
  return Bound(q.get_mpq_t());
}
Rational from_bound(const Bound& b) {
  return Rational(b.get_mp());
}

// Drops leading zero coefficients (of the highest powers).
std::vector<Integer> trimmed(std::vector<Integer> c) {
  while (!c.empty() && sgn(c.back()) == 0) c.pop_back();
  return c;
}

// The integer polynomial L * p for L > 0 the lcm of the denominators: the
// same roots and, at every point, the same sign.
std::vector<Integer> integer_multiple(const std::vector<Rational>& p) {
  Integer l(1);
  for (const Rational& c : p) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), c.get_den().get_mpz_t());
  std::vector<Integer> out;
  out.reserve(p.size());
  for (const Rational& c : p) {
    Rational s = c * l;
    out.push_back(s.get_num());
  }
  return out;
}

Polynomial to_polynomial(const std::vector<Integer>& c) {
  std::vector<CORE::BigInt> core;
  core.reserve(c.size());
  for (const Integer& z : c) core.emplace_back(z.get_mpz_t());
  return Polynomial(core.begin(), core.end());
}

// The coefficients of p divided by their content, with a positive leading one.
std::vector<Integer> primitive_coefficients(const Polynomial& p) {
  std::vector<Integer> c;
  for (int i = 0; i <= p.degree(); ++i) c.emplace_back(p[i].get_mp());
  c = trimmed(std::move(c));
  Integer g(0);
  for (const Integer& z : c) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), z.get_mpz_t());
  if (sgn(g) == 0) return c;
  if (sgn(c.back()) < 0) g = -g;
  for (Integer& z : c) mpz_divexact(z.get_mpz_t(), z.get_mpz_t(), g.get_mpz_t());
  return c;
}

// Horner's rule, exactly.
Rational evaluate(const std::vector<Integer>& c, const Rational& x) {
  Rational v(0);
  for (auto it = c.rbegin(); it != c.rend(); ++it) v = v * x + Rational(*it);
  return v;
}

int to_int(CGAL::Comparison_result r) {
  return static_cast<int>(r);
}

}  // namespace

struct AlgebraicReal::Impl {
  Root root;
  // Set once is_rational() has decided: the value, or nullopt if irrational.
  std::optional<std::optional<Rational>> rational;
  // A double interval holding the root (an irrational one), for the filter of
  // sign_at: set on first use, after refining the isolating interval.
  std::optional<std::pair<double, double>> box;
  // defining_polynomial(), with the CGAL polynomial it was read from: CGAL
  // may replace an irrational root's polynomial by a factor when it compares
  // roots, and then the cache is read again (a rational's b t - a is fixed). Q(t*) arithmetic
  // (RootNumber::normalize) asks for it on every operation.
  std::optional<std::pair<Polynomial, std::vector<Integer>>> defining;
};

namespace {

// The sign of c0 + c1 x + ... over the interval x if the interval evaluation
// (Horner, rounding toward +inf under protection) decides it. Coefficients
// beyond double's range enclose as [DBL_MAX, inf] (to_interval), so the
// evaluation stays an enclosure, or NaN and undecided.
template <class Coefficient>
std::optional<int> filtered_sign(const std::vector<Coefficient>& c,
                                 const std::pair<double, double>& box) {
  ProtectRounding protect;
  const Interval x(box.first, box.second);
  Interval v(0);
  for (std::size_t k = c.size(); k-- > 0;) v = v * x + to_interval(Rational(c[k]));
  if (v.inf() > 0) return 1;
  if (v.sup() < 0) return -1;
  return std::nullopt;
}

}  // namespace

AlgebraicReal::AlgebraicReal() : AlgebraicReal(Rational(0)) {}

AlgebraicReal::AlgebraicReal(const Rational& q)
    : impl_(std::make_shared<Impl>(Impl{Root(to_bound(q)), std::optional<Rational>(q), {}, {}})) {}

std::vector<AlgebraicReal> AlgebraicReal::real_roots(const std::vector<Integer>& coefficients) {
  std::vector<Integer> c = trimmed(coefficients);
  if (c.empty()) throw std::invalid_argument("real_roots: zero polynomial");
  std::vector<AlgebraicReal> out;
  if (c.size() == 1) return out;
  std::vector<std::pair<Root, Kernel::Multiplicity_type>> roots;
  kernel().solve_1_object()(to_polynomial(c), std::back_inserter(roots));
  for (auto& r : roots)
    out.push_back(AlgebraicReal(std::make_shared<Impl>(Impl{r.first, {}, {}, {}})));
  std::sort(out.begin(), out.end(),
            [](const AlgebraicReal& a, const AlgebraicReal& b) { return a.compare(b) < 0; });
  return out;
}

std::vector<AlgebraicReal> AlgebraicReal::real_roots(const std::vector<Rational>& coefficients) {
  return real_roots(integer_multiple(coefficients));
}

std::vector<AlgebraicReal> AlgebraicReal::real_roots_in(const std::vector<Integer>& coefficients,
                                                        const Rational& lo, const Rational& hi) {
  std::vector<AlgebraicReal> out;
  for (AlgebraicReal& r : real_roots(coefficients))
    if (r.compare(lo) >= 0 && r.compare(hi) <= 0) out.push_back(std::move(r));
  return out;
}

std::vector<AlgebraicReal> AlgebraicReal::real_roots_in(const std::vector<Rational>& coefficients,
                                                        const Rational& lo, const Rational& hi) {
  return real_roots_in(integer_multiple(coefficients), lo, hi);
}

AlgebraicReal AlgebraicReal::from_isolating_interval(const std::vector<Integer>& coefficients,
                                                     const Rational& lo, const Rational& hi) {
  std::vector<AlgebraicReal> inside;
  for (AlgebraicReal& r : real_roots_in(coefficients, lo, hi))
    if (r.compare(lo) > 0 && r.compare(hi) < 0) inside.push_back(std::move(r));
  if (inside.size() != 1)
    throw std::invalid_argument("from_isolating_interval: not exactly one root in (lo, hi)");
  return inside.front();
}

// Signs of polynomials at the number (predicate "algebraic.sign_at"): a
// rational number is evaluated exactly; an irrational one is filtered by the
// interval Horner evaluation at a cached double box around it, then decided
// by CGAL's Sign_at_1.
int AlgebraicReal::sign_at(const std::vector<Integer>& polynomial) const {
  std::vector<Integer> c = trimmed(polynomial);
  if (c.empty()) return 0;
  if (c.size() == 1) return sgn(c.front());
  // A rational number: evaluate at it (decided once, cached). CGAL's
  // Sign_at_1 refines the interval while Descartes' rule sees roots of the
  // polynomial in it, and a refinement that lands exactly on a rational root
  // collapses the interval to a point, violating the low < high precondition
  // of its next Descartes test (CGAL 5.5.1; caught by the debug build).
  if (is_rational()) return sgn(evaluate(c, **impl_->rational));
  static thread_local PredicateStats stats("algebraic.sign_at");
  return filtered(
      stats, [&]() { return filtered_sign(c, box()); },
      [&]() {
        return static_cast<int>(kernel().sign_at_1_object()(to_polynomial(c), impl_->root));
      });
}

int AlgebraicReal::sign_at(const std::vector<Rational>& polynomial) const {
  std::size_t n = polynomial.size();
  while (n > 0 && polynomial[n - 1] == 0) --n;
  if (n <= 1 || is_rational()) return sign_at(integer_multiple(polynomial));
  // The interval filter on the rational coefficients (saving the integer
  // conversion); an interval that cannot decide falls back to CGAL.
  static thread_local PredicateStats stats("algebraic.sign_at");
  return filtered(
      stats, [&]() { return filtered_sign(polynomial, box()); },
      [&]() {
        const std::vector<Integer> c = trimmed(integer_multiple(polynomial));
        return static_cast<int>(kernel().sign_at_1_object()(to_polynomial(c), impl_->root));
      });
}

std::pair<double, double> AlgebraicReal::box() const {
  Impl& m = *impl_;
  if (!m.box) {
    // Narrow enough that a polynomial of moderate coefficients evaluates to
    // an interval that excludes zero unless its value is tiny (a sign too
    // close to call with doubles is left to CGAL).
    refine(Rational(1, Integer(1) << 50));
    const Rational lo =
        m.root.is_rational() ? from_bound(m.root.rational()) : from_bound(m.root.low());
    const Rational hi = m.root.is_rational() ? lo : from_bound(m.root.high());
    m.box = std::pair<double, double>(to_interval(lo).inf(), to_interval(hi).sup());
  }
  return *m.box;
}

int AlgebraicReal::compare(const AlgebraicReal& other) const {
  if (impl_ == other.impl_) return 0;
  return to_int(kernel().compare_1_object()(impl_->root, other.impl_->root));
}

int AlgebraicReal::compare(const Rational& q) const {
  return to_int(kernel().compare_1_object()(impl_->root, to_bound(q)));
}

// A rational root a/b (lowest terms) of an integer polynomial P has b | lc(P),
// so two distinct rationals of denominator <= |lc| differ by >= 1/lc^2. Once
// the isolating interval is narrower than 1/lc^2, a rational root inside it
// is the only rational of denominator <= |lc| there, hence the simplest
// rational of the interval: it suffices to test that one candidate exactly.
bool AlgebraicReal::is_rational() const {
  Impl& m = *impl_;
  if (m.rational) return m.rational->has_value();
  if (m.root.is_rational()) {
    m.rational = std::optional<Rational>(from_bound(m.root.rational()));
    return true;
  }
  std::vector<Integer> p = primitive_coefficients(m.root.polynomial());
  std::optional<Rational> value;
  if (p.size() == 2) {
    value = Rational(Integer(-p[0]), p[1]);
    value->canonicalize();
  } else {
    Rational limit(Integer(1), Integer(p.back() * p.back()));
    while (!m.root.is_rational() && from_bound(m.root.high()) - from_bound(m.root.low()) >= limit)
      m.root.refine();
    if (m.root.is_rational()) {
      value = from_bound(m.root.rational());
    } else {
      Rational candidate = simplest_rational(from_bound(m.root.low()), from_bound(m.root.high()));
      if (sgn(evaluate(p, candidate)) == 0) value = candidate;
    }
  }
  if (value) m.root = Root(to_bound(*value));
  m.rational = value;
  return value.has_value();
}

std::optional<Rational> AlgebraicReal::rational_value() const {
  if (!is_rational()) return std::nullopt;
  return **impl_->rational;
}

const std::vector<Integer>& AlgebraicReal::defining_polynomial() const {
  Impl& m = *impl_;
  if (is_rational()) {
    if (!m.defining) {
      const Rational& r = **m.rational;
      m.defining.emplace(m.root.polynomial(),
                         std::vector<Integer>{Integer(-r.get_num()), r.get_den()});
    }
    return m.defining->second;
  }
  const Polynomial& p = m.root.polynomial();
  if (!m.defining || !m.defining->first.is_identical(p))
    m.defining.emplace(p, primitive_coefficients(p));
  return m.defining->second;
}

std::pair<Rational, Rational> AlgebraicReal::isolating_interval() const {
  if (auto r = rational_value()) return {Rational(*r - 1), Rational(*r + 1)};
  // CGAL's invariant: the only root of the (squarefree) polynomial in the open
  // interval ]low, high[, neither end a root.
  return {from_bound(impl_->root.low()), from_bound(impl_->root.high())};
}

void AlgebraicReal::refine(const Rational& width) const {
  if (sgn(width) <= 0) throw std::invalid_argument("AlgebraicReal::refine: width <= 0");
  const Root& root = impl_->root;
  while (!root.is_rational() && from_bound(root.high()) - from_bound(root.low()) > width)
    root.refine();
}

std::pair<Rational, Rational> AlgebraicReal::bounds(const Rational& width) const {
  refine(width);
  const Root& root = impl_->root;
  if (root.is_rational()) {
    Rational r = from_bound(root.rational());
    return {r, r};
  }
  return {from_bound(root.low()), from_bound(root.high())};
}

std::string AlgebraicReal::to_decimal(int digits) const {
  if (auto r = rational_value()) return fineplan::to_decimal(*r, digits);
  // Irrational: x != 0 and its decimal never terminates, so a narrow enough
  // enclosure decides the truncated digits (common_decimal).
  const Root& root = impl_->root;
  while (sgn(from_bound(root.low())) != sgn(from_bound(root.high())) ||
         sgn(from_bound(root.low())) == 0)
    root.refine();
  Rational magnitude = std::min(abs(from_bound(root.low())), abs(from_bound(root.high())));
  Integer scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(std::max(digits, 1) + 4));
  Rational width = magnitude / scale;
  for (;;) {
    auto [lo, hi] = bounds(width);
    if (auto s = common_decimal(lo, hi, digits)) return *s;
    width /= 1 << 16;
  }
}

namespace {

// The simplest rational (smallest denominator, then smallest absolute value)
// in the open interval (lo, hi), lo < hi; hi may be infinite (nullopt) when
// lo >= 0. Continued fractions, as simplest_rational for closed intervals.
Rational simplest_open(const Rational& lo, const std::optional<Rational>& hi) {
  if (hi && sgn(lo) < 0 && sgn(*hi) > 0) return Rational(0);
  if (hi && sgn(*hi) <= 0) return Rational(-simplest_open(Rational(-*hi), Rational(-lo)));
  // 0 <= lo < hi: f = floor(lo); f + 1 > lo is the answer if below hi, else
  // (lo, hi) lies in [f, f + 1] and the answer is f + 1 / simplest(1 / (hi - f),
  // 1 / (lo - f)), the latter infinite when lo = f.
  Integer f;
  mpz_fdiv_q(f.get_mpz_t(), lo.get_num().get_mpz_t(), lo.get_den().get_mpz_t());
  if (!hi || Rational(f + 1) < *hi) return Rational(f + 1);
  Rational a = 1 / (*hi - f);
  std::optional<Rational> b;
  if (lo != Rational(f)) b = Rational(1 / (lo - f));
  Rational x = Rational(f) + 1 / simplest_open(a, b);
  x.canonicalize();
  return x;
}

// Whether s in (a, b) is the simplest rational there: every rational of
// smaller denominator lies at or beyond one of its two Farey neighbours (for
// an integer s, the integers next to it toward 0), so s is the simplest iff
// those are outside (a, b).
bool is_simplest_between(const Rational& s, const AlgebraicReal& a, const AlgebraicReal& b) {
  if (s.get_den() == 1) {
    if (sgn(s) > 0) return a.compare(Rational(s - 1)) >= 0;
    if (sgn(s) < 0) return b.compare(Rational(s + 1)) <= 0;
    return true;
  }
  const Integer& p = s.get_num();
  const Integer& d = s.get_den();
  Integer g, x, y;
  mpz_gcdext(g.get_mpz_t(), x.get_mpz_t(), y.get_mpz_t(), p.get_mpz_t(), d.get_mpz_t());
  // x p + y d = 1; the left neighbour l = pl / ql has p ql - d pl = 1, taking
  // ql = x mod d in (0, d) and pl = (p ql - 1) / d.
  Integer ql;
  mpz_fdiv_r(ql.get_mpz_t(), x.get_mpz_t(), d.get_mpz_t());
  Integer pl = p * ql - 1;
  mpz_divexact(pl.get_mpz_t(), pl.get_mpz_t(), d.get_mpz_t());
  Rational left(pl, ql), right(Integer(p - pl), Integer(d - ql));
  left.canonicalize();
  right.canonicalize();
  return a.compare(left) >= 0 && b.compare(right) <= 0;
}

}  // namespace

Rational rational_between(const AlgebraicReal& a, const AlgebraicReal& b) {
  if (a.compare(b) >= 0) throw std::invalid_argument("rational_between: requires a < b");
  // With enclosures a <= ah < bl <= b, the simplest rational s of (ah, bl) is
  // in (a, b); it is the simplest of (a, b) once the enclosures are tight
  // enough, which is_simplest_between checks exactly.
  Rational width(1);
  for (;;) {
    auto [al, ah] = a.bounds(width);
    auto [bl, bh] = b.bounds(width);
    if (ah < bl) {
      Rational s = simplest_open(ah, bl);
      if (is_simplest_between(s, a, b)) return s;
    }
    width /= 1 << 8;
  }
}

}  // namespace fineplan
