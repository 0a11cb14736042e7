#include "kernel/rational.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace fineplan {
namespace {

// Reads an unsigned decimal `D*[.D*]([eE][+-]?D+)?` with at least one digit in
// the mantissa; on success returns the value exactly. With a digit limit, a
// value whose numerator or denominator would have more digits is refused
// (*too_large set) before any GMP arithmetic.
std::optional<Rational> parse_unsigned_decimal(std::string_view s, long limit, bool* too_large) {
  std::size_t i = 0;
  std::string digits;
  long fraction_digits = 0;
  bool any_digit = false;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
    digits.push_back(s[i++]);
    any_digit = true;
  }
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
      digits.push_back(s[i++]);
      ++fraction_digits;
      any_digit = true;
    }
  }
  if (!any_digit) return std::nullopt;
  long exponent = 0;
  bool huge_exponent = false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
    if (i == s.size()) return std::nullopt;
    long e = 0;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
      e = e * 10 + (s[i++] - '0');
      if (e > 100000000) {  // read on, but never compute 10^e
        huge_exponent = true;
        e = 100000000;
      }
    }
    exponent = negative ? -e : e;
  }
  if (i != s.size()) return std::nullopt;
  const std::size_t first = digits.find_first_not_of('0');
  const long significant =
      first == std::string::npos ? 0 : static_cast<long>(digits.size() - first);
  const long shift = exponent - fraction_digits;
  if (significant > 0) {
    // Digits of the numerator (shift >= 0) or of the denominator (shift < 0).
    const long size = shift >= 0 ? significant + shift : std::max(significant, 1 - shift);
    if (huge_exponent || (limit > 0 && size > limit)) {
      if (too_large) *too_large = true;
      return std::nullopt;
    }
  }
  if (significant == 0) return Rational(0);
  Integer mantissa(digits.substr(first), 10);
  Integer power;
  mpz_ui_pow_ui(power.get_mpz_t(), 10, static_cast<unsigned long>(shift < 0 ? -shift : shift));
  Rational value = shift < 0 ? Rational(mantissa, power) : Rational(mantissa * power);
  value.canonicalize();
  return value;
}

// Whether |z| has more than `limit` decimal digits (mpz_sizeinbase may say
// one digit too many: then the power of ten decides).
bool more_digits_than(const Integer& z, long limit) {
  const auto size = static_cast<long>(mpz_sizeinbase(z.get_mpz_t(), 10));
  if (size <= limit) return false;
  if (size > limit + 1) return true;
  Integer power;
  mpz_ui_pow_ui(power.get_mpz_t(), 10, static_cast<unsigned long>(limit));
  return mpz_cmpabs(z.get_mpz_t(), power.get_mpz_t()) >= 0;
}

std::optional<Rational> parse_unsigned(std::string_view s, long limit, bool* too_large) {
  auto slash = s.find('/');
  if (slash == std::string_view::npos) return parse_unsigned_decimal(s, limit, too_large);
  auto num = parse_unsigned_decimal(s.substr(0, slash), limit, too_large);
  auto den = parse_unsigned_decimal(s.substr(slash + 1), limit, too_large);
  if (!num || !den || *den == 0) return std::nullopt;
  Rational value(*num / *den);
  // Each side within the limit does not keep the quotient within it
  // (5003/51e-100000 has a numerator of 100004 digits): the value's own
  // numerator and denominator are held to the limit too, so that every value
  // read prints as a text that reads back (fuzz finding 5).
  if (limit > 0 &&
      (more_digits_than(value.get_num(), limit) || more_digits_than(value.get_den(), limit))) {
    if (too_large) *too_large = true;
    return std::nullopt;
  }
  return value;
}

std::optional<Rational> parse_signed(std::string_view text, long limit, bool* too_large) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front())))
    text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
    text.remove_suffix(1);
  if (text.empty()) return std::nullopt;
  bool negative = false;
  if (text.front() == '+' || text.front() == '-') {
    negative = text.front() == '-';
    text.remove_prefix(1);
  }
  auto value = parse_unsigned(text, limit, too_large);
  if (!value) return std::nullopt;
  if (negative) *value = -*value;
  return value;
}

}  // namespace

std::optional<Rational> parse_rational(std::string_view text) {
  // No input limit, but no absurd computation either (10^(10^7) would take
  // seconds): at most 100 001 digits, 10^100000.
  return parse_signed(text, 100001, nullptr);
}

std::optional<Rational> parse_input_number(std::string_view text, bool* too_large) {
  if (too_large) *too_large = false;
  return parse_signed(text, kMaxInputDigits, too_large);
}

std::string to_string(const Rational& q) {
  return q.get_str(10);
}

std::string to_decimal(const Rational& q, int digits) {
  if (q == 0) return "0";
  Integer num = abs(q.get_num());
  const Integer& den = q.get_den();
  // Choose a power of ten so that floor(num * 10^k / den) has at least
  // digits + 2 decimal digits; its digits are the truncated expansion.
  long k = 0;
  {
    long num_digits = static_cast<long>(mpz_sizeinbase(num.get_mpz_t(), 10));
    long den_digits = static_cast<long>(mpz_sizeinbase(den.get_mpz_t(), 10));
    k = digits + 3 - (num_digits - den_digits);
    if (k < 0) k = 0;
  }
  Integer scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(k));
  Integer scaled = num * scale;
  Integer quotient, remainder;
  mpz_tdiv_qr(quotient.get_mpz_t(), remainder.get_mpz_t(), scaled.get_mpz_t(), den.get_mpz_t());
  std::string s = quotient.get_str(10);
  // Insert the decimal point k places from the right.
  if (static_cast<long>(s.size()) <= k)
    s.insert(0, static_cast<std::size_t>(k) - s.size() + 1, '0');
  std::string int_part = s.substr(0, s.size() - static_cast<std::size_t>(k));
  std::string frac_part = s.substr(s.size() - static_cast<std::size_t>(k));
  if (remainder == 0) {
    while (!frac_part.empty() && frac_part.back() == '0') frac_part.pop_back();
  }
  std::string out = (sgn(q) < 0 ? "-" : "") + int_part;
  if (!frac_part.empty()) out += "." + frac_part;
  return out;
}

Integer floor_of(const Rational& q) {
  Integer f;
  mpz_fdiv_q(f.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  return f;
}

std::string to_rounded(const Rational& q, int places) {
  Integer scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(places));
  // round(|q| * 10^places) = floor(|q| * 10^places + 1/2)
  Rational scaled = abs(q) * scale + Rational(1, 2);
  Integer n;
  mpz_fdiv_q(n.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t());
  Rational r(n, scale);
  r.canonicalize();
  if (r == 0) return "0";
  std::string out = to_decimal(r, places + 40);
  if (sgn(q) < 0) out.insert(out.begin(), '-');
  return out;
}

}  // namespace fineplan
