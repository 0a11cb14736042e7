#include "kernel/certified.h"

#include <mpfr.h>

#include <algorithm>
#include <stdexcept>
#include <utility>
#include <vector>

namespace fineplan {
namespace {

// An MPFR variable that frees itself.
class Mpfr {
 public:
  explicit Mpfr(mpfr_prec_t precision) { mpfr_init2(v_, std::max<mpfr_prec_t>(precision, 2)); }
  ~Mpfr() { mpfr_clear(v_); }
  Mpfr(const Mpfr&) = delete;
  Mpfr& operator=(const Mpfr&) = delete;
  mpfr_ptr get() { return v_; }
  mpfr_srcptr get() const { return v_; }

 private:
  mpfr_t v_;
};

// An MPFR variable holding the integer z exactly (its precision is z's bit size).
class ExactInteger : public Mpfr {
 public:
  explicit ExactInteger(const Integer& z)
      : Mpfr(static_cast<mpfr_prec_t>(mpz_sizeinbase(z.get_mpz_t(), 2))) {
    mpfr_set_z(get(), z.get_mpz_t(), MPFR_RNDN);  // exact: the precision holds every bit
  }
};

// The exact value of a finite MPFR number (mpfr_get_q is exact).
Rational to_rational(mpfr_srcptr f) {
  Rational q;
  mpfr_get_q(q.get_mpq_t(), f);
  return q;
}

// Bits of 1 / slack, rounded up (0 when slack >= 1).
long inverse_bits(const Rational& slack) {
  long b = static_cast<long>(mpz_sizeinbase(slack.get_den().get_mpz_t(), 2)) -
           static_cast<long>(mpz_sizeinbase(slack.get_num().get_mpz_t(), 2)) + 1;
  return std::max(b, 0L);
}

constexpr mpfr_prec_t kMaxPrecision = mpfr_prec_t{1} << 24;

// Runs compute(precision, bounds) at increasing precision until the bounds are
// no wider than slack. compute returns false when MPFR met a pole or an
// overflow at that precision (the precision is then raised and it is retried).
// Every compute below fills bounds that are safe at any precision; only their
// width depends on it.
template <class Compute>
RationalBounds refine_bounds(const Rational& slack, Compute compute) {
  if (sgn(slack) <= 0) throw std::invalid_argument("certified bounds: slack must be positive");
  mpfr_prec_t precision = 64 + inverse_bits(slack);
  for (;;) {
    RationalBounds b;
    if (compute(precision, b)) {
      if (b.lo > b.hi) throw std::logic_error("certified bounds: lo > hi");
      Rational width = b.hi - b.lo;
      if (width <= slack) return b;
      // Raise the precision by the missing bits (plus a margin).
      Rational ratio = width / slack;
      long missing = static_cast<long>(mpz_sizeinbase(ratio.get_num().get_mpz_t(), 2)) -
                     static_cast<long>(mpz_sizeinbase(ratio.get_den().get_mpz_t(), 2)) + 1;
      precision += std::max(missing + 16, 32L);
    } else {
      precision *= 2;
    }
    if (precision > kMaxPrecision)
      throw std::runtime_error("certified bounds: precision limit reached");
  }
}

bool finite(mpfr_srcptr f) {
  return mpfr_number_p(f) != 0;
}

// Bounds of q * c for a constant c > 0 known as cl <= c <= ch:
// for q >= 0, q*cl <= q*c <= q*ch; for q < 0 the ends swap. mpfr_mul_q rounds
// the exact product once, downward for lo and upward for hi.
void scale_constant(const Rational& q, mpfr_srcptr cl, mpfr_srcptr ch, mpfr_prec_t precision,
                    RationalBounds& b) {
  Mpfr lo(precision), hi(precision);
  bool nonnegative = sgn(q) >= 0;
  mpfr_mul_q(lo.get(), nonnegative ? cl : ch, q.get_mpq_t(), MPFR_RNDD);
  mpfr_mul_q(hi.get(), nonnegative ? ch : cl, q.get_mpq_t(), MPFR_RNDU);
  b.lo = to_rational(lo.get());
  b.hi = to_rational(hi.get());
}

// A common positive denominator of x and y, so that x*L and y*L are integers.
Integer common_denominator(const Rational& x, const Rational& y) {
  Integer l;
  mpz_lcm(l.get_mpz_t(), x.get_den().get_mpz_t(), y.get_den().get_mpz_t());
  return l;
}

// Shared part of cos_bounds and sin_bounds. The rational angle a is enclosed
// by two adjacent MPFR numbers ad <= a <= au; f (cos or sin) is evaluated at
// ad with both roundings, and since |f'| <= 1, |f(a) - f(ad)| <= au - ad.
// Widening both ends by e = au - ad therefore keeps f(a) inside.
template <class F>
RationalBounds lipschitz_trig(const Rational& radians, const Rational& slack, F f) {
  return refine_bounds(slack, [&](mpfr_prec_t p, RationalBounds& b) {
    Mpfr ad(p), au(p), lo(p), hi(p);
    mpfr_set_q(ad.get(), radians.get_mpq_t(), MPFR_RNDD);
    mpfr_set_q(au.get(), radians.get_mpq_t(), MPFR_RNDU);
    f(lo.get(), ad.get(), MPFR_RNDD);
    f(hi.get(), ad.get(), MPFR_RNDU);
    Rational e = to_rational(au.get()) - to_rational(ad.get());
    b.lo = std::max(Rational(-1), Rational(to_rational(lo.get()) - e));  // -1 <= f(a) always
    b.hi = std::min(Rational(1), Rational(to_rational(hi.get()) + e));   // f(a) <= 1 always
    return true;
  });
}

Integer pow10(long e) {
  Integer p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(e));
  return p;
}

// floor(log10(a)) for a > 0.
long decimal_exponent(const Rational& a) {
  long e = static_cast<long>(mpz_sizeinbase(a.get_num().get_mpz_t(), 10)) -
           static_cast<long>(mpz_sizeinbase(a.get_den().get_mpz_t(), 10));
  auto power = [](long k) { return k >= 0 ? Rational(pow10(k)) : Rational(1, pow10(-k)); };
  while (power(e) > a) --e;
  while (power(e + 1) <= a) ++e;
  return e;
}

}  // namespace

