// Real algebraic numbers (kernel/algebraic.h), checked against an independent
// root isolation written here: Sturm sequences and bisection in plain GMP
// rationals, no CGAL.
#include "kernel/algebraic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>

#include "tests/support/rationals.h"

namespace fineplan {

// gtest prints numbers by their decimals (found by ADL).
void PrintTo(const AlgebraicReal& x, std::ostream* os) {
  *os << x.to_decimal(20);
}

namespace {

using Poly = std::vector<Rational>;

using namespace testing_support;

// ---- Independent polynomial arithmetic over Q --------------------------------

Poly trim(Poly p) {
  while (!p.empty() && sgn(p.back()) == 0) p.pop_back();
  return p;
}

Poly to_q(const std::vector<Integer>& c) {
  Poly p;
  for (const Integer& z : c) p.emplace_back(z);
  return p;
}

Rational eval(const Poly& p, const Rational& x) {
  Rational v(0);
  for (auto it = p.rbegin(); it != p.rend(); ++it) v = v * x + *it;
  return v;
}

Poly mul(const Poly& a, const Poly& b) {
  if (a.empty() || b.empty()) return {};
  Poly r(a.size() + b.size() - 1, Rational(0));
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  return trim(r);
}

Poly derivative(const Poly& p) {
  Poly d;
  for (std::size_t i = 1; i < p.size(); ++i) d.push_back(p[i] * static_cast<long>(i));
  return trim(d);
}

Poly remainder(Poly a, const Poly& b) {
  a = trim(a);
  while (a.size() >= b.size() && !a.empty()) {
    Rational f = a.back() / b.back();
    std::size_t shift = a.size() - b.size();
    for (std::size_t i = 0; i < b.size(); ++i) a[i + shift] -= f * b[i];
    a.pop_back();
    a = trim(a);
  }
  return a;
}

Poly gcd(Poly a, Poly b) {
  a = trim(a);
  b = trim(b);
  while (!b.empty()) {
    Poly r = remainder(a, b);
    a = b;
    b = r;
  }
  return a;
}

std::vector<Poly> sturm(const Poly& p) {
  std::vector<Poly> s = {trim(p), derivative(p)};
  while (!s.back().empty() && s.back().size() > 1) {
    Poly r = remainder(s[s.size() - 2], s.back());
    if (r.empty()) break;
    for (Rational& c : r) c = -c;
    s.push_back(r);
  }
  if (s.back().empty()) s.pop_back();
  return s;
}

int changes(const std::vector<Poly>& s, const Rational& x) {
  int n = 0, last = 0;
  for (const Poly& p : s) {
    int v = sgn(eval(p, x));
    if (v == 0) continue;
    if (last != 0 && v != last) ++n;
    last = v;
  }
  return n;
}

// Distinct real roots in the open interval (a, b); a and b must not be roots.
int count_roots(const Poly& p, const Rational& a, const Rational& b) {
  EXPECT_NE(sgn(eval(p, a)), 0);
  EXPECT_NE(sgn(eval(p, b)), 0);
  auto s = sturm(p);
  return changes(s, a) - changes(s, b);
}

// A point of (a, b) that is not a root of p.
Rational split_point(const Poly& p, const Rational& a, const Rational& b) {
  for (long k : {1L, 3L, 2L, 5L, 4L, 6L}) {
    Rational m = a + (b - a) * k / 7;
    if (k == 1) m = (a + b) / 2;
    if (sgn(eval(p, m)) != 0) return m;
  }
  ADD_FAILURE() << "no split point";
  return (a + b) / 2;
}

// Isolating intervals (a, b), increasing, width < eps, of the distinct real
// roots of p (ends never roots).
std::vector<std::pair<Rational, Rational>> isolate(const Poly& p0, const Rational& eps) {
  Poly p = trim(p0);
  Rational bound(1);
  for (std::size_t i = 0; i + 1 < p.size(); ++i) bound += abs(Rational(p[i] / p.back()));
  std::vector<std::pair<Rational, Rational>> out;
  std::vector<std::pair<Rational, Rational>> stack = {{-bound - 1, bound + 1}};
  while (!stack.empty()) {
    auto [a, b] = stack.back();
    stack.pop_back();
    int n = count_roots(p, a, b);
    if (n == 0) continue;
    if (n == 1 && b - a < eps) {
      out.push_back({a, b});
      continue;
    }
    Rational m = split_point(p, a, b);
    stack.push_back({a, m});
    stack.push_back({m, b});
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Checks the roots of p returned by AlgebraicReal against the independent
// isolation: same number, each inside its own independent interval (so also
// the same order), and each root's isolating interval really isolates.
void check_roots(const Poly& p, const std::vector<AlgebraicReal>& roots) {
  auto own = isolate(p, pow10_inv(40));
  ASSERT_EQ(roots.size(), own.size());
  for (std::size_t i = 0; i < roots.size(); ++i) {
    EXPECT_GT(roots[i].compare(own[i].first), 0) << i;
    EXPECT_LT(roots[i].compare(own[i].second), 0) << i;
    Poly d = to_q(roots[i].defining_polynomial());
    auto [lo, hi] = roots[i].isolating_interval();
    EXPECT_LT(lo, hi);
    EXPECT_EQ(count_roots(d, lo, hi), 1) << i;
    // The defining polynomial's root in (lo, hi) is p's root: p and d share
    // a root there (gcd has one), and it is roots[i] (inside own[i]).
    Poly g = gcd(p, d);
    Rational a = std::max(lo, own[i].first), b = std::min(hi, own[i].second);
    ASSERT_LT(a, b);
    EXPECT_EQ(count_roots(g, a, b), 1) << i;
    // Primitive with a positive leading coefficient.
    auto c = roots[i].defining_polynomial();
    EXPECT_GT(sgn(c.back()), 0);
    Integer content(0);
    for (const Integer& z : c) mpz_gcd(content.get_mpz_t(), content.get_mpz_t(), z.get_mpz_t());
    EXPECT_EQ(content, 1);
  }
  for (std::size_t i = 0; i + 1 < roots.size(); ++i) {
    EXPECT_LT(roots[i], roots[i + 1]);
    EXPECT_EQ(roots[i].compare(roots[i + 1]), -1);
    EXPECT_EQ(roots[i + 1].compare(roots[i]), 1);
  }
}

// Independent sign of g at the root of p isolated by (a, b) (ends not roots of
// p): bisect (a, b) with Sturm counts of p until g has no root in [a, b]
// (sign g(a)) or gcd(p, g) has a root in (a, b), which is then p's only root
// there (sign 0).
int own_sign_at(const Poly& p, Rational a, Rational b, const Poly& g0) {
  Poly g = trim(g0);
  if (g.empty()) return 0;
  if (g.size() == 1) return sgn(g[0]);
  Poly common = gcd(p, g);
  Poly pg = mul(p, g);
  for (int iter = 0; iter < 2000; ++iter) {
    if (sgn(eval(g, a)) != 0 && sgn(eval(g, b)) != 0) {
      // common divides g, so its ends are not roots either.
      if (common.size() > 1 && count_roots(common, a, b) == 1) return 0;
      if (count_roots(g, a, b) == 0) return sgn(eval(g, a));
    }
    Rational m = split_point(pg, a, b);
    if (count_roots(p, a, m) == 1)
      b = m;
    else
      a = m;
  }
  ADD_FAILURE() << "own_sign_at did not converge";
  return 2;
}

Poly random_poly(std::mt19937_64& rng, int degree, long range) {
  Poly p;
  for (int i = 0; i <= degree; ++i)
    p.emplace_back(
        Integer(static_cast<long>(rng() % static_cast<unsigned long>(2 * range + 1)) - range));
  if (sgn(p.back()) == 0) p.back() = 1;
  return p;
}

std::vector<Integer> to_z(const Poly& p) {
  std::vector<Integer> z;
  for (const Rational& c : p) z.push_back(c.get_num());  // integer polys only
  return z;
}

// ---- Tests -------------------------------------------------------------------

TEST(AlgebraicTest, SqrtFiveMinusTwo) {
  std::vector<Integer> p = {-1, 4, 1};  // t^2 + 4t - 1, roots -2 +- sqrt(5)
  auto roots = AlgebraicReal::real_roots(p);
  ASSERT_EQ(roots.size(), 2u);
  check_roots(to_q(p), roots);
  const AlgebraicReal& x = roots[1];
  EXPECT_GT(x, Rational(0));
  EXPECT_LT(x, Rational(1));
  EXPECT_FALSE(x.is_rational());
  EXPECT_FALSE(x.rational_value());
  EXPECT_EQ(x.defining_polynomial(), p);
  EXPECT_EQ(x.to_decimal(40), "0.236067977499789696409173668731276235440618");
  EXPECT_EQ(roots[0].to_decimal(32), "-4.236067977499789696409173668731276");
  // Rational comparisons around sqrt(5) - 2 = 0.23606797749978969640917...
  EXPECT_GT(x, q("0.2360679774997896964"));
  EXPECT_LT(x, q("0.2360679774997896965"));
  EXPECT_TRUE(x > q("0.23606797749978969640917"));
  EXPECT_TRUE(x < q("0.23606797749978969640918"));
  EXPECT_FALSE(x == q("0.23606797749978969640917"));
  EXPECT_EQ(x.compare(q("1/4")), -1);
  EXPECT_EQ(x.compare(q("0.2")), 1);
  // from its isolating interval (the INTERFACE §3 form)
  auto [lo, hi] = x.isolating_interval();
  AlgebraicReal y = AlgebraicReal::from_isolating_interval(x.defining_polynomial(), lo, hi);
  EXPECT_EQ(x, y);
  EXPECT_EQ(AlgebraicReal::from_isolating_interval(p, Rational(0), Rational(1)), x);
  EXPECT_THROW(AlgebraicReal::from_isolating_interval(p, Rational(-10), Rational(1)),
               std::invalid_argument);
  EXPECT_THROW(AlgebraicReal::from_isolating_interval(p, Rational(1), Rational(2)),
               std::invalid_argument);
}

TEST(AlgebraicTest, RationalNumbers) {
  AlgebraicReal half(q("1/2"));
  EXPECT_TRUE(half.is_rational());
  EXPECT_EQ(*half.rational_value(), q("1/2"));
  EXPECT_EQ(half.defining_polynomial(), (std::vector<Integer>{-1, 2}));
  auto [lo, hi] = half.isolating_interval();
  EXPECT_LT(lo, q("1/2"));
  EXPECT_GT(hi, q("1/2"));
  EXPECT_EQ(half.to_decimal(), "0.5");
  EXPECT_EQ(AlgebraicReal(q("1/3")).to_decimal(10), to_decimal(q("1/3"), 10));
  EXPECT_EQ(AlgebraicReal().compare(Rational(0)), 0);
  EXPECT_EQ(AlgebraicReal(Rational(-7)), Rational(-7));
  EXPECT_LT(AlgebraicReal(Rational(-7)), AlgebraicReal(Rational(2)));
  EXPECT_EQ(half.sign_at(Poly{q("-1/2"), Rational(1)}), 0);
  EXPECT_EQ(half.sign_at(Poly{Rational(0), Rational(1)}), 1);
}

TEST(AlgebraicTest, RationalRootsDetected) {
  // (2t - 1)(3t - 1) = 6t^2 - 5t + 1: roots 1/3, 1/2.
  std::vector<Integer> p = {1, -5, 6};
  auto roots = AlgebraicReal::real_roots(p);
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_TRUE(roots[0].is_rational());
  EXPECT_EQ(*roots[0].rational_value(), q("1/3"));
  EXPECT_EQ(*roots[1].rational_value(), q("1/2"));
  // (t^2 - 2)(3t - 1) = 3t^3 - t^2 - 6t + 2 is squarefree, so 1/3 comes with a
  // cubic: it must still be recognised as rational.
  std::vector<Integer> c = {2, -6, -1, 3};
  auto cr = AlgebraicReal::real_roots(c);
  check_roots(to_q(c), cr);
  ASSERT_EQ(cr.size(), 3u);
  EXPECT_FALSE(cr[0].is_rational());
  EXPECT_TRUE(cr[1].is_rational());
  EXPECT_FALSE(cr[2].is_rational());
  EXPECT_EQ(*cr[1].rational_value(), q("1/3"));
  EXPECT_EQ(cr[1].defining_polynomial(), (std::vector<Integer>{-1, 3}));
  EXPECT_EQ(cr[1].to_decimal(20), to_decimal(q("1/3"), 20));
  EXPECT_EQ(cr[2].to_decimal(32), "1.414213562373095048801688724209698");
  // A rational root with a large denominator, with an irrational factor:
  // (t^3 - 2)(123456789 t - 987654321).
  Poly big = mul(Poly{Rational(-2), 0, 0, 1}, Poly{Rational(-987654321), Rational(123456789)});
  auto br = AlgebraicReal::real_roots(big);
  check_roots(big, br);
  ASSERT_EQ(br.size(), 2u);
  EXPECT_FALSE(br[0].is_rational());
  EXPECT_EQ(br[0].to_decimal(32), "1.259921049894873164767210607278228");
  EXPECT_EQ(*br[1].rational_value(), q("987654321/123456789"));
}

TEST(AlgebraicTest, MultipleRootsCountedOnce) {
  // (t - 1)^2 (t^2 - 2)
  Poly p = mul(mul(Poly{-1, 1}, Poly{-1, 1}), Poly{-2, 0, 1});
  auto roots = AlgebraicReal::real_roots(to_z(p));
  check_roots(p, roots);
  ASSERT_EQ(roots.size(), 3u);
  EXPECT_EQ(roots[1], Rational(1));
  EXPECT_TRUE(roots[1].is_rational());
  EXPECT_EQ(roots[2].defining_polynomial(), (std::vector<Integer>{-2, 0, 1}));
}

TEST(AlgebraicTest, DegenerateInputs) {
  EXPECT_THROW(AlgebraicReal::real_roots(std::vector<Integer>{}), std::invalid_argument);
  EXPECT_THROW(AlgebraicReal::real_roots(std::vector<Integer>{0, 0}), std::invalid_argument);
  EXPECT_TRUE(AlgebraicReal::real_roots(std::vector<Integer>{5}).empty());
  EXPECT_TRUE(AlgebraicReal::real_roots(std::vector<Integer>{1, 0, 1}).empty());  // t^2 + 1
  auto lin = AlgebraicReal::real_roots(std::vector<Integer>{3, 6, 0, 0});         // 6t + 3
  ASSERT_EQ(lin.size(), 1u);
  EXPECT_EQ(lin[0], q("-1/2"));
}

TEST(AlgebraicTest, RationalCoefficients) {
  auto roots = AlgebraicReal::real_roots(Poly{q("-1/4"), 0, 1});  // t^2 - 1/4
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_EQ(roots[0], q("-1/2"));
  EXPECT_EQ(roots[1], q("1/2"));
  auto r2 = AlgebraicReal::real_roots(Poly{q("-2/3"), 0, q("1/3")});  // (t^2 - 2)/3
  ASSERT_EQ(r2.size(), 2u);
  EXPECT_EQ(r2[1].defining_polynomial(), (std::vector<Integer>{-2, 0, 1}));
}

TEST(AlgebraicTest, RootsInClosedInterval) {
  // (t - 1)(t - 2)(t - 3)
  Poly p = mul(mul(Poly{-1, 1}, Poly{-2, 1}), Poly{-3, 1});
  auto a = AlgebraicReal::real_roots_in(to_z(p), Rational(1), Rational(2));
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0], Rational(1));
  EXPECT_EQ(a[1], Rational(2));
  EXPECT_EQ(AlgebraicReal::real_roots_in(to_z(p), q("1.5"), q("3")).size(), 2u);
  EXPECT_EQ(AlgebraicReal::real_roots_in(to_z(p), q("1.1"), q("1.9")).size(), 0u);
  EXPECT_EQ(AlgebraicReal::real_roots_in(p, q("0"), q("10")).size(), 3u);
  EXPECT_EQ(AlgebraicReal::from_isolating_interval(to_z(p), Rational(1), Rational(3)), Rational(2));
}

TEST(AlgebraicTest, EqualNumbersFromDifferentPolynomials) {
  auto a = AlgebraicReal::real_roots(std::vector<Integer>{-2, 0, 1});          // +-sqrt 2
  auto b = AlgebraicReal::real_roots(std::vector<Integer>{-4, 0, 0, 0, 1});    // t^4 - 4
  auto c = AlgebraicReal::real_roots(to_z(mul(Poly{-2, 0, 1}, Poly{-1, 1})));  // with t = 1
  ASSERT_EQ(b.size(), 2u);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(a[1], b[1]);
  EXPECT_EQ(a[0], b[0]);
  EXPECT_EQ(a[1], c[2]);
  EXPECT_EQ(a[1].compare(c[2]), 0);
  EXPECT_NE(a[1], c[1]);
  // sqrt(2) between the convergents 140/99 < sqrt 2 < 99/70, and sqrt(2) vs a
  // very close other root: t^2 - 2 - 1e-40.
  EXPECT_LT(a[1], q("99/70"));
  EXPECT_GT(a[1], q("140/99"));
  EXPECT_LT(a[1], q("1.4142135623730950488016887242097"));
  EXPECT_GT(a[1], q("1.4142135623730950488016887242096"));
  auto d = AlgebraicReal::real_roots(Poly{Rational(-2) - pow10_inv(40), 0, 1});
  EXPECT_LT(a[1], d[1]);
  EXPECT_GT(a[0], d[0]);
  EXPECT_EQ(d[1].sign_at(Poly{-2, 0, 1}), 1);
}

TEST(AlgebraicTest, RandomPolynomialsAgainstSturm) {
  std::mt19937_64 rng(31337);
  for (int trial = 0; trial < 60; ++trial) {
    int degree = 1 + static_cast<int>(rng() % 6);
    Poly p = random_poly(rng, degree, trial < 30 ? 20 : 1000000);
    auto roots = AlgebraicReal::real_roots(to_z(p));
    check_roots(p, roots);
    auto own = isolate(p, pow10_inv(40));
    // sign_at a random other polynomial, and at p, p', p * g.
    Poly g = random_poly(rng, 1 + static_cast<int>(rng() % 4), 30);
    for (std::size_t i = 0; i < roots.size(); ++i) {
      EXPECT_EQ(roots[i].sign_at(p), 0);
      EXPECT_EQ(roots[i].sign_at(mul(p, g)), 0);
      EXPECT_EQ(roots[i].sign_at(g), own_sign_at(p, own[i].first, own[i].second, g))
          << "trial " << trial << " root " << i;
      Poly dp = derivative(p);
      EXPECT_EQ(roots[i].sign_at(dp), own_sign_at(p, own[i].first, own[i].second, dp));
    }
  }
}

TEST(AlgebraicTest, SexticsFromProductsOfQuadratics) {
  // Products of three quadratics with close roots: 6 roots to order exactly.
  Poly p = mul(mul(Poly{-2, 0, 1}, Poly{Rational(-2) - pow10_inv(30), 0, 1}),
               Poly{q("-1/1000000"), 4, 1});
  auto roots = AlgebraicReal::real_roots(p);
  ASSERT_EQ(roots.size(), 6u);
  check_roots(p, roots);
  // Roots of different factors compared with each other.
  std::vector<AlgebraicReal> all;
  for (const Poly& f :
       {Poly{-2, 0, 1}, Poly{Rational(-2) - pow10_inv(30), 0, 1}, Poly{q("-1/1000000"), 4, 1}})
    for (auto& r : AlgebraicReal::real_roots(f)) all.push_back(r);
  std::sort(all.begin(), all.end());
  ASSERT_EQ(all.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(all[i], roots[i]) << i;
}

TEST(AlgebraicTest, RefineAndBounds) {
  auto x = AlgebraicReal::real_roots(std::vector<Integer>{-1, 4, 1})[1];
  x.refine(pow10_inv(50));
  auto [lo, hi] = x.isolating_interval();
  EXPECT_LE(Rational(hi - lo), pow10_inv(50));
  EXPECT_EQ(count_roots(Poly{-1, 4, 1}, lo, hi), 1);
  auto [blo, bhi] = x.bounds(pow10_inv(80));
  EXPECT_LE(Rational(bhi - blo), pow10_inv(80));
  // sqrt(5) - 2 in [blo, bhi]  <=>  (blo + 2)^2 <= 5 <= (bhi + 2)^2
  EXPECT_LE(Rational((blo + 2) * (blo + 2)), 5);
  EXPECT_GE(Rational((bhi + 2) * (bhi + 2)), 5);
  EXPECT_THROW(x.refine(Rational(0)), std::invalid_argument);
  // Copies share the refinement and stay equal.
  AlgebraicReal copy = x;
  EXPECT_EQ(copy, x);
}

TEST(AlgebraicTest, DecimalsCertified) {
  // to_decimal against an independent enclosure: truncation of the value.
  std::mt19937_64 rng(4242);
  for (int trial = 0; trial < 20; ++trial) {
    Poly p = random_poly(rng, 2 + static_cast<int>(rng() % 4), 1000);
    auto roots = AlgebraicReal::real_roots(to_z(p));
    auto own = isolate(p, pow10_inv(60));
    for (std::size_t i = 0; i < roots.size(); ++i) {
      if (roots[i].is_rational()) continue;
      std::string s = roots[i].to_decimal(32);
      Rational v = *parse_rational(s);
      auto dot = s.find('.');
      ASSERT_NE(dot, std::string::npos) << s;
      Rational ulp = pow10_inv(static_cast<int>(s.size() - dot - 1));
      // |v| <= |x| < |v| + ulp, with x in (own.first, own.second).
      if (s[0] != '-') {
        EXPECT_LE(v, own[i].first) << s;
        EXPECT_GE(Rational(v + ulp), own[i].second) << s;
      } else {
        EXPECT_GE(v, own[i].second) << s;
        EXPECT_LE(Rational(v - ulp), own[i].first) << s;
      }
    }
  }
}

TEST(AlgebraicTest, RationalBetween) {
  auto r = AlgebraicReal::real_roots(std::vector<Integer>{-2, 0, 1});
  Rational s = rational_between(r[0], r[1]);
  EXPECT_EQ(s, 0);
  AlgebraicReal a(Rational(1)), b = r[1];
  Rational m = rational_between(a, b);
  EXPECT_GT(m, 1);
  EXPECT_GT(b, m);
  EXPECT_EQ(m, q("4/3"));  // the simplest rational in (1, sqrt 2)
  auto d = AlgebraicReal::real_roots(Poly{Rational(-2) - pow10_inv(40), 0, 1});
  Rational between = rational_between(r[1], d[1]);
  EXPECT_GT(between, Rational(0));
  EXPECT_GT(Rational(between * between), 2);
  EXPECT_LT(Rational(between * between), Rational(2) + pow10_inv(40));
  EXPECT_THROW(rational_between(b, a), std::invalid_argument);
  EXPECT_THROW(rational_between(a, a), std::invalid_argument);
}

}  // namespace
}  // namespace fineplan
