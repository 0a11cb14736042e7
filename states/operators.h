// The operator sets of the states (thesis Def 5.10, 5.6; STATES.md S17-S21):
// which commanded directions t = (t_x, t_y, t_q) of C3 (world frame, q = rho
// phi) can move the task from a state to a contiguous one (group A,
// TS(E; E')), keep it in the state in static equilibrium (group B, TS(E; E))
// or make it lose contact (group C, TS(E; empty)); phase 1 without velocity
// uncertainty, phase 2 with it (every velocity of the ellipsoid E(t) of 4.50).
//
// Every set is a certified superset (STATES.md D1): a direction outside it
// cannot have that outcome in any world the tolerances allow. The sets are
// held per sub-piece of each state's realization pieces (states/reaction.h:
// the real orientations where the state can be realized under deviation),
// each sub-piece at most 2 atan(1/8) (about 14.25 degrees) wide, as
// world-frame cones (reaction.h's world_contact_reaction: the lever turned
// along arcs held by their hull triangles, the arc-hull lemma). A sub-piece on
// which the state's contact set is certainly not realizable (the intersection
// of its contacts' CUr regions over the sub-range is empty; STATES.md D9) is
// dropped. The cones:
// N_h: the world-frame cone of contact h's C-surface normals under deviation
// (mu = 0); DGr^W: the world-frame cone of the state's reaction forces (with
// friction).
//
// Group B (5.4, S19): t in TS1(E; E) iff -t in DGr^W on some sub-piece: the
// damping controller applies a force proportional to t (STATES.md D7), which
// the contacts balance. Phase 2 (S21): some V of E(t) has -V in DGr^W, decided
// exactly by the nearest point of -DGr^W to t in the metric of E(t) (the
// nearest point lies in the relative interior of a face of the cone, where it
// is the projection onto the face's span: the apex, the lines of the extreme
// rays, the planes of the facets and the whole space are the candidates).
//
// Group C (5.5, S20, A19): t in TS1(E; empty) iff on some sub-piece, for
// every contact h, some n in N_h has <t, n> > 0 (each contact can separate).
// Phase 2, decoupled by contact (outer): for every h some generator e of N_h
// has <t, e> + |t| |P e| > 0, P = diag(p_x, p_y, p_q): the support of E(t).
//
// Group A (5.3, S18, A18): the frictionless damped motion, t projected on
// the tangent space T of the kept contacts K, approaches the new contacts B
// (case a, the lower state to the upper one: <P_T t, n_h> < 0) or leaves them
// (case b, upper to lower: <P_T t, n_h> > 0), for normals n of the upper
// state's contacts on a sub-piece of its realization. The conditions are
// multilinear in the normals with nonnegative weights, so the products of the
// cones' generators are outer generators:
//   |K| = 1, B = {h}: |n_k|^2 <P_T t, n_h> = -<t, n_k x (n_k x n_h)>;
//     a: g_i x (g_j x g'_l), b: the negation;
//   |K| = 2, B = {h}: P_T t = <t, d> d / |d|^2, d = n_k1 x n_k2, and
//     <d, n_h> = det[n_h, n_k1, n_k2] =: s, certified constant over the
//     generator triples (else both signs): a: -s (g_i x g'_j), b: +s;
//   |K| = 1, |B| = 2: a: the union of the two single-contact sets; b: the
//     tangents of the two C-edges leaving the vertex, s (g_i x g^h2_l) and
//     -s (g_i x g^h3_l), s = sign det[n_k, n_h2, n_h3];
//   the along condition (decision 0024), in place of the made contacts, where
//     the upper state pins a vertex on a vertex (reaction.h's vertex_pins)
//     at an end of a kept contact's edge: the lower state reaches it only by
//     that contact's point sliding to the end, P_T t with a positive
//     component along W_z(w) (reaction.h's world_contact_tangent, w toward
//     the pin), and leaves it only by sliding back (-w): the formulas above
//     with W_z(w) for n_h, case b; the union when two kept contacts end there;
//   anything else (redundant contacts: the orders are not |K| and |K| + |B|,
//     or larger sets): every direction (outer), counted as degenerate.
// t in TS1(E; E') iff some generator e has <t, e> > 0; in TS2 iff
// <t, e> + |t| |P e| > 0 for some e (exact: sign of a + sqrt(b)).
//
// The contiguous pairs are the pairs of primary states whose contact sets are
// nested (STATES.md D8) and whose realization pieces meet in orientation
// (possible contiguity under deviation, outer), or that G-Nom joins.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "cspace/topology.h"
#include "states/cone.h"
#include "states/reaction.h"
#include "uncertainty/envelope.h"
#include "uncertainty/velocity.h"

