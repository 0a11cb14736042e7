// Q(theta) arithmetic against identities that hold exactly, and decimals
// against independently known digits.
#include <gtest/gtest.h>

#include "kernel/root_number.h"

namespace fineplan {
namespace {

std::shared_ptr<const AlgebraicReal> sqrt5_minus_2() {
  auto roots = AlgebraicReal::real_roots_in(std::vector<Integer>{-1, 4, 1}, 0, 1);
  return std::make_shared<AlgebraicReal>(roots.at(0));
}

TEST(RootNumber, MinimalPolynomialVanishes) {
  auto th = sqrt5_minus_2();
  RootNumber t = RootNumber::generator(th);
  EXPECT_EQ((t * t + 4 * t - 1).sign(), 0);
  EXPECT_EQ(((t + 2) * (t + 2) - 5).sign(), 0);
  EXPECT_GT(t.sign(), 0);
}

// theta = sqrt 2 as a root of the reducible (t^2 - 2)(t^2 - 3): reduction
// modulo it leaves (t^2 - 2) t + k non-constant, though it equals k at theta.
// Its decimal is k's, above and below zero (truncation goes toward zero, so
// the exact decimal is the upper bound's above zero and the lower one's below).
TEST(RootNumber, HiddenDecimalsOfBothSigns) {
  auto roots =
      AlgebraicReal::real_roots_in(std::vector<Integer>{6, 0, -5, 0, 1}, 1, Rational(3, 2));
  ASSERT_EQ(roots.size(), 1u);
  auto th = std::make_shared<AlgebraicReal>(roots[0]);
  RootNumber t = RootNumber::generator(th);
  for (int k : {25, -25}) {
    RootNumber v = (t * t - 2) * t + k;
    EXPECT_EQ(v.to_decimal(), std::to_string(k));
    EXPECT_EQ((v - k).sign(), 0);
  }
  RootNumber w = (t * t - 2) * t - Rational(5, 2);
  EXPECT_EQ(w.to_decimal(), "-2.5");
}

TEST(RootNumber, InverseIsThetaPlusFour) {
  // theta^2 + 4 theta = 1  =>  1/theta = theta + 4.
  auto th = sqrt5_minus_2();
  RootNumber t = RootNumber::generator(th);
  EXPECT_EQ(compare(RootNumber(1) / t, t + 4), 0);
  EXPECT_NE(compare(RootNumber(1) / t, t + Rational(4001, 1000)), 0);
}

TEST(RootNumber, CosineAtTheFlushOrientation) {
  // tan(phi/2) = sqrt5 - 2 means tan(phi) = 1/2: cos^2 = 4/5, sin = cos / 2.
  auto th = sqrt5_minus_2();
  RootNumber t = RootNumber::generator(th);
  RootNumber c = (1 - t * t) / (1 + t * t), s = 2 * t / (1 + t * t);
  EXPECT_EQ((c * c - Rational(4, 5)).sign(), 0);
  EXPECT_EQ(compare(s * 2, c), 0);
  EXPECT_EQ((c * c + s * s - 1).sign(), 0);
  // 2/sqrt(5) = 0.894427190999915878563669467492510494329...
  EXPECT_EQ(c.to_decimal(30).substr(0, 32), "0.894427190999915878563669467492");
  EXPECT_NEAR(c.approx(), 0.8944271909999159, 1e-15);
}

TEST(RootNumber, OrderAgainstRationals) {
  auto th = sqrt5_minus_2();
  RootNumber t = RootNumber::generator(th);
  EXPECT_LT(compare(t, Rational(23607, 100000)), 0);
  EXPECT_GT(compare(t, Rational(23606, 100000)), 0);
  auto [lo, hi] = t.bounds(Rational(1, 1000000));
  EXPECT_LE(hi - lo, Rational(1, 1000000));
  EXPECT_LT(lo * lo + 4 * lo - 1, 0);  // f increasing on (0, 1): f(lo) <= 0 <= f(hi)
  EXPECT_GT(hi * hi + 4 * hi - 1, 0);
}

TEST(RootNumber, DivisionByZeroIsRefused) {
  auto th = sqrt5_minus_2();
  RootNumber t = RootNumber::generator(th);
  EXPECT_THROW((void)(RootNumber(1) / (t * t + 4 * t - 1)), std::domain_error);
}

TEST(RootNumber, ConstantsStayRational) {
  RootNumber a(Rational(3, 7)), b(Rational(-2, 5));
  auto v = (a * b + a / b).rational_value();
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(*v, Rational(3, 7) * Rational(-2, 5) + Rational(3, 7) / Rational(-2, 5));
}

}  // namespace
}  // namespace fineplan
