#include "planner/item_outcomes.h"

#include <cstddef>
#include <set>

#include "planner/motion_cone.h"
#include "planner/plan.h"

namespace fineplan {
namespace {

using Index = std::size_t;
Index at(int i) {
  return static_cast<Index>(i);
}

const std::vector<Vec3>& halfspace_directions() {
  static const std::vector<Vec3> dirs = [] {
    std::vector<Vec3> d;
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        for (int c = -1; c <= 1; ++c)
          if (a != 0 || b != 0 || c != 0) d.push_back({Rational(a), Rational(b), Rational(c)});
    return d;
  }();
  return dirs;
}

// The halfspaces of `from` that hold on every generator of k.
std::vector<Vec3> holding(const std::vector<Vec3>& from, const Cone& k) {
  std::vector<Vec3> out;
  for (const Vec3& a : from) {
    bool all = true;
    for (const Vec3& g : k.generators())
      if (sgn(dot3(a, g)) < 0) {
        all = false;
        break;
      }
    if (all) out.push_back(a);
  }
  return out;
}

// The part of `to` that the potential and the halfspaces leave reachable
// from `from`, as a box (outer); nullopt when none of it.
std::optional<ConfigBox> reachable_part(const ConfigBox& from, const ConfigBox& to,
                                        const VelocityBox& v, const std::vector<Vec3>& halfspaces) {
  std::optional<ConfigBox> part = reach_box(from, to, v);
  if (!part) return std::nullopt;
  for (const Vec3& a : halfspaces) {
    // The largest <a, c - p> over c in the part and p in `from`.
    Rational most(0);
    int nonzero = 0, axis = -1;
    for (Index z = 0; z < 3; ++z) {
      const int s = sgn(a[z]);
      if (s > 0) most += a[z] * (part->hi[z] - from.lo[z]);
      if (s < 0) most += a[z] * (part->lo[z] - from.hi[z]);
      if (s != 0) {
        ++nonzero;
        axis = static_cast<int>(z);
      }
    }
    if (sgn(most) < 0) return std::nullopt;
    if (nonzero == 1) {  // a coordinate that cannot decrease (increase): cut the part
      const Index z = at(axis);
      if (sgn(a[z]) > 0 && part->lo[z] < from.lo[z]) part->lo[z] = from.lo[z];
      if (sgn(a[z]) < 0 && part->hi[z] > from.hi[z]) part->hi[z] = from.hi[z];
      if (part->lo[z] > part->hi[z]) return std::nullopt;
    }
  }
  return part;
}

}  // namespace

ItemOutcomes::ItemOutcomes(const OperatorModel& ops, const ObservationItems& items,
                           const std::vector<char>& final_marks, int depth)
    : ops_(ops), items_(items), final_(final_marks), sphere_(sphere_triangles(depth)) {
  for (const auto& tri : sphere_) {
    centre_.push_back(triangle_centre(tri));
    velocity_.push_back(velocity_box(centre_.back(), ops.velocity()));
  }
  labels_.assign(at(ops.size()), std::vector<std::optional<PieceOutcomes>>(sphere_.size()));
}

const Vec3& ItemOutcomes::direction(int triangle) const {
  return centre_[at(triangle)];
}

const PieceOutcomes& ItemOutcomes::label(int state, int triangle) const {
  std::optional<PieceOutcomes>& l = labels_[at(state)][at(triangle)];
  if (!l) {
    l = triangle_piece_outcomes(ops_, state, sphere_[at(triangle)]);
    ++stats_.labels;
  }
  return *l;
}

bool ItemOutcomes::blocked(int item, int triangle) const {
  const ObservationItem& it = items_.items[at(item)];
  const PieceOutcomes& l = label(it.state, triangle);
  return l.self[at(it.piece)] != 0 || l.free[at(it.piece)] != 0;
}

const std::optional<Cone>& ItemOutcomes::cone(int state, int piece, int triangle) const {
  const std::array<int, 3> key{state, piece, triangle};
  auto it = cones_.find(key);
  if (it == cones_.end()) {
    ++stats_.cones;
    it =
        cones_
            .emplace(key, motion_cone(ops_.state(state).pieces[at(piece)], velocity_[at(triangle)]))
            .first;
  }
  return it->second;
}

const ItemOutcome& ItemOutcomes::of(int item, int triangle) const {
  const auto key = std::make_pair(item, triangle);
  if (const auto it = outcomes_.find(key); it != outcomes_.end()) return it->second;
  return outcomes_.emplace(key, from(item, triangle, items_.items[at(item)].real)).first->second;
}

ItemOutcome ItemOutcomes::from(int item, int triangle, const ConfigBox& begin) const {
  ++stats_.outcomes;
  ItemOutcome out;
  const ObservationItem& start = items_.items[at(item)];
  const VelocityBox& v = velocity_[at(triangle)];
  const PieceOutcomes& l = label(start.state, triangle);
  std::vector<Vec3> halfspaces;
  std::set<int> pieces;
  auto join = [&](int piece) {
    const bool first = pieces.empty();
    pieces.insert(piece);
    const std::optional<Cone>& k = cone(start.state, piece, triangle);
    if (!k)
      halfspaces.clear();
    else
      halfspaces = holding(first ? halfspace_directions() : halfspaces, *k);
  };
  join(start.piece);
  std::vector<int> got{item};
  auto touches = [&](int j) {
    const ConfigBox& b = items_.items[at(j)].real;
    for (int g : got)
      if (items_.items[at(g)].real.meets(b)) return true;
    return false;
  };
  auto test = [&](int j) {
    ++stats_.tests;
    return reachable_part(begin, items_.items[at(j)].real, v, halfspaces);
  };
  const std::vector<int>& own = items_.of_state[at(start.state)];
  std::vector<char> in(own.size(), 0);
  for (Index k = 0; k < own.size(); ++k)
    if (own[k] == item) in[k] = 1;
  for (bool grew = true; grew;) {
    grew = false;
    for (Index k = 0; k < own.size(); ++k) {
      if (in[k] != 0 || !touches(own[k])) continue;
      const std::optional<ConfigBox> part = test(own[k]);
      if (!part) continue;
      in[k] = 1;
      grew = true;
      got.push_back(own[k]);
      out.reached.push_back({own[k], *part});
      const int piece = items_.items[at(own[k])].piece;
      if (pieces.count(piece) == 0) join(piece);
    }
  }
  for (int piece : pieces)
    if (l.self[at(piece)] != 0 || l.free[at(piece)] != 0) out.dead = true;
  if (out.dead) {
    out.reached.clear();
  } else {
    for (int s : l.states)
      for (int j : items_.of_state[at(s)]) {
        if (!touches(j)) continue;
        const std::optional<ConfigBox> part = test(j);
        if (!part) continue;
        if (final_[at(s)] != 0)
          out.goal = true;
        else
          out.reached.push_back({j, *part});
      }
  }
  return out;
}

}  // namespace fineplan
