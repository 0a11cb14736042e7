#include "states/reaction.h"

#include <algorithm>
#include <cstddef>
#include <optional>

#include "uncertainty/envelope.h"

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

std::vector<Vec3> turning_sector_generators(const Point2& b, const Point2& e_minus,
                                            const Point2& e_plus, const TurnRange& range,
                                            const Rational& rho) {
  std::vector<Vec3> out;
  auto at = [&](const Turn& theta) {
    const Turn back = theta.inverse();
    out.push_back(wrench(b, back.apply(e_minus), rho));
    out.push_back(wrench(b, back.apply(e_plus), rho));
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

}  // namespace fineplan
