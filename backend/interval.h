// The interval arithmetic of the exact predicates' filters: CGAL's
// Interval_nt behind fineplan's names (backend/ is the layer below kernel/
// that holds the third-party arithmetic headers; only .cpp files include it,
// so no domain header carries CGAL; public headers use kernel/predicate.h).
//
// A filter evaluates a predicate approximately with a stated error bound and
// answers when that bound decides the sign; otherwise the exact evaluation
// answers (kernel/predicate.h counts both). Intervals are CGAL::Interval_nt
// under protected rounding. The bounds assume values inside double's range:
// to_interval gives a true enclosure also beyond it ([DBL_MAX, inf], or
// [0, DBL_MIN] below the normal range), interval arithmetic keeps enclosures
// with infinities, and an uncertain or NaN result goes to the exact path.
// A semi-static double filter (an error bound derived for round-to-nearest
// doubles, classify's) must check within_relative_bound() on its inputs: a subnormal
// input has no relative error bound.
#pragma once

#include <CGAL/Interval_nt.h>
#include <gmpxx.h>

#include <cmath>
#include <optional>
#include <utility>

namespace fineplan {

using Interval = CGAL::Interval_nt<false>;
// Sets rounding toward +inf for the scope, as Interval_nt<false> requires.
using ProtectRounding = CGAL::Protect_FPU_rounding<true>;

// A certified enclosure of q (no rounding-mode requirement).
Interval to_interval(const mpq_class& q);

// d = q.get_d() errs by less than 2u relatively: q is zero, or d is finite
// and normal (|d| >= DBL_MIN). A subnormal d, or 0 for a nonzero q, errs by up
// to 2^-1074 absolutely, which another factor of up to 1e308 makes large.
bool within_relative_bound(const mpq_class& q, double d);

// The sign of an interval if certain (never for a NaN bound).
inline std::optional<int> certain_sign(const Interval& v) {
  if (v.inf() > 0) return 1;
  if (v.sup() < 0) return -1;
  if (v.inf() == 0 && v.sup() == 0) return 0;
  return std::nullopt;
}

// The bounds of an enclosure as a pair lo <= hi, a NaN bound widened to the
// infinity on its side (for pruning boxes, which must stay conservative).
inline std::pair<double, double> bounds_of(const Interval& v) {
  const double inf = HUGE_VAL;
  return {std::isnan(v.inf()) ? -inf : v.inf(), std::isnan(v.sup()) ? inf : v.sup()};
}

// An interval evaluation `f()` returning an optional answer, with an interval
// comparison that cannot decide (CGAL throws Uncertain_conversion_exception)
// turned into nullopt: the `approx` of filtered() for intervals. The caller
// protects the rounding (once per batch of calls: setting the rounding mode
// costs more than a filtered call).
template <class F>
auto unless_uncertain(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const CGAL::Uncertain_conversion_exception&) {
    return std::nullopt;
  }
}

}  // namespace fineplan
