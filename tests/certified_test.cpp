// Certified rounding (kernel/certified.h): every bound is checked independently,
// exactly where possible (squares, rational identities) and otherwise with MPFR
// at a much higher precision than the one that produced it.
#include "kernel/certified.h"

#include <gtest/gtest.h>
#include <mpfr.h>

#include <random>
#include <stdexcept>

#include "tests/support/mpfr_helpers.h"
#include "tests/support/rationals.h"

namespace fineplan {
namespace {

using namespace testing_support;

// A high-precision MPFR scratch value for the checks.
constexpr mpfr_prec_t kCheck = 2000;
using Big = BigFloat<kCheck>;

// sign(f(r) - x) decided from f(r) computed at 2000 bits with a given rounding,
// compared with x exactly (mpfr_cmp_q). The caller chooses the rounding so the
// check is itself safe (e.g. sin(hi) rounded down must still be >= x).
template <class F>
int cmp_f(F f, const Rational& r, const Rational& x, mpfr_rnd_t rounding_of_r,
          mpfr_rnd_t rounding_of_f) {
  Big a;
  mpfr_set_q(a.v, r.get_mpq_t(), rounding_of_r);
  f(a.v, a.v, rounding_of_f);
  return mpfr_cmp_q(a.v, x.get_mpq_t());
}

void expect_valid(const RationalBounds& b, const Rational& slack) {
  EXPECT_LE(b.lo, b.hi);
  EXPECT_LE(b.width(), slack);
  EXPECT_EQ(b.inner(), b.lo);
  EXPECT_EQ(b.outer(), b.hi);
}

TEST(CertifiedTest, DefaultSlackIs1e30) {
  EXPECT_EQ(default_slack(), pow10_inv(30));
}

TEST(CertifiedTest, SqrtBoundsSquareAroundX) {
  std::mt19937_64 rng(12345);
  std::vector<Rational> xs = {
      q("2"), q("3"), q("1/3"), q("143.3"), q("1e-20"), q("1e20"), q("12345678901234567890123/7")};
  for (int i = 0; i < 50; ++i)
    xs.push_back(frac(static_cast<long>(rng() % 1000000 + 1), static_cast<long>(rng() % 997 + 1)));
  for (const Rational& x0 : xs) {
    Rational x = x0;
    x.canonicalize();
    for (const Rational& slack : {default_slack(), pow10_inv(12), pow10_inv(60)}) {
      RationalBounds b = sqrt_bounds(x, slack);
      expect_valid(b, slack);
      EXPECT_GE(b.lo, 0);
      EXPECT_LE(Rational(b.lo * b.lo), x) << to_string(x);
      EXPECT_GE(Rational(b.hi * b.hi), x) << to_string(x);
    }
  }
}

TEST(CertifiedTest, SqrtOfSquaresAndZero) {
  RationalBounds z = sqrt_bounds(Rational(0));
  EXPECT_EQ(z.lo, 0);
  EXPECT_EQ(z.hi, 0);
  RationalBounds four = sqrt_bounds(Rational(4));
  EXPECT_TRUE(four.contains(Rational(2)));
  RationalBounds ninth = sqrt_bounds(Rational(1, 9));
  EXPECT_TRUE(ninth.contains(Rational(1, 3)));
  EXPECT_THROW(sqrt_bounds(Rational(-1)), std::domain_error);
  EXPECT_THROW(sqrt_bounds(Rational(2), Rational(0)), std::invalid_argument);
}

TEST(CertifiedTest, NormAndDistance) {
  RationalBounds n = norm_bounds(Rational(3), Rational(4));
  EXPECT_TRUE(n.contains(Rational(5)));
  RationalBounds d = distance_bounds(Point2{q("1/3"), q("-2")}, Point2{q("7.5"), q("1/7")});
  Rational sq = (q("7.5") - q("1/3")) * (q("7.5") - q("1/3")) + (q("1/7") + 2) * (q("1/7") + 2);
  expect_valid(d, default_slack());
  EXPECT_LE(Rational(d.lo * d.lo), sq);
  EXPECT_GE(Rational(d.hi * d.hi), sq);
}

TEST(CertifiedTest, ArcsinBoundsCheckedBySine) {
  std::vector<Rational> xs = {q("0"),     q("1"),       q("-1"),
                              q("1/2"),   q("-1/3"),    q("0.999999"),
                              q("1e-15"), q("2/143.3"), q("-0.7071067811865475244")};
  std::mt19937_64 rng(7);
  for (int i = 0; i < 30; ++i) xs.push_back(frac(static_cast<long>(rng() % 2001) - 1000, 1000));
  for (const Rational& x0 : xs) {
    Rational x = x0;
    x.canonicalize();
    RationalBounds b = arcsin_bounds(x);
    expect_valid(b, default_slack());
    // sin is increasing on [-pi/2, pi/2]; the bounds may pass +-pi/2 by the
    // slack, where sin(hi) <= 1 = x is still the right answer only with an
    // exactness check, so clamp the check to x = +-1 separately.
    if (x == 1) {
      EXPECT_LE(cmp_f(mpfr_sin, b.lo, x, MPFR_RNDU, MPFR_RNDU), 0);
      continue;
    }
    if (x == -1) {
      EXPECT_GE(cmp_f(mpfr_sin, b.hi, x, MPFR_RNDD, MPFR_RNDD), 0);
      continue;
    }
    // sin(lo) <= x: evaluate sin(lo) rounded up at 2000 bits; <= x proves it.
    EXPECT_LE(cmp_f(mpfr_sin, b.lo, x, MPFR_RNDU, MPFR_RNDU), 0) << to_string(x);
    // sin(hi) >= x: sin(hi) rounded down >= x proves it.
    EXPECT_GE(cmp_f(mpfr_sin, b.hi, x, MPFR_RNDD, MPFR_RNDD), 0) << to_string(x);
  }
  EXPECT_THROW(arcsin_bounds(q("1.0000001")), std::domain_error);
  EXPECT_THROW(arcsin_bounds(q("-2")), std::domain_error);
}

TEST(CertifiedTest, ArcsinOfHalfIsPiOverSix) {
  RationalBounds a = arcsin_bounds(q("1/2"));
  RationalBounds p = pi_bounds(pow10_inv(80));
  // pi/6 in [p.lo/6, p.hi/6], which must overlap [a.lo, a.hi] — and more:
  // a contains pi/6, so a.lo <= p.hi/6 and a.hi >= p.lo/6.
  EXPECT_LE(a.lo, Rational(p.hi / 6));
  EXPECT_GE(a.hi, Rational(p.lo / 6));
}

TEST(CertifiedTest, ArccosChecked) {
  for (const char* s : {"0", "1/2", "-1/2", "0.3", "-0.99"}) {
    Rational x = q(s);
    RationalBounds b = arccos_bounds(x);
    expect_valid(b, default_slack());
    // cos is decreasing on [0, pi]: cos(lo) >= x >= cos(hi).
    EXPECT_GE(cmp_f(mpfr_cos, b.lo, x, MPFR_RNDU, MPFR_RNDD), 0) << s;
    EXPECT_LE(cmp_f(mpfr_cos, b.hi, x, MPFR_RNDD, MPFR_RNDU), 0) << s;
  }
}

TEST(CertifiedTest, PiAgainstKnownDigits) {
  RationalBounds p = pi_bounds(pow10_inv(45));
  // pi = 3.14159265358979323846264338327950288419716939937510...
  Rational below = q("3.141592653589793238462643383279502884197169399375");
  Rational above = q("3.141592653589793238462643383279502884197169399376");
  // below < pi < above and p.lo <= pi <= p.hi, p.hi - p.lo <= 1e-45.
  EXPECT_LE(p.width(), pow10_inv(45));
  EXPECT_GT(p.hi, below);
  EXPECT_LT(p.lo, above);
  EXPECT_GT(p.lo, Rational(below - pow10_inv(45)));
  EXPECT_LT(p.hi, Rational(above + pow10_inv(45)));
}

TEST(CertifiedTest, DegreesRadiansConsistent) {
  RationalBounds p = pi_bounds(pow10_inv(80));
  for (const char* s : {"0", "1", "-1", "45", "-179.5", "1/3", "1e6"}) {
    Rational d = q(s);
    RationalBounds r = degrees_to_radians_bounds(d);
    expect_valid(r, default_slack());
    // d*pi/180 lies in d/180 * [p.lo, p.hi] (ends swapped for d < 0).
    Rational a = d / 180 * p.lo, b = d / 180 * p.hi;
    if (a > b) std::swap(a, b);
    EXPECT_LE(r.lo, b) << s;
    EXPECT_GE(r.hi, a) << s;
    RationalBounds back = radians_to_degrees_bounds(r.lo);
    RationalBounds back_hi = radians_to_degrees_bounds(r.hi);
    EXPECT_LE(back.lo, d);
    EXPECT_GE(back_hi.hi, d);
  }
}

TEST(CertifiedTest, CosSinBoundsCheckedAtHighPrecision) {
  std::mt19937_64 rng(99);
  // Not 0: there cos and sin are exact and the 1e-500 margin below cannot
  // fit; 0 is checked separately.
  std::vector<Rational> angles = {q("1"),     q("-1/3"),    q("100"),
                                  q("1e-10"), q("355/113"), q("-22/7")};
  for (int i = 0; i < 30; ++i)
    angles.push_back(frac(static_cast<long>(rng() % 20000) + 1, 1777) * (i % 2 ? 1 : -1));
  for (const Rational& a0 : angles) {
    Rational a = a0;
    a.canonicalize();
    RationalBounds c = cos_bounds(a), s = sin_bounds(a);
    expect_valid(c, default_slack());
    expect_valid(s, default_slack());
    // At 2000 bits the angle's rounding error is ~2^-1990 * |a|, far below the
    // gap we test: cos(a) rounded up/down and moved by 1e-500 must still be
    // inside (the bounds are wider than the exact value by no less than 0).
    Big v, e;
    mpfr_set_q(v.v, a.get_mpq_t(), MPFR_RNDN);
    mpfr_cos(v.v, v.v, MPFR_RNDN);
    mpfr_set_q(e.v, pow10_inv(500).get_mpq_t(), MPFR_RNDU);
    Big lo, hi;
    mpfr_sub(lo.v, v.v, e.v, MPFR_RNDD);
    mpfr_add(hi.v, v.v, e.v, MPFR_RNDU);
    EXPECT_LE(mpfr_cmp_q(lo.v, c.hi.get_mpq_t()), 0);
    EXPECT_GE(mpfr_cmp_q(hi.v, c.lo.get_mpq_t()), 0);
    EXPECT_LE(mpfr_cmp_q(hi.v, c.hi.get_mpq_t()), 0) << to_string(a);
    EXPECT_GE(mpfr_cmp_q(lo.v, c.lo.get_mpq_t()), 0) << to_string(a);
    mpfr_set_q(v.v, a.get_mpq_t(), MPFR_RNDN);
    mpfr_sin(v.v, v.v, MPFR_RNDN);
    mpfr_sub(lo.v, v.v, e.v, MPFR_RNDD);
    mpfr_add(hi.v, v.v, e.v, MPFR_RNDU);
    EXPECT_LE(mpfr_cmp_q(hi.v, s.hi.get_mpq_t()), 0) << to_string(a);
    EXPECT_GE(mpfr_cmp_q(lo.v, s.lo.get_mpq_t()), 0) << to_string(a);
    // cos^2 + sin^2 = 1 must be compatible with the bounds (exact check).
    auto sq_lo = [](const RationalBounds& b) -> Rational {
      if (b.lo <= 0 && b.hi >= 0) return 0;
      return std::min(b.lo * b.lo, b.hi * b.hi);
    };
    auto sq_hi = [](const RationalBounds& b) -> Rational {
      return std::max(b.lo * b.lo, b.hi * b.hi);
    };
    EXPECT_LE(sq_lo(c) + sq_lo(s), 1);
    EXPECT_GE(sq_hi(c) + sq_hi(s), 1);
  }
  RationalBounds c0 = cos_bounds(Rational(0));
  EXPECT_TRUE(c0.contains(Rational(1)));
  EXPECT_LE(c0.hi, 1);  // clamped
}

TEST(CertifiedTest, Atan2Bounds) {
  RationalBounds p = pi_bounds(pow10_inv(80));
  // Exact special angles: atan2(1, 1) = pi/4, atan2(0, -1) = pi, atan2(-1, 0) = -pi/2.
  RationalBounds a = atan2_bounds(Rational(1), Rational(1));
  EXPECT_LE(a.lo, Rational(p.hi / 4));
  EXPECT_GE(a.hi, Rational(p.lo / 4));
  RationalBounds b = atan2_bounds(Rational(0), Rational(-3));
  EXPECT_LE(b.lo, p.hi);
  EXPECT_GE(b.hi, p.lo);
  EXPECT_GT(b.lo, 3);  // +pi, not -pi
  RationalBounds c = atan2_bounds(Rational(-5), Rational(0));
  EXPECT_LE(c.lo, Rational(-p.lo / 2));
  EXPECT_GE(c.hi, Rational(-p.hi / 2));
  // Scaling invariance with non-integer inputs: atan2(y, x) checked through
  // tan of the bounds: for x > 0, tan(lo) <= y/x <= tan(hi).
  for (const char* ys : {"1/3", "-7/2", "143.3", "1e-9"}) {
    Rational y = q(ys), x = q("2/7");
    RationalBounds r = atan2_bounds(y, x);
    expect_valid(r, default_slack());
    Rational ratio = y / x;
    EXPECT_LE(cmp_f(mpfr_tan, r.lo, ratio, MPFR_RNDU, MPFR_RNDU), 0) << ys;
    EXPECT_GE(cmp_f(mpfr_tan, r.hi, ratio, MPFR_RNDD, MPFR_RNDD), 0) << ys;
  }
  RationalBounds d = atan2_degrees_bounds(Rational(1), Rational(1));
  EXPECT_TRUE(d.contains(Rational(45)));
  RationalBounds e = atan2_degrees_bounds(Rational(0), Rational(-1));
  EXPECT_TRUE(e.contains(Rational(180)));
  EXPECT_THROW(atan2_bounds(Rational(0), Rational(0)), std::domain_error);
}

TEST(CertifiedTest, TanHalfDegrees) {
  EXPECT_TRUE(tan_half_degrees_bounds(Rational(90)).contains(Rational(1)));
  EXPECT_TRUE(tan_half_degrees_bounds(Rational(-90)).contains(Rational(-1)));
  EXPECT_TRUE(tan_half_degrees_bounds(Rational(0)).contains(Rational(0)));
  EXPECT_TRUE(tan_half_degrees_bounds(Rational(450)).contains(Rational(1)));
  EXPECT_THROW(tan_half_degrees_bounds(Rational(180)), std::domain_error);
  EXPECT_THROW(tan_half_degrees_bounds(Rational(-540)), std::domain_error);
  // Near the pole: 179.9999999 deg, t ~ 1.1e9; still of width <= slack.
  RationalBounds near = tan_half_degrees_bounds(q("179.9999999"), pow10_inv(50));
  EXPECT_LE(near.width(), pow10_inv(50));
  EXPECT_GT(near.lo, Rational(1000000000));
}

TEST(CertifiedTest, ReduceDegrees) {
  EXPECT_EQ(reduce_degrees(Rational(180)), 180);
  EXPECT_EQ(reduce_degrees(Rational(-180)), 180);
  EXPECT_EQ(reduce_degrees(Rational(540)), 180);
  EXPECT_EQ(reduce_degrees(Rational(181)), -179);
  EXPECT_EQ(reduce_degrees(Rational(-181)), 179);
  EXPECT_EQ(reduce_degrees(Rational(720)), 0);
  EXPECT_EQ(reduce_degrees(q("-359.5")), q("0.5"));
  EXPECT_EQ(reduce_degrees(q("1/3")), q("1/3"));
}

// Brute force: the smallest denominator d such that some n/d lies in [lo, hi].
Rational brute_simplest(const Rational& lo, const Rational& hi) {
  for (long d = 1;; ++d) {
    // smallest |n| with lo <= n/d <= hi
    Rational a = lo * d, b = hi * d;
    Integer n0;
    mpz_cdiv_q(n0.get_mpz_t(), a.get_num().get_mpz_t(), a.get_den().get_mpz_t());
    Integer n1;
    mpz_fdiv_q(n1.get_mpz_t(), b.get_num().get_mpz_t(), b.get_den().get_mpz_t());
    if (n0 <= n1) {
      Integer n = n0;
      if (n0 <= 0 && n1 >= 0)
        n = 0;
      else if (n1 < 0)
        n = n1;
      Rational r(n, d);
      r.canonicalize();
      return r;
    }
  }
}

TEST(CertifiedTest, SimplestRational) {
  EXPECT_EQ(simplest_rational(q("-1/2"), q("1/3")), 0);
  EXPECT_EQ(simplest_rational(q("0.3"), q("0.34")), q("1/3"));
  EXPECT_EQ(simplest_rational(q("-0.34"), q("-0.3")), q("-1/3"));
  EXPECT_EQ(simplest_rational(q("2"), q("2")), 2);
  EXPECT_EQ(simplest_rational(q("2.5"), q("3")), 3);
  EXPECT_EQ(simplest_rational(q("3.14159"), q("3.1416")), q("355/113"));
  EXPECT_EQ(simplest_rational(q("7/3"), q("7/3")), q("7/3"));
  EXPECT_THROW(simplest_rational(Rational(1), Rational(0)), std::invalid_argument);
  std::mt19937_64 rng(2024);
  for (int i = 0; i < 400; ++i) {
    Rational a = frac(static_cast<long>(rng() % 4001) - 2000, static_cast<long>(rng() % 300 + 1));
    Rational w = frac(static_cast<long>(rng() % 50), static_cast<long>(rng() % 5000 + 1));
    Rational b = a + w;
    Rational s = simplest_rational(a, b);
    Rational brute = brute_simplest(a, b);
    EXPECT_EQ(s, brute) << to_string(a) << " " << to_string(b);
  }
}

TEST(CertifiedTest, CommonDecimal) {
  EXPECT_EQ(*common_decimal(q("1/3"), q("1/3"), 5), to_decimal(q("1/3"), 5));
  EXPECT_EQ(*common_decimal(q("0.12345678"), q("0.12345679"), 5), "0.1234567");
  EXPECT_EQ(*common_decimal(q("-0.12345679"), q("-0.12345678"), 5), "-0.1234567");
  EXPECT_FALSE(common_decimal(q("0.1234567"), q("0.1234568"), 5));
  EXPECT_FALSE(common_decimal(q("-0.1"), q("0.1"), 5));
  EXPECT_FALSE(common_decimal(q("0.99999999"), q("1.0000001"), 3));
  EXPECT_EQ(*common_decimal(q("123456.78"), q("123456.781"), 2), "123456");
  EXPECT_EQ(*common_decimal(q("1.5e-20"), q("1.50001e-20"), 3), "0.000000000000000000015000");
}

}  // namespace
}  // namespace fineplan