const Rational& default_slack() {
  static const Rational slack(Integer(1), pow10(30));
  return slack;
}

// sqrt is increasing: xd = RNDD(x) <= x gives sqrt(xd) >= RNDD(sqrt(xd)) as a
// lower bound, and xu = RNDU(x) >= x gives RNDU(sqrt(xu)) as an upper bound.
// x >= 0 keeps xd >= 0 (0 is representable).
RationalBounds sqrt_bounds(const Rational& x, const Rational& slack) {
  if (sgn(x) < 0) throw std::domain_error("sqrt_bounds: negative argument");
  return refine_bounds(slack, [&](mpfr_prec_t p, RationalBounds& b) {
    Mpfr lo(p), hi(p);
    mpfr_set_q(lo.get(), x.get_mpq_t(), MPFR_RNDD);
    mpfr_sqrt(lo.get(), lo.get(), MPFR_RNDD);
    mpfr_set_q(hi.get(), x.get_mpq_t(), MPFR_RNDU);
    mpfr_sqrt(hi.get(), hi.get(), MPFR_RNDU);
    if (!finite(hi.get())) return false;
    b.lo = to_rational(lo.get());
    b.hi = to_rational(hi.get());
    return true;
  });
}

// dx^2 + dy^2 is computed exactly; sqrt_bounds rounds it safely.
RationalBounds norm_bounds(const Rational& dx, const Rational& dy, const Rational& slack) {
  return sqrt_bounds(Rational(dx * dx + dy * dy), slack);
}

