#include "states/complementary.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "cspace/c_surface.h"
#include "cspace/classify.h"
#include "states/envelope_regions.h"
#include "uncertainty/cell_region.h"

namespace fineplan {

bool in_realization_domain(const ContactModel& model, const Envelopes& cur,
                           const std::vector<int>& contacts, const Rational& x, const Rational& y,
                           const Orientation& phi) {
  return std::all_of(contacts.begin(), contacts.end(), [&](int h) {
    return envelope_contains(model, cur.contacts[static_cast<std::size_t>(h)], x, y, phi);
  });
}

namespace {

using states_detail::EnvelopeRegions;

// Rank of the contacts' C-surface gradients in (x, y, phi) at the
// configuration (the rank in (x, y, q = rho phi) is the same).
int gradient_rank(const ContactModel& model, const std::vector<int>& contacts, const Rational& x,
                  const Rational& y, const Orientation& phi) {
  const Rational c = phi.cos(), s = phi.sin();
  std::vector<std::array<Rational, 3>> rows;
  for (int h : contacts) {
    const TrigAffine<Rational>& f = model.contacts()[static_cast<std::size_t>(h)].surface.exact;
    const Line<Rational> l = at_orientation(f, c, s);
    rows.push_back({l.a, l.b, phi_derivative(f, c, s).at(x, y)});
  }
  return exact_rank(std::move(rows));
}

// The meeting of a set's regions on one topology cell.
struct Meeting {
  bool meets = false;                // nonempty, or touching (outer)
  bool touching = false;             // only touching: no interior in common
  std::optional<CellRegion> region;  // the regularized intersection, when nonempty
};

class Enumerator {
 public:
  Enumerator(const ContactModel& model, const Topology& topo, const Envelopes& cur,
             ComplementaryStats& stats)
      : model_(model), cur_(cur), regions_(model, cur, topo.sweep.cells.size()), stats_(stats) {}

  EnvelopeRegions& regions() { return regions_; }

  const EnvelopeRegions::Region* region(int h, std::size_t c) {
    if (!regions_.has_cell(static_cast<std::size_t>(h), c)) return nullptr;
    const EnvelopeRegions::Region& r = regions_.region(static_cast<std::size_t>(h), c);
    return r.box ? &r : nullptr;  // an empty region has no box
  }

  // The regularized intersection of the regions of a < b on cell c (cached;
  // nullopt when either has none or their boxes are apart), and whether the
  // closed regions meet.
  const Meeting& pair(int a, int b, std::size_t c) {
    const std::array<std::size_t, 3> key{static_cast<std::size_t>(a), static_cast<std::size_t>(b),
                                         c};
    auto it = pairs_.find(key);
    if (it != pairs_.end()) return it->second;
    Meeting m;
    const auto* ra = region(a, c);
    const auto* rb = region(b, c);
    if (ra && rb && states_detail::boxes_meet(*ra->box, *rb->box)) {
      CellRegion both = intersection(ra->region, rb->region);
      if (!both.is_empty()) {
        m.meets = true;
        m.region = std::move(both);
      } else if (ra->region.touches_or_intersects(rb->region)) {
        m.meets = m.touching = true;
      }
    }
    return pairs_.emplace(key, std::move(m)).first->second;
  }

  // The box of the (nonempty) intersection of a pair's regions (cached).
  std::optional<RegionBox> pair_box(int a, int b, std::size_t c) {
    if (a > b) std::swap(a, b);
    const std::array<std::size_t, 3> key{static_cast<std::size_t>(a), static_cast<std::size_t>(b),
                                         c};
    auto it = pair_boxes_.find(key);
    if (it != pair_boxes_.end()) return it->second;
    const Meeting& m = pair(a, b, c);
    std::optional<RegionBox> box;
    if (m.region) box = m.region->bbox();
    return pair_boxes_.emplace(key, box).first->second;
  }

