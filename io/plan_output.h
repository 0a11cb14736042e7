// The plan file of `fineplan plan` and `fineplan verify` (issue 13), its
// table and its Graphviz picture (thesis figs 7.34-7.37). Keys:
//   "format": "fineplan-plan 1", "task", "complete", "depth", "max_repeats",
//   "frame": "world", "coordinates": "(x, y, q = rho phi)",
//   "approach": {"start", "direction": null, "first_states": null, "note"}
//     (the certified approach is not built yet: every state is initial),
//   "goal": {"state", "contacts"}, "goal_nodes": [state ids],
//   "nodes": [{"id", "contacts", "candidates", "direction": [TX, TY, TQ],
//              "outcomes", "margin": {"sin2", "deg"}, "next", "distance"}],
//   "circuits": [{"nodes", "max_repeats"}],
//   "certificate": [{"node", "triangle": [[X, Y, Z] x 3], "labels":
//                    [{"state", "outcomes"}], "excluded"}],
//   "uncovered": [{"node", "direction", "sticks", "frees", "outside"}],
//   "dgnom": [{"state", "self", "free", "to": [{"state", "nominal"}]}].
// Exact numbers as INTERFACE §3 (rationals as strings); "deg" a decimal
// rounded down.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "planner/verify.h"

namespace fineplan {

nlohmann::json plan_json(const ContactModel& model, const Topology& topo, const TaskPlan& plan);

// The claims of a plan file; std::runtime_error naming the key when it is
// malformed.
PlanClaims plan_claims(const nlohmann::json& plan);

// One line a node: candidates, direction, margin, outcomes, successors; then
// the circuits, or the blocked nodes.
std::string plan_table(const ContactModel& model, const TaskPlan& plan);

// The plan's graph: a node per plan node and goal state, an edge per outcome.
std::string plan_dot(const TaskPlan& plan);

}  // namespace fineplan