RationalBounds distance_bounds(const Point2& a, const Point2& b, const Rational& slack) {
  return norm_bounds(Rational(b.x - a.x), Rational(b.y - a.y), slack);
}

// MPFR's constant is correctly rounded in the requested direction.
RationalBounds pi_bounds(const Rational& slack) {
  return refine_bounds(slack, [&](mpfr_prec_t p, RationalBounds& b) {
    Mpfr lo(p), hi(p);
    mpfr_const_pi(lo.get(), MPFR_RNDD);
    mpfr_const_pi(hi.get(), MPFR_RNDU);
    b.lo = to_rational(lo.get());
    b.hi = to_rational(hi.get());
    return true;
  });
}

// arcsin is increasing on [-1, 1]: RNDD(x) <= x <= RNDU(x), both still in
// [-1, 1] because -1 and 1 are representable, and each arcsin is rounded away
// from the true value on its side.
RationalBounds arcsin_bounds(const Rational& x, const Rational& slack) {
  if (x < -1 || x > 1) throw std::domain_error("arcsin_bounds: |x| > 1");
  return refine_bounds(slack, [&](mpfr_prec_t p, RationalBounds& b) {
    Mpfr lo(p), hi(p);
    mpfr_set_q(lo.get(), x.get_mpq_t(), MPFR_RNDD);
    mpfr_asin(lo.get(), lo.get(), MPFR_RNDD);
    mpfr_set_q(hi.get(), x.get_mpq_t(), MPFR_RNDU);
    mpfr_asin(hi.get(), hi.get(), MPFR_RNDU);
    b.lo = to_rational(lo.get());
    b.hi = to_rational(hi.get());
    return true;
  });
}

// arccos is decreasing on [-1, 1]: the lower bound is taken at RNDU(x) >= x,
// the upper one at RNDD(x) <= x, each rounded away from the true value.
RationalBounds arccos_bounds(const Rational& x, const Rational& slack) {
  if (x < -1 || x > 1) throw std::domain_error("arccos_bounds: |x| > 1");
  return refine_bounds(slack, [&](mpfr_prec_t p, RationalBounds& b) {
    Mpfr lo(p), hi(p);
    mpfr_set_q(lo.get(), x.get_mpq_t(), MPFR_RNDU);
    mpfr_acos(lo.get(), lo.get(), MPFR_RNDD);
    mpfr_set_q(hi.get(), x.get_mpq_t(), MPFR_RNDD);
    mpfr_acos(hi.get(), hi.get(), MPFR_RNDU);
    b.lo = to_rational(lo.get());
    b.hi = to_rational(hi.get());
    return true;
  });
}

// (deg / 180) * pi with pi enclosed by RNDD(pi) <= pi <= RNDU(pi); see
// scale_constant for the choice of ends by the sign of deg.
RationalBounds degrees_to_radians_bounds(const Rational& degrees, const Rational& slack) {
  Rational q = degrees / 180;
  return refine_bounds(slack, [&](mpfr_prec_t p, RationalBounds& b) {
    Mpfr pl(p), ph(p);
    mpfr_const_pi(pl.get(), MPFR_RNDD);
    mpfr_const_pi(ph.get(), MPFR_RNDU);
    scale_constant(q, pl.get(), ph.get(), p, b);
    return true;
  });
}

// (rad * 180) * (1 / pi) with RNDD(1 / RNDU(pi)) <= 1/pi <= RNDU(1 / RNDD(pi)):
// dividing by the larger pi and rounding down can only decrease, and vice versa.
RationalBounds radians_to_degrees_bounds(const Rational& radians, const Rational& slack) {
  Rational q = radians * 180;
  return refine_bounds(slack, [&](mpfr_prec_t p, RationalBounds& b) {
    Mpfr pl(p), ph(p), il(p), ih(p);
    mpfr_const_pi(pl.get(), MPFR_RNDD);
    mpfr_const_pi(ph.get(), MPFR_RNDU);
    mpfr_ui_div(il.get(), 1, ph.get(), MPFR_RNDD);
    mpfr_ui_div(ih.get(), 1, pl.get(), MPFR_RNDU);
    scale_constant(q, il.get(), ih.get(), p, b);
    return true;
  });
}

