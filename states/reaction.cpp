#include "states/reaction.h"

#include <algorithm>
#include <cstddef>
#include <optional>
#include <stdexcept>

#include "uncertainty/envelope.h"
#include "uncertainty/normals.h"
#include "uncertainty/position.h"

namespace fineplan {
namespace {

bool holds(const std::vector<int>& states, int state) {
  return std::find(states.begin(), states.end(), state) != states.end();
}

// The counter-clockwise extent from a to b is at most 90 degrees.
bool within_quarter(const Turn& a, const Turn& b) {
  // b after a^-1: tan of half the relative angle is u / w.
  Rational u = b.u * a.w - b.w * a.u, w = b.w * a.w + b.u * a.u;
  if (sgn(w) < 0) {
    u = -u;
    w = -w;
  }
  return sgn(w) > 0 && sgn(u) >= 0 && u <= w;
}

// 2 atan(1/3), about 36.87 degrees: ten steps make more than a full turn.
const Rational& step_tan() {
  static const Rational s(1, 3);
  return s;
}

const Point2& vertex(const Polygon& poly, int i) {
  return poly[static_cast<std::size_t>(i) % poly.size()];
}

Point2 plus_minus(const Point2& n, const Rational& k) {
  const Point2 j = perp(n);
  return {n.x + k * j.x, n.y + k * j.y};
}

// e turned by the rotation with tan(angle / 2) = tau.
Point2 turned(const Point2& e, const Rational& tau) {
  return Turn::from_t(tau).apply(e);
}

// The vertices of a polygon that contains arc(b; +-eps_phi_g) ⊕ disc(r), for
// tau_g >= tan(eps_phi_g / 2): the arc's hull triangle (R(-tau_g) b,
// R(tau_g) b and the meeting point of their tangents) or, for an arc of more
// than about 106 degrees (tau_g >= 1/2), the square circumscribing the circle
// of radius |b|; each point then taken at the corners of the square
// [-r, r]^2.
void zone_points(const Point2& b, const Rational& tau_g, const Rational& r,
                 std::vector<Point2>& out) {
  std::vector<Point2> arc;
  const Rational n2 = b.x * b.x + b.y * b.y;
  if (sgn(n2) == 0 || sgn(tau_g) == 0) {
    arc = {b};
  } else if (tau_g < Rational(1, 2)) {
    const Point2 p1 = turned(b, -tau_g), p2 = turned(b, tau_g);
    const Rational k = n2 / (n2 + p1.x * p2.x + p1.y * p2.y);
    arc = {p1, p2, {(p1.x + p2.x) * k, (p1.y + p2.y) * k}};
  } else {
    const Rational big = abs(b.x) + abs(b.y);
    arc = {{big, big}, {-big, big}, {-big, -big}, {big, -big}};
  }
  for (const Point2& a : arc) {
    if (sgn(r) == 0) {
      out.push_back(a);
      continue;
    }
    for (const Rational& dx : {Rational(-r), r})
      for (const Rational& dy : {Rational(-r), r}) out.push_back({a.x + dx, a.y + dy});
  }
}

bool has_contact(const ContactModel& model, const std::vector<int>& contacts, ContactType type,
                 int moving, int object, int fixed) {
  return std::any_of(contacts.begin(), contacts.end(), [&](int id) {
    const BasicContact& c = model.contacts()[static_cast<std::size_t>(id)];
    return c.type == type && c.moving == moving && c.object == object && c.fixed == fixed;
  });
}

// The moving vertex K at which the static vertex of the type-2 contact `c`
// (edge [b_I, b_I+1] on static vertex a_J) must lie when all of `contacts`
// occur: K an end of edge I, and either a_J also on the other moving edge at K,
// or b_K on both static edges at a_J (two consecutive edges of a simple
// polygon meet only at their common vertex). nullopt when no end is pinned.
std::optional<int> pinned_end(const ContactModel& model, const std::vector<int>& contacts,
                              const BasicContact& c) {
  const Task& task = model.task();
  const int n = static_cast<int>(task.moving.vertices.size());
  const int m = static_cast<int>(task.statics[static_cast<std::size_t>(c.object)].vertices.size());
  for (int k : {c.moving, (c.moving + 1) % n}) {
    const int other_edge = k == c.moving ? (c.moving + n - 1) % n : k;
    if (has_contact(model, contacts, ContactType::EdgeOnVertex, other_edge, c.object, c.fixed))
      return k;
    if (has_contact(model, contacts, ContactType::VertexOnEdge, k, c.object,
                    (c.fixed + m - 1) % m) &&
        has_contact(model, contacts, ContactType::VertexOnEdge, k, c.object, c.fixed))
      return k;
  }
  return std::nullopt;
}

}  // namespace

std::vector<VertexPin> vertex_pins(const ContactModel& model, const std::vector<int>& contacts) {
  std::vector<VertexPin> out;
  auto add = [&](const VertexPin& p) {
    if (std::none_of(out.begin(), out.end(), [&](const VertexPin& q) {
          return q.object == p.object && q.fixed == p.fixed && q.moving == p.moving;
        }))
      out.push_back(p);
  };
  for (int id : contacts) {
    const BasicContact& c = model.contacts()[static_cast<std::size_t>(id)];
    if (c.type == ContactType::EdgeOnVertex) {
      if (auto k = pinned_end(model, contacts, c)) add({c.object, c.fixed, *k});
      continue;
    }
    const int m =
        static_cast<int>(model.task().statics[static_cast<std::size_t>(c.object)].vertices.size());
    const int next = (c.fixed + 1) % m;
    if (has_contact(model, contacts, ContactType::VertexOnEdge, c.moving, c.object, next))
      add({c.object, next, c.moving});
  }
  return out;
}

int along_sign(const ContactModel& model, const BasicContact& c, const VertexPin& pin) {
  if (c.object != pin.object) return 0;
  const Task& task = model.task();
  if (c.type == ContactType::VertexOnEdge) {
    const int m =
        static_cast<int>(task.statics[static_cast<std::size_t>(c.object)].vertices.size());
    if (c.moving != pin.moving) return 0;
    if (pin.fixed == (c.fixed + 1) % m) return 1;
    return pin.fixed == c.fixed ? -1 : 0;
  }
  const int n = static_cast<int>(task.moving.vertices.size());
  if (c.fixed != pin.fixed) return 0;
  if (pin.moving == c.moving) return 1;
  return pin.moving == (c.moving + 1) % n ? -1 : 0;
}

std::vector<StatePiece> state_pieces(const Topology& topo, int state) {
  const Sweep& sweep = topo.sweep;
  const PrimaryStates& ps = topo.states;
  struct Keyed {
    OrientationValue key;
    bool minus_infinity = false;
    StatePiece piece;
  };
  std::vector<Keyed> keyed;
  for (std::size_t i = 0; i < sweep.cells.size(); ++i) {
    if (!holds(ps.cell_edge_state[i], state) && !holds(ps.cell_vertex_state[i], state)) continue;
    const Cell& c = sweep.cells[i];
    StatePiece p;
    p.cell = static_cast<int>(i);
    p.range = {outer_turn(c.lo, true, c.from_minus_infinity), outer_turn(c.hi, false), false};
    keyed.push_back({c.lo, c.from_minus_infinity, std::move(p)});
  }
  for (std::size_t k = 0; k < sweep.events.size(); ++k) {
    if (!holds(ps.event_edge_state[k], state) && !holds(ps.event_vertex_state[k], state)) continue;
    const OrientationValue& at = sweep.events[k].event.at;
    StatePiece p;
    p.event = static_cast<int>(k);
    p.range = {outer_turn(at, true), outer_turn(at, false), false};
    keyed.push_back({at, false, std::move(p)});
  }
  // By phi; an event before the cell that starts at it.
  std::stable_sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) {
    if (a.minus_infinity != b.minus_infinity) return a.minus_infinity;
    if (a.minus_infinity) return false;
    const int c = compare(a.key, b.key);
    if (c != 0) return c < 0;
    return a.piece.event >= 0 && b.piece.event < 0;
  });
  std::vector<StatePiece> out;
  out.reserve(keyed.size());
  for (Keyed& k : keyed) out.push_back(std::move(k.piece));
  return out;
}

