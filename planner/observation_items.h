// What the executor can tell apart, finer than whole states (decision 0028):
// observation items and the plan's nodes over them.
//
// An item is a primary state, one of its operator sub-pieces (states/
// operators.h, at most 2 atan(1/8) of real gripper orientations), a run of
// at most `parts_per_item` consecutive parts of it (states/piece_boxes.h
// piece_part_boxes: at most 2 atan(1/64) each) and a slab of their hull at
// most `slab` long in x and in y. Its real box holds every real gripper
// configuration of the state with its orientation in those parts and (x, y)
// in the slab: the hull of each part's box cut to the slab, less the
// quarters of quarters of it that are certainly penetrating (states/
// piece_boxes.h certainly_penetrating: the part lies inside a static object
// there in every world). Its observed box is the real one widened by the
// robot's sensing error: eps_pr in x and y, rho eps_phi_r (radians,
// certified above) in q. So when the part is in the item, the observed
// configuration lies in the observed box.
//
// The candidates of an observation c are the items whose observed boxes hold
// c. Those boxes meet pairwise; conversely, axis-aligned boxes that meet
// pairwise share a point (Helly's theorem for boxes: per coordinate the
// intervals meet pairwise, so they share a point). So the candidate sets are
// exactly the cliques of the graph "observed boxes meet", and every one lies
// in a maximal clique: the nodes. A node's common box, the intersection of
// its items' observed boxes, is where its observations are.
#pragma once

#include <vector>

#include "kernel/rational.h"
#include "states/operators.h"
#include "states/piece_boxes.h"

namespace fineplan {

struct ObservationItem {
  int state = -1;      // primary state id
  int piece = -1;      // index into ops.state(state).pieces
  ConfigBox real;      // its real gripper configurations
  ConfigBox observed;  // real widened by the sensing error
};

struct ObservationItems {
  std::vector<ObservationItem> items;
  std::vector<std::vector<int>> of_state;  // per state id, its items in order
  Rational slab;                           // the largest x and y extent of a slab
  Rational eps_p, eps_q;                   // the widening: x and y, q
};

// Every item of every primary state (final ones too). `cur`: the CUr
// envelopes the operator model was built on; slab > 0.
ObservationItems observation_items(const ContactModel& model, const Envelopes& cur,
                                   const OperatorModel& ops, const Rational& slab,
                                   int parts_per_item);

struct ObservationNode {
  std::vector<int> items;  // ascending
  ConfigBox common;        // the intersection of their observed boxes
};

// The maximal cliques of "observed boxes meet" over the items whose state is
// not marked in `leave_out` (the final states: the executor stops when one is
// a candidate), in lexicographic order.
std::vector<ObservationNode> observation_item_nodes(const ObservationItems& items,
                                                    const std::vector<char>& leave_out);

}  // namespace fineplan