RationalBounds cos_bounds(const Rational& radians, const Rational& slack) {
  return lipschitz_trig(radians, slack, mpfr_cos);
}

RationalBounds sin_bounds(const Rational& radians, const Rational& slack) {
  return lipschitz_trig(radians, slack, mpfr_sin);
}

// atan2 is invariant under scaling (x, y) by L > 0, so it is evaluated at the
// integers (x L, y L), held exactly; each end is then one directed rounding of
// the true value. y = +0 > x gives +pi, as the range (-pi, pi] asks.
RationalBounds atan2_bounds(const Rational& y, const Rational& x, const Rational& slack) {
  if (sgn(x) == 0 && sgn(y) == 0) throw std::domain_error("atan2_bounds: (0, 0)");
  Integer l = common_denominator(x, y);
  Rational xs = x * l, ys = y * l;
  ExactInteger xe(xs.get_num()), ye(ys.get_num());
  return refine_bounds(slack, [&](mpfr_prec_t p, RationalBounds& b) {
    Mpfr lo(p), hi(p);
    mpfr_atan2(lo.get(), ye.get(), xe.get(), MPFR_RNDD);
    mpfr_atan2(hi.get(), ye.get(), xe.get(), MPFR_RNDU);
    b.lo = to_rational(lo.get());
    b.hi = to_rational(hi.get());
    return true;
  });
}

// As atan2_bounds, with MPFR's atan2u(y, x, 360) = atan2(y, x) * 360 / (2 pi),
// which rounds the value in degrees once (no separate pi to round).
RationalBounds atan2_degrees_bounds(const Rational& y, const Rational& x, const Rational& slack) {
  if (sgn(x) == 0 && sgn(y) == 0) throw std::domain_error("atan2_degrees_bounds: (0, 0)");
  Integer l = common_denominator(x, y);
  Rational xs = x * l, ys = y * l;
  ExactInteger xe(xs.get_num()), ye(ys.get_num());
  return refine_bounds(slack, [&](mpfr_prec_t p, RationalBounds& b) {
    Mpfr lo(p), hi(p);
    mpfr_atan2u(lo.get(), ye.get(), xe.get(), 360, MPFR_RNDD);
    mpfr_atan2u(hi.get(), ye.get(), xe.get(), 360, MPFR_RNDU);
    b.lo = to_rational(lo.get());
    b.hi = to_rational(hi.get());
    return true;
  });
}

Rational reduce_degrees(const Rational& degrees) {
  // phi = d - 360 * ceil((d - 180) / 360) lies in (-180, 180].
  Rational s = (degrees - 180) / 360;
  Integer k;
  mpz_cdiv_q(k.get_mpz_t(), s.get_num().get_mpz_t(), s.get_den().get_mpz_t());
  Rational phi = degrees - 360 * Rational(k);
  return phi;
}

