#include "uncertainty/envelope.h"

#include "kernel/polynomial.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <tuple>

namespace fineplan {
namespace {

const Point2& vertex(const Polygon& poly, int i) {
  const auto n = static_cast<int>(poly.size());
  return poly[static_cast<std::size_t>(((i % n) + n) % n)];
}

Rational dist2(const Point2& a, const Point2& b) {
  Rational dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}

// Is orientation value v inside the span of state s (closed, circular)?
bool span_meets(const PrimaryState& s, const OrientationValue& v) {
  if (s.whole_circle) return true;
  bool above_lo = s.lo_from_minus_infinity || compare(s.lo, v) <= 0;
  bool below_hi = compare(v, s.hi) <= 0;
  if (s.wraps) return above_lo || below_hi;
  return above_lo && below_hi;
}

// Counter-clockwise extent from `from` to `to` in [0, 2 pi).
double extent(const Turn& from, const Turn& to) {
  double e = to.radians() - from.radians();
  while (e < 0) e += 2 * std::numbers::pi;
  while (e >= 2 * std::numbers::pi) e -= 2 * std::numbers::pi;
  return e;
}

struct Term {
  std::string name;
  std::optional<RationalBounds> radians;  // nullopt: no bound
};

// The largest of the candidates with a bound (outer = hi). A substitute
// without one (its length L is 0: the other contact touches l_a, or a, itself)
// describes no pinning pair of the thesis's kind and is passed over; the
// thesis's own terms (4.27-4.29, 4.40-4.42) have no bound only when 2 eps >= l,
// which makes the end unbounded.
Term largest(const std::vector<Term>& candidates) {
  Term best{"", RationalBounds{Rational(0), Rational(0)}};
  for (const Term& t : candidates) {
    if (!t.radians) {
      if (t.name.rfind("no bound", 0) == 0) continue;
      return t;
    }
    if (best.name.empty() || t.radians->hi > best.radians->hi) best = t;
  }
  return best;
}

Term bound_term(const std::string& name, const NormalBound& b) {
  return {name, b.angle};
}

// The extension of one end of a span (4.30 / 4.43): the observation term
// eps_phi_r + eps_phi_g, the static-edge term and the moving-edge term, each
// the largest of the thesis's bound and of the substitutes (4.31, 4.32, 4.44,
// 4.45) for the contacts that meet the end and are not contiguous (decision
// 0010 gives the reading).
SpanEnd extend_end(const ContactModel& model, const BasicContact& c, const std::vector<int>& others,
                   const PositionUncertainty& pu, const std::vector<NormalBound>& moving_nb,
                   const std::vector<StaticNormalBounds>& static_nb, const Rational& slack) {
  const Task& task = model.task();
  const Polygon& B = task.moving.vertices;
  const auto nb = static_cast<int>(B.size());
  const Polygon& A = task.statics[static_cast<std::size_t>(c.object)].vertices;
  const auto na = static_cast<int>(A.size());
  const auto& snb = static_nb[static_cast<std::size_t>(c.object)].composed;
  const Rational& eps_v = pu.moving.eps_v;
  const Rational& eps_a = pu.statics[static_cast<std::size_t>(c.object)].eps_a;
  auto mod = [](int i, int n) { return ((i % n) + n) % n; };
  std::vector<Term> stat, mov;
  if (c.type == ContactType::VertexOnEdge) {
    const int i = c.moving, j = c.fixed;
    stat.push_back(bound_term("eps_psi_na (4.27)", snb[static_cast<std::size_t>(j)]));
    // At an end where b reaches an end of l_a (vertex on vertex), the edge
    // next to l_a stops the rotation: its bound too (found by the
    // containment test, decision 0010).
    stat.push_back(bound_term("eps_psi of edge j-1 (4.27, at a_j)",
                              snb[static_cast<std::size_t>(mod(j - 1, na))]));
    stat.push_back(bound_term("eps_psi of edge j+1 (4.27, at a_j+1)",
                              snb[static_cast<std::size_t>(mod(j + 1, na))]));
    mov.push_back(
        bound_term("eps_psi_nb1 (4.28)", moving_nb[static_cast<std::size_t>(mod(i - 1, nb))]));
    mov.push_back(bound_term("eps_psi_nb2 (4.29)", moving_nb[static_cast<std::size_t>(i)]));
    for (int k : others) {
      const BasicContact& o = model.contacts()[static_cast<std::size_t>(k)];
      if (o.type == ContactType::VertexOnEdge) {
        bool same_side = o.object == c.object &&
                         (o.fixed == j || o.fixed == mod(j - 1, na) || o.fixed == mod(j + 1, na));
        bool near_vertex =
            o.moving == i || o.moving == mod(i - 1, nb) || o.moving == mod(i + 1, nb);
        if (same_side && near_vertex) continue;
        if (o.moving == i) {
          mov.push_back(
              {"no bound (" + o.name + ": one vertex on non-contiguous edges)", std::nullopt});
          continue;
        }
        // (4.31) arcsin(2 eps_v / L_v1v2).
        mov.push_back({"eps_psi (4.31, " + o.name + ")",
                       arcsin_over_length(2 * eps_v,
                                          dist2(B[static_cast<std::size_t>(i)],
                                                B[static_cast<std::size_t>(o.moving)]),
                                          slack)});
      } else {
        const Polygon& A2 = task.statics[static_cast<std::size_t>(o.object)].vertices;
        const Point2& av = A2[static_cast<std::size_t>(o.fixed)];
        bool adjacent_edge = o.moving == i || o.moving == mod(i - 1, nb);
        bool end_of_la = o.object == c.object && (o.fixed == j || o.fixed == mod(j + 1, na));
        if (adjacent_edge && end_of_la) continue;
        // (4.32) arcsin((eps_v + eps_a) / L_lv), L_lv the distance from the
        // static contact vertex to l_a (decision 0009 for the numerator).
        const Point2& a1 = A[static_cast<std::size_t>(j)];
        const Point2& a2 = vertex(A, j + 1);
        Rational d2 = distance2_to_segment(av, a1, a2);
        if (sign(d2) == 0) {
          stat.push_back({"no bound (" + o.name + ": its vertex lies on l_a)", std::nullopt});
          continue;
        }
        stat.push_back(
            {"eps_psi (4.32, " + o.name + ")", arcsin_over_length(eps_v + eps_a, d2, slack)});
      }
    }
  } else {
    const int i = c.moving, j = c.fixed;
    stat.push_back(bound_term("eps_psi_na1 (4.40)", snb[static_cast<std::size_t>(mod(j - 1, na))]));
    stat.push_back(bound_term("eps_psi_na2 (4.41)", snb[static_cast<std::size_t>(j)]));
    mov.push_back(bound_term("eps_psi_nb (4.42)", moving_nb[static_cast<std::size_t>(i)]));
    // At an end where a reaches an end of l_b, the moving edge next to l_b.
    mov.push_back(bound_term("eps_psi of edge i-1 (4.42, at b_i)",
                             moving_nb[static_cast<std::size_t>(mod(i - 1, nb))]));
    mov.push_back(bound_term("eps_psi of edge i+1 (4.42, at b_i+1)",
                             moving_nb[static_cast<std::size_t>(mod(i + 1, nb))]));
    const Point2& a = A[static_cast<std::size_t>(j)];
    for (int k : others) {
      const BasicContact& o = model.contacts()[static_cast<std::size_t>(k)];
      if (o.type == ContactType::VertexOnEdge) {
        bool end_of_lb = o.moving == i || o.moving == mod(i + 1, nb);
        bool side_at_a = o.object == c.object && (o.fixed == j || o.fixed == mod(j - 1, na));
        if (end_of_lb && side_at_a) continue;
        // (4.44) arcsin((eps_v + eps_a) / L_lv), L_lv from a to the other
        // contact's static edge.
        const Polygon& A2 = task.statics[static_cast<std::size_t>(o.object)].vertices;
        Rational d2 =
            distance2_to_segment(a, A2[static_cast<std::size_t>(o.fixed)], vertex(A2, o.fixed + 1));
        if (sign(d2) == 0) {
          stat.push_back({"no bound (" + o.name + ": a lies on its edge)", std::nullopt});
          continue;
        }
        stat.push_back(
            {"eps_psi (4.44, " + o.name + ")", arcsin_over_length(eps_v + eps_a, d2, slack)});
      } else {
        bool near_edge = o.moving == i || o.moving == mod(i - 1, nb) || o.moving == mod(i + 1, nb);
        bool near_vertex = o.object == c.object &&
                           (o.fixed == j || o.fixed == mod(j - 1, na) || o.fixed == mod(j + 1, na));
        if (near_edge && near_vertex) continue;
        const Polygon& A2 = task.statics[static_cast<std::size_t>(o.object)].vertices;
        Rational d2 = dist2(a, A2[static_cast<std::size_t>(o.fixed)]);
        if (sign(d2) == 0) {
          stat.push_back({"no bound (" + o.name + ": the same static point)", std::nullopt});
          continue;
        }
        // (4.45) arcsin(2 eps_a / L_a1a2).
        stat.push_back(
            {"eps_psi (4.45, " + o.name + ")", arcsin_over_length(2 * eps_a, d2, slack)});
      }
    }
  }
  SpanEnd end;
  Term s = largest(stat), m = largest(mov);
  const RationalBounds& obs = pu.moving.eps_phirphig.radians;
  end.terms = {"eps_phi_r + eps_phi_g (3.42)", s.name, m.name};
  if (!s.radians || !m.radians) {
    end.unbounded = true;
    end.extension = obs;
    return end;
  }
  end.extension = {obs.lo + s.radians->lo + m.radians->lo, obs.hi + s.radians->hi + m.radians->hi};
  return end;
}

// The outward normal of the static side at a contact as polynomials in
// t = tan(phi/2), times 1 + t^2 > 0 (a factor that changes no sign below):
// the static edge's (d_y, -d_x) for type 1, minus the turned moving edge's
// -(R mu) for type 2 (qpoly::lift_trig).
struct LiftedNormal {
  QPoly x, y;
};
LiftedNormal static_normal(const ContactModel& model, int k) {
  const BasicContact& c = model.contacts()[static_cast<std::size_t>(k)];
  const Task& task = model.task();
  if (c.type == ContactType::VertexOnEdge) {
    const Polygon& A = task.statics[static_cast<std::size_t>(c.object)].vertices;
    const Point2& a1 = A[static_cast<std::size_t>(c.fixed)];
    const Point2& a2 = vertex(A, c.fixed + 1);
    return {qpoly::lift_trig(a2.y - a1.y, 0, 0), qpoly::lift_trig(a1.x - a2.x, 0, 0)};
  }
  const Polygon& B = task.moving.vertices;
  const Point2& b1 = B[static_cast<std::size_t>(c.moving)];
  const Point2& b2 = vertex(B, c.moving + 1);
  const Rational mx = b2.y - b1.y, my = b1.x - b2.x;
  // -(R mu) = -(cos mx - sin my, sin mx + cos my).
  return {qpoly::lift_trig(0, -mx, my), qpoly::lift_trig(0, -my, -mx)};
}

// A point of the static feature of a contact: the start of its edge (type
// 1) or its vertex (type 2).
const Point2& static_point(const ContactModel& model, int k) {
  const BasicContact& c = model.contacts()[static_cast<std::size_t>(k)];
  return model.task()
      .statics[static_cast<std::size_t>(c.object)]
      .vertices[static_cast<std::size_t>(c.fixed)];
}

// The least integer above sqrt(x), x >= 0: floor(sqrt(floor(x))) + 1.
Rational integer_above_sqrt(const Rational& x) {
  Integer f = x.get_num() / x.get_den(), r;
  mpz_sqrt(r.get_mpz_t(), f.get_mpz_t());
  return Rational(r + 1);
}

// A certified upper bound, in radians, of the counter-clockwise extent from
// `from` to `to`, in [0, 2 pi]: the angle of the relative rotation
// (u_t w_f - w_t u_f : w_t w_f + u_t u_f), made non-negative.
Rational extent_upper(const Turn& from, const Turn& to, const Rational& slack) {
  const Turn rel{to.u * from.w - to.w * from.u, to.w * from.w + to.u * from.u};
  const Point2 d = rel.direction();
  if (sign(d.y) == 0 && sign(d.x) > 0) return 0;
  const Rational a = atan2_bounds(d.y, d.x, slack).hi;
  return sign(d.y) < 0 ? Rational(a + 2 * pi_bounds(slack).hi) : a;
}

}  // namespace

// tan(x / 2) rounded up, for 0 <= x.hi < pi: sin(x) / (1 + cos(x)) with sin
// rounded up and cos down. nullopt when x may reach pi (no half-turn bound).
std::optional<Rational> tan_half_up(const Rational& x, const Rational& slack) {
  if (sign(x) <= 0) return Rational(0);
  if (x >= pi_bounds(slack).lo) return std::nullopt;
  Rational s = sin_bounds(x, slack).hi, c = cos_bounds(x, slack).lo;
  if (c <= -1) return std::nullopt;
  // Any larger value is an upper bound too: the simplest rational within
  // slack / 4 above (tan(x/2) grows at least x/2, so the angle grows by at
  // most slack / 2) keeps the numbers of every rotation small.
  Rational up = s / (1 + c);
  return simplest_rational(up, up + slack / 4);
}

Turn outer_turn(const OrientationValue& v, bool lower, bool minus_infinity) {
  if (minus_infinity || v.infinite) return Turn{Rational(1), Rational(0)};
  if (auto q = v.t.rational_value()) return Turn::from_t(*q);
  // The neighbour of t on the grid of 10^-24 below (lower) or above it, decided
  // by exact comparison from a first guess, as the sweep's samples are
  // (cspace/sweep.cpp): the same rational whatever refinement earlier queries
  // made, so outputs do not depend on what was computed before (python/: one
  // Task for many queries).
  static const Integer grid("1000000000000000000000000");
  auto point = [](const Integer& k) {
    Rational q(k, grid);
    q.canonicalize();
    return q;
  };
  Integer k = floor_of(v.t.bounds(point(1)).first * grid);
  while (v.t.compare(point(k)) < 0) --k;
  while (v.t.compare(point(k + 1)) > 0) ++k;
  // k / grid <= t <= (k + 1) / grid, both strict since t is irrational
  return Turn::from_t(point(lower ? k : k + 1));
}

Rational default_envelope_slack(const Task& task) {
  const Uncertainty& u = task.uncertainty;
  std::vector<Rational> lengths{u.moving_shape,   u.moving_feeder, u.grasp_slip,
                                u.robot_position, u.static_shape,  u.static_placement};
  if (u.static_measurement) lengths.push_back(*u.static_measurement);
  for (const StaticObject& o : task.statics) {
    lengths.push_back(o.uncertainty.shape);
    lengths.push_back(o.uncertainty.placement);
    if (o.uncertainty.measurement) lengths.push_back(*o.uncertainty.measurement);
  }
  std::optional<Rational> least;
  for (const Rational& l : lengths)
    if (sign(l) > 0 && (!least || l < *least)) least = l;
  return least ? Rational(*least / 100) : Rational(1, 1000000);
}

TurnRange arc_at(const ContactEnvelope& env, const Turn& phi) {
  if (env.whole_turn) return {phi, phi, true};
  return {phi.turned(-env.tau), phi.turned(env.tau), false};
}

TurnRange arc_over(const ContactEnvelope& env, const TurnRange& range) {
  if (env.whole_turn || range.whole) return {Turn{}, Turn{}, true};
  return {range.from.turned(-env.tau), range.to.turned(env.tau), false};
}

Envelopes envelopes(const ContactModel& model, const Topology& topo, Variant variant,
                    const Rational& slack) {
  if (sign(slack) <= 0) throw std::invalid_argument("envelopes: slack <= 0");
  const Task& task = model.task();
  Envelopes out;
  out.variant = variant;
  out.requested_slack = slack;
  // Angles are certified to slack / (4 (h + r + 1)) radians: their effect on a
  // point at distance h from P_r stays below a quarter of the requested slack.
  Rational reach2(0);
  for (const Point2& b : task.moving.vertices)
    reach2 = std::max(reach2, Rational(b.x * b.x + b.y * b.y));
  const Rational reach = integer_above_sqrt(reach2) + 1;
  // ε_prpgv is exact (a sum), whatever the slack: a first, coarse call gives
  // it, the angle slack follows, and the sources are certified to that.
  out.sources = position_uncertainty(task, variant, slack / (8 * reach));
  const Rational angle_slack = slack / (8 * (reach + out.sources.moving.eps_prpgv + 2));
  out.sources = position_uncertainty(task, variant, angle_slack);
  const PositionUncertainty& pu = out.sources;
  std::vector<NormalBound> moving_nb = moving_normal_bounds(task, angle_slack);
  std::vector<StaticNormalBounds> static_nb;
  for (const StaticObject& o : task.statics)
    static_nb.push_back(static_normal_bounds(o, angle_slack));

  const RationalBounds& E = pu.moving.eps_phirphig.radians;
  std::optional<Rational> tau = tan_half_up(E.hi, angle_slack);
  const auto& states = topo.states.states;
  for (const BasicContact& c : model.contacts()) {
    ContactEnvelope env;
    env.contact = static_cast<int>(out.contacts.size());
    env.name = c.name;
    env.type = c.type;
    env.r = pu.moving.eps_prpgv + pu.statics[static_cast<std::size_t>(c.object)].eps_a;
    env.e_phi = E;
    env.whole_turn = !tau.has_value();
    env.tau = tau.value_or(Rational(0));
    const Polygon& B = task.moving.vertices;
    if (c.type == ContactType::VertexOnEdge) {
      const Point2& b = B[static_cast<std::size_t>(c.moving)];
      env.h2_max = b.x * b.x + b.y * b.y;
    } else {
      const Point2& b1 = B[static_cast<std::size_t>(c.moving)];
      const Point2& b2 = vertex(B, c.moving + 1);
      env.h2_max =
          std::max(Rational(b1.x * b1.x + b1.y * b1.y), Rational(b2.x * b2.x + b2.y * b2.y));
    }
    // Slack: the arc reaches 2 atan(tau) >= E; the excess over E.lo moves a
    // point at distance <= h + r by at most (h + r) times it.
    Rational h_up = sqrt_bounds(env.h2_max, angle_slack).hi + env.r;
    if (env.whole_turn) {
      env.slack = 0;
    } else {
      Rational excess = 2 * atan2_bounds(env.tau, Rational(1), angle_slack).hi - E.lo;
      env.slack = h_up * std::max(excess, Rational(0));
    }
    // Spans: every primary state that contains the contact.
    for (const PrimaryState& s : states) {
      if (std::find(s.contacts.begin(), s.contacts.end(), env.contact) == s.contacts.end())
        continue;
      bool duplicate = false;
      for (const EnvelopeSpan& e : env.spans) {
        const PrimaryState& t = states[static_cast<std::size_t>(e.state)];
        if (t.whole_circle == s.whole_circle && t.wraps == s.wraps &&
            t.lo_from_minus_infinity == s.lo_from_minus_infinity && compare(t.lo, s.lo) == 0 &&
            compare(t.hi, s.hi) == 0)
          duplicate = true;
      }
      if (duplicate) continue;
      EnvelopeSpan span;
      span.state = s.id;
      span.whole = s.whole_circle;
      // The states that contain the contact and meet the end v (minus_inf: the
      // end at t = -inf, phi = -180 deg).
      auto meets_end = [&](const PrimaryState& t, const OrientationValue& v, bool minus_inf) {
        if (std::find(t.contacts.begin(), t.contacts.end(), env.contact) == t.contacts.end())
          return false;
        return minus_inf ? (t.whole_circle || t.lo_from_minus_infinity || t.wraps || t.hi.infinite)
                         : span_meets(t, v);
      };
      auto others_at = [&](const OrientationValue& v, bool minus_inf) {
        std::vector<int> others;
        for (const PrimaryState& t : states) {
          if (!meets_end(t, v, minus_inf)) continue;
          for (int k : t.contacts)
            if (k != env.contact && std::find(others.begin(), others.end(), k) == others.end())
              others.push_back(k);
        }
        return others;
      };
      // A zero-clearance fit at the end: two contacts of one state there push
      // from opposite sides (antiparallel normals, the part between parallel
      // walls). Real clearance lets the part tilt by about atan(c / depth),
      // unbounded as the depth goes to 0: the thesis's substitutes (1 / L)
      // do not bound it, so the end is unbounded (decision 0010).
      auto jammed_at = [&](const OrientationValue& v, bool minus_inf) -> std::string {
        // Exact signs at the end: of a polynomial at a finite t, and at phi =
        // 180 deg (t = +-inf) of the limit of p(t) / (1 + t^2)^(degree / 2),
        // its coefficient of t^degree.
        const bool at_180 = minus_inf || v.infinite;
        auto sign_at_end = [&](const QPoly& p, std::size_t degree) {
          if (at_180) return p.size() > degree ? sign(p[degree]) : 0;
          return v.t.sign_at(p);
        };
        for (const PrimaryState& t : states) {
          if (!meets_end(t, v, minus_inf)) continue;
          std::vector<LiftedNormal> normals;
          for (int k : t.contacts) normals.push_back(static_normal(model, k));
          for (std::size_t a = 0; a < normals.size(); ++a)
            for (std::size_t b = a + 1; b < normals.size(); ++b) {
              const LiftedNormal &na = normals[a], &nb = normals[b];
              // Antiparallel: na x nb = 0 and na . nb < 0.
              if (sign_at_end(qpoly::sub(qpoly::mul(na.x, nb.y), qpoly::mul(na.y, nb.x)), 4) != 0)
                continue;
              if (sign_at_end(qpoly::add(qpoly::mul(na.x, nb.x), qpoly::mul(na.y, nb.y)), 4) >= 0)
                continue;
              // Opposite walls, not one line touched from both sides (two
              // collinear faces meeting at a vertex): the contact points lie
              // apart along the normal.
              const Point2& pa = static_point(model, t.contacts[a]);
              const Point2& pb = static_point(model, t.contacts[b]);
              const QPoly sep =
                  qpoly::add(qpoly::scale(na.x, pb.x - pa.x), qpoly::scale(na.y, pb.y - pa.y));
              if (sign_at_end(sep, 2) != 0)
                return model.contacts()[static_cast<std::size_t>(t.contacts[a])].name + " and " +
                       model.contacts()[static_cast<std::size_t>(t.contacts[b])].name;
            }
        }
        return {};
      };
      span.lo = extend_end(model, c, others_at(s.lo, s.lo_from_minus_infinity), pu, moving_nb,
                           static_nb, angle_slack);
      span.lo.nominal = outer_turn(s.lo, true, s.lo_from_minus_infinity);
      span.hi = extend_end(model, c, others_at(s.hi, false), pu, moving_nb, static_nb, angle_slack);
      span.hi.nominal = outer_turn(s.hi, false);
      if (!span.whole) {
        for (auto [end, v, minus_inf] : {std::tuple{&span.lo, &s.lo, s.lo_from_minus_infinity},
                                         std::tuple{&span.hi, &s.hi, false}}) {
          std::string pair = jammed_at(*v, minus_inf);
          if (pair.empty()) continue;
          end->unbounded = true;
          end->terms.push_back("no bound: zero-clearance fit (" + pair +
                               " push from opposite sides)");
        }
      }
      auto tau_lo = tan_half_up(span.lo.extension.hi, angle_slack);
      auto tau_hi = tan_half_up(span.hi.extension.hi, angle_slack);
      // The extended span is the whole circle when its certified extent, with
      // the rotations tau_lo, tau_hi actually applied, may reach 2 pi.
      bool full = span.whole || span.lo.unbounded || span.hi.unbounded || !tau_lo || !tau_hi;
      if (!full) {
        const Rational total = extent_upper(span.lo.nominal, span.hi.nominal, angle_slack) +
                               2 * atan2_bounds(*tau_lo, 1, angle_slack).hi +
                               2 * atan2_bounds(*tau_hi, 1, angle_slack).hi;
        full = total >= 2 * pi_bounds(angle_slack).lo;
      }
      if (full) {
        span.extended = {Turn{}, Turn{}, true};
      } else {
        span.extended = {span.lo.nominal.turned(-*tau_lo), span.hi.nominal.turned(*tau_hi), false};
      }
      env.spans.push_back(std::move(span));
    }
    // Cells: the topology's cells whose closure meets an extended span.
    const double h = std::sqrt(env.h2_max.get_d()) + env.r.get_d();
    for (std::size_t k = 0; k < topo.sweep.cells.size(); ++k) {
      const Cell& cell = topo.sweep.cells[k];
      EnvelopeCell ec;
      ec.topology_cell = static_cast<int>(k);
      ec.lo = outer_turn(cell.lo, true, cell.from_minus_infinity);
      ec.hi = outer_turn(cell.hi, false);
      TurnRange closure{ec.lo, ec.hi, false};
      bool meets = false;
      for (const EnvelopeSpan& s : env.spans) meets = meets || ranges_overlap(closure, s.extended);
      if (!meets) continue;
      ec.theta = arc_over(env, TurnRange{ec.lo, ec.hi, false});
      ec.slack = env.slack;
      ec.spread = h * extent(ec.lo, ec.hi);
      env.cells.push_back(ec);
    }
    out.contacts.push_back(std::move(env));
  }
  return out;
}

bool orientation_in_envelope(const ContactEnvelope& env, const Turn& phi) {
  for (const EnvelopeSpan& s : env.spans)
    if (turn_in(s.extended, phi)) return true;
  return false;
}

bool cut_contains(const ContactModel& model, const ContactEnvelope& env, const Point2& p,
                  const TurnRange& theta) {
  const BasicContact& c = model.contacts()[static_cast<std::size_t>(env.contact)];
  const Task& task = model.task();
  const Polygon& B = task.moving.vertices;
  const Polygon& A = task.statics[static_cast<std::size_t>(c.object)].vertices;
  if (c.type == ContactType::VertexOnEdge) {
    // p + R(theta) b within r of [a_j, a_j+1].
    return arc_within(p, B[static_cast<std::size_t>(c.moving)], theta,
                      A[static_cast<std::size_t>(c.fixed)], vertex(A, c.fixed + 1), env.r);
  }
  // R(-theta) (a - p) within r of [b_i, b_i+1].
  const Point2& a = A[static_cast<std::size_t>(c.fixed)];
  TurnRange back{theta.to.inverse(), theta.from.inverse(), theta.whole};
  return arc_within(Point2{Rational(0), Rational(0)}, Point2{a.x - p.x, a.y - p.y}, back,
                    B[static_cast<std::size_t>(c.moving)], vertex(B, c.moving + 1), env.r);
}

bool envelope_contains(const ContactModel& model, const ContactEnvelope& env, const Rational& x,
                       const Rational& y, const Orientation& phi) {
  Turn t = Turn::of(phi);
  if (!orientation_in_envelope(env, t)) return false;
  return cut_contains(model, env, Point2{x, y}, arc_at(env, t));
}

bool cut_contains_float(const ContactModel& model, const ContactEnvelope& env, double x, double y,
                        double from, double to, bool whole) {
  const BasicContact& c = model.contacts()[static_cast<std::size_t>(env.contact)];
  const Task& task = model.task();
  const Polygon& B = task.moving.vertices;
  const Polygon& A = task.statics[static_cast<std::size_t>(c.object)].vertices;
  auto dp = [](const Point2& p) { return DoublePoint{p.x.get_d(), p.y.get_d()}; };
  const double r = env.r.get_d();
  if (c.type == ContactType::VertexOnEdge)
    return arc_within_double({x, y}, dp(B[static_cast<std::size_t>(c.moving)]), from, to, whole,
                             dp(A[static_cast<std::size_t>(c.fixed)]), dp(vertex(A, c.fixed + 1)),
                             r);
  const Point2& a = A[static_cast<std::size_t>(c.fixed)];
  return arc_within_double({0, 0}, {a.x.get_d() - x, a.y.get_d() - y}, -to, -from, whole,
                           dp(B[static_cast<std::size_t>(c.moving)]), dp(vertex(B, c.moving + 1)),
                           r);
}

bool envelope_contains_float(const ContactModel& model, const ContactEnvelope& env, double x,
                             double y, double phi) {
  const double two_pi = 2 * std::numbers::pi;
  auto in_arc = [&](double a, double from, double to) {
    double e = std::fmod(to - from + 2 * two_pi, two_pi),
           d = std::fmod(a - from + 2 * two_pi, two_pi);
    return d <= e;
  };
  bool in_range = false;
  for (const EnvelopeSpan& s : env.spans)
    in_range = in_range || s.extended.whole ||
               in_arc(phi, s.extended.from.radians(), s.extended.to.radians());
  if (!in_range) return false;
  const double E = env.whole_turn ? std::numbers::pi : 2 * std::atan(env.tau.get_d());
  return cut_contains_float(model, env, x, y, phi - E, phi + E, env.whole_turn);
}

bool cut_meets_segment(const ContactModel& model, const ContactEnvelope& env, const Point2& p1,
                       const Point2& p2, const TurnRange& theta) {
  const BasicContact& c = model.contacts()[static_cast<std::size_t>(env.contact)];
  const Task& task = model.task();
  const Polygon& B = task.moving.vertices;
  const Polygon& A = task.statics[static_cast<std::size_t>(c.object)].vertices;
  if (c.type == ContactType::VertexOnEdge) {
    const Point2& b = B[static_cast<std::size_t>(c.moving)];
    const Point2& a1 = A[static_cast<std::size_t>(c.fixed)];
    const Point2& a2 = vertex(A, c.fixed + 1);
    // The segment {p + R(theta) b : p in [p1, p2]} against [a1, a2]: its ends
    // turning, the edge's ends against it, or a crossing at the first rotation.
    if (arc_within(p1, b, theta, a1, a2, env.r) || arc_within(p2, b, theta, a1, a2, env.r))
      return true;
    Point2 mb{-b.x, -b.y};
    if (arc_within(a1, mb, theta, p1, p2, env.r) || arc_within(a2, mb, theta, p1, p2, env.r))
      return true;
    Turn at = theta.whole ? Turn{} : theta.from;
    Point2 rb = at.apply(b);
    return segments_meet({p1.x + rb.x, p1.y + rb.y}, {p2.x + rb.x, p2.y + rb.y}, a1, a2);
  }
  // dist(a - p, R(theta) [b1, b2]) <= r for some p in [p1, p2].
  const Point2& a = A[static_cast<std::size_t>(c.fixed)];
  return turning_segment_within(B[static_cast<std::size_t>(c.moving)], vertex(B, c.moving + 1),
                                theta, {a.x - p1.x, a.y - p1.y}, {a.x - p2.x, a.y - p2.y}, env.r);
}

TangentLines type1_tangent_lines(const ContactModel& model, const ContactEnvelope& env,
                                 double phi) {
  const BasicContact& c = model.contacts()[static_cast<std::size_t>(env.contact)];
  if (c.type != ContactType::VertexOnEdge)
    throw std::invalid_argument("type1_tangent_lines: not a type-1 contact");
  const Task& task = model.task();
  const Point2& b = task.moving.vertices[static_cast<std::size_t>(c.moving)];
  const Polygon& A = task.statics[static_cast<std::size_t>(c.object)].vertices;
  const Point2& a1 = A[static_cast<std::size_t>(c.fixed)];
  const Point2& a2 = vertex(A, c.fixed + 1);
  const double h = std::hypot(b.x.get_d(), b.y.get_d());
  const double gamma = std::atan2(b.y.get_d(), b.x.get_d());
  // psi_na: the outward normal of l_a, (d_y, -d_x).
  const Rational dx = a2.x - a1.x, dy = a2.y - a1.y;
  const double psi = std::atan2(-dx.get_d(), dy.get_d());
  const double eps = env.e_phi.hi.get_d(), r = env.r.get_d();
  // x = psi_na - phi - gamma in (-pi, pi].
  double x = std::remainder(psi - phi - gamma, 2 * std::numbers::pi);
  TangentLines out;
  out.nominal = -h * std::cos(x);
  // With p = a - R(theta) b the signed distance of the cut from l_a is
  // r - h cos(psi - theta - gamma): the thesis's h cos(...) with gamma read
  // as the direction from the vertex to P_r (decision 0010).
  const double eta = x > 0 ? 1.0 : -1.0;       // (4.23), (4.24)
  out.d_e = -h * std::cos(x + eta * eps) + r;  // (4.21)
  out.d_i = -h * std::cos(x - eta * eps) - r;  // (4.22)
  if (std::abs(std::remainder(x + std::numbers::pi, 2 * std::numbers::pi)) < eps) {
    out.d_e = h + r;  // (4.25)
    out.exception_e = true;
  }
  if (std::abs(x) < eps) {
    out.d_i = -(h + r);  // (4.26)
    out.exception_i = true;
  }
  return out;
}

}  // namespace fineplan
