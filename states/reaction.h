// Nominal reaction directions of the primary states (thesis 5.3.2, Figs
// 5.7-5.9; STATES.md S9): DGr_n(E), the directions of the generalized
// reaction forces that can be sensed in the state without deviations, in the
// gripper (sensor) frame, stored per orientation piece.
//
// On a piece of orientations Phi the set is the positive hull of the friction
// cones of the state's contacts at the configurations of its nominal
// realization with phi in Phi (2.136-2.137: at one configuration the reaction
// is any nonnegative combination of one force per contact cone). In the
// gripper frame:
//   type 1 (vertex b on static edge with normal nu_a): the point is b, fixed;
//     the direction R(-phi) nu_a turns with phi, so the cone is
//     {W_b(R(-phi)(nu_a + s mu J nu_a)) : phi in Phi, |s| <= 1}: a sector in
//     the plane f_tau = (b x f) / rho (its dual is a piece of b's dual line,
//     Fig. 5.7);
//   type 2 (moving edge [b1, b2] on a static vertex): the direction is fixed,
//     -nu_b +- mu J nu_b, and the point slides along the edge: the cone of the
//     four generators W_z(-nu_b +- mu J nu_b), z in {b1, b2} (Fig. 5.8; the
//     whole edge, which STATES.md A28 allows as the outer choice), or the one
//     end b_K where the contact set pins the static vertex (a vertex on a
//     vertex: the static vertex on both moving edges at b_K, or b_K on both
//     static edges at the static vertex).
// Both are certified supersets (STATES.md D1): the rotating directions are
// taken at the ends of sub-ranges of at most 90 degrees (every direction of
// the sub-range lies in the cone of its ends), and a piece's ends are rational
// rotations outside the exact ends (outer_turn).
#pragma once

#include <vector>

#include "cspace/topology.h"
#include "states/cone.h"
#include "uncertainty/swept_arc.h"

namespace fineplan {

// An orientation piece of a state: a cell of the sweep that holds one of the
// state's elements, or an event slice that does; `range` is a closed rational
// range of rotations that contains the cell's interval (or the event).
struct StatePiece {
  int cell = -1, event = -1;
  TurnRange range;
};

// The pieces of a state, in the order of the sweep (cells and events by phi).
std::vector<StatePiece> state_pieces(const Topology& topo, int state);

// The cone of W_b(R(-theta) f) for theta in `range` and f in cone{e_minus,
// e_plus} (a sector of less than 180 degrees, counter-clockwise from e_minus):
// the generators at the ends of sub-ranges of at most 90 degrees (10 steps of
// 2 atan(1/3) for the whole circle).
std::vector<Vec3> turning_sector_generators(const Point2& b, const Point2& e_minus,
                                            const Point2& e_plus, const TurnRange& range,
                                            const Rational& rho);

// DGr_n of the contacts `contacts` (basic-contact indices) on one piece of
// rotations, gripper frame. friction mu >= 0, rho > 0.
Cone nominal_reaction(const ContactModel& model, const std::vector<int>& contacts,
                      const TurnRange& range, const Rational& mu, const Rational& rho);

// The friction cone of a contact at the configuration (x, y, phi), in the
// gripper frame: the physical reaction directions the sensor can report there
// (the independent check of nominal_reaction, tests/reaction_test.cpp).
std::array<Vec3, 2> gripper_friction_edges(const ContactModel& model, const BasicContact& contact,
                                           const Rational& x, const Rational& y,
                                           const Orientation& phi, const Rational& mu,
                                           const Rational& rho);

struct ReactionPiece {
  StatePiece piece;
  Cone cone;
};

// DGr_n of every primary state, piece by piece (by state id).
std::vector<std::vector<ReactionPiece>> nominal_reactions(const ContactModel& model,
                                                          const Topology& topo);

}  // namespace fineplan
