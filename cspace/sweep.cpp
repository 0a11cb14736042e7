#include "cspace/sweep.h"

#include <stdexcept>

namespace fineplan {
namespace {

Integer floor_of(const Rational& q) {
  Integer f;
  mpz_fdiv_q(f.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  return f;
}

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

}  // namespace

Sweep sweep(const ContactModel& model,
            const std::function<void(std::size_t, std::size_t)>& progress) {
  Sweep out;
  std::vector<CriticalOrientation> critical = critical_orientations(model, &out.stats);
  const bool whole_circle = !model.task().orientation_window.has_value();
  // Cells between consecutive critical orientations; on the whole circle also
  // the one from t = -inf to the first (the last one then ends at t = inf,
  // which is always critical there).
  struct Span {
    OrientationValue lo, hi;
    bool from_minus_inf;
  };
  std::vector<Span> spans;
  if (whole_circle && !critical.empty())
    spans.push_back({OrientationValue::at_infinity(), critical.front().at, true});
  for (std::size_t i = 0; i + 1 < critical.size(); ++i)
    spans.push_back({critical[i].at, critical[i + 1].at, false});
  const std::size_t total = spans.size() + critical.size();
  std::size_t done = 0;
  auto tick = [&] {
    ++done;
    if (progress) progress(done, total);
  };
  for (const Span& s : spans) {
    Cell cell{s.lo,
              s.hi,
              s.from_minus_inf,
              Orientation::from_t(sample_between(s.lo, s.hi, s.from_minus_inf)),
              {}};
    cell.slice = compute_slice<ExactPolicy>(model, cell.sample);
    out.cells.push_back(std::move(cell));
    tick();
  }
  for (CriticalOrientation& c : critical) {
    EventSlice e;
    if (c.at.infinite) {
      e.rational = compute_slice<ExactPolicy>(model, Orientation::infinity());
    } else if (auto q = c.at.t.rational_value()) {
      e.rational = compute_slice<ExactPolicy>(model, Orientation::from_t(*q));
    } else {
      e.algebraic = compute_slice_at_root(model, std::make_shared<const AlgebraicReal>(c.at.t));
    }
    e.event = std::move(c);
    out.events.push_back(std::move(e));
    tick();
  }
  return out;
}

}  // namespace fineplan
