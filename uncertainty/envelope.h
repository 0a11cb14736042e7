// The position envelopes of the thesis's chapter 4 (4.7-4.45, DESIGN §5): for
// every basic contact, the certified set CU of observed configurations at which
// the contact can occur, in two variants (CU: every source; CUr: the robot's
// current observation exact, 5.4.1).
//
// At one observed orientation phi the cut CUl(phi) is the Minkowski sum of the
// thesis's closed forms: a type-1 contact (vertex b on edge [a1, a2]) gives
// [a1, a2] ⊕ disc(r) ⊕ (-R(phi + [-E, E]) b) (Uv 4.7-4.13 moved onto the
// edge: CUv 4.14-4.20, swept along it: CUl 4.21-4.26); a type-2 contact (edge
// [b1, b2] on vertex a) gives a ⊕ disc(r) ⊕ (-R(phi + [-E, E]) [b1, b2]) (Ul
// cases A and B, CUl 4.33-4.39). Here r = eps_prpgv + eps_a and E =
// eps_phirphig. Membership is decided exactly (uncertainty/swept_arc.h); the
// only rounding is the rational half-turn tau >= tan(E / 2) of the arc's ends,
// whose effect in millimetres is the envelope's reported slack.
//
// Over orientation, CU is CUl(phi) for phi in the contact's nominal
// orientation spans (the primary states that contain it, from the certified
// topology) extended at both ends by (4.30) / (4.43), with the substitutions
// (4.31, 4.32, 4.44, 4.45) for extremes caused by non-contiguous contacts
// (decision 0010). Sweep cells over rational t-intervals store it for later
// intersections: a cell's region, the union of CUl over its interval, is the
// same sum with the arc widened to the interval, exactly.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cspace/contact_model.h"
#include "cspace/topology.h"
#include "uncertainty/normals.h"
#include "uncertainty/position.h"
#include "uncertainty/swept_arc.h"

namespace fineplan {

// One end of a nominal span and how far uncertainty extends it.
struct SpanEnd {
  Turn nominal;                    // rational, outside the exact end
  RationalBounds extension;        // radians (outer = hi)
  std::vector<std::string> terms;  // which bounds make it, e.g. "eps_psi_na (4.27)"
  bool unbounded = false;          // a term has no bound: the span becomes the whole circle
};

struct EnvelopeSpan {
  int state = -1;      // the primary state whose orientations it covers
  bool whole = false;  // the nominal span is the whole circle
  SpanEnd lo, hi;
  TurnRange extended;  // lo turned back by lo.extension, hi on by hi.extension
};

// A sweep cell: a rational t-interval of the topology that meets the extended
// spans, with its region (the union of CUl over the interval).
struct EnvelopeCell {
  int topology_cell = -1;
  Turn lo, hi;        // rational, outside the topology cell's (lo, hi)
  TurnRange theta;    // rotations of the arc over the cell: [lo - tau, hi + tau]
  Rational slack;     // mm: the rounding of tau (the region contains the true union)
  double spread = 0;  // mm: how far the union exceeds one orientation's cut (h * width)
};

struct ContactEnvelope {
  int contact = -1;
  std::string name;
  ContactType type = ContactType::VertexOnEdge;
  Rational r;               // eps_prpgv + eps_a (4.15, 4.36)
  RationalBounds e_phi;     // eps_phirphig, radians (4.9)
  Rational tau;             // >= tan(e_phi.hi / 2): the arc's half-width, rational
  bool whole_turn = false;  // e_phi >= pi: every rotation
  Rational h2_max;          // the largest |b|^2 of the turning points
  Rational slack;           // mm: sqrt(h2_max) * (2 atan(tau) - e_phi.lo), rounded up
  std::vector<EnvelopeSpan> spans;
  std::vector<EnvelopeCell> cells;
};

struct Envelopes {
  Variant variant = Variant::CU;
  PositionUncertainty sources;
  Rational requested_slack;               // mm
  std::vector<ContactEnvelope> contacts;  // by contact index of the model
};

// 1% of the smallest nonzero length tolerance of the task (1e-6 mm when every
// tolerance is 0): the default for the envelopes' slack.
Rational default_envelope_slack(const Task& task);

Envelopes envelopes(const ContactModel& model, const Topology& topo, Variant variant,
                    const Rational& slack);

// A rational rotation just outside an exact orientation of the topology:
// below it when `lower` (above otherwise), exactly it when it is rational;
// 180 deg when it is t = inf or `minus_infinity` (phi = -180 deg).
Turn outer_turn(const OrientationValue& v, bool lower, bool minus_infinity = false);

// A rational tau >= tan(x / 2) for an angle x in radians, 0 <= x < pi (sin
// rounded up, cos down, within `slack`); nullopt when x may reach pi.
std::optional<Rational> tan_half_up(const Rational& x, const Rational& slack);

// The rotations of the arc at observed orientation phi: [phi - tau, phi + tau].
TurnRange arc_at(const ContactEnvelope& env, const Turn& phi);
// The same over a range of orientations: [from - tau, to + tau], every
// rotation when the range or the envelope turns all the way.
TurnRange arc_over(const ContactEnvelope& env, const TurnRange& range);

// Is p in the cut of the envelope for the given rotations of the arc
// (arc_at(env, phi) for CUl(phi), a cell's theta for its region)? Exact.
bool cut_contains(const ContactModel& model, const ContactEnvelope& env, const Point2& p,
                  const TurnRange& theta);

// Is phi in one of the extended spans?
bool orientation_in_envelope(const ContactEnvelope& env, const Turn& phi);

// Is the observed configuration (x, y, phi) in CU (or CUr) of the contact? Exact.
bool envelope_contains(const ContactModel& model, const ContactEnvelope& env, const Rational& x,
                       const Rational& y, const Orientation& phi);

// The float build of envelope_contains (DESIGN §9): doubles throughout (the
// orientation ranges by their angles, the cut by arc_within_double). For the
// benchmarks and the count of its wrong answers only.
bool envelope_contains_float(const ContactModel& model, const ContactEnvelope& env, double x,
                             double y, double phi_radians);

// The float build of cut_contains: the arc's rotations from `from` to `to`
// (radians, counter-clockwise) or every rotation.
bool cut_contains_float(const ContactModel& model, const ContactEnvelope& env, double x, double y,
                        double from, double to, bool whole);

// Does some configuration (p, theta-range) with p on the segment [p1, p2] lie
// in the cut for the given rotations? Exact (the positions' segment ⊕ the arc).
bool cut_meets_segment(const ContactModel& model, const ContactEnvelope& env, const Point2& p1,
                       const Point2& p2, const TurnRange& theta);

// The thesis's closed form of a type-1 CUl (4.21-4.26): the supporting lines
// parallel to l_a at signed distances d_e (outside) and d_i (inside) from it,
// as doubles (for pictures and for the closed-form check), at observed
// orientation phi in radians.
struct TangentLines {
  double d_e = 0, d_i = 0;
  double nominal = 0;  // the nominal C-surface: -h cos(psi_na - phi - gamma)
  bool exception_e = false, exception_i = false;  // (4.25), (4.26)
};
TangentLines type1_tangent_lines(const ContactModel& model, const ContactEnvelope& env,
                                 double phi_radians);

}  // namespace fineplan
