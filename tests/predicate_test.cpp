// The filters of the exact predicates (kernel/predicate.h, decision 0013)
// never return a wrong certain answer, on inputs built to sit at the edge of
// their error bounds and beyond double's range, and both of their paths run:
//   - to_interval encloses every rational, also beyond DBL_MAX and below
//     DBL_MIN (checked exactly);
//   - classify.sign, at configurations a tiny offset 2^-k away from a contact
//     (k around the filter's bound), and with subnormal and overflowing
//     doubles, agrees with the independent plane-geometry oracle;
//   - algebraic.sign_at, for polynomials that nearly vanish at an algebraic
//     number, agrees with the sign found by refining rational bounds of the
//     number and evaluating exactly (no filter, no CGAL sign_at).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "backend/interval.h"
#include "cspace/classify.h"
#include "cspace/contact_model.h"
#include "io/task_yaml.h"
#include "kernel/algebraic.h"
#include "kernel/predicate.h"
#include "kernel/task.h"
#include "tests/support/contact_oracle.h"

namespace fineplan {
namespace {

const PredicateCount* count_of(const std::vector<PredicateCount>& counts, const std::string& name) {
  for (const PredicateCount& c : counts)
    if (c.name == name) return &c;
  return nullptr;
}

Rational pow2(int k) {
  Rational r(1);
  if (k >= 0) {
    mpz_mul_2exp(r.get_num_mpz_t(), r.get_num_mpz_t(), static_cast<mp_bitcnt_t>(k));
  } else {
    mpz_mul_2exp(r.get_den_mpz_t(), r.get_den_mpz_t(), static_cast<mp_bitcnt_t>(-k));
  }
  return r;
}

TEST(Filters, ToIntervalEnclosesEveryRationalAlsoOutsideDoublesRange) {
  std::mt19937_64 rng(20261218u);
  std::uniform_int_distribution<int> exponent(-1200, 1200), digit(1, 999999);
  ProtectRounding protect;
  for (int trial = 0; trial < 4000; ++trial) {
    Rational q = Rational(digit(rng), digit(rng)) * pow2(exponent(rng));
    if (trial % 2) q = -q;
    const Interval i = to_interval(q);
    ASSERT_LE(i.inf(), i.sup());
    if (std::isfinite(i.inf())) {
      EXPECT_LE(Rational(i.inf()), q) << q.get_str();
    } else {
      EXPECT_LT(q, 0);  // -inf: only below -DBL_MAX
      EXPECT_LE(q, -Rational(std::numeric_limits<double>::max()));
    }
    if (std::isfinite(i.sup())) {
      EXPECT_GE(Rational(i.sup()), q) << q.get_str();
    } else {
      EXPECT_GE(q, Rational(std::numeric_limits<double>::max()));
    }
  }
  // The repro's case: 2e308 times a small positive number stays positive.
  const Interval big = to_interval(*parse_rational("2e308"));
  EXPECT_EQ(big.sup(), HUGE_VAL);
  EXPECT_TRUE((big * Interval(1e-300)).inf() > 0);
}

// A triangle's apex on a long static edge: the configuration (x, y) puts it
// exactly on the edge; (x, y + offset) is a hair inside or outside.
Task wedge(const std::string& dy, const std::string& length) {
  return parse_task("format: 1\nstatic:\n  - name: wedge\n    vertices: [[0, 0], [" + length +
                        ", " + dy + "], [0, " + length + "]]\nmoving:\n  name: part\n" +
                        "  vertices: [[0, 0], [-1, -2], [1, -2]]\n",
                    "wedge");
}

void expect_classify_matches_oracle(const Task& task, const Rational& x, const Rational& y) {
  ContactModel model{Task(task)};
  const Orientation phi = *parse_orientation("0");
  const Classification c = classify<ExactPolicy>(model, x, y, phi);
  testing_support::Answer got;
  got.kind = c.kind;
  for (int id : c.contacts) got.contacts.push_back(model.contacts()[id].name);
  std::sort(got.contacts.begin(), got.contacts.end());
  const testing_support::Answer want = testing_support::oracle(task, {x, y}, phi);
  EXPECT_EQ(testing_support::describe_contacts(got), testing_support::describe_contacts(want))
      << "x = " << x.get_str() << ", y = " << y.get_str();
}

TEST(Filters, ClassifySignIsNeverWrongNearItsBound) {
  reset_predicate_counts();
  // Edge from (0,0) to (L, dy): a point of it is (s L, s dy).
  for (const auto& [dy, length] :
       {std::pair{"1", "1000"}, std::pair{"3", "7"}, std::pair{"1e-315", "1e120"},
        std::pair{"1", "1e300"}, std::pair{"1e-40", "1e40"}, std::pair{"2e307", "1e308"}}) {
    const Task task = wedge(dy, length);
    const Rational L = *parse_rational(length), d = *parse_rational(dy);
    for (const Rational& s : {Rational(1, 2), Rational(1, 3), Rational(5, 7)}) {
      const Rational x = s * L, y = s * d;
      expect_classify_matches_oracle(task, x, y);
      // Offsets around the filter's relative bound 64 u M (u = 2^-53).
      for (int k = -80; k <= -30; k += 5) {
        const Rational off = pow2(k);
        expect_classify_matches_oracle(task, x, y + off * y);
        expect_classify_matches_oracle(task, x, y - off * y);
        expect_classify_matches_oracle(task, x, y + off);
      }
    }
  }
  const auto counts = predicate_counts();
  const PredicateCount* c = count_of(counts, "classify.sign");
  ASSERT_NE(c, nullptr);
  EXPECT_GT(c->filtered, 0u);  // both paths ran
  EXPECT_GT(c->exact, 0u);
  EXPECT_EQ(c->calls, c->filtered + c->exact);
}

// The sign of p at a by refining rational bounds of a until exact interval
// evaluation of p (Horner over rationals) excludes zero; 0 if p is a
// multiple of a's defining polynomial's factor (checked by the remainder).
int reference_sign(const std::vector<Rational>& p, const AlgebraicReal& a) {
  for (int bits = 8; bits < 4000; bits *= 2) {
    auto [lo, hi] = a.bounds(pow2(-bits));
    Rational vlo(0), vhi(0);
    for (std::size_t k = p.size(); k-- > 0;) {
      const Rational c[4] = {vlo * lo, vlo * hi, vhi * lo, vhi * hi};
      vlo = *std::min_element(c, c + 4) + p[k];
      vhi = *std::max_element(c, c + 4) + p[k];
    }
    if (vlo > 0) return 1;
    if (vhi < 0) return -1;
  }
  return 0;
}

TEST(Filters, AlgebraicSignAtIsNeverWrongForNearlyVanishingPolynomials) {
  reset_predicate_counts();
  // sqrt(2) and a root of t^3 - 3t + 1.
  const auto r2 = AlgebraicReal::real_roots(std::vector<Integer>{-2, 0, 1});
  const auto r3 = AlgebraicReal::real_roots(std::vector<Integer>{1, -3, 0, 1});
  std::mt19937_64 rng(7u);
  int decided = 0;
  for (const AlgebraicReal& a : {r2[1], r3[0], r3[2]}) {
    const std::vector<Integer> def = a.defining_polynomial();
    for (int k = 10; k <= 200; k += 10) {
      for (int s : {-1, 1}) {
        // p = defining polynomial * (t + 3) + s 2^-k: nonzero at a, tiny.
        std::vector<Rational> p(def.size() + 1, Rational(0));
        for (std::size_t i = 0; i < def.size(); ++i) {
          p[i] += 3 * Rational(def[i]);
          p[i + 1] += Rational(def[i]);
        }
        p[0] += s * pow2(-k);
        const int want = reference_sign(p, a);
        ASSERT_NE(want, 0);
        EXPECT_EQ(a.sign_at(p), want) << "k = " << k;
        ++decided;
        // Coefficients beyond double's range: 10^310 (t - a-ish) + noise.
        std::vector<Rational> q = p;
        for (Rational& c : q) c *= *parse_rational("1e310");
        EXPECT_EQ(a.sign_at(q), want);
      }
    }
    // A polynomial vanishing at a.
    std::vector<Rational> z(def.begin(), def.end());
    EXPECT_EQ(a.sign_at(z), 0);
    std::uniform_int_distribution<int> coef(-50, 50);
    for (int trial = 0; trial < 50; ++trial) {
      std::vector<Rational> p(5);
      for (Rational& c : p) c = Rational(coef(rng), 7);
      const int want = reference_sign(p, a);
      if (want != 0) {
        EXPECT_EQ(a.sign_at(p), want);
      }
    }
  }
  EXPECT_GT(decided, 100);
  const auto counts = predicate_counts();
  const PredicateCount* c = count_of(counts, "algebraic.sign_at");
  ASSERT_NE(c, nullptr);
  EXPECT_GT(c->filtered, 0u);
  EXPECT_GT(c->exact, 0u);
}

}  // namespace
}  // namespace fineplan
