// The initial state of a plan (thesis 6.1.2, fig. 6.3; STATES.md P3): a
// guarded straight move from the task's start in free space whose first
// contact, for every admissible deviation and every velocity the controller
// may realize, is a state of a known small set.
//
// The move, in observed coordinates (x, y, q = rho phi): from c_0 in the start
// box B (the start +- robot_position in x and y, +- robot_orientation in phi:
// where the robot may see itself when it believes it is at the start) along a
// velocity V of the ellipsoid E(t) of 4.50, c(s) = c_0 + s V, s >= 0. E(t)
// lies in the box t_i +- p_i N, N >= |t| rational, so up to s = S every
// configuration lies in the prism
//     W = hull(B_xy, B_xy + S Bv_xy) x Phi,
//     Phi = phi_0 + [-eps_phi_r + S min(0, t_q - p_q N) / rho,
//                     eps_phi_r + S max(0, t_q + p_q N) / rho]
// (B_xy + s Bv_xy is convex in s; hull of two boxes, Phi certified outward by
// tan_half_up). The claims, each decided exactly:
//   * the start box B x Phi_0 misses every contact's CU and one of its points
//     is nominally free: it lies in ClI (4.58);
//   * the end box B_xy + S Bv_xy, over Phi, misses every CU and one of its
//     points is nominally obstacle: it lies in CiI (4.57), so every path has
//     met a contact before s = S;
//   * the contacts whose CU meets W are `contacts` (K): a contact occurring at
//     the first touch puts the observed configuration in its CU (4.56), and
//     that configuration lies in W; so the first contact set is a nonempty
//     subset of K, and the first state one of `states`, the primary states
//     whose contact set lies in K.
// CU over Phi is taken as the cut with the arc's rotations widened to Phi
// (a superset: the extended spans are not used to cut it).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "cspace/topology.h"
#include "kernel/geometry.h"
#include "uncertainty/envelope.h"
#include "uncertainty/swept_arc.h"
#include "uncertainty/velocity.h"

namespace fineplan {

using Vec3 = std::array<Rational, 3>;

struct Approach {
  Configuration start;                     // the task's start (observed)
  Vec3 direction;                          // t = (t_x, t_y, t_q), q = rho phi
  Rational travel;                         // S: every path has touched by s = S (c(s) = c_0 + s V)
  Rational speed_bound;                    // N >= |t|
  std::vector<Point2> swept;               // hull(B_xy, B_xy + S Bv_xy), counter-clockwise
  std::array<Point2, 2> end;               // the end box: lower left, upper right
  TurnRange orientations;                  // Phi (observed)
  std::vector<int> contacts;               // K: the contacts whose CU meets W (by index)
  std::vector<std::string> contact_names;  // their names
  std::vector<int> states;                 // the primary states whose contact set lies in K
};

// Is the start box in ClI? (the first claim; also used to refuse a start)
bool start_certainly_free(const ContactModel& model, const Envelopes& cu,
                          const Configuration& start);

// The directions tried, t_q = 0: (a, b) with a, b in {-2..2} primitive, those
// closer in angle to the goal first (all of them when there is no goal
// configuration). best_approach checks the start box once, then tries each
// direction: none when no travel up to s = 4096 puts the end box in CiI
// within 64 steps of 1 after its first touch, or when Phi reaches a radian
// either way. The approach kept: the fewest first states, then the fewest
// contacts, then the first in that order (the search stops at one state of
// one contact). `cu`: the CU envelopes (every source).
std::vector<Vec3> approach_directions(const Configuration& start,
                                      const std::optional<Configuration>& goal);
std::optional<Approach> best_approach(const ContactModel& model, const Topology& topo,
                                      const Envelopes& cu, const Configuration& start,
                                      const std::optional<Configuration>& goal,
                                      std::string* why = nullptr);

// verify's re-check of an approach's claims (direction, travel, the contacts
// and states) against the task, from its start: the first false one in
// words, or empty when all hold.
std::string check_approach(const ContactModel& model, const Topology& topo, const Envelopes& cu,
                           const Vec3& t, const Rational& travel, const std::vector<int>& contacts,
                           const std::vector<int>& states);

}  // namespace fineplan
