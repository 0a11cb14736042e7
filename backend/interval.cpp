#include "backend/interval.h"

#include <cmath>
#include <limits>

namespace fineplan {

Interval to_interval(const mpq_class& q) {
  // mpq_get_d truncates toward zero, so the true value lies between the
  // truncation and its next double away from zero; that holds for subnormal
  // results too. Beyond double's range it returns an infinity (the value
  // lies in [DBL_MAX, inf]), and below it 0 or a subnormal: both cases get the enclosure, not a
  // point.
  const int s = sgn(q);
  if (s == 0) return Interval(0.0);
  constexpr double inf = std::numeric_limits<double>::infinity();
  constexpr double max = std::numeric_limits<double>::max();
  constexpr double min = std::numeric_limits<double>::min();
  const double d = mpq_get_d(q.get_mpq_t());
  if (std::isinf(d)) return s > 0 ? Interval(max, inf) : Interval(-inf, -max);
  // GMP documents subnormal results as system dependent: below DBL_MIN take
  // the enclosure [0, DBL_MIN] whatever it returned.
  if (std::fabs(d) < min) return s > 0 ? Interval(0.0, min) : Interval(-min, 0.0);
  if (s > 0) return Interval(d, std::nextafter(d, inf));
  return Interval(std::nextafter(d, -inf), d);
}

bool within_relative_bound(const mpq_class& q, double d) {
  return sgn(q) == 0 || (std::isfinite(d) && std::fabs(d) >= std::numeric_limits<double>::min());
}

}  // namespace fineplan