  // The meeting on cell c of the contacts `order` (distinct ids): the
  // regularized intersection of their regions, contact by contact from
  // `base`, the meeting of order[0, k) (k >= 2), or from the cached pair of
  // the first two. Where a step only touches, the rest is outer: every pair
  // of the remaining contacts' regions must meet (a touching piece).
  Meeting meeting(const std::vector<int>& order, std::size_t c, const Meeting* base = nullptr,
                  std::size_t k = 2) {
    Meeting out;
    for (int h : order)
      if (!region(h, c)) return out;
    ++stats_.cells_tested;
    if (order.size() == 1) {
      out.meets = true;
      out.region = region(order[0], c)->region;
      ++stats_.cells_after_bbox;
      return out;
    }
    for (std::size_t p = 0; p < order.size(); ++p)
      for (std::size_t q = p + 1; q < order.size(); ++q)
        if (!states_detail::boxes_meet(*region(order[p], c)->box, *region(order[q], c)->box))
          return out;
    // Without a base: every pair must meet, and the boxes of the pairs'
    // intersections (those with an interior) must have a common point.
    if (!base && order.size() >= 3) {
      std::optional<RegionBox> common;
      for (std::size_t p = 0; p < order.size(); ++p)
        for (std::size_t q = p + 1; q < order.size(); ++q) {
          const int a = std::min(order[p], order[q]), b = std::max(order[p], order[q]);
          if (!pair(a, b, c).meets) return out;
          const std::optional<RegionBox> box = pair_box(a, b, c);
          if (!box) continue;  // only touching
          if (common) {
            common =
                RegionBox{std::max(common->xmin, box->xmin), std::max(common->ymin, box->ymin),
                          std::min(common->xmax, box->xmax), std::min(common->ymax, box->ymax)};
            if (common->xmin > common->xmax || common->ymin > common->ymax) return out;
          } else {
            common = box;
          }
        }
    }
    ++stats_.cells_after_bbox;
    auto pairs_meet = [&](std::size_t from) {
      for (std::size_t p = 0; p < order.size(); ++p)
        for (std::size_t q = std::max(p + 1, from); q < order.size(); ++q)
          if (!pair(std::min(order[p], order[q]), std::max(order[p], order[q]), c).meets)
            return false;
      return true;
    };
    if (!base) k = 2;
    const Meeting& start =
        base ? *base : pair(std::min(order[0], order[1]), std::max(order[0], order[1]), c);
    if (!start.meets) return out;
    if (!start.region) {
      if (pairs_meet(k)) out.meets = out.touching = true;
      return out;
    }
    const CellRegion* now = &*start.region;
    std::optional<RegionBox> box = base ? start.region->bbox() : pair_box(order[0], order[1], c);
    CellRegion held;
    for (std::size_t i = k; i < order.size(); ++i) {
      const CellRegion& next = region(order[i], c)->region;
      // The intersection so far and the next region: boxes apart, no meeting.
      if (!box || !states_detail::boxes_meet(*box, *region(order[i], c)->box)) return out;
      CellRegion both = intersection(*now, next);
      if (both.is_empty()) {
        if (now->touches_or_intersects(next) && pairs_meet(i + 1)) out.meets = out.touching = true;
        return out;
      }
      held = std::move(both);
      now = &held;
      box = held.bbox();
    }
    out.meets = true;
    if (now == &held)
      out.region = std::move(held);
    else
      out.region = *now;
    return out;
  }

  // The pieces of the set.
  std::vector<std::pair<std::size_t, Meeting>> pieces(const std::vector<int>& set) {
    std::vector<std::pair<std::size_t, Meeting>> out;
    for (std::size_t c = 0; c < regions_.cells(); ++c) {
      Meeting m = meeting(set, c);
      if (!m.meets) continue;
      out.emplace_back(c, std::move(m));
    }
    return out;
  }

  // An exact witness of D(set) on the pieces: up to `budget` rotations.
  std::optional<ComplementaryWitness> witness(
      const std::vector<int>& set, const std::vector<std::pair<std::size_t, Meeting>>& pieces,
      const std::optional<ComplementaryWitness>& hint) {
    auto certify = [&](const Rational& x, const Rational& y, const Orientation& phi) {
      return in_realization_domain(model_, cur_, set, x, y, phi);
    };
    // A witness of a larger candidate (D shrinks as the set grows).
    if (hint && certify(hint->x, hint->y, hint->phi)) return hint;
    auto rotations = [&](std::size_t c) -> const std::vector<Turn>& {
      const EnvelopeCell& ec = regions_.envelope_cell(static_cast<std::size_t>(set[0]), c);
      return regions_.candidates(c, ec.lo, ec.hi);
    };
    // The interior point of each nonempty piece's intersection, at each
    // candidate rotation of its cell (exact memberships only).
    for (const auto& [c, m] : pieces) {
      if (!m.region) continue;
      const std::optional<Point2> point = m.region->interior_point();
      if (!point) continue;
      for (const Turn& t : rotations(c)) {
        const Orientation phi = states_detail::orientation_of(t);
        if (certify(point->x, point->y, phi))
          return ComplementaryWitness{point->x, point->y, phi, static_cast<int>(c)};
      }
    }
    // The intersection of the cuts at one rotation: the middle one of each
    // piece (nonempty pieces first), then the next ones, kCutTries in all.
    constexpr int kCutTries = 2;
    int budget = kCutTries;
    for (std::size_t n = 0; n < 9 && budget > 0; ++n)
      for (int round = 0; round < 2 && budget > 0; ++round)
        for (const auto& [c, m] : pieces) {
          if ((round == 0) == m.touching) continue;
          const std::vector<Turn>& cand = rotations(c);
          if (n >= cand.size() || budget == 0) continue;
          --budget;
          if (const auto p = regions_.witness_at(set, std::nullopt, cand[n], c, n, certify))
            return ComplementaryWitness{p->x, p->y, states_detail::orientation_of(cand[n]),
                                        static_cast<int>(c)};
        }
    return std::nullopt;
  }

