// Orientation::from_degrees and Orientation::degrees_decimal (kernel/degrees.cpp),
// checked against MPFR at 3000 bits and exact rational identities.
#include <gtest/gtest.h>
#include <mpfr.h>

#include <random>

#include "kernel/algebraic.h"
#include "kernel/orientation.h"
#include "tests/support/mpfr_helpers.h"
#include "tests/support/rationals.h"

namespace fineplan {
namespace {

using namespace testing_support;

constexpr mpfr_prec_t kCheck = 3000;
using Big = BigFloat<kCheck>;

// A random fraction (rng() % num_mod - num_offset) / (rng() % den_mod + 1).
Rational random_fraction(std::mt19937_64& rng, unsigned long num_mod, long num_offset,
                         unsigned long den_mod) {
  Rational r(Integer(static_cast<long>(rng() % num_mod) - num_offset),
             Integer(static_cast<long>(rng() % den_mod + 1)));
  r.canonicalize();
  return r;
}

// phi + 360 k in (-180, 180].
Rational reduce_independently(Rational phi) {
  while (phi > 180) phi -= 360;
  while (phi <= -180) phi += 360;
  return phi;
}

// tan(phi/2), phi in degrees, at 3000 bits: [lo, hi] certified by rounding
// phi down/up (tan increasing on the reduced range) and tan down/up. The
// caller passes phi already in (-180, 180).
std::pair<Rational, Rational> tan_half_reference(const Rational& phi) {
  Big a, b;
  mpfr_set_q(a.v, phi.get_mpq_t(), MPFR_RNDD);
  mpfr_tanu(a.v, a.v, 720, MPFR_RNDD);
  mpfr_set_q(b.v, phi.get_mpq_t(), MPFR_RNDU);
  mpfr_tanu(b.v, b.v, 720, MPFR_RNDU);
  return {to_q(a.v), to_q(b.v)};
}

// 2 atan(t) in degrees at 3000 bits, as certified [lo, hi].
std::pair<Rational, Rational> degrees_reference(const Orientation& o) {
  Big y, x, lo, hi;
  mpfr_set_z(y.v, o.u().get_mpz_t(), MPFR_RNDN);  // exact: |u| << 2^3000
  mpfr_set_z(x.v, o.w().get_mpz_t(), MPFR_RNDN);
  mpfr_atan2u(lo.v, y.v, x.v, 360, MPFR_RNDD);
  mpfr_atan2u(hi.v, y.v, x.v, 360, MPFR_RNDU);
  return {Rational(2 * to_q(lo.v)), Rational(2 * to_q(hi.v))};
}

// The Farey neighbours of p/q (q > 1) among fractions of denominator < q:
// the closest smaller and larger fractions of smaller denominator. If both lie
// outside an interval around p/q, p/q has the smallest denominator in it.
std::pair<Rational, Rational> farey_neighbours(const Rational& t) {
  const Integer& p = t.get_num();
  const Integer& d = t.get_den();
  Integer g, s, u;
  mpz_gcdext(g.get_mpz_t(), s.get_mpz_t(), u.get_mpz_t(), p.get_mpz_t(), d.get_mpz_t());
  // s p + u d = 1: the left neighbour p'/q' has p q' - d p' = 1, q' = s, p' = -u,
  // shifted by multiples of (p, d) so that 0 < q' <= d.
  Integer k;
  Integer qs = s;
  mpz_fdiv_q(k.get_mpz_t(), qs.get_mpz_t(), d.get_mpz_t());  // s = k d + r, 0 <= r < d
  Integer q1 = s - k * d;
  Integer p1 = -u - k * p;
  if (q1 == 0) {
    q1 += d;
    p1 += p;
  }
  EXPECT_EQ(Integer(p * q1 - d * p1), 1);
  Rational left(p1, q1), right(Integer(p - p1), Integer(d - q1));
  left.canonicalize();
  right.canonicalize();
  return {left, right};
}

// The properties from_degrees promises at a phi with t irrational.
void check_from_degrees(const Rational& degrees) {
  Orientation o = Orientation::from_degrees(degrees);
  // Reduce independently: phi = degrees + 360 k in (-180, 180].
  const Rational phi = reduce_independently(degrees);
  ASSERT_FALSE(o.is_infinite()) << to_string(degrees);
  auto [lo, hi] = tan_half_reference(phi);
  Rational t = o.t();
  Rational r = pow10_inv(30);
  // |t - tan(phi/2)| < 1e-30, certified: t in (hi - r, lo + r).
  EXPECT_GT(t, Rational(hi - r)) << to_string(degrees);
  EXPECT_LT(t, Rational(lo + r)) << to_string(degrees);
  // Smallest denominator: every fraction of smaller denominator is at least
  // as far as a Farey neighbour, which lies beyond 1e-30 of tan(phi/2).
  if (t.get_den() > 1) {
    auto [left, right] = farey_neighbours(t);
    EXPECT_LT(left, Rational(lo - r)) << to_string(degrees);
    EXPECT_GT(right, Rational(hi + r)) << to_string(degrees);
  }
}

TEST(DegreesTest, ExactSpecialAngles) {
  EXPECT_EQ(Orientation::from_degrees(Rational(0)), Orientation::from_t(Rational(0)));
  EXPECT_EQ(Orientation::from_degrees(Rational(90)), Orientation::from_t(Rational(1)));
  EXPECT_EQ(Orientation::from_degrees(Rational(-90)), Orientation::from_t(Rational(-1)));
  EXPECT_EQ(Orientation::from_degrees(Rational(360)), Orientation::from_t(Rational(0)));
  EXPECT_EQ(Orientation::from_degrees(Rational(450)), Orientation::from_t(Rational(1)));
  EXPECT_EQ(Orientation::from_degrees(Rational(-270)), Orientation::from_t(Rational(1)));
  EXPECT_TRUE(Orientation::from_degrees(Rational(180)).is_infinite());
  EXPECT_TRUE(Orientation::from_degrees(Rational(-180)).is_infinite());
  EXPECT_TRUE(Orientation::from_degrees(Rational(540)).is_infinite());
  EXPECT_TRUE(Orientation::from_degrees(Rational(-900)).is_infinite());
  EXPECT_EQ(Orientation::from_degrees(Rational(90)).u(), 1);
  EXPECT_EQ(Orientation::from_degrees(Rational(90)).w(), 1);
}

TEST(DegreesTest, SixtyDegrees) {
  Orientation o = Orientation::from_degrees(Rational(60));
  Rational t = o.t();
  // |t - 1/sqrt(3)| <= 1e-30 implies |3 t^2 - 1| = 3 |t - s| |t + s| < 3.5e-30.
  Rational e = 3 * t * t - 1;
  EXPECT_LT(abs(e), Rational(35) * pow10_inv(31));
  EXPECT_GT(t.get_den(), Integer(1000000));  // not a coarse approximation
  check_from_degrees(Rational(60));
  // Symmetric: from_degrees(-x) = -from_degrees(x).
  EXPECT_EQ(Orientation::from_degrees(Rational(-60)).t(), Rational(-t));
  // 1/sqrt(3) = 0.57735026918962576450914878050195745564760175127...
  EXPECT_EQ(to_decimal(t, 28).substr(0, 30), "0.5773502691896257645091487805");
}

TEST(DegreesTest, FractionalAndLargeDegrees) {
  for (const char* s : {"1/3", "-45", "45", "12.5", "0.000001", "-0.000001", "179.9999999",
                        "-179.9999999", "1e-20", "123456789.123", "359.5", "-1e6"})
    check_from_degrees(q(s));
}

TEST(DegreesTest, RandomDegreesCheckedAtHighPrecision) {
  std::mt19937_64 rng(20240611);
  for (int i = 0; i < 200; ++i) {
    const Rational d = random_fraction(rng, 7200001, 3600000, 9999);
    const Rational phi = reduce_independently(d);
    if (phi == 180 || phi == 0 || phi == 90 || phi == -90) continue;
    check_from_degrees(d);
  }
}

TEST(DegreesTest, DecimalSpecialValues) {
  EXPECT_EQ(Orientation().degrees_decimal(), "0");
  EXPECT_EQ(Orientation::infinity().degrees_decimal(), "180");
  EXPECT_EQ(Orientation::from_t(Rational(1)).degrees_decimal(), "90");
  EXPECT_EQ(Orientation::from_t(Rational(-1)).degrees_decimal(), "-90");
}

// Found by fuzz_cli_numbers (docs/fuzzing.md): a huge |t| took MPFR seconds
// to minutes (about log2|t| bits to round atan2 next to 180).
TEST(DegreesTest, DecimalOfHugeT) {
  const Rational huge = *parse_rational("1e100000");
  EXPECT_EQ(Orientation::from_t(huge).degrees_decimal(), "179.9999999999999999999999999999999");
  EXPECT_EQ(Orientation::from_t(-huge).degrees_decimal(), "-179.9999999999999999999999999999999");
  EXPECT_EQ(Orientation::from_t(Rational(7) / pow10_inv(41)).degrees_decimal(),
            Orientation::from_t(Rational(7) / pow10_inv(39)).degrees_decimal());
}

// Exponents beyond 1e100000 are refused, not computed (one digit more used to
// pass the cap).
TEST(DegreesTest, ExponentCap) {
  EXPECT_TRUE(parse_rational("1e100000"));
  EXPECT_TRUE(parse_rational("1e-100000"));
  EXPECT_FALSE(parse_rational("1e100001"));
  EXPECT_FALSE(parse_rational("1e0180001"));
  EXPECT_FALSE(parse_orientation("t=1001.e0180001"));
}

// Each side of a quotient within the cap does not keep the quotient within
// it: 5003/51e-100000 is 5003e100000/51, a numerator of 100004 digits, which
// printed would not read back (fuzz finding 5, fuzz/findings/). The value's
// numerator and denominator are held to the cap; every value read reads back.
TEST(DegreesTest, QuotientCap) {
  EXPECT_FALSE(parse_rational("5003/51e-100000"));
  EXPECT_FALSE(parse_rational("1e-100000/1e100000"));
  for (const char* text : {"5003/51e-99990", "1e100000/7", "-3e-50000/7e50000"}) {
    auto q = parse_rational(text);
    ASSERT_TRUE(q) << text;
    EXPECT_EQ(parse_rational(to_string(*q)), q) << text;
  }
  bool too_large = false;
  EXPECT_TRUE(parse_input_number("7/1e-1999", &too_large));  // 2000 digits
  EXPECT_FALSE(too_large);
  EXPECT_FALSE(parse_input_number("11/1e-1999", &too_large));  // 2001 digits
  EXPECT_TRUE(too_large);
}

TEST(DegreesTest, DecimalKnownDigits) {
  // 2 atan(1/2) = 53.130102354155978703144387440906589342408428599290... deg
  std::string a = Orientation::from_t(Rational(1, 2)).degrees_decimal(40);
  EXPECT_EQ(a, "53.1301023541559787031443874409065893424084");
  // 2 atan(-7/3) = -133.602818972703623540489732173887329135330754532611... deg
  std::string b = Orientation::from_t(q("-7/3")).degrees_decimal(32);
  EXPECT_EQ(b, "-133.6028189727036235404897321738873");
}

// The decimal is the truncation of the certified value: |D| <= |phi| < |D| + ulp.
void check_decimal(const Orientation& o, int digits) {
  std::string s = o.degrees_decimal(digits);
  auto parsed = parse_rational(s);
  ASSERT_TRUE(parsed) << s;
  Rational value = *parsed;
  auto [lo, hi] = degrees_reference(o);
  auto dot = s.find('.');
  long frac = dot == std::string::npos ? 0 : static_cast<long>(s.size() - dot - 1);
  Rational ulp = pow10_inv(static_cast<int>(frac));
  // Significant digits printed >= digits.
  std::string sig;
  for (char c : s)
    if (c >= '0' && c <= '9') sig.push_back(c);
  sig.erase(0, sig.find_first_not_of('0'));
  EXPECT_GE(static_cast<int>(sig.size()), digits) << s;
  if (sgn(value) >= 0) {
    EXPECT_LE(value, lo) << s;
    EXPECT_GT(Rational(value + ulp), hi) << s;
  } else {
    EXPECT_GE(value, hi) << s;
    EXPECT_LT(Rational(value - ulp), lo) << s;
  }
}

TEST(DegreesTest, DecimalTruncationCertified) {
  std::mt19937_64 rng(77);
  for (int i = 0; i < 100; ++i) {
    const Rational t = random_fraction(rng, 2000001, 1000000, 100000);
    if (t == 0 || t == 1 || t == -1) continue;
    for (int digits : {5, 32, 60}) check_decimal(Orientation::from_t(t), digits);
  }
  check_decimal(Orientation::from_t(q("1e-40")), 32);
  check_decimal(Orientation::from_t(q("1e40")), 32);
}

TEST(DegreesTest, RoundTrip) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 100; ++i) {
    Rational d(Integer(static_cast<long>(rng() % 3599999) - 1799999), Integer(10000));
    d.canonicalize();
    Orientation o = Orientation::from_degrees(d);
    if (o.is_infinite()) continue;
    Rational back = *parse_rational(o.degrees_decimal(32));
    // dphi/dt = 2 / (1 + t^2) rad <= 115 deg per unit of t: 1e-30 in t moves
    // phi by < 1.2e-28 deg; the decimal truncates at ~34 significant digits.
    EXPECT_LT(abs(Rational(back - d)), Rational(2) * pow10_inv(28)) << to_string(d);
    // And the exact orientation parses back to itself.
    EXPECT_EQ(Orientation::from_degrees(d), *parse_orientation(to_decimal(d, 40)));
  }
}

