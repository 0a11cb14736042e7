// Where a motion that keeps a state's contacts can go: the cone of its
// velocities, from the reactions and the C-surface normals of the state's
// operator sub-pieces (decision 0027). A forward set that knows the
// obstacles, where reach_box (planner/forward.h) knows only the command.
//
// The bound. Under the damping controller (STATES.md D7, b = 1 after
// scaling) the velocity is v = V + u with V in the box of E(t) (velocity_box)
// and u the reaction, a point of the piece's reaction cone cone(G) (world
// frame, friction mu; states/operators.h OperatorPiece::reaction). While
// the motion keeps contact k its velocity is tangent to that C-surface,
// <n_k, v> = 0, with n_k in the contact's normal cone N_k
// (OperatorPiece::normals). Choose a rational l with <l, g> > 0 on every
// generator of G and of the N_k, and scale each to <l, .> = 1 (g^, n^).
// Then u = sum_j s_j g^_j with s_j >= 0 and, for nbar = sum_k n^_k (each a
// point of conv N^_k, so nbar a point of their Minkowski sum, whose vertices
// are sums of vertices),
//     sum_j s_j <nbar, g^_j> = -<nbar, V>,
// so sum_j s_j <= Lambda = max(-<nbar, V>) / min <nbar, g^>, both over the
// vertices (a bilinear form takes its extremes at vertices), when the
// minimum is positive. Hence v lies in the polytope
//     P = conv{V_c, V_c + Lambda g^_j}   (V_c the corners of the box),
// and every displacement of the motion, the integral of v, in the cone
// K = cone(P). This holds for any V of the box at each instant (no
// assumption that the velocity error is constant), for the sliding, sticking
// and pivoting motions alike; it is an outer bound: P ignores which way
// friction points.
#pragma once

#include <optional>

#include "planner/forward.h"
#include "states/cone.h"
#include "states/operators.h"
#include "states/piece_boxes.h"

namespace fineplan {

// K for one sub-piece (its real gripper orientations), or nullopt where the
// bound does not exist: a contact without a normal bound, a reaction cone
// that is not pointed, no l positive on every generator, or no subset of
// the contacts with min <nbar, g^> > 0 (opposed contacts, such as a part
// between two walls).
std::optional<Cone> motion_cone(const OperatorPiece& piece, const VelocityBox& v);

// The positive hull of motion_cone over every sub-piece of the state: the
// velocities of a motion that keeps the state's contacts whichever of its
// orientations it passes; nullopt when some piece has no bound.
std::optional<Cone> state_motion_cone(const OperatorModel& ops, int state, const VelocityBox& v);

// Can a displacement of `k` take a configuration of `from` to one of `to`?
// Exactly: is there d in the box to - from (the differences) with d in k;
// decided as "0 is such a difference, or k meets the cone of that box in
// more than {0}" (a ray of cone(box) inside k passes through the box).
bool cone_reaches(const Cone& k, const ConfigBox& from, const ConfigBox& to);

}  // namespace fineplan
