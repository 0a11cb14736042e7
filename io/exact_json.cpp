#include "io/exact_json.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace fineplan {

nlohmann::json orientation_json(const Orientation& phi, int digits) {
  return {{"t", phi.t_string()}, {"deg", phi.degrees_decimal(digits)}};
}

nlohmann::json orientation_json(const AlgebraicReal& t) {
  if (auto q = t.rational_value()) return orientation_json(Orientation::from_t(*q));
  nlohmann::json poly = nlohmann::json::array();
  for (const Integer& c : t.defining_polynomial()) poly.push_back(c.get_str());
  auto [lo, hi] = t.decimal_isolating_interval();
  return {{"t", {{"poly", poly}, {"interval", {to_string(lo), to_string(hi)}}}},
          {"deg", t.degrees_decimal()}};
}

nlohmann::json orientation_json(const OrientationValue& v, bool minus_infinity) {
  if (v.infinite) {
    nlohmann::json j = orientation_json(Orientation::infinity());
    if (minus_infinity) j["deg"] = "-180";
    return j;
  }
  return orientation_json(v.t);
}

nlohmann::json orientation_json(const Turn& t) {
  if (sign(t.w) == 0) return orientation_json(Orientation::infinity());
  return orientation_json(Orientation::from_t(t.u / t.w), 30);
}

nlohmann::json orientation_json(double t, bool infinite, bool minus) {
  if (infinite) return {{"t", "inf"}, {"deg", minus ? "-180" : "180"}};
  return {{"t", t}, {"deg", coordinate_decimal(2 * std::atan(t) * 180 / std::numbers::pi)}};
}

std::string degrees_display(const Orientation& phi, int places) {
  return to_rounded(*parse_rational(phi.degrees_decimal(places + 20)), places);
}

std::string degrees_display(const AlgebraicReal& t, int places) {
  return to_rounded(*parse_rational(t.degrees_decimal(places + 20)), places);
}

nlohmann::json coordinate_json(const Rational& v) {
  return to_string(v);
}

nlohmann::json coordinate_json(double v) {
  return coordinate_decimal(v);
}

nlohmann::json coordinate_json(const RootNumber& v) {
  if (auto q = v.rational_value()) return to_string(*q);
  nlohmann::json num = nlohmann::json::array(), den = nlohmann::json::array();
  for (const Rational& c : v.num()) num.push_back(to_string(c));
  for (const Rational& c : v.den()) den.push_back(to_string(c));
  return {{"num", num}, {"den", den}};
}

std::string coordinate_decimal(const Rational& v) {
  return to_decimal(v);
}

std::string coordinate_decimal(const RootNumber& v) {
  return v.to_decimal();
}

std::string coordinate_decimal(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

nlohmann::json bounds_json(const RationalBounds& b) {
  return {to_decimal(b.lo, 20), to_decimal(b.hi, 20)};
}

}  // namespace fineplan
