// libFuzzer: bytes -> the command line's number and orientation parsers
// (apps/main.cpp number_arg / orientation_arg: parse_rational and
// parse_orientation) and the printers of their values in the output, with the
// properties that tie them together:
//   * parse_rational(to_string(q)) == q;
//   * to_decimal(q) has the sign of q, is not larger in magnitude (truncated
//     toward zero) and within a relative 1e-31 of q (32 correct digits);
//   * parse_orientation("t=" + o.t_string()) == o;
//   * degrees go to t = tan(phi/2) on the right quarter of the circle (sign of
//     t = sign of phi reduced into (-180, 180] unless |phi| < 1e-27 where t
//     may be 0, |t| <= 1 iff |phi| <= 90).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "kernel/orientation.h"
#include "kernel/rational.h"

namespace {

using fineplan::Integer;
using fineplan::Rational;

[[noreturn]] void fail(const char* what, std::string_view input) {
  std::fprintf(stderr, "property failed: %s for input '%.*s'\n", what,
               static_cast<int>(input.size()), input.data());
  std::abort();
}

// phi modulo 360 into (-180, 180], independently of kernel/degrees.cpp.
Rational reduce(const Rational& phi) {
  Rational k = (phi + 180) / 360;
  Integer f;
  mpz_fdiv_q(f.get_mpz_t(), k.get_num_mpz_t(), k.get_den_mpz_t());
  Rational r = phi - Rational(f * 360);  // in [-180, 180)
  if (r == -180) r = 180;
  return r;
}

Rational p27() {
  static const Rational p = [] {
    Integer q;
    mpz_ui_pow_ui(q.get_mpz_t(), 10, 27);
    return Rational(q);
  }();
  return p;
}

void check_rational(const Rational& q, std::string_view input) {
  if (q.get_den() <= 0 || gcd(q.get_num(), q.get_den()) != 1) fail("not canonical", input);
  auto again = fineplan::parse_rational(fineplan::to_string(q));
  if (!again || *again != q) fail("to_string round trip", input);
  auto decimal = fineplan::parse_rational(fineplan::to_decimal(q, 32));
  if (decimal) {
    if (sgn(*decimal) != sgn(q) || abs(*decimal) > abs(q)) fail("to_decimal not truncated", input);
    Integer p;
    mpz_ui_pow_ui(p.get_mpz_t(), 10, 31);
    if (abs(q - *decimal) * p > abs(q)) fail("to_decimal has < 32 correct digits", input);
  } else {
    // 32 significant digits of a value whose numerator or denominator is near
    // the 100 001-digit cap of parse_rational can need up to 34 digits more
    // than the value has (1/3e100000 is 3.33...e-100001): such a decimal is
    // shown, not read back. Below that size it must read back.
    const auto size =
        std::max(mpz_sizeinbase(q.get_num_mpz_t(), 10), mpz_sizeinbase(q.get_den_mpz_t(), 10));
    if (size + 40 <= 100001) fail("to_decimal does not parse", input);
  }
  (void)fineplan::to_rounded(q, 3);
  (void)q.get_d();  // `--at X Y` of `slice` draws at double coordinates
}

void check_orientation(const fineplan::Orientation& o, std::string_view input) {
  if (o.w() < 0 || gcd(o.u(), o.w()) != 1) fail("orientation not primitive", input);
  auto again = fineplan::parse_orientation("t=" + o.t_string());
  if (!again || !(*again == o)) fail("t= round trip", input);
  (void)o.degrees_decimal(32);  // every command prints the orientation used
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (auto q = fineplan::parse_rational(text)) check_rational(*q, text);
  if (auto o = fineplan::parse_orientation(text)) {
    check_orientation(*o, text);
    const bool t_form = text.find("t=") != std::string_view::npos;
    if (!t_form) {
      // Degrees: the text is also a rational (parse_orientation read it so).
      auto phi = fineplan::parse_rational(text);
      if (!phi) fail("degrees that are not a number", text);
      const Rational r = reduce(*phi);
      if ((r == 180) != o->is_infinite()) fail("t = inf iff phi = 180 (mod 360)", text);
      if (!o->is_infinite()) {
        const Rational t = o->t();
        // t = 0 is the simplest rational within 1e-30 of tan(phi/2) for
        // |phi| up to about 1.15e-28 degrees, so only angles below 1e-27 may
        // lose their sign.
        if (sgn(t) != sgn(r) && !(t == 0 && abs(r) * p27() < 1))
          fail("sign of t differs from the sign of phi", text);
        if (abs(r) < 90 && abs(t) > 1) fail("|phi| < 90 but |t| > 1", text);
        if (abs(r) > 90 && abs(t) < 1) fail("|phi| > 90 but |t| < 1", text);
      }
    }
  }
  return 0;
}
