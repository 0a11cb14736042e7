// JSON forms of exact values and results (INTERFACE §3, §4).
#pragma once

#include <nlohmann/json.hpp>

#include "cspace/classify.h"
#include "cspace/slice.h"

namespace fineplan {

// {"t": "P/Q" | "inf", "deg": "DECIMAL"}
nlohmann::json orientation_json(const Orientation& phi);
// {"t": {"poly": ["c0", ...], "interval": ["lo", "hi"]}, "deg": "DECIMAL"} for
// an algebraic t (a rational one is written as above).
nlohmann::json orientation_json(const AlgebraicReal& t);
// phi = 2 atan(t) in degrees with at least `digits` certified digits.
std::string degrees_decimal(const AlgebraicReal& t, int digits = 32);
// For a person (tables, titles; the JSON keeps the certified decimals): phi in
// degrees rounded to `places` decimals, so -30 typed by a user reads "-30".
std::string degrees_display(const Orientation& phi, int places = 9);
std::string degrees_display(const AlgebraicReal& t, int places = 9);

// A coordinate: the exact rational string (exact policy) or the double's
// shortest round-trip decimal (float policy).
nlohmann::json coordinate_json(const Rational& v);
nlohmann::json coordinate_json(double v);
// A coordinate in Q(t*): {"num": [...], "den": [...]}, the rational function
// of t* it equals (coefficients of t^0, t^1, ...), or "P/Q" when rational.
nlohmann::json coordinate_json(const RootNumber& v);
nlohmann::json contacts_json(const ContactModel& model, const std::vector<int>& ids);

nlohmann::json classification_json(const ContactModel& model, const Classification& c,
                                   const Orientation& phi);

// {"orientation", "vertices": [{"at": [X, Y], "at_decimal": [..], "contacts"}],
//  "edges": [{"from", "to", "from_decimal", "to_decimal", "contacts"}]}
template <class P>
nlohmann::json slice_json(const ContactModel& model, const Slice<P>& slice);

}  // namespace fineplan
