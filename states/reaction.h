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

#include <optional>
#include <vector>

#include "cspace/topology.h"
#include "states/cone.h"
#include "uncertainty/envelope.h"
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

// ---------------------------------------------------------------------------
// Reaction directions under uncertainty, DGr (5.4.2, STATES.md S12).
//
// Every deviation that the realization domain DR keeps (shapes, placements,
// the grasp; not the observation, 5.4.1) moves the contact point and turns the
// direction. In the gripper frame, for the configurations with real gripper
// orientation phi in a piece Phi:
//   type 1: the point is the real vertex R(d)(b + dv) + dpg, in
//     Z = arc(b; +-eps_phi_g) ⊕ disc(r_v), r_v = eps_pg + eps_v; the direction
//     R(-phi) R(beta) (nu_a +- mu J nu_a), |beta| <= eps_psi_na (4.27);
//   type 2: the point is on the real moving edge, in
//     Z = U_{|d| <= eps_phi_g} R(d)[b1, b2] ⊕ disc(r_v); the direction
//     R(beta)(-nu_b +- mu J nu_b), |beta| <= eps_psi_nb + eps_phi_g (the
//     thesis omits eps_phi_g, A9), fixed in the gripper frame.
// W_z(f) is bilinear in (z, f), so the cone of W_z(f) for z in a polygon P_Z
// containing Z and f in a cone containing the directions is generated by the
// vertices of P_Z times the generators: P_Z is the arc's hull triangle
// {R(-tau_g) b, R(tau_g) b, apex} (cell_region.h's apex) plus the square
// circumscribing disc(r_v) (12 points per end), the rotations rounded outward
// to rational half-turns tau >= tan(angle / 2). A certified superset (D1, D10:
// the positive hull of the thesis's non-convex set).
struct ReactionUncertainty {
  Rational r_v;    // eps_pg + eps_v, mm (CUr's eps_prpgv, 3.41 without eps_pr)
  Rational tau_g;  // >= tan(eps_phi_g / 2) (3.30)
  // >= tan(eps_psi_na / 2) of every static edge (composed, 4.27), and
  // >= tan((eps_psi_nb + eps_phi_g) / 2) of every moving edge (4.42 + 3.30);
  // nullopt where the normal bound does not exist (2 eps >= the edge).
  std::vector<std::vector<std::optional<Rational>>> tau_static;  // [object][edge]
  std::vector<std::optional<Rational>> tau_moving;               // [edge]
};

ReactionUncertainty reaction_uncertainty(const Task& task);

// DGr of the contacts on one piece of real gripper orientations, gripper frame.
// All of F3 when a contact's normal bound does not exist.
Cone uncertain_reaction(const ContactModel& model, const ReactionUncertainty& u,
                        const std::vector<int>& contacts, const TurnRange& range,
                        const Rational& mu, const Rational& rho);

// One contact's part of uncertain_reaction: the generators for contact `id`
// in the contact set `contacts` (which may pin an end of a moving edge);
// nullopt when its normal bound does not exist (all of F3). With mu = 0 it
// holds the contact's C-surface normals W_z(n) under deviation (the normal
// cones N_h of the operator sets, STATES.md S18-S20).
std::optional<std::vector<Vec3>> uncertain_contact_reaction(
    const ContactModel& model, const ReactionUncertainty& u, const std::vector<int>& contacts,
    int id, const TurnRange& range, const Rational& mu, const Rational& rho);

// The same in the world frame, Rot3(theta) g for the real gripper
// orientations theta of `range` (at most 90 degrees, else
// std::invalid_argument): the lever turned along the arcs of the zone's
// points (each arc in its hull triangle, whose apex is rational), the static
// edge's directions fixed, the moving edge's turned to both ends of the range.
// For the operator sets (STATES.md S18-S20), which pair forces with world
// directions t.
std::optional<std::vector<Vec3>> world_contact_reaction(const ContactModel& model,
                                                        const ReactionUncertainty& u,
                                                        const std::vector<int>& contacts, int id,
                                                        const TurnRange& range, const Rational& mu,
                                                        const Rational& rho);

// A vertex of the moving part on a vertex of a static object, pinned by a
// contact set: b_moving = a_fixed of `object` wherever every contact of the set
// occurs. Pinned when the static vertex lies on both moving edges at b_K, or
// b_K on both static edges at a_J (two consecutive edges of a simple polygon
// meet only at their common vertex); an edge on an edge (b_K on one static
// edge, a_J on one moving edge) pins nothing.
struct VertexPin {
  int object = -1, fixed = -1, moving = -1;
};
std::vector<VertexPin> vertex_pins(const ContactModel& model, const std::vector<int>& contacts);

// Which way the part's contact point must move along contact c's edge to reach
// the pin: +1 along the edge's direction (type 1: a2 - a1, the pin at a2;
// type 2: b2 - b1, the pin at b1, so that b1 comes to the static vertex), -1
// against it (the pin at a1, or at b2), 0 when c's edge does not end at the
// pin. The sign to give world_contact_tangent.
int along_sign(const ContactModel& model, const BasicContact& c, const VertexPin& pin);

// The rate of a contact's `along` coordinate (cspace/c_surface.h) under
// deviation, for the along condition of the operator sets (STATES.md S18, a
// vertex reaching a vertex): W_z(w), world frame, for z the contact point's
// zone of world_contact_reaction and w the edge's direction, sign (a2 - a1)
// for type 1 and sign R(theta) (b2 - b1) for type 2, turned by the normal's
// angles. <W_z(w), c'> is the speed at which the part's contact point moves
// along w (for type 2 the part's point at the static vertex; where the contact
// set pins an end b_K the zone is b_K's). sign = +1 or -1; nullopt where the
// normal bound does not exist.
std::optional<std::vector<Vec3>> world_contact_tangent(const ContactModel& model,
                                                       const ReactionUncertainty& u,
                                                       const std::vector<int>& contacts, int id,
                                                       const TurnRange& range, int sign,
                                                       const Rational& rho);

// The pieces of real orientations where the state can be realized under the
// deviations of CUr: the cells of the sweep where every contact of the state
// has a CUr envelope cell (the contact can occur there under deviation), in
// the runs of such cells that hold a cell of the state's nominal realization or
// meet one of its events; an event piece alone where no neighbouring cell
// qualifies (zero tolerances). `cur` is the CUr envelopes of the topology.
std::vector<StatePiece> realization_pieces(const Topology& topo, const Envelopes& cur, int state);

// DGr of every primary state on its realization pieces (by state id).
std::vector<std::vector<ReactionPiece>> uncertain_reactions(const ContactModel& model,
                                                            const Topology& topo,
                                                            const Envelopes& cur);

}  // namespace fineplan