std::vector<Point2> turning_directions(const std::vector<Point2>& directions,
                                       const TurnRange& range) {
  std::vector<Point2> out;
  auto at = [&](const Turn& theta) {
    const Turn back = theta.inverse();
    for (const Point2& d : directions) out.push_back(back.apply(d));
  };
  Turn cur = range.whole ? Turn{} : range.from;
  at(cur);
  for (int step = 0; step < 10; ++step) {
    if (!range.whole && within_quarter(cur, range.to)) {
      at(range.to);
      return out;
    }
    cur = cur.turned(step_tan());
    at(cur);
  }
  return out;  // the whole circle: 10 steps of 2 atan(1/3) pass 360 degrees
}

std::vector<Vec3> turning_sector_generators(const Point2& b, const Point2& e_minus,
                                            const Point2& e_plus, const TurnRange& range,
                                            const Rational& rho) {
  std::vector<Vec3> out;
  for (const Point2& d : turning_directions({e_minus, e_plus}, range))
    out.push_back(wrench(b, d, rho));
  return out;
}

Cone nominal_reaction(const ContactModel& model, const std::vector<int>& contacts,
                      const TurnRange& range, const Rational& mu, const Rational& rho) {
  const Task& task = model.task();
  const Polygon& part = task.moving.vertices;
  std::vector<Vec3> gens;
  for (int id : contacts) {
    const BasicContact& c = model.contacts()[static_cast<std::size_t>(id)];
    const Polygon& obj = task.statics[static_cast<std::size_t>(c.object)].vertices;
    if (c.type == ContactType::VertexOnEdge) {
      const Point2& a1 = vertex(obj, c.fixed);
      const Point2& a2 = vertex(obj, c.fixed + 1);
      const Point2 nu{a2.y - a1.y, a1.x - a2.x};
      std::vector<Vec3> g = turning_sector_generators(vertex(part, c.moving), plus_minus(nu, -mu),
                                                      plus_minus(nu, mu), range, rho);
      gens.insert(gens.end(), g.begin(), g.end());
    } else {
      const Point2& b1 = vertex(part, c.moving);
      const Point2& b2 = vertex(part, c.moving + 1);
      const Point2 n{b1.y - b2.y, b2.x - b1.x};  // -nu_b = -(g_y, -g_x)
      std::vector<const Point2*> points{&b1, &b2};
      if (auto k = pinned_end(model, contacts, c)) points = {&vertex(part, *k)};
      for (const Point2* z : points)
        for (const Rational& k : {Rational(-mu), mu})
          gens.push_back(wrench(*z, plus_minus(n, k), rho));
    }
  }
  return Cone::from_generators(gens);
}

