// Small exact-rational helpers shared by the test files (header-only).
#pragma once

#include <optional>

#include "kernel/rational.h"

namespace fineplan::testing_support {

// A rational in task-file syntax ("1/3", "143.3", "1e-20"); the text must parse.
inline Rational q(const char* s) {
  return *parse_rational(s);
}

// n / d in lowest terms (mpq_class(n, d) is not canonicalized, and GMP's
// arithmetic and comparisons require canonical operands).
inline Rational frac(long n, long d) {
  Rational r{Integer(n), Integer(d)};
  r.canonicalize();
  return r;
}

// 10^-k.
inline Rational pow10_inv(int k) {
  Integer p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(k));
  return Rational(Integer(1), p);
}

// sqrt(q) if it is rational.
inline std::optional<Rational> rational_sqrt(const Rational& q) {
  Rational c = q;
  c.canonicalize();
  if (sgn(c) < 0 || !mpz_perfect_square_p(c.get_num_mpz_t()) ||
      !mpz_perfect_square_p(c.get_den_mpz_t()))
    return std::nullopt;
  Integer n, d;
  mpz_sqrt(n.get_mpz_t(), c.get_num_mpz_t());
  mpz_sqrt(d.get_mpz_t(), c.get_den_mpz_t());
  return Rational(n, d);
}

}  // namespace fineplan::testing_support
