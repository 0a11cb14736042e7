#include "planner/observation_items.h"

#include <algorithm>
#include <cstddef>
#include <optional>
#include <stdexcept>

#include "planner/maximal_cliques.h"
#include "uncertainty/position.h"

namespace fineplan {
namespace {

using Index = std::size_t;

ConfigBox widened(const ConfigBox& b, const Rational& e, const Rational& q) {
  ConfigBox o = b;
  const std::array<Rational, 3> w{e, e, q};
  for (Index i = 0; i < 3; ++i) {
    o.lo[i] -= w[i];
    o.hi[i] += w[i];
  }
  return o;
}

// The number of equal slabs of [lo, hi] at most `slab` long.
long slab_count(const Rational& lo, const Rational& hi, const Rational& slab) {
  const Rational n = (hi - lo) / slab;
  Integer k = floor_of(n);
  if (Rational(k) < n) k += 1;
  return k < 1 ? 1 : k.get_si();
}

// The hull of the parts of `box` (x and y cut in halves `levels` times) that
// certainly_penetrating does not drop; nullopt when it drops them all. The
// test asks one convex piece of a static object to hold a vertex over the
// whole box, so smaller boxes let it drop more: a vertex below the floor's
// corner, on both sides of the pieces' common edge, is dropped only in parts.
std::optional<ConfigBox> kept(const ContactModel& model, const Envelopes& cur, const ConfigBox& box,
                              const TurnRange& range, int levels) {
  if (certainly_penetrating(model, cur, {box.lo[0], box.lo[1], box.hi[0], box.hi[1]}, range))
    return std::nullopt;
  if (levels == 0) return box;
  const Rational mx = (box.lo[0] + box.hi[0]) / 2, my = (box.lo[1] + box.hi[1]) / 2;
  std::optional<ConfigBox> out;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      ConfigBox q = box;
      (i == 0 ? q.hi[0] : q.lo[0]) = mx;
      (j == 0 ? q.hi[1] : q.lo[1]) = my;
      if (const auto k = kept(model, cur, q, range, levels - 1))
        out = out ? box_hull(*out, *k) : *k;
    }
  return out;
}

// Two levels: quarters of quarters of a slab (about 6 mm for 25 mm slabs).
constexpr int kSplits = 2;

}  // namespace

ObservationItems observation_items(const ContactModel& model, const Envelopes& cur,
                                   const OperatorModel& ops, const Rational& slab,
                                   int parts_per_item) {
  if (parts_per_item < 1)
    throw std::invalid_argument("observation_items: at least one part an item");
  if (sgn(slab) <= 0) throw std::invalid_argument("observation_items: the slab must be positive");
  ObservationItems out;
  out.slab = slab;
  const MovingUncertainty mu =
      moving_uncertainty(model.task(), Variant::CU, Rational(1, 1000000000));
  out.eps_p = mu.eps_pr;
  out.eps_q = model.task().rho * mu.eps_phi_r.radians.hi;
  const auto parts = piece_part_boxes(model, cur, ops);
  out.of_state.resize(parts.size());
  for (Index s = 0; s < parts.size(); ++s)
    for (Index p = 0; p < parts[s].size(); ++p) {
      const std::vector<PartBox>& all = parts[s][p];
      for (Index first = 0; first < all.size(); first += static_cast<Index>(parts_per_item)) {
        const Index last = std::min(all.size(), first + static_cast<Index>(parts_per_item));
        const std::vector<PartBox> run(all.begin() + static_cast<long>(first),
                                       all.begin() + static_cast<long>(last));
        ConfigBox hull = run.front().box;
        for (const PartBox& b : run) hull = box_hull(hull, b.box);
        const long kx = slab_count(hull.lo[0], hull.hi[0], slab);
        const long ky = slab_count(hull.lo[1], hull.hi[1], slab);
        for (long i = 0; i < kx; ++i)
          for (long j = 0; j < ky; ++j) {
            ConfigBox cut = hull;
            const Rational wx = hull.hi[0] - hull.lo[0], wy = hull.hi[1] - hull.lo[1];
            cut.lo[0] = hull.lo[0] + wx * Rational(i, kx);
            cut.hi[0] = hull.lo[0] + wx * Rational(i + 1, kx);
            cut.lo[1] = hull.lo[1] + wy * Rational(j, ky);
            cut.hi[1] = hull.lo[1] + wy * Rational(j + 1, ky);
            std::optional<ConfigBox> real;
            for (const PartBox& b : run) {
              const auto c = box_intersection(b.box, cut);
              if (!c) continue;
              if (const auto k = kept(model, cur, *c, b.range, kSplits))
                real = real ? box_hull(*real, *k) : *k;
            }
            if (!real) continue;
            out.of_state[s].push_back(static_cast<int>(out.items.size()));
            out.items.push_back({static_cast<int>(s), static_cast<int>(p), *real,
                                 widened(*real, out.eps_p, out.eps_q)});
          }
      }
    }
  return out;
}

std::vector<ObservationNode> observation_item_nodes(const ObservationItems& items,
                                                    const std::vector<char>& leave_out) {
  const Index n = items.items.size();
  std::vector<int> kept;
  for (Index i = 0; i < n; ++i) {
    const Index s = static_cast<Index>(items.items[i].state);
    if (s >= leave_out.size() || leave_out[s] == 0) kept.push_back(static_cast<int>(i));
  }
  std::vector<std::vector<char>> adj(n, std::vector<char>(n, 0));
  for (Index a = 0; a < kept.size(); ++a)
    for (Index b = a + 1; b < kept.size(); ++b) {
      const Index i = static_cast<Index>(kept[a]), j = static_cast<Index>(kept[b]);
      if (items.items[i].observed.meets(items.items[j].observed)) adj[i][j] = adj[j][i] = 1;
    }
  std::vector<ObservationNode> out;
  for (std::vector<int>& clique : maximal_cliques(adj, kept)) {
    ObservationNode node;
    std::optional<ConfigBox> common;
    for (int i : clique) {
      const ConfigBox& b = items.items[static_cast<Index>(i)].observed;
      common = common ? box_intersection(*common, b) : b;
      // Helly: boxes that meet pairwise share a point.
      if (!common)
        throw std::logic_error("observation_item_nodes: a clique without a common point");
    }
    node.items = std::move(clique);
    node.common = *common;
    out.push_back(std::move(node));
  }
  return out;
}

}  // namespace fineplan