namespace fineplan {

// The sub-ranges of at most 2 atan(step) of a range (all of it when whole).
std::vector<TurnRange> split_range(const TurnRange& range, const Rational& step);

// Does some velocity V of the ellipsoid E(t) = {V : sum (V_i - t_i)^2 / p_i^2
// <= |t|^2} (4.50) have -V in `reaction` (group B, phase 2)? Exact: the
// nearest point of the cone to -t in the metric diag(1 / p_i^2) among the
// candidates above. Where some p_i is 0 the metric degenerates; then only the
// facets of the cone separate (a . V > 0 on all of E(t) for an inward normal
// a): an outer answer.
bool some_velocity_balanced(const Cone& reaction, const Vec3& t, const VelocityUncertainty& p);

struct OperatorPiece {
  TurnRange range;  // real gripper orientations
  Cone reaction;    // DGr^W (friction mu), world frame
  // N_h^W of every contact of the state (in the state's contact order);
  // nullopt: the normal bound does not exist (every direction).
  std::vector<std::optional<Cone>> normals;
};

struct Transition {
  int to = -1;
  bool approach = false;  // case a (to is the upper state) or b
  // t in TS1 iff <t, e> > 0 for a generator e; every direction when `whole`.
  Cone generators;
  bool whole = false;
  bool degenerate = false;  // `whole` because of redundant contacts or an unsure sign
};

struct StateOperators {
  int state = -1;
  std::vector<int> contacts;
  std::vector<OperatorPiece> pieces;
  std::vector<Transition> transitions;  // by target state id
};

enum class Phase { One, Two };

struct Outcomes {
  bool self = false;        // t in TS(E; E)
  bool free = false;        // t in TS(E; empty)
  std::vector<int> states;  // t in TS(E; E'), ascending
};

// Built lazily: a state's sub-pieces on first use, its transitions (which
// need its contiguous states' sub-pieces) when asked for. `model`, `topo` and
// `cur` must outlive it. Not thread-safe.
class OperatorModel {
 public:
  OperatorModel(const ContactModel& model, const Topology& topo, const Envelopes& cur);

  int size() const;  // the number of primary states
  // The state's sub-pieces and transitions (by target id).
  const StateOperators& state(int id) const;
  const VelocityUncertainty& velocity() const { return velocity_; }

  // Membership, exact (t != 0).
  bool stays(int id, const Vec3& t, Phase phase) const;
  bool frees(int id, const Vec3& t, Phase phase) const;
  bool moves(const Transition& tr, const Vec3& t, Phase phase) const;
  Outcomes outcomes(int id, const Vec3& t, Phase phase) const;
  // The float build of outcomes (DESIGN §9): the same sets (built exactly,
  // then rounded to double once per state) and the same tests in double with
  // no tolerance (cone membership by the facets, some_velocity_balanced's
  // candidates, the phase-2 terms with std::sqrt). For the benchmarks and
  // the count of its disagreements (tests/operators_test) only.
  Outcomes outcomes_float(int id, const Vec3& t, Phase phase) const;
  // triangle_outcomes' float build: the same sets and the same three-vertex
  // tests, in double with no tolerance (the triangle's vertices rounded once).
  // For `fineplan-float plan` and the count of its disagreements only: a
  // label it gives is not certified.
  Outcomes triangle_outcomes_float(int id, const std::array<Vec3, 3>& tri) const;

  OperatorModel(const OperatorModel&) = delete;
  OperatorModel& operator=(const OperatorModel&) = delete;
  ~OperatorModel();

  struct Stats {
    long pieces = 0, transitions = 0, degenerate = 0;
    long unrealizable = 0;  // sub-pieces dropped: D(CB) certified empty on them
  };
  // Builds every state first.
  const Stats& stats() const;

 private:
  StateOperators& pieces_of(int id) const;
  std::optional<Transition> transition(int lower, int upper, bool approach) const;

  const ContactModel& model_;
  const Topology& topo_;
  const Envelopes& cur_;
  VelocityUncertainty velocity_;
  ReactionUncertainty reaction_;
  mutable std::vector<std::optional<StateOperators>> built_;
  mutable std::vector<char> joined_;
  mutable Stats stats_;
  struct FloatState;  // outcomes_float's copy of a state's sets
  const FloatState& float_state(int id) const;
  mutable std::vector<std::unique_ptr<FloatState>> float_built_;
};

// The sphere of directions of one state partitioned by possible outcomes
// (fig. 6.6's redistribution, STATES.md S21, P5): the octahedron's eight
// faces, each cut into 4^depth spherical triangles (midpoints of the edges,
// not normalized: directions are homogeneous, so every vertex is rational),
// each labelled with the phase-2 outcomes that are not certified impossible on
// the whole triangle (the cone of its three vertices). An outer label: every
// direction of the triangle has its outcomes among them. Certified out, exact,
// from the values at the three vertices (S21):
//   group A and C: f(t) = <t, e> + |t| |P e| is convex and positively
//     homogeneous, so f <= 0 at the vertices holds on the triangle (A: every
//     generator of the transition; C: on every sub-piece some contact with
//     every generator);
//   group B: g(t) = <a, t> - |t| |P a| for an inward facet normal a of the
//     reaction cone is concave, so g > 0 at the vertices separates E(t) from
//     the negated cone on the whole triangle (on every sub-piece some facet).
struct SphereTriangle {
  std::array<Vec3, 3> vertices;  // counter-clockwise seen from outside
  Outcomes possible;
};
std::vector<SphereTriangle> outcome_sphere(const OperatorModel& ops, int state, int depth);

// The triangles of outcome_sphere at `depth`, in its order (the same for
// every state).
std::vector<std::array<Vec3, 3>> sphere_triangles(int depth);

// The label of one spherical triangle (vertices counter-clockwise seen from
// outside, spanning less than a hemisphere) as outcome_sphere gives it: the
// phase-2 outcomes not certified impossible on the whole triangle.
Outcomes triangle_outcomes(const OperatorModel& ops, int state, const std::array<Vec3, 3>& tri);

// triangle_outcomes piece by piece: self and free decided on each sub-piece
// of ops.state(state).pieces alone (1: not certified impossible there), the
// transitions as triangle_outcomes gives them. triangle_outcomes' self (free)
// is the OR of these. For plans that know which sub-pieces the part can be in
// (planner/forward.h).
struct PieceOutcomes {
  std::vector<char> self, free;  // per sub-piece
  std::vector<int> states;
};
PieceOutcomes triangle_piece_outcomes(const OperatorModel& ops, int state,
                                      const std::array<Vec3, 3>& tri);

}  // namespace fineplan