// tan(phi/2 deg) = tanu(phi, 720) is increasing on (-180, 180). With
// pd = RNDD(phi) <= phi <= RNDU(phi) = pu, RNDD(tanu(pd)) <= tan(phi/2) <=
// RNDU(tanu(pu)). pd and pu stay in [-180, 180] (both representable); a pole
// at an end (pd = -180 or pu = 180) only means the precision is too low.
RationalBounds tan_half_degrees_bounds(const Rational& degrees, const Rational& slack) {
  Rational phi = reduce_degrees(degrees);
  if (phi == 180) throw std::domain_error("tan_half_degrees_bounds: phi = 180 deg (t = inf)");
  return refine_bounds(slack, [&](mpfr_prec_t p, RationalBounds& b) {
    Mpfr pd(p), pu(p), lo(p), hi(p);
    mpfr_set_q(pd.get(), phi.get_mpq_t(), MPFR_RNDD);
    mpfr_set_q(pu.get(), phi.get_mpq_t(), MPFR_RNDU);
    if (mpfr_cmp_si(pd.get(), -180) <= 0 || mpfr_cmp_si(pu.get(), 180) >= 0) return false;
    mpfr_tanu(lo.get(), pd.get(), 720, MPFR_RNDD);
    mpfr_tanu(hi.get(), pu.get(), 720, MPFR_RNDU);
    if (!finite(lo.get()) || !finite(hi.get())) return false;
    b.lo = to_rational(lo.get());
    b.hi = to_rational(hi.get());
    return true;
  });
}

Rational simplest_rational(const Rational& lo, const Rational& hi) {
  if (lo > hi) throw std::invalid_argument("simplest_rational: lo > hi");
  if (sgn(lo) <= 0 && sgn(hi) >= 0) return Rational(0);
  if (sgn(hi) < 0) return Rational(-simplest_rational(Rational(-hi), Rational(-lo)));
  // 0 < a <= b. Continued fraction: with f = floor(a), the simplest rational
  // is f if a is the integer f, else f + 1 if f + 1 <= b, else
  // f + 1 / simplest(1 / (b - f), 1 / (a - f)).
  Rational a = lo, b = hi;
  std::vector<Integer> terms;
  for (;;) {
    Integer f;
    mpz_fdiv_q(f.get_mpz_t(), a.get_num().get_mpz_t(), a.get_den().get_mpz_t());
    if (a == Rational(f)) {
      terms.push_back(f);
      break;
    }
    if (Rational(f + 1) <= b) {
      terms.push_back(f + 1);
      break;
    }
    terms.push_back(f);
    Rational na = 1 / (b - f), nb = 1 / (a - f);
    a = std::move(na);
    b = std::move(nb);
  }
  Rational x(terms.back());
  for (auto it = terms.rbegin() + 1; it != terms.rend(); ++it) x = Rational(*it) + 1 / x;
  x.canonicalize();
  return x;
}

std::optional<std::string> common_decimal(const Rational& lo, const Rational& hi, int digits) {
  if (lo > hi) throw std::invalid_argument("common_decimal: lo > hi");
  if (digits < 1) digits = 1;
  if (lo == hi) return to_decimal(lo, digits);
  if (sgn(lo) != sgn(hi) || sgn(lo) == 0 || sgn(hi) == 0) return std::nullopt;
  bool negative = sgn(lo) < 0;
  // Truncation toward zero is monotone in |x|, so equal truncations of the two
  // ends are the truncation of everything between them.
  Rational a = negative ? Rational(-hi) : lo;
  Rational b = negative ? Rational(-lo) : hi;
  long e = decimal_exponent(a);
  if (decimal_exponent(b) != e) return std::nullopt;
  long k = std::max(static_cast<long>(digits) + 1 - e, 0L);  // digits + 2 significant digits
  Integer scale = pow10(k);
  Integer qa, qb;
  Rational sa = a * scale, sb = b * scale;
  mpz_fdiv_q(qa.get_mpz_t(), sa.get_num().get_mpz_t(), sa.get_den().get_mpz_t());
  mpz_fdiv_q(qb.get_mpz_t(), sb.get_num().get_mpz_t(), sb.get_den().get_mpz_t());
  if (qa != qb) return std::nullopt;
  std::string s = qa.get_str(10);
  auto uk = static_cast<std::size_t>(k);
  if (s.size() <= uk) s.insert(0, uk - s.size() + 1, '0');
  std::string out = negative ? "-" : "";
  out.append(s, 0, s.size() - uk);
  if (uk > 0) {
    out.push_back('.');
    out.append(s, s.size() - uk, uk);
  }
  return out;
}

}  // namespace fineplan
