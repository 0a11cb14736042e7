#include "cspace/sweep.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fineplan {
namespace {

// A rational strictly between two critical orientations (either may be the
// infinite one at the end of the order).
Rational sample_between(const OrientationValue& lo, const OrientationValue& hi,
                        bool from_minus_inf) {
  if (from_minus_inf && hi.infinite) return 0;  // the whole circle but t = inf
  // Toward infinity: the integer next to the finite end, chosen exactly so
  // that it does not depend on how far that end's interval has been refined.
  if (from_minus_inf) {  // the largest integer < hi
    auto [l, h] = hi.t.bounds(Rational(1));
    Integer k = floor_of(l) - 1;
    while (hi.t.compare(Rational(k + 1)) > 0) ++k;
    return Rational(k);
  }
  if (hi.infinite) {  // the smallest integer > lo
    auto [l, h] = lo.t.bounds(Rational(1));
    Integer k = floor_of(h) + 1;
    while (lo.t.compare(Rational(k - 1)) < 0) --k;
    return Rational(k);
  }
  return rational_between(lo.t, hi.t);
}

// The float build: the midpoint of the cell, or 1 (or |t|) beyond its finite
// end toward t = +-inf, converted exactly.
Rational sample_between(const BasicOrientationValue<FloatArithmetic>& lo,
                        const BasicOrientationValue<FloatArithmetic>& hi, bool from_minus_inf) {
  if (from_minus_inf && hi.infinite) return 0;
  if (from_minus_inf) return Rational(hi.t - std::max(1.0, std::abs(hi.t)));
  if (hi.infinite) return Rational(lo.t + std::max(1.0, std::abs(lo.t)));
  return Rational(lo.t + (hi.t - lo.t) / 2);
}

}  // namespace

template <class A>
BasicSweep<A> basic_sweep(const ContactModel& model,
                          const std::function<void(std::size_t, std::size_t)>& progress) {
  using OValue = BasicOrientationValue<A>;
  using Policy = typename A::Policy;
  BasicSweep<A> out;
  std::vector<BasicCriticalOrientation<A>> critical =
      basic_critical_orientations<A>(model, &out.stats);
  const bool whole_circle = !model.task().orientation_window.has_value();
  // Cells between consecutive critical orientations; on the whole circle also
  // the one from t = -inf to the first (the last one then ends at t = inf,
  // which is always critical there).
  struct Span {
    OValue lo, hi;
    bool from_minus_inf;
  };
  std::vector<Span> spans;
  if (whole_circle && !critical.empty())
    spans.push_back({OValue::at_infinity(), critical.front().at, true});
  for (std::size_t i = 0; i + 1 < critical.size(); ++i)
    spans.push_back({critical[i].at, critical[i + 1].at, false});
  const std::size_t total = spans.size() + critical.size();
  std::size_t done = 0;
  auto tick = [&] {
    ++done;
    if (progress) progress(done, total);
  };
  for (const Span& s : spans) {
    BasicCell<A> cell{s.lo,
                      s.hi,
                      s.from_minus_inf,
                      Orientation::from_t(sample_between(s.lo, s.hi, s.from_minus_inf)),
                      {}};
    cell.slice = compute_slice<Policy>(model, cell.sample);
    out.cells.push_back(std::move(cell));
    tick();
  }
  for (BasicCriticalOrientation<A>& c : critical) {
    BasicEventSlice<A> e;
    if (c.at.infinite) {
      e.rational = compute_slice<Policy>(model, Orientation::infinity());
    } else if (auto q = A::rational_value(c.at.t)) {
      e.rational = compute_slice<Policy>(model, Orientation::from_t(*q));
    } else if constexpr (A::exact) {
      e.algebraic = compute_slice_at_root(model, std::make_shared<const AlgebraicReal>(c.at.t));
    } else {
      e.rational = compute_slice<Policy>(model, Orientation::from_t(Rational(c.at.t)));
    }
    e.event = std::move(c);
    out.events.push_back(std::move(e));
    tick();
  }
  return out;
}

template BasicSweep<ExactArithmetic> basic_sweep<ExactArithmetic>(
    const ContactModel&, const std::function<void(std::size_t, std::size_t)>&);
template BasicSweep<FloatArithmetic> basic_sweep<FloatArithmetic>(
    const ContactModel&, const std::function<void(std::size_t, std::size_t)>&);

}  // namespace fineplan
