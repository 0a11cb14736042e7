// The JSON, the table and the picture of `fineplan operators` (issue 12): the
// sphere of commanded directions of one state partitioned by possible
// outcomes (states/operators.h, outcome_sphere).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cspace/topology.h"
#include "states/operators.h"

namespace fineplan {

// {"state": {"id", "contacts"}, "depth": D, "frame": "world", "coordinates": "(x, y, q)",
//  "regions": [{"outcomes": [...as fineplan outcomes...], "triangles": [[[X, Y, Z] x 3], ...],
//               "area_fraction": A}]}: the triangles' vertices are exact directions
// (unnormalized, exact rationals as strings); A the region's share of the
// sphere in doubles (for reading only).
nlohmann::json operators_json(const ContactModel& model, const Topology& topo, int state, int depth,
                              const std::vector<SphereTriangle>& triangles);

// One line a region: its share of the sphere and its outcomes.
std::string operators_table(const ContactModel& model, const Topology& topo, int state,
                            const std::vector<SphereTriangle>& triangles);

// Both hemispheres (t_q >= 0 and t_q <= 0) in Lambert's azimuthal equal-area
// projection, the regions filled by outcome set (thesis figs. 7.29-7.32).
std::string operators_svg(const ContactModel& model, const Topology& topo, int state,
                          const std::vector<SphereTriangle>& triangles);

}  // namespace fineplan
