// The envelopes for people and programs: the JSON of `fineplan uncertainty`,
// its summary table, and the pictures in the manner of the thesis's figures
// 4.1-4.8 (Uv, Ul, CUl cut at an orientation, the section of CU across an
// edge, the partition at one orientation).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "uncertainty/envelope.h"

namespace fineplan {

// A rational turn as {"t": "P/Q" | "inf", "deg": "DECIMAL"}.
nlohmann::json turn_json(const Turn& t);

// {"variant", "slack_requested", "sources": {...}, "contacts": [...]}.
nlohmann::json envelopes_json(const ContactModel& model, const Envelopes& env);

std::string envelopes_table(const ContactModel& model, const Envelopes& cu, const Envelopes& cur);

// Pictures (file name, SVG text). The pictures sample the arc's rotations to
// draw the Minkowski sums; the dots of the cut pictures are exact membership
// tests (filled: in CUl, hollow: not).
struct PictureOptions {
  Rational x, y;  // the configuration the part is drawn at
  Orientation phi;
};
std::vector<std::pair<std::string, std::string>> envelope_pictures(const ContactModel& model,
                                                                   const Envelopes& env,
                                                                   const PictureOptions& at);

}  // namespace fineplan
