// Named predicates and their counters (DESIGN §2, STYLE: geogram PCK's
// PredicateStats). Every exact predicate of fineplan has the shape
//   filter -> exact fallback, counted:
// a double or interval evaluation with a stated error bound decides when it
// can (the call is "filtered"), else the exact evaluation does (the call is
// "exact"). Each predicate site owns one PredicateStats, named after it
// ("classify.sign", "slice.side", ...); benchmarks print the table of
// predicate_counts(). The filtered evaluation itself lives in the internal
// header backend/interval.h (it needs CGAL's Interval_nt).
//
// Counts are per thread (a plain increment costs nothing next to a
// predicate; an atomic one would be a visible share of a filtered call).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fineplan {

enum class Sign : signed char { Negative = -1, Zero = 0, Positive = 1 };
inline int to_int(Sign s) {
  return static_cast<int>(s);
}
inline Sign sign_of(int v) {
  return v > 0 ? Sign::Positive : (v < 0 ? Sign::Negative : Sign::Zero);
}

class PredicateStats {
 public:
  // Registers the predicate in this thread's table; use it as
  // `static thread_local PredicateStats stats("name");` at the site.
  explicit PredicateStats(const char* name);
  PredicateStats(const PredicateStats&) = delete;
  PredicateStats& operator=(const PredicateStats&) = delete;

  void filtered() {
    ++calls_;
    ++filtered_;
  }
  void exact() {
    ++calls_;
    ++exact_;
  }
  const char* name() const { return name_; }
  std::uint64_t calls() const { return calls_; }
  std::uint64_t filtered_calls() const { return filtered_; }
  std::uint64_t exact_calls() const { return exact_; }
  void reset() { calls_ = filtered_ = exact_ = 0; }

 private:
  const char* name_;
  std::uint64_t calls_ = 0, filtered_ = 0, exact_ = 0;
};

// The filter -> exact shape once (CGAL's Filtered_predicate, geogram's
// PCK): `approx()` returns the answer when its stated error bound decides
// it, nullopt otherwise; then `exact()` answers. Both are counted in stats.
template <class Approx, class Exact>
auto filtered(PredicateStats& stats, Approx&& approx, Exact&& exact) -> decltype(exact()) {
  if (auto r = approx()) {
    stats.filtered();
    return *r;
  }
  stats.exact();
  return exact();
}

struct PredicateCount {
  std::string name;
  std::uint64_t calls = 0, filtered = 0, exact = 0;
};

// This thread's predicates that were called, summed by name, sorted by name.
std::vector<PredicateCount> predicate_counts();
// Their sum (name "all").
PredicateCount predicate_totals();
void reset_predicate_counts();

}  // namespace fineplan
