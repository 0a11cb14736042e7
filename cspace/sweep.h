// The certified sweep over orientation (DESIGN §4): the critical orientations
// of the window, a cell for each open interval between consecutive ones with a
// rational sample orientation and its exact slice, and the exact event slice at
// each critical orientation (rational, t = inf, or in Q(t*) for an irrational
// t*). A cell is certified: no candidate event lies inside it
// (cspace/critical_orientations.h proves the pruning conservative), so its
// slice's structure is that of the sample over the whole interval.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "cspace/critical_orientations.h"
#include "cspace/slice.h"

namespace fineplan {

// Cells, event slices and the sweep in the arithmetic A (cspace/arithmetic.h);
// the exact ones are Cell, EventSlice, Sweep.
template <class A>
struct BasicCell {
  // The open interval (lo, hi) in the order of phi. from_minus_infinity: lo is
  // t = -inf (phi = -180 deg, the same orientation as t = +inf), for the cell
  // that wraps around through phi = 180 deg on the whole circle.
  BasicOrientationValue<A> lo, hi;
  bool from_minus_infinity = false;
  Orientation sample;  // rational, strictly inside
  Slice<typename A::Policy> slice;
};

template <class A>
struct BasicEventSlice {
  BasicCriticalOrientation<A> event;
  // Rational t or t = inf; in the float build every event, at its double t
  // (converted exactly).
  std::optional<Slice<typename A::Policy>> rational;
  std::optional<Slice<typename A::EventPolicy>> algebraic;  // irrational t (exact build)
};

template <class A>
struct BasicSweep {
  std::vector<BasicCell<A>> cells;         // in the order of phi
  std::vector<BasicEventSlice<A>> events;  // in the order of phi
  EventStats stats;
};

using Cell = BasicCell<ExactArithmetic>;
using EventSlice = BasicEventSlice<ExactArithmetic>;
using Sweep = BasicSweep<ExactArithmetic>;

// progress(done, total) is called after each slice. Instantiated for
// ExactArithmetic and FloatArithmetic.
template <class A>
BasicSweep<A> basic_sweep(const ContactModel& model,
                          const std::function<void(std::size_t, std::size_t)>& progress = {});
inline Sweep sweep(const ContactModel& model,
                   const std::function<void(std::size_t, std::size_t)>& progress = {}) {
  return basic_sweep<ExactArithmetic>(model, progress);
}

}  // namespace fineplan
