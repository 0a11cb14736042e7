// JSON forms of the classification and of slices (INTERFACE §4); the exact
// values in them are io/exact_json.h's.
#pragma once

#include <nlohmann/json.hpp>

#include "cspace/classify.h"
#include "cspace/slice.h"
#include "cspace/topology.h"
#include "io/exact_json.h"
#include "states/operators.h"

namespace fineplan {

nlohmann::json contacts_json(const ContactModel& model, const std::vector<int>& ids);
// A phase-2 outcome set as `fineplan outcomes` writes it: "self", "free",
// then {"state": ID, "contacts": [...]} per state.
nlohmann::json outcomes_json(const ContactModel& model, const Topology& topo, const Outcomes& o);

nlohmann::json classification_json(const ContactModel& model, const Classification& c,
                                   const Orientation& phi);

// {"orientation", "vertices": [{"at": [X, Y], "at_decimal": [..], "contacts"}],
//  "edges": [{"from", "to", "from_decimal", "to_decimal", "contacts"}]}
template <class P>
nlohmann::json slice_json(const ContactModel& model, const Slice<P>& slice);

}  // namespace fineplan