// AlgebraicReal::degrees_decimal of t = sqrt(c) (the positive root of t^2 - c),
// against 2 atan(sqrt(c)) deg computed by MPFR at 3000 bits with outward
// rounding (sqrt and atan increasing), and the rational case against
// Orientation::degrees_decimal.
TEST(DegreesTest, AlgebraicDecimalCertified) {
  std::mt19937_64 rng(11);
  int irrational = 0;
  for (int i = 0; i < 60; ++i) {
    const Rational c = random_fraction(rng, 1000000, 0, 1000);
    if (c == 0) continue;
    const std::vector<Rational> poly = {-c, 0, 1};
    const std::vector<AlgebraicReal> roots = AlgebraicReal::real_roots(poly);
    ASSERT_EQ(roots.size(), 2u);
    const AlgebraicReal& t = roots[1];
    if (auto r = t.rational_value()) {
      EXPECT_EQ(t.degrees_decimal(32), Orientation::from_t(*r).degrees_decimal(32));
      continue;
    }
    ++irrational;
    Big lo, hi, pi_lo, pi_hi;
    mpfr_set_q(lo.v, c.get_mpq_t(), MPFR_RNDD);
    mpfr_sqrt(lo.v, lo.v, MPFR_RNDD);
    mpfr_atan(lo.v, lo.v, MPFR_RNDD);
    mpfr_set_q(hi.v, c.get_mpq_t(), MPFR_RNDU);
    mpfr_sqrt(hi.v, hi.v, MPFR_RNDU);
    mpfr_atan(hi.v, hi.v, MPFR_RNDU);
    mpfr_const_pi(pi_lo.v, MPFR_RNDD);
    mpfr_const_pi(pi_hi.v, MPFR_RNDU);
    // phi = 360 atan(t) / pi > 0.
    mpfr_mul_ui(lo.v, lo.v, 360, MPFR_RNDD);
    mpfr_div(lo.v, lo.v, pi_hi.v, MPFR_RNDD);
    mpfr_mul_ui(hi.v, hi.v, 360, MPFR_RNDU);
    mpfr_div(hi.v, hi.v, pi_lo.v, MPFR_RNDU);
    // degrees_decimal's contract for an algebraic t (kernel/algebraic.h): at
    // least `digits` correct significant digits. The decimal is the
    // truncation of the enclosure's common digits, or, when they do not
    // settle (a decimal angle), of its lower end once the enclosure is
    // 10^-(digits + 2) wide relatively: within 2 10^-(digits + 1) of phi
    // relatively either way.
    const Rational phi_lo = to_q(lo.v), phi_hi = to_q(hi.v);
    for (int digits : {5, 32, 50}) {
      const auto d = parse_rational(t.degrees_decimal(digits));
      ASSERT_TRUE(d);
      const Rational tol = 2 * phi_lo * pow10_inv(digits + 1);
      EXPECT_LE(abs(Rational(*d - phi_lo)), tol) << t.degrees_decimal(digits);
      EXPECT_LE(abs(Rational(*d - phi_hi)), tol) << t.degrees_decimal(digits);
    }
    // The negative root: phi is odd in t.
    const std::string neg = roots[0].degrees_decimal(32), pos = t.degrees_decimal(32);
    ASSERT_EQ(neg.front(), '-');
    EXPECT_EQ(neg.substr(1), pos);
  }
  EXPECT_GT(irrational, 40);
}

