// The interval filter of every exact predicate (DESIGN §2, STYLE: geogram PCK).
//
// A predicate is first evaluated with intervals (CGAL::Interval_nt under
// protected rounding); when the sign is certain it is the answer (a filter
// success), otherwise it is recomputed with GMP rationals (an exact fallback).
// Both are counted, process-wide, so benchmarks can print how often the filter
// does its work.
#pragma once

#include <CGAL/Interval_nt.h>

#include <cstdint>
#include <optional>

#include "kernel/rational.h"

namespace fineplan {

using Interval = CGAL::Interval_nt<false>;
// Sets rounding toward +inf for the scope, as Interval_nt<false> requires.
using ProtectRounding = CGAL::Protect_FPU_rounding<true>;

// A certified enclosure of q (no rounding-mode requirement).
Interval to_interval(const Rational& q);

// The sign of an interval if certain.
inline std::optional<int> certain_sign(const Interval& v) {
  if (v.inf() > 0) return 1;
  if (v.sup() < 0) return -1;
  if (v.inf() == 0 && v.sup() == 0) return 0;
  return std::nullopt;
}

// Per thread (a plain increment costs nothing next to the predicate; an atomic
// one would be a visible share of a filtered predicate's time).
struct FilterCounters {
  std::uint64_t filter_success = 0;
  std::uint64_t exact_fallback = 0;
  void reset() { filter_success = exact_fallback = 0; }
};
inline FilterCounters& filter_counters() {
  thread_local FilterCounters counters;
  return counters;
}

}  // namespace fineplan
