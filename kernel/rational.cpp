#include "kernel/rational.h"

#include <cctype>
#include <string>

namespace fineplan {
namespace {

// Reads an unsigned decimal `D*[.D*]([eE][+-]?D+)?` with at least one digit in
// the mantissa; on success returns the value exactly.
std::optional<Rational> parse_unsigned_decimal(std::string_view s) {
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
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
    if (i == s.size()) return std::nullopt;
    long e = 0;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
      e = e * 10 + (s[i++] - '0');
      // Absurd exponents are refused, not computed; tested after the digit
      // (e <= 100000 before it, so e * 10 + 9 cannot overflow a long).
      if (e > 100000) return std::nullopt;
    }
    exponent = negative ? -e : e;
  }
  if (i != s.size()) return std::nullopt;
  Integer mantissa(digits, 10);
  long shift = exponent - fraction_digits;
  Integer power;
  mpz_ui_pow_ui(power.get_mpz_t(), 10, static_cast<unsigned long>(shift < 0 ? -shift : shift));
  Rational value = shift < 0 ? Rational(mantissa, power) : Rational(mantissa * power);
  value.canonicalize();
  return value;
}

std::optional<Rational> parse_unsigned(std::string_view s) {
  auto slash = s.find('/');
  if (slash == std::string_view::npos) return parse_unsigned_decimal(s);
  auto num = parse_unsigned_decimal(s.substr(0, slash));
  auto den = parse_unsigned_decimal(s.substr(slash + 1));
  if (!num || !den || *den == 0) return std::nullopt;
  return Rational(*num / *den);
}

}  // namespace

std::optional<Rational> parse_rational(std::string_view text) {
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
  auto value = parse_unsigned(text);
  if (!value) return std::nullopt;
  if (negative) *value = -*value;
  return value;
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
