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

struct Cell {
  // The open interval (lo, hi) in the order of phi. from_minus_infinity: lo is
  // t = -inf (phi = -180 deg, the same orientation as t = +inf), for the cell
  // that wraps around through phi = 180 deg on the whole circle.
  OrientationValue lo, hi;
  bool from_minus_infinity = false;
  Orientation sample;  // rational, strictly inside
  Slice<ExactPolicy> slice;
};

struct EventSlice {
  CriticalOrientation event;
  std::optional<Slice<ExactPolicy>> rational;  // rational t or t = inf
  std::optional<Slice<RootPolicy>> algebraic;  // irrational t
};

struct Sweep {
  std::vector<Cell> cells;         // in the order of phi
  std::vector<EventSlice> events;  // in the order of phi
  EventStats stats;
};

// progress(done, total) is called after each slice.
Sweep sweep(const ContactModel& model,
            const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace fineplan