 private:
  const ContactModel& model_;
  const Envelopes& cur_;
  EnvelopeRegions regions_;
  ComplementaryStats& stats_;
  std::map<std::array<std::size_t, 3>, Meeting> pairs_;  // [a, b, cell]
  std::map<std::array<std::size_t, 3>, std::optional<RegionBox>> pair_boxes_;
};

}  // namespace

ComplementaryStates complementary_states(const ContactModel& model, const Topology& topo,
                                         const Envelopes& cur, int first_id) {
  ComplementaryStates out;
  ComplementaryStats& st = out.stats;
  Enumerator en(model, topo, cur, st);
  const auto t0 = std::chrono::steady_clock::now();

  // The contact sets of the primary states (ascending ids), and the pairs
  // inside one (they co-occur nominally, so in CUr).
  std::set<std::vector<int>> primary;
  std::set<std::pair<int, int>> nominal_pairs;
  for (const PrimaryState& s : topo.states.states) {
    std::vector<int> c = s.contacts;
    std::sort(c.begin(), c.end());
    for (std::size_t p = 0; p < c.size(); ++p)
      for (std::size_t q = p + 1; q < c.size(); ++q) nominal_pairs.insert({c[p], c[q]});
    primary.insert(std::move(c));
  }
  st.primary_sets = static_cast<long>(primary.size());

  std::vector<int> active;
  for (std::size_t h = 0; h < cur.contacts.size(); ++h)
    if (!cur.contacts[h].cells.empty()) active.push_back(static_cast<int>(h));
  st.contacts = static_cast<long>(active.size());

  std::vector<std::pair<std::vector<int>, std::vector<std::pair<std::size_t, Meeting>>>> found;
  std::map<std::vector<int>, int> constraints;  // of the vertex-on-vertex sets (else the size)
  std::set<std::vector<int>> listed;
  auto consider = [&](std::vector<int> set) {
    ++st.cliques[set.size()];
    if (primary.count(set) || listed.count(set)) return;
    auto pieces = en.pieces(set);
    if (pieces.empty()) return;
    listed.insert(set);
    found.emplace_back(std::move(set), std::move(pieces));
  };

  // Size 1.
  for (int h : active) consider({h});
  // The co-occurrence graph, and size 2.
  const std::size_t n = active.size();
  std::vector<std::vector<char>> edge(n, std::vector<char>(n, 0));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const std::vector<int> set{active[i], active[j]};
      // A pair inside a primary contact set co-occurs (its nominal
      // realization is in both CUr); any other pair is an edge when it is a
      // candidate (it is not primary, and D is nonempty).
      const std::size_t before = found.size();
      consider(set);
      const bool e = nominal_pairs.count({active[i], active[j]}) > 0 || found.size() > before;
      edge[i][j] = edge[j][i] = e ? 1 : 0;
      st.edges += e ? 1 : 0;
    }
  // Size 3: the triangles.
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!edge[i][j]) continue;
      for (std::size_t k = j + 1; k < n; ++k)
        if (edge[i][k] && edge[j][k]) consider({active[i], active[j], active[k]});
    }
  // Vertex on vertex (A30 with INTERFACE §2): part vertex i on static vertex
  // j makes the four basic contacts vi/o.e(j-1), vi/o.ej, e(i-1)/o.vj and
  // ei/o.vj occur at once, two constraints only; a generic deviated world
  // meets such a group alone or with one more basic contact.
  std::map<std::array<int, 3>, std::vector<int>> groups;  // (i, object, j) -> contacts
  const Task& task = model.task();
  const int nb = static_cast<int>(task.moving.vertices.size());
  for (std::size_t k = 0; k < model.contacts().size(); ++k) {
    const BasicContact& bc = model.contacts()[k];
    const int na =
        static_cast<int>(task.statics[static_cast<std::size_t>(bc.object)].vertices.size());
    const int h = static_cast<int>(k);
    if (bc.type == ContactType::VertexOnEdge) {
      groups[{bc.moving, bc.object, bc.fixed}].push_back(h);
      groups[{bc.moving, bc.object, (bc.fixed + 1) % na}].push_back(h);
    } else {
      groups[{bc.moving, bc.object, bc.fixed}].push_back(h);
      groups[{(bc.moving + 1) % nb, bc.object, bc.fixed}].push_back(h);
    }
  }
  std::vector<int> index(model.contacts().size(), -1);  // into active
  for (std::size_t i = 0; i < n; ++i)
    index[static_cast<std::size_t>(active[i])] = static_cast<int>(i);
  auto adjacent = [&](int a, int b) {
    const int ia = index[static_cast<std::size_t>(a)], ib = index[static_cast<std::size_t>(b)];
    return ia >= 0 && ib >= 0 && edge[static_cast<std::size_t>(ia)][static_cast<std::size_t>(ib)];
  };
  for (auto& [key, g] : groups) {
    std::sort(g.begin(), g.end());
    if (g.size() < 2) continue;
    if (!std::all_of(g.begin(), g.end(),
                     [&](int h) { return index[static_cast<std::size_t>(h)] >= 0; }))
      continue;  // a member never occurs (no CUr): D is empty
    ++st.vertex_groups;
    std::vector<std::pair<std::size_t, Meeting>> at = en.pieces(g);
    if (at.empty()) continue;
    if (!primary.count(g) && !listed.count(g)) {
      listed.insert(g);
      found.emplace_back(g, at);
    }
    constraints[g] = 2;
    for (int h : active) {
      if (std::binary_search(g.begin(), g.end(), h)) continue;
      if (!std::all_of(g.begin(), g.end(), [&](int m) { return adjacent(m, h); })) continue;
      ++st.vertex_group_sets;
      std::vector<int> set = g;
      set.push_back(h);
      std::sort(set.begin(), set.end());
      if (primary.count(set) || listed.count(set)) continue;
      std::vector<int> order = g;
      order.push_back(h);
      std::vector<std::pair<std::size_t, Meeting>> pieces;
      for (const auto& [c, m] : at) {
        Meeting one = en.meeting(order, c, &m, g.size());
        if (one.meets) pieces.emplace_back(c, std::move(one));
      }
      if (pieces.empty()) continue;
      listed.insert(set);
      constraints[set] = 3;
      found.emplace_back(std::move(set), std::move(pieces));
    }
  }
  st.cells_nonempty = 0;
  for (const auto& f : found) st.cells_nonempty += static_cast<long>(f.second.size());

  const auto t1 = std::chrono::steady_clock::now();
  // Largest sets first: a witness of a set is one of each of its subsets.
  std::stable_sort(found.begin(), found.end(),
                   [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
  std::map<std::vector<int>, ComplementaryWitness> hints;
  for (auto& [set, pieces] : found) {
    ComplementaryState s;
    s.contacts = set;
    model.sort_by_name(s.contacts);
    for (const auto& [c, m] : pieces) {
      const EnvelopeCell& ec = en.regions().envelope_cell(static_cast<std::size_t>(set[0]), c);
      s.pieces.push_back(StatePiece{static_cast<int>(c), -1, TurnRange{ec.lo, ec.hi, false}});
      s.touching.push_back(m.touching);
    }
    const auto hint = hints.find(set);
    s.witness = en.witness(
        set, pieces,
        hint == hints.end() ? std::nullopt : std::optional<ComplementaryWitness>(hint->second));
    if (s.witness && set.size() > 1)
      for (unsigned mask = 1; mask + 1 < (1u << set.size()); ++mask) {
        std::vector<int> sub;
        for (std::size_t k = 0; k < set.size(); ++k)
          if (mask & (1u << k)) sub.push_back(set[k]);
        hints.emplace(std::move(sub), *s.witness);
      }
    const auto k = constraints.find(set);
    s.dim = 3 - (k != constraints.end() ? k->second : static_cast<int>(set.size()));
    s.order = s.witness ? gradient_rank(model, set, s.witness->x, s.witness->y, s.witness->phi)
                        : 3 - s.dim;
    if (!s.witness) ++st.unwitnessed;
    out.states.push_back(std::move(s));
  }
  const auto t2 = std::chrono::steady_clock::now();
  st.seconds_sets = std::chrono::duration<double>(t1 - t0).count();
  st.seconds_witnesses = std::chrono::duration<double>(t2 - t1).count();
  // By size, then by the contacts' names.
  std::vector<int> rank(model.contacts().size());
  for (std::size_t k = 0; k < model.by_name().size(); ++k)
    rank[static_cast<std::size_t>(model.by_name()[k])] = static_cast<int>(k);
  auto key = [&](const ComplementaryState& s) {
    std::vector<int> r;
    for (int h : s.contacts) r.push_back(rank[static_cast<std::size_t>(h)]);
    return std::pair{s.contacts.size(), r};
  };
  std::sort(
      out.states.begin(), out.states.end(),
      [&](const ComplementaryState& a, const ComplementaryState& b) { return key(a) < key(b); });
  int id = first_id;
  for (ComplementaryState& s : out.states) s.id = id++;
  st.regions = en.regions().built();
  return out;
}

ComplementaryStates complementary_states(const StateModel& states) {
  return complementary_states(states.model(), states.topology(), states.cur(),
                              static_cast<int>(states.topology().states.states.size()));
}

}  // namespace fineplan
