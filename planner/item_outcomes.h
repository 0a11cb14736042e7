// Where one commanded motion can take the part from an observation item
// (planner/observation_items.h, decision 0028): the items it may pass through
// or end in, and whether it may stick, lose contact or finish.
//
// The motion is commanded along t, the centre of a spherical triangle of the
// operator sphere (states/operators.h); its velocity lies in the box of E(t)
// (planner/forward.h velocity_box). From item I of state s, starting at a
// configuration p of a box B inside I's real box:
//   * inside s the configuration path is continuous and stays in the union
//     of s's items' real boxes, which are closed; so the items it visits can
//     be ordered with each one's box meeting an earlier one's. Every
//     configuration c of the path satisfies
//       - the potential: <V, c - p> >= 0 for some V of the box
//         (planner/forward.h reach_box, decision 0025), and
//       - every halfspace <a, c - p> >= 0, a from a fixed set (the 26
//         directions with coordinates in {-1, 0, 1}), that holds on the
//         motion cone (planner/motion_cone.h, decision 0027) of every
//         sub-piece visited so far: the displacement lies in their hull.
//     The items of s are added to a closure until it stops growing: an item
//     whose box meets one already reached and where some configuration
//     passes those tests (box arithmetic, exact), with the halfspaces of the
//     sub-pieces reached so far. The closure holds every item the motion
//     can visit in s (the tests only weaken as sub-pieces join it).
//   * it is dead when on a sub-piece of a reached item the triangle's label
//     (triangle_piece_outcomes) may stick (self) or lose contact (free);
//   * otherwise, for every outcome state s' of the triangle's label, the
//     items of s' whose box meets a reached item's and passes the same
//     tests: the motion enters s' at a configuration of both boxes. A final
//     s' makes it `goal`.
// A sub-piece without a motion cone (planner/motion_cone.h: no bound)
// removes every halfspace. Outer: the part reaches no item left out.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "planner/forward.h"
#include "planner/observation_items.h"
#include "states/cone.h"
#include "states/operators.h"

namespace fineplan {

struct ItemReach {
  int item = -1;
  ConfigBox part;  // the part of its real box the motion may reach (outer)
};

struct ItemOutcome {
  bool dead = false;  // may stick or lose contact somewhere on the way
  bool goal = false;  // may enter a final state
  // The items of its own state the motion may pass through (itself left
  // out) and the items of non-final outcome states it may enter; empty when
  // dead.
  std::vector<ItemReach> reached;
};

// Per item and triangle of the sphere at `depth`, memoized. `ops`, `items`
// and `final_marks` (per state id, 1 for a final state) must outlive it.
// Not thread-safe.
class ItemOutcomes {
 public:
  ItemOutcomes(const OperatorModel& ops, const ObservationItems& items,
               const std::vector<char>& final_marks, int depth);

  const std::vector<std::array<Vec3, 3>>& sphere() const { return sphere_; }
  const Vec3& direction(int triangle) const;  // the triangle's centre
  // The triangle's per-piece label of the state (triangle_piece_outcomes).
  const PieceOutcomes& label(int state, int triangle) const;
  // May the item itself (its own sub-piece) stick or lose contact there?
  bool blocked(int item, int triangle) const;
  // From anywhere in the item's real box (memoized).
  const ItemOutcome& of(int item, int triangle) const;
  // From the configurations of `from` (a box inside the item's real box:
  // where the part can be when the motion starts).
  ItemOutcome from(int item, int triangle, const ConfigBox& from) const;

  struct Stats {
    long labels = 0, cones = 0, outcomes = 0, tests = 0;
  };
  const Stats& stats() const { return stats_; }

 private:
  const std::optional<Cone>& cone(int state, int piece, int triangle) const;

  const OperatorModel& ops_;
  const ObservationItems& items_;
  const std::vector<char>& final_;
  std::vector<std::array<Vec3, 3>> sphere_;
  std::vector<Vec3> centre_;
  std::vector<VelocityBox> velocity_;
  mutable std::vector<std::vector<std::optional<PieceOutcomes>>> labels_;
  mutable std::map<std::array<int, 3>, std::optional<Cone>> cones_;
  mutable std::map<std::pair<int, int>, ItemOutcome> outcomes_;
  mutable Stats stats_;
};

}  // namespace fineplan
