// The exact values of INTERFACE §3, written in one place: every JSON number
// form of fineplan's output comes from here (decision 0012).
//
//   rational     "P/Q" | "P", lowest terms
//   orientation  {"t": EXACT, "deg": "DECIMAL"}, EXACT a rational string, "inf"
//                (phi = 180 deg), or {"poly": [...], "interval": ["lo", "hi"]}
//   coordinate   the exact form, and beside it a "DECIMAL" of at least 30
//                correct significant digits
//
// and the float build's doubles in the same places (shortest round-trip
// "%.17g" decimals; "t" a JSON number).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "cspace/critical_orientations.h"
#include "kernel/algebraic.h"
#include "kernel/certified.h"
#include "kernel/orientation.h"
#include "kernel/rational.h"
#include "kernel/root_number.h"
#include "uncertainty/swept_arc.h"

namespace fineplan {

// ---- Orientations -----------------------------------------------------------
// {"t": "P/Q" | "inf", "deg": DECIMAL of `digits` certified digits}
nlohmann::json orientation_json(const Orientation& phi, int digits = 32);
// {"t": {"poly": ["c0", ...], "interval": ["lo", "hi"]}, "deg": "DECIMAL"} for
// an algebraic t (a rational one is written as above).
nlohmann::json orientation_json(const AlgebraicReal& t);
// An orientation of the sweep; minus_infinity: the lower end of the cell that
// wraps through phi = 180 deg ("deg": "-180").
nlohmann::json orientation_json(const OrientationValue& v, bool minus_infinity = false);
// A rational turn (u : w) of the envelopes, with 30 certified digits.
nlohmann::json orientation_json(const Turn& t);
// The float build: {"t": number | "inf", "deg": "%.17g"}; infinite with
// minus: phi = -180 deg.
nlohmann::json orientation_json(double t, bool infinite, bool minus = false);

// For a person (tables, titles; the JSON keeps the certified decimals): phi in
// degrees rounded to `places` decimals, so -30 typed by a user reads "-30".
std::string degrees_display(const Orientation& phi, int places = 9);
std::string degrees_display(const AlgebraicReal& t, int places = 9);

// ---- Coordinates ------------------------------------------------------------
// The exact rational string (exact policy) or the double's "%.17g" decimal
// (float policy).
nlohmann::json coordinate_json(const Rational& v);
nlohmann::json coordinate_json(double v);
// A coordinate in Q(t*): {"num": [...], "den": [...]}, the rational function
// of t* it equals (coefficients of t^0, t^1, ...), or "P/Q" when rational.
nlohmann::json coordinate_json(const RootNumber& v);
// The "DECIMAL" beside it: 32 significant digits (at least 30 correct).
std::string coordinate_decimal(const Rational& v);
std::string coordinate_decimal(const RootNumber& v);
std::string coordinate_decimal(double v);

// ---- Bounds -----------------------------------------------------------------
// Certified bounds of an irrational quantity as ["lo", "hi"] decimals of 20
// digits.
nlohmann::json bounds_json(const RationalBounds& b);

}  // namespace fineplan
