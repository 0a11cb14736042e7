#include "kernel/filter.h"

#include <cmath>
#include <limits>

namespace fineplan {

Interval to_interval(const Rational& q) {
  // mpq_get_d truncates toward zero, so the true value lies between the
  // truncation and its next double away from zero.
  double d = mpq_get_d(q.get_mpq_t());
  int s = sgn(q);
  if (s == 0) return Interval(0.0);
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (s > 0) return Interval(d, std::nextafter(d, inf));
  return Interval(std::nextafter(d, -inf), d);
}

}  // namespace fineplan
