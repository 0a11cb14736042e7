// The certified contact-space topology of a task over its orientation window
// (DESIGN §4, thesis 2.3.4-2.3.5, 5.2-5.3.1): the sweep (critical
// orientations, cells, event slices) and the primary states with G-Nom, and
// the queries on them.
#pragma once

#include <functional>
#include <vector>

#include "cspace/classify.h"
#include "cspace/primary_states.h"
#include "cspace/sweep.h"

namespace fineplan {

struct Topology {
  Sweep sweep;
  PrimaryStates states;
  // Wall-clock seconds: critical orientations and slices, then the states.
  double sweep_seconds = 0, states_seconds = 0;
};

// progress(done, total) after each slice of the sweep.
Topology topology(const ContactModel& model,
                  const std::function<void(std::size_t, std::size_t)>& progress = {});

// Where an exact configuration lies: in the C-obstacle, free, or on the
// closure of the C-obstacle in exactly one primary state.
struct ConfigurationLocation {
  Classification classification;
  int state = -1;  // >= 0 iff classification.kind == Contact
  // Where in the sweep: a cell (cell >= 0) or an event (event >= 0); both -1
  // outside the orientation window.
  int cell = -1, event = -1;
};

// The configuration's class and contact set come from classify (exact); its
// state from the sweep: at an event orientation the event slice's element
// holding (x, y); inside a cell the element of the cell's slice moved to phi
// (its vertices follow their C-edge curves, 2.62-2.97, exactly at phi).
// Throws std::out_of_range when phi is outside the orientation window.
ConfigurationLocation locate(const ContactModel& model, const Topology& topo, const Rational& x,
                             const Rational& y, const Orientation& phi);

// The states whose nominal realization meets the closed orientation range
// [lo, hi] (lo <= hi in the order of phi in (-180, 180]): those with an
// element in a cell whose open interval meets the range or in an event slice
// inside it. Sorted ids.
std::vector<int> states_meeting(const Topology& topo, const Orientation& lo, const Orientation& hi);

}  // namespace fineplan
