// The JSON and the table of `fineplan states` (issue 12): every primary state
// with its contact set, order, kind and orientation pieces, and per piece the
// nominal reaction directions DGr_n (5.3.2) as a cone with exact rational
// generators and facet normals, in the gripper frame.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cspace/topology.h"
#include "states/complementary.h"
#include "states/cone.h"
#include "states/confusable.h"
#include "states/contiguity.h"
#include "states/observation.h"
#include "states/reaction.h"

namespace fineplan {

// {"generators": [[P, Q, R], ...], "normals": [...], "dimension": D, "pointed": B}
nlohmann::json cone_json(const Cone& cone);

// {"frame": "gripper", "friction", "rho", "force_box_inside_threshold",
//  "states": [state_json(...) + {"kind",
//   "pieces": [{"cell" | "event", "orientations": [O1, O2], "reaction_nominal": CONE}],
//   "realization_pieces": [{"cell" | "event", "orientations", "reaction": CONE,
//                           "force_domain": [{"normal": [..], "offset": ".."}, ...]}]}]}
// Then, when given, the complementary states (states/complementary.h), ids
// after the primary ones, in the same shape as far as it applies:
//   {"id", "contacts", "order", "dim", "orientations": [O1, O2] (the first
//    piece's start, the last one's end), "sample": the witness {"x", "y",
//    "x_decimal", "y_decimal", "orientation"} | null, "kind": "complementary",
//    "pieces": [{"cell", "orientations", "touching"}], "realization_pieces": []}
nlohmann::json states_json(const ContactModel& model, const Topology& topo,
                           const std::vector<std::vector<ReactionPiece>>& reactions,
                           const StateModel& observable,
                           const ComplementaryStates* complementary = nullptr);

// One complementary state in that shape.
nlohmann::json complementary_state_json(const ContactModel& model, const ComplementaryState& s);

// One line a state: id, kind, order, dimension, pieces, the shapes of the
// nominal and the uncertain reaction cones (the widest over the pieces),
// contacts.
// Then one line a complementary state (id, kind, order, dimension, pieces,
// witnessed or not, contacts) and their counts.
std::string states_table(const ContactModel& model, const Topology& topo,
                         const std::vector<std::vector<ReactionPiece>>& reactions,
                         const StateModel& observable,
                         const ComplementaryStates* complementary = nullptr);

// The confusable pairs (STATES.md S16), for the "confusable" key of the
// states JSON: [{"states": [I, J], "config": B, "force": B, "joint": B,
//   "config_witness": {"x", "y", "orientation", "cell"} | null,
//   "force_witness": [P, Q, R] | null,
//   "joint_witness": {"configuration": {...}, "force": [P, Q, R]} | null}],
// only pairs with a flag set.
nlohmann::json confusable_json(const Confusable& confusable);

// A short block for the table: the counts and one line per config-confusable
// pair.
std::string confusable_table(const ContactModel& model, const Topology& topo,
                             const Confusable& confusable);

// The possibly contiguous pairs (STATES.md S6), for the "contiguity" key of
// the states JSON: [{"states": [LOWER, UPPER], "nominal": B}], LOWER's contact
// set strictly inside UPPER's, nominal when G-Nom joins them.
nlohmann::json contiguity_json(const std::vector<Contiguity>& pairs);

// The answer of `fineplan estimate` (the states an observation at the
// orientation phi can come from): {"significant", "candidates": [{"state",
// "contacts", "kind": "primary" | "complementary"}], "free_possible",
// "orientation"}.
nlohmann::json estimate_json(const ContactModel& model, const StateModel& states,
                             const StateModel::Estimate& e, const Orientation& phi);

// One line for the table: the counts, and the pairs contiguous only under
// deviation (at most 20 listed).
std::string contiguity_table(const std::vector<Contiguity>& pairs);

}  // namespace fineplan
