#include "states/envelope_regions.h"

#include <utility>

namespace fineplan::states_detail {
namespace {

// The rotation by 180 deg: (u + tau w : w - tau u) as tau -> inf.
Turn half_turn(const Turn& t) {
  return {t.w, -t.u};
}

}  // namespace

Orientation orientation_of(const Turn& t) {
  if (sgn(t.w) == 0) return Orientation::infinity();
  return Orientation::from_t(t.u / t.w);
}

std::vector<Turn> spread(const Turn& lo, const Turn& hi) {
  std::vector<Turn> out;
  auto finite_increasing = [](const Turn& a, const Turn& b) {
    return sgn(a.w) != 0 && sgn(b.w) != 0 && a.u / a.w < b.u / b.w;
  };
  bool turned = false;
  Turn a = lo, b = hi;
  if (!finite_increasing(a, b)) {
    a = half_turn(lo);
    b = half_turn(hi);
    turned = true;
  }
  if (finite_increasing(a, b)) {
    const Rational ta = a.u / a.w, tb = b.u / b.w;
    for (int num : {4, 2, 6, 1, 3, 5, 7}) {
      Turn t = Turn::from_t(ta + (tb - ta) * Rational(num) / 8);
      if (turned) t = half_turn(t);  // back: -180 deg is +180 deg
      out.push_back(t);
    }
  }
  out.push_back(lo);
  out.push_back(hi);
  return out;
}

bool boxes_meet(const RegionBox& a, const RegionBox& b) {
  return a.xmin <= b.xmax && b.xmin <= a.xmax && a.ymin <= b.ymax && b.ymin <= a.ymax;
}

EnvelopeRegions::EnvelopeRegions(const ContactModel& model, const Envelopes& env,
                                 std::size_t ncells)
    : model_(model),
      env_(env),
      ncells_(ncells),
      by_cell_(env.contacts.size()),
      cache_(env.contacts.size()) {
  for (std::size_t h = 0; h < env_.contacts.size(); ++h) {
    by_cell_[h].resize(ncells_);
    cache_[h].resize(ncells_);
    const auto& cells = env_.contacts[h].cells;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const int c = cells[k].topology_cell;
      if (c >= 0 && static_cast<std::size_t>(c) < ncells_)
        by_cell_[h][static_cast<std::size_t>(c)].push_back(k);
    }
  }
}

const EnvelopeRegions::Region& EnvelopeRegions::region(std::size_t h, std::size_t c) {
  Region& r = cache_[h][c];
  if (r.built) return r;
  r.built = true;
  const auto& ks = by_cell_[h][c];
  r.exists = !ks.empty();
  const ContactEnvelope& env = env_.contacts[h];
  for (std::size_t k : ks) {
    CellRegion one = cell_region(model_, env, env.cells[k], env_.requested_slack);
    r.region = r.region.is_empty() ? std::move(one) : region_union(r.region, one);
    ++built_;
  }
  r.box = r.region.bbox();
  return r;
}

const std::optional<CellRegion>& EnvelopeRegions::cut_at(std::size_t h, std::size_t c,
                                                         std::size_t n, const Turn& t) {
  auto it = cuts_.find({h, c, n});
  if (it != cuts_.end()) return it->second;
  const ContactEnvelope& env = env_.contacts[h];
  std::optional<CellRegion> r;
  if (orientation_in_envelope(env, t))
    r = swept_segment_region(contact_sweep(model_, env, arc_at(env, t)), env_.requested_slack);
  return cuts_.emplace(std::array<std::size_t, 3>{h, c, n}, std::move(r)).first->second;
}

const std::vector<Turn>& EnvelopeRegions::candidates(std::size_t c, const Turn& lo,
                                                     const Turn& hi) {
  auto it = candidates_.find(c);
  if (it == candidates_.end()) it = candidates_.emplace(c, spread(lo, hi)).first;
  return it->second;
}

std::optional<Point2> EnvelopeRegions::witness_at(
    const std::vector<int>& contacts, const std::optional<Point2>& cell_point, const Turn& t,
    std::size_t c, std::size_t n,
    const std::function<bool(const Rational&, const Rational&, const Orientation&)>& certify) {
  const Orientation phi = orientation_of(t);
  if (cell_point && certify(cell_point->x, cell_point->y, phi)) return cell_point;
  CellRegion cut;
  bool first = true;
  for (int h : contacts) {
    const auto& one = cut_at(static_cast<std::size_t>(h), c, n, t);
    if (!one) return std::nullopt;
    cut = first ? *one : intersection(cut, *one);
    first = false;
    if (cut.is_empty()) return std::nullopt;
  }
  auto p = cut.interior_point();
  if (p && certify(p->x, p->y, phi)) return p;
  return std::nullopt;
}

}  // namespace fineplan::states_detail