std::array<Vec3, 2> gripper_friction_edges(const ContactModel& model, const BasicContact& contact,
                                           const Rational& x, const Rational& y,
                                           const Orientation& phi, const Rational& mu,
                                           const Rational& rho) {
  const FrictionCone fc = friction_cone(contact_frame(model, contact, x, y, phi), mu, rho);
  return {to_gripper_frame(fc.edges[0], phi), to_gripper_frame(fc.edges[1], phi)};
}

std::vector<std::vector<ReactionPiece>> nominal_reactions(const ContactModel& model,
                                                          const Topology& topo) {
  const Task& task = model.task();
  std::vector<std::vector<ReactionPiece>> out;
  out.reserve(topo.states.states.size());
  for (const PrimaryState& s : topo.states.states) {
    std::vector<ReactionPiece> pieces;
    for (StatePiece& p : state_pieces(topo, s.id)) {
      Cone cone = nominal_reaction(model, s.contacts, p.range, task.friction, task.rho);
      pieces.push_back({std::move(p), std::move(cone)});
    }
    out.push_back(std::move(pieces));
  }
  return out;
}

ReactionUncertainty reaction_uncertainty(const Task& task) {
  const Rational slack(1, 1000000000);
  const MovingUncertainty mu = moving_uncertainty(task, Variant::CUr, slack);
  ReactionUncertainty out;
  out.r_v = mu.eps_prpgv;
  const Rational& phi_g = mu.eps_phi_g.radians.hi;
  out.tau_g = tan_half_up(phi_g, slack).value_or(Rational(1000000));
  for (const StaticObject& o : task.statics) {
    std::vector<std::optional<Rational>> edges;
    for (const NormalBound& nb : static_normal_bounds(o, slack).composed)
      edges.push_back(nb.angle ? tan_half_up(nb.angle->hi, slack) : std::nullopt);
    out.tau_static.push_back(std::move(edges));
  }
  for (const NormalBound& nb : moving_normal_bounds(task, slack))
    out.tau_moving.push_back(nb.angle ? tan_half_up(nb.angle->hi + phi_g, slack) : std::nullopt);
  return out;
}

