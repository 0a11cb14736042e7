// Internal to states/ (not part of the library's interface): the envelope
// regions per topology cell that the confusable pairs (confusable.cpp, CU)
// and the complementary states (complementary.cpp, CUr) intersect, and the
// rotations at which both seek exact witness configurations.
//
// A contact's region on a topology cell is the union of the regions of its
// envelope cells on that cell (cell_region, a certified superset of the union
// of its cuts over the cell's rotations), built once on demand with its box.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "cspace/contact_model.h"
#include "kernel/orientation.h"
#include "uncertainty/cell_region.h"
#include "uncertainty/envelope.h"
#include "uncertainty/swept_arc.h"

namespace fineplan::states_detail {

// The exact orientation of a rational rotation (t = inf at 180 deg).
Orientation orientation_of(const Turn& t);

// Rational rotations spread over the range [lo, hi] (counter-clockwise):
// interpolated in t = tan(phi / 2), or in the chart turned by 180 deg when
// the range crosses phi = 180 deg; the midpoint first, the ends last.
std::vector<Turn> spread(const Turn& lo, const Turn& hi);

bool boxes_meet(const RegionBox& a, const RegionBox& b);

class EnvelopeRegions {
 public:
  struct Region {
    bool built = false;
    bool exists = false;  // the contact has an envelope cell on the topology cell
    CellRegion region;
    std::optional<RegionBox> box;
  };

  EnvelopeRegions(const ContactModel& model, const Envelopes& env, std::size_t ncells);

  const Envelopes& envelopes() const { return env_; }
  std::size_t cells() const { return ncells_; }
  // The envelope cells (indices into contacts[h].cells) of contact h on
  // topology cell c.
  const std::vector<std::size_t>& on_cell(std::size_t h, std::size_t c) const {
    return by_cell_[h][c];
  }
  bool has_cell(std::size_t h, std::size_t c) const { return !by_cell_[h][c].empty(); }
  // The first envelope cell of contact h on topology cell c (has_cell).
  const EnvelopeCell& envelope_cell(std::size_t h, std::size_t c) const {
    return env_.contacts[h].cells[by_cell_[h][c].front()];
  }
  // Contact h's region on topology cell c (built on the first call).
  const Region& region(std::size_t h, std::size_t c);
  // How many cell regions were built (each once).
  long built() const { return built_; }

  // The cut of contact h at rotation t, the n-th candidate rotation of
  // topology cell c (cached by (h, c, n)); nullopt when t is outside its
  // envelope.
  const std::optional<CellRegion>& cut_at(std::size_t h, std::size_t c, std::size_t n,
                                          const Turn& t);

  // The n-th of spread(lo, hi) of topology cell c's range [lo, hi] (the
  // candidates are computed once per cell).
  const std::vector<Turn>& candidates(std::size_t c, const Turn& lo, const Turn& hi);

  // A configuration at rotation t (the n-th candidate of cell c) that
  // `certify` accepts: `cell_point` (a point of the cell regions'
  // intersection) when accepted, else the interior point of the intersection
  // of the contacts' cuts at t.
  std::optional<Point2> witness_at(
      const std::vector<int>& contacts, const std::optional<Point2>& cell_point, const Turn& t,
      std::size_t c, std::size_t n,
      const std::function<bool(const Rational&, const Rational&, const Orientation&)>& certify);

 private:
  const ContactModel& model_;
  const Envelopes& env_;
  std::size_t ncells_;
  std::vector<std::vector<std::vector<std::size_t>>> by_cell_;  // [contact][cell] -> cells
  std::vector<std::vector<Region>> cache_;                      // [contact][cell]
  std::map<std::array<std::size_t, 3>, std::optional<CellRegion>> cuts_;  // [contact, cell, n]
  std::map<std::size_t, std::vector<Turn>> candidates_;                   // [cell]
  long built_ = 0;
};

}  // namespace fineplan::states_detail
