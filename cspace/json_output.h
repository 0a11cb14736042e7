// JSON forms of exact values and results (INTERFACE §3, §4).
#pragma once

#include <nlohmann/json.hpp>

#include "cspace/classify.h"
#include "cspace/slice.h"

namespace fineplan {

// {"t": "P/Q" | "inf", "deg": "DECIMAL"}
nlohmann::json orientation_json(const Orientation& phi);
// A coordinate: the exact rational string (exact policy) or the double's
// shortest round-trip decimal (float policy).
nlohmann::json coordinate_json(const Rational& v);
nlohmann::json coordinate_json(double v);
nlohmann::json contacts_json(const ContactModel& model, const std::vector<int>& ids);

nlohmann::json classification_json(const ContactModel& model, const Classification& c,
                                   const Orientation& phi);

// {"orientation", "vertices": [{"at": [X, Y], "at_decimal": [..], "contacts"}],
//  "edges": [{"from", "to", "from_decimal", "to_decimal", "contacts"}]}
template <class P>
nlohmann::json slice_json(const ContactModel& model, const Slice<P>& slice);

}  // namespace fineplan