namespace {

// The zone of the contact point and the directions of one contact's reaction
// under deviation (5.4.2): gripper frame on `range`, or world frame on a
// range of at most 90 degrees. nullopt: the normal bound does not exist.
struct ContactZone {
  std::vector<Point2> points, directions;
};

// The points of the arcs {R(theta) z : theta in range} hull, for a range of at
// most 90 degrees: R(A) z, R(B) z and the meeting point of their tangents.
void arc_hulls(const std::vector<Point2>& zone, const TurnRange& range, std::vector<Point2>& out) {
  for (const Point2& z : zone) {
    const Point2 p1 = range.from.apply(z), p2 = range.to.apply(z);
    out.push_back(p1);
    if (p1 == p2) continue;
    out.push_back(p2);
    const Rational n2 = z.x * z.x + z.y * z.y;
    const Rational k = n2 / (n2 + p1.x * p2.x + p1.y * p2.y);
    out.push_back({(p1.x + p2.x) * k, (p1.y + p2.y) * k});
  }
}

// tangent = 0: the reaction directions (normal and friction edges); +1 or -1:
// the edge's direction (a2 - a1 for type 1, b2 - b1 for type 2) times tangent,
// turned by the same angles as the normal (mu is then ignored).
std::optional<ContactZone> contact_zone(const ContactModel& model, const ReactionUncertainty& u,
                                        const std::vector<int>& contacts, int id,
                                        const TurnRange& range, const Rational& mu, bool world,
                                        int tangent = 0) {
  const Task& task = model.task();
  const Polygon& part = task.moving.vertices;
  const BasicContact& c = model.contacts()[static_cast<std::size_t>(id)];
  const Polygon& obj = task.statics[static_cast<std::size_t>(c.object)].vertices;
  if (world && (range.whole || !within_quarter(range.from, range.to)))
    throw std::invalid_argument("world_contact_reaction: a range of more than 90 degrees");
  ContactZone out;
  std::vector<Point2> zone;
  if (c.type == ContactType::VertexOnEdge) {
    const auto& tau = u.tau_static[static_cast<std::size_t>(c.object)]
                                  [static_cast<std::size_t>(c.fixed) % obj.size()];
    if (!tau) return std::nullopt;
    const Point2& a1 = vertex(obj, c.fixed);
    const Point2& a2 = vertex(obj, c.fixed + 1);
    const Point2 nu = tangent == 0 ? Point2{a2.y - a1.y, a1.x - a2.x}
                                   : Point2{tangent * (a2.x - a1.x), tangent * (a2.y - a1.y)};
    const Rational m = tangent == 0 ? mu : Rational(0);
    const std::vector<Point2> fixed{turned(plus_minus(nu, -m), -*tau), nu,
                                    turned(plus_minus(nu, m), *tau)};
    // The static edge's normal is fixed in the world and turns in the gripper.
    out.directions = world ? fixed : turning_directions(fixed, range);
    zone_points(vertex(part, c.moving), u.tau_g, u.r_v, zone);
  } else {
    const auto& tau = u.tau_moving[static_cast<std::size_t>(c.moving) % part.size()];
    if (!tau) return std::nullopt;
    const Point2& b1 = vertex(part, c.moving);
    const Point2& b2 = vertex(part, c.moving + 1);
    const Point2 n = tangent == 0 ? Point2{b1.y - b2.y, b2.x - b1.x}  // -nu_b
                                  : Point2{tangent * (b2.x - b1.x), tangent * (b2.y - b1.y)};
    const Rational m = tangent == 0 ? mu : Rational(0);
    const std::vector<Point2> fixed{turned(plus_minus(n, -m), -*tau), n,
                                    turned(plus_minus(n, m), *tau)};
    // The moving edge's normal is fixed in the gripper and turns in the world:
    // within 90 degrees, every direction is in the cone of those at the ends.
    out.directions = fixed;
    if (world) {
      out.directions.clear();
      for (const Turn& end : {range.from, range.to})
        for (const Point2& d : fixed) out.directions.push_back(end.apply(d));
    }
    if (auto k = pinned_end(model, contacts, c)) {
      zone_points(vertex(part, *k), u.tau_g, u.r_v, zone);
    } else {
      zone_points(b1, u.tau_g, u.r_v, zone);
      zone_points(b2, u.tau_g, u.r_v, zone);
    }
  }
  // The lever in the world is the gripper-frame lever turned by the real
  // gripper orientation.
  if (world)
    arc_hulls(zone, range, out.points);
  else
    out.points = std::move(zone);
  return out;
}

// For one direction d, W_z(d) = (d, (z x d) / rho) differs between the points
// only in its torque, which is linear in z: the points of least and greatest
// z x d are enough.
std::vector<Vec3> zone_generators(const ContactZone& zone, const Rational& rho) {
  std::vector<Vec3> gens;
  for (const Point2& d : zone.directions) {
    const Point2 *lo = &zone.points.front(), *hi = &zone.points.front();
    Rational t_lo = cross(*lo, d), t_hi = t_lo;
    for (const Point2& z : zone.points) {
      const Rational t = cross(z, d);
      if (t < t_lo) {
        t_lo = t;
        lo = &z;
      }
      if (t > t_hi) {
        t_hi = t;
        hi = &z;
      }
    }
    gens.push_back(wrench(*lo, d, rho));
    if (hi != lo) gens.push_back(wrench(*hi, d, rho));
  }
  return gens;
}

}  // namespace