// phi may be a decimal: t = tan(15 deg) = 2 - sqrt(3) and tan(75 deg) = 2 +
// sqrt(3), the roots of t^2 - 4 t + 1, are phi = 30 and 150 deg. The written
// decimal is within one unit of the 32nd significant digit.
TEST(DegreesTest, AlgebraicDecimalOfADecimalAngle) {
  const std::vector<AlgebraicReal> roots =
      AlgebraicReal::real_roots(std::vector<Integer>{1, -4, 1});
  ASSERT_EQ(roots.size(), 2u);
  const Rational expected[2] = {30, 150};
  for (int k = 0; k < 2; ++k) {
    const auto d = parse_rational(roots[k].degrees_decimal(32));
    ASSERT_TRUE(d);
    EXPECT_LE(abs(Rational(*d - expected[k])), Rational(expected[k] * pow10_inv(31)))
        << roots[k].degrees_decimal(32);
  }
}

// The short isolating interval of INTERFACE §3: decimal ends around sqrt(c),
// the only root of t^2 - c inside (lo^2 < c < hi^2 and lo > 0 > -sqrt(c)), and
// short: ends of the grid 10^-k that bounds of width 10^-k widened by a grid
// step each side give, so hi - lo <= 5 10^-k, where 10^k is at least the least
// power of ten the ends' denominators divide.
TEST(DegreesTest, DecimalIsolatingInterval) {
  std::mt19937_64 rng(12);
  for (int i = 0; i < 40; ++i) {
    const Rational c = random_fraction(rng, 100000, 0, 100) + 1;
    const AlgebraicReal t = AlgebraicReal::real_roots(std::vector<Rational>{-c, 0, 1})[1];
    if (t.is_rational()) continue;
    const auto [lo, hi] = t.decimal_isolating_interval();
    EXPECT_GT(lo, 0);
    EXPECT_LT(Rational(lo * lo), c);
    EXPECT_GT(Rational(hi * hi), c);
    const Integer den = lcm(lo.get_den(), hi.get_den());
    Integer ten = 1;
    while (ten % den != 0 && ten < den * den * 1000) ten *= 10;
    ASSERT_EQ(ten % den, 0) << to_string(lo) << " " << to_string(hi);  // decimal ends
    EXPECT_LE(Rational(hi - lo), Rational(5, ten));
    EXPECT_EQ(AlgebraicReal::from_isolating_interval(t.defining_polynomial(), lo, hi), t);
  }
}

}  // namespace
}  // namespace fineplan
