// Where one commanded motion can take the part (the forward projection of a
// box of configurations), bounded by a potential that the motion cannot
// decrease (decision 0025).
//
// The lemma. Under the damping controller (STATES.md D7) the applied
// generalized force is b (V - v), with V the velocity the controller realizes
// for the command t (a point of the ellipsoid E(t) of 4.50, the same during
// one motion) and v the part's velocity, in (x, y, q = rho phi), where the
// pairing of forces and velocities is the dot product (F2). Quasi-static:
// b (V - v) + r = 0 with r the reaction of the contacts. The reaction does no
// positive work, <r, v> <= 0: a normal force is nonzero only while its
// contact is kept (no power), and friction opposes sliding. So
//     <V, v> = |v|^2 - <r, v> / b >= |v|^2 >= 0,
// and <V, c> never decreases along the motion: from a configuration p the part
// only reaches configurations c with <V, c - p> >= 0.
//
// reach_box bounds that set over boxes: from a box R (where the part may be
// when the motion starts) to a box Q (a piece of a state, states/
// piece_boxes.h), the configurations c of Q with <V, c - p> >= 0 for some
// V in the box of E(t) (|V_i - t_i| <= p_i |t|) and p in R. Coordinate by
// coordinate: <V, d> separates into the products V_i d_i, d = c - p, whose
// largest values over the boxes are taken at corners; where V_k has one sign
// on the whole box, V_k d_k >= -max(sum of the others) bounds d_k on that
// side. Exact in rationals; an outer bound (a box holding the set).
#pragma once

#include <array>
#include <optional>

#include "kernel/rational.h"
#include "states/piece_boxes.h"
#include "uncertainty/velocity.h"

namespace fineplan {

// N >= |t|: the simplest rational within 10^-6 above sqrt(t . t).
Rational speed_bound(const Vec3& t);

// Per coordinate, [lo, hi] of the velocities V of E(t): t_i -+ p_i N, N =
// speed_bound(t) (t != 0). The certified approach (planner/approach.h) sweeps
// the same box.
using VelocityBox = std::array<std::array<Rational, 2>, 3>;
VelocityBox velocity_box(const Vec3& t, const VelocityUncertainty& p);

// The part of `to` that a motion commanded along t (velocities in `v`) can
// reach from a configuration of `from`, as a box; nullopt when none of it can
// be reached.
std::optional<ConfigBox> reach_box(const ConfigBox& from, const ConfigBox& to,
                                   const VelocityBox& v);

}  // namespace fineplan