std::optional<std::vector<Vec3>> uncertain_contact_reaction(
    const ContactModel& model, const ReactionUncertainty& u, const std::vector<int>& contacts,
    int id, const TurnRange& range, const Rational& mu, const Rational& rho) {
  auto zone = contact_zone(model, u, contacts, id, range, mu, false);
  if (!zone) return std::nullopt;
  return zone_generators(*zone, rho);
}

std::optional<std::vector<Vec3>> world_contact_reaction(const ContactModel& model,
                                                        const ReactionUncertainty& u,
                                                        const std::vector<int>& contacts, int id,
                                                        const TurnRange& range, const Rational& mu,
                                                        const Rational& rho) {
  auto zone = contact_zone(model, u, contacts, id, range, mu, true);
  if (!zone) return std::nullopt;
  return zone_generators(*zone, rho);
}

std::optional<std::vector<Vec3>> world_contact_tangent(const ContactModel& model,
                                                       const ReactionUncertainty& u,
                                                       const std::vector<int>& contacts, int id,
                                                       const TurnRange& range, int sign,
                                                       const Rational& rho) {
  if (sign != 1 && sign != -1) throw std::invalid_argument("world_contact_tangent: sign");
  auto zone = contact_zone(model, u, contacts, id, range, Rational(0), true, sign);
  if (!zone) return std::nullopt;
  return zone_generators(*zone, rho);
}

