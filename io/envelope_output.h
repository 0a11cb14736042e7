// The envelopes for people and programs: the JSON of `fineplan uncertainty`,
// its summary table, and the pictures in the manner of the thesis's figures
// 4.1-4.8 (Uv, Ul, CUl cut at an orientation, the section of CU across an
// edge, the partition at one orientation).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "uncertainty/cell_region.h"
#include "uncertainty/envelope.h"

namespace fineplan {

// {"variant", "slack_requested", "sources": {...}, "contacts": [...]}; with
// `regions` (cell_region_stats), every cell also gets its "region".
nlohmann::json envelopes_json(const ContactModel& model, const Envelopes& env,
                              const std::vector<std::vector<RegionStats>>* regions = nullptr);

// With `cu_regions`, each contact's largest cell-region slack (region + tau
// rounding) is a column.
std::string envelopes_table(const ContactModel& model, const Envelopes& cu, const Envelopes& cur,
                            const std::vector<std::vector<RegionStats>>* cu_regions = nullptr);

// Pictures (file name, SVG text). The pictures sample the arc's rotations to
// draw the Minkowski sums; the dots of the cut pictures are exact membership
// tests (filled: in CUl, hollow: not). The region pictures draw a cell's
// CGAL region (its boundary arcs and segments) with the exact membership of
// the union over the cell as dots.
struct PictureOptions {
  Rational x, y;  // the configuration the part is drawn at
  Orientation phi;
};
std::vector<std::pair<std::string, std::string>> envelope_pictures(const ContactModel& model,
                                                                   const Envelopes& env,
                                                                   const PictureOptions& at);

}  // namespace fineplan
