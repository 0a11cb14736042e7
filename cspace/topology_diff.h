// The contact-space topology in doubles, for comparing the two builds
// (DESIGN §9, docs/decisions/0007): the float build's topology
// (basic_sweep / basic_primary_states over FloatArithmetic, the same code as
// the exact build with every number a double and every decision taken with a
// stated tolerance, cspace/arithmetic.h) and the exact topology rounded to the
// same form; compare_topologies counts their disagreements.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "cspace/contact_model.h"
#include "cspace/critical_orientations.h"
#include "cspace/primary_states.h"
#include "cspace/slice.h"
#include "cspace/sweep.h"

namespace fineplan {

struct FloatEvent {
  double t = 0;                  // meaningful when !infinite
  bool infinite = false;         // t = inf (phi = 180 deg)
  std::vector<EventKind> kinds;  // distinct causes, sorted
  Slice<FloatPolicy> slice;      // compute_slice<FloatPolicy> at the double t
};

struct FloatCell {
  // The open interval (lo, hi); hi = +inf (HUGE_VAL) for the cell ending at
  // t = inf; from_minus_infinity: lo = -inf (the cell wrapping through 180 deg
  // on the whole circle).
  double lo = 0, hi = 0;
  bool from_minus_infinity = false;
  double sample_t = 0;  // strictly inside, in double
  Slice<FloatPolicy> slice;
};

struct FloatState {
  int id = 0;
  std::vector<int> contacts;  // ordered by name
  int order = 0;
  int dim = 0;  // 2: C-face, 1: C-edge, 0: C-vertex
  // The orientations the state occupies, as in PrimaryState: lo_t = -inf
  // (lo_infinite) when it starts in the cell from t = -inf, +inf (and
  // lo_infinite) when it lies at the t = inf event only; hi_t = +inf
  // (hi_infinite) when it reaches t = inf.
  // On the whole circle (PrimaryState): wraps, the span runs from lo up
  // through 180 deg to hi; whole_circle, it meets every orientation (lo_t =
  // -inf, hi_t = +inf).
  double lo_t = 0, hi_t = 0;
  bool lo_infinite = false, hi_infinite = false;
  bool wraps = false, whole_circle = false;
  double x = 0, y = 0, t = 0;  // a sample configuration (t = +inf: phi = 180)
  bool t_infinite = false;
};

struct FloatTopology {
  std::vector<FloatEvent> events;  // in the order of phi, t = inf last
  std::vector<FloatCell> cells;    // in the order of phi
  std::vector<FloatState> states;
  std::vector<std::pair<int, int>> adjacency;  // G-Nom edges, a < b, sorted
  EventStats stats;                            // of the float event search
};

// The float build (basic_sweep<FloatArithmetic>, basic_primary_states) in this
// form; progress(done, total) is called after each slice.
FloatTopology float_topology(const ContactModel& model,
                             const std::function<void(std::size_t, std::size_t)>& progress = {});

// The exact topology in the float form (doubles within 1e-15 of the exact
// values; slices rounded coordinate-wise): a reference for compare_topologies.
FloatTopology float_topology_from_exact(const ContactModel& model, const Sweep& sweep,
                                        const PrimaryStates& states);

// Disagreements between the exact topology and a float one. Events match when
// |t_float - t_exact| <= 1e-6 max(1, |t_exact|) (or both are t = inf), one to
// one in order. States match one to one on (contact set, dim) with both span
// ends equal within that tolerance. C-vertices (dim-0 states) match on their
// contact set: missing / extra when unmatched, moved when the nearest match
// is farther than 1e-6 mm in x or y or 1e-6 max(1, |t|) in t.
struct TopologyDiff {
  std::size_t exact_events = 0, float_events = 0, events_missing = 0, events_extra = 0;
  std::size_t exact_states = 0, float_states = 0, states_missing = 0, states_extra = 0;
  std::size_t c_vertices_missing = 0, c_vertices_extra = 0, c_vertices_moved = 0;
  // states_missing / states_extra by dim (index 0, 1, 2).
  std::size_t missing_by_dim[3] = {0, 0, 0}, extra_by_dim[3] = {0, 0, 0};
  std::size_t exact_adjacency = 0, float_adjacency = 0;
  // The first disagreements, one line each (for reports and debugging).
  std::vector<std::string> details;
  // Sum of the disagreement counts (0: the float build agrees).
  std::size_t disagreements() const {
    return events_missing + events_extra + states_missing + states_extra + c_vertices_missing +
           c_vertices_extra + c_vertices_moved;
  }
};

TopologyDiff compare_topologies(const ContactModel& model, const Sweep& exact_sweep,
                                const PrimaryStates& exact_states, const FloatTopology& f);

}  // namespace fineplan
