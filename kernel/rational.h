// Exact numbers of fineplan: GMP integers and rationals, read from their text.
//
// DESIGN §2: every number of a task is an exact rational read from its decimal
// or fraction text (`143.3` is exactly 1433/10, `-7/3` is minus seven thirds);
// nothing passes through `double` in the exact build.
#pragma once

#include <gmpxx.h>

#include <optional>
#include <string>
#include <string_view>

namespace fineplan {

using Integer = mpz_class;
using Rational = mpq_class;

// Parses `-12`, `12.5`, `+.5`, `1/3`, `-7/3`, `1.5e-3`, `2E4` exactly.
// Returns nullopt (never throws) when the text is not such a number; a zero
// denominator is not a number; nor is a number whose text or whose value has
// a numerator or denominator of more than 100 001 digits (10^100000; a side
// of a/b is refused before it is computed, the quotient after): every value
// read prints as a text that reads back.
std::optional<Rational> parse_rational(std::string_view text);

// The numbers a task file or the command line may write: a numerator and a
// denominator of at most this many decimal digits each (the default task
// scaled by 10^310 has 312). Larger ones would cost minutes of GMP work in
// the degree-6 event polynomials; they are refused instead.
inline constexpr long kMaxInputDigits = 2000;
// parse_rational with that limit: nullopt for a number that is too large
// (*too_large set, before any big-number arithmetic) or not a number.
std::optional<Rational> parse_input_number(std::string_view text, bool* too_large = nullptr);

// `"P/Q"` or `"P"` in lowest terms (INTERFACE §3).
// The largest integer <= q.
Integer floor_of(const Rational& q);

std::string to_string(const Rational& q);

// A decimal string of `q` with at least `digits` correct significant digits:
// exact (trailing zeros trimmed) when the expansion terminates within them,
// otherwise truncated toward zero after `digits` + 2 significant digits.
std::string to_decimal(const Rational& q, int digits = 32);

// For a person to read (never for exact output): q rounded half away from
// zero to `places` decimals, trailing zeros trimmed ("-30", "12.5").
std::string to_rounded(const Rational& q, int places);

// Sign of a rational: -1, 0, +1.
inline int sign(const Rational& q) {
  return sgn(q);
}

}  // namespace fineplan
