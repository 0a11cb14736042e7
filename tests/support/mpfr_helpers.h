// MPFR scratch values for the tests that check certified bounds at a much
// higher precision than the one that produced them (header-only).
#pragma once

#include <mpfr.h>

#include "kernel/rational.h"

namespace fineplan::testing_support {

// An MPFR value of `Precision` bits, initialized and cleared with its scope.
template <mpfr_prec_t Precision>
struct BigFloat {
  mpfr_t v;
  BigFloat() { mpfr_init2(v, Precision); }
  ~BigFloat() { mpfr_clear(v); }
  BigFloat(const BigFloat&) = delete;
  BigFloat& operator=(const BigFloat&) = delete;
};

// The exact rational value of a (finite) MPFR number.
inline Rational to_q(mpfr_srcptr f) {
  Rational r;
  mpfr_get_q(r.get_mpq_t(), f);
  return r;
}

}  // namespace fineplan::testing_support
