// The scene of `fineplan view` (issue 15): the contact space of a task in
// (x, y, q = rho phi), as display data for the browser viewer (io/view_html.h).
// Everything here is for display and is in double: the C-obstacle boundary
// as one triangle mesh per primary state (its C-face pieces: each slice edge
// of a sweep cell between its two vertices' C-edge curves, at orientations
// every `step_deg` inside the cell), the C-edges as the curves of the cells'
// slice vertices, the C-vertices as points at their event orientations (and
// the edges that exist at an event alone, flush sets, as segments there); the
// slice at every step of the window for the orientation slider; one state's
// DR and DC (the intersections of its contacts' CUr and CU cuts, Prop 5.5) at
// orientations of its span; and a plan file's approach and nodes. The points
// are exact points of the curves (at rational orientations) rounded to double;
// the cuts are the certified outer regions of uncertainty/cell_region.h, their
// arcs sampled.
#pragma once

#include <nlohmann/json.hpp>

#include "cspace/topology.h"
#include "uncertainty/envelope.h"

namespace fineplan {

struct ViewOptions {
  double step_deg = 1;  // the orientation step of the meshes and the slider's slices (> 0)
  // The state whose DR and DC are drawn (-1 for none); then `cu` and `cur`
  // are its task's envelopes.
  int focus_state = -1;
  const Envelopes* cu = nullptr;
  const Envelopes* cur = nullptr;
  int focus_slices = 12;                 // at most this many orientations (where its CUr reach)
  const nlohmann::json* plan = nullptr;  // a plan file (fineplan plan --json), checked
};

// {"task", "rho", "window_deg", "step_deg", "states": [...], "surfaces",
// "curves", "points", "slices", "focus", "plan", "counts"}: see view_scene.cpp.
nlohmann::json view_scene(const ContactModel& model, const Topology& topo,
                          const ViewOptions& options);

// The state a view focuses on by default: the goal's state (the first final
// state for a goal by contacts), or -1 when the task has no goal or it is
// refused.
int goal_state_or_none(const ContactModel& model, const Topology& topo);

}  // namespace fineplan