Cone uncertain_reaction(const ContactModel& model, const ReactionUncertainty& u,
                        const std::vector<int>& contacts, const TurnRange& range,
                        const Rational& mu, const Rational& rho) {
  std::vector<Vec3> gens;
  for (int id : contacts) {
    auto g = uncertain_contact_reaction(model, u, contacts, id, range, mu, rho);
    if (!g) return Cone::whole_space();
    gens.insert(gens.end(), g->begin(), g->end());
  }
  return Cone::from_generators(gens);
}

std::vector<StatePiece> realization_pieces(const Topology& topo, const Envelopes& cur, int state) {
  const Sweep& sweep = topo.sweep;
  const std::size_t n = sweep.cells.size();
  const PrimaryState& s = topo.states.states[static_cast<std::size_t>(state)];
  std::vector<char> possible(n, 1), in(n, 0);
  for (int h : s.contacts) {
    std::vector<char> has(n, 0);
    for (const EnvelopeCell& ec : cur.contacts[static_cast<std::size_t>(h)].cells)
      if (ec.topology_cell >= 0) has[static_cast<std::size_t>(ec.topology_cell)] = 1;
    for (std::size_t i = 0; i < n; ++i) possible[i] = possible[i] && has[i];
  }
  const bool circle = n > 1 && sweep.cells.front().from_minus_infinity;
  std::vector<std::size_t> todo;
  std::vector<StatePiece> lone_events;
  auto seed = [&](std::size_t i) {
    if (!in[i]) {
      in[i] = 1;
      todo.push_back(i);
    }
  };
  for (const StatePiece& p : state_pieces(topo, state)) {
    if (p.cell >= 0) {
      seed(static_cast<std::size_t>(p.cell));
      continue;
    }
    const OrientationValue& at = sweep.events[static_cast<std::size_t>(p.event)].event.at;
    bool any = false;
    for (std::size_t i = 0; i < n; ++i) {
      const Cell& c = sweep.cells[i];
      const bool next = compare(c.hi, at) == 0 ||
                        (!c.from_minus_infinity && compare(c.lo, at) == 0) ||
                        (c.from_minus_infinity && at.infinite);
      if (next && possible[i]) {
        seed(i);
        any = true;
      }
    }
    if (!any) lone_events.push_back(p);
  }
  while (!todo.empty()) {
    const std::size_t i = todo.back();
    todo.pop_back();
    std::vector<std::size_t> next;
    if (i > 0) next.push_back(i - 1);
    if (i + 1 < n) next.push_back(i + 1);
    if (circle && i == 0) next.push_back(n - 1);
    if (circle && i == n - 1) next.push_back(0);
    for (std::size_t j : next)
      if (possible[j]) seed(j);
  }
  std::vector<StatePiece> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (!in[i]) continue;
    const Cell& c = sweep.cells[i];
    StatePiece p;
    p.cell = static_cast<int>(i);
    p.range = {outer_turn(c.lo, true, c.from_minus_infinity), outer_turn(c.hi, false), false};
    out.push_back(std::move(p));
  }
  out.insert(out.end(), lone_events.begin(), lone_events.end());
  return out;
}

std::vector<std::vector<ReactionPiece>> uncertain_reactions(const ContactModel& model,
                                                            const Topology& topo,
                                                            const Envelopes& cur) {
  const Task& task = model.task();
  const ReactionUncertainty u = reaction_uncertainty(task);
  std::vector<std::vector<ReactionPiece>> out;
  out.reserve(topo.states.states.size());
  for (const PrimaryState& s : topo.states.states) {
    std::vector<ReactionPiece> pieces;
    for (StatePiece& p : realization_pieces(topo, cur, s.id)) {
      Cone cone = uncertain_reaction(model, u, s.contacts, p.range, task.friction, task.rho);
      pieces.push_back({std::move(p), std::move(cone)});
    }
    out.push_back(std::move(pieces));
  }
  return out;
}

}  // namespace fineplan
