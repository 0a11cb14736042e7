#include "states/operators.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "kernel/certified.h"
#include "uncertainty/cell_region.h"
#include "uncertainty/swept_arc.h"

namespace fineplan {
namespace {

// The counter-clockwise extent from a to b is at most 2 atan(step).
bool within(const Turn& a, const Turn& b, const Rational& step) {
  Rational u = b.u * a.w - b.w * a.u, w = b.w * a.w + b.u * a.u;
  if (sgn(w) < 0) {
    u = -u;
    w = -w;
  }
  return sgn(w) > 0 && sgn(u) >= 0 && u <= step * w;
}

Rational norm2(const Vec3& v) {
  return dot3(v, v);
}

// Can the contact set be realized under the deviations of CUr at some real
// gripper orientation of `sub` (STATES.md D9: D(CB) on the sub-piece)? False
// only when certified: the contacts' regions over the sub-range (their
// swept cuts over `sub` widened by each contact's tau, as a cell's region,
// supersets of the union of the cuts) have an empty intersection. Touching
// regions count as meeting.
bool may_realize(const ContactModel& model, const Envelopes& cur, const std::vector<int>& contacts,
                 const TurnRange& sub) {
  if (contacts.size() < 2 || sub.whole) return true;
  std::optional<CellRegion> acc;
  for (int h : contacts) {
    const ContactEnvelope& env = cur.contacts[static_cast<std::size_t>(h)];
    if (env.whole_turn) return true;
    const TurnRange theta{sub.from.turned(-env.tau), sub.to.turned(env.tau), false};
    CellRegion r = swept_segment_region(contact_sweep(model, env, theta), cur.requested_slack);
    if (!acc) {
      acc = std::move(r);
      continue;
    }
    CellRegion next = intersection(*acc, r);
    if (next.is_empty()) return acc->touches_or_intersects(r);
    acc = std::move(next);
  }
  return true;
}

// sum p_i^2 e_i^2: |P e|^2.
Rational p_norm2(const VelocityUncertainty& p, const Vec3& e) {
  return p.p_x * p.p_x * e[0] * e[0] + p.p_y * p.p_y * e[1] * e[1] + p.p_q * p.p_q * e[2] * e[2];
}

// Some generator e of `cone` has <t, e> > 0 (phase 1), or <t, e> + |t| |P e|
// > 0 (phase 2: some velocity of E(t) has a positive component along e).
bool some_positive(const Cone& cone, const Vec3& t, Phase phase, const VelocityUncertainty& p) {
  const Rational tt = norm2(t);
  return std::any_of(cone.generators().begin(), cone.generators().end(), [&](const Vec3& e) {
    const Rational a = dot3(t, e);
    if (phase == Phase::One) return sgn(a) > 0;
    return sign_plus_sqrt(a, Rational(1), tt * p_norm2(p, e)) > 0;
  });
}

Vec3 scaled(const Rational& k, const Vec3& v) {
  return {k * v[0], k * v[1], k * v[2]};
}

Rational det3(const Vec3& a, const Vec3& b, const Vec3& c) {
  return dot3(a, cross3(b, c));
}

// The sign s of det[a, b, c] over every choice of generators, when it is one
// (zeros allowed): +1 or -1; 0 when every determinant is 0; nullopt when both
// signs occur.
std::optional<int> certified_sign(const Cone& a, const Cone& b, const Cone& c) {
  bool pos = false, neg = false;
  for (const Vec3& x : a.generators())
    for (const Vec3& y : b.generators())
      for (const Vec3& z : c.generators()) {
        const int sg = sgn(det3(x, y, z));
        pos = pos || sg > 0;
        neg = neg || sg < 0;
        if (pos && neg) return std::nullopt;
      }
  return pos ? 1 : (neg ? -1 : 0);
}

// Group A generators on one sub-piece of the upper state (S18); nullopt: every
// direction (degenerate). `kept` and `made` are indices into the upper
// state's contacts.
// `along`: where the kept contacts slide to a vertex on a vertex, the cones
// their contact points must move along (the along condition), used in place
// of the made contacts.
std::optional<std::vector<Vec3>> transition_generators(const OperatorPiece& piece,
                                                       const std::vector<std::size_t>& kept,
                                                       const std::vector<std::size_t>& made,
                                                       const std::vector<Cone>& along,
                                                       bool approach) {
  for (std::size_t i : kept)
    if (!piece.normals[i]) return std::nullopt;
  if (along.empty())
    for (std::size_t i : made)
      if (!piece.normals[i]) return std::nullopt;
  auto cone = [&](std::size_t i) -> const Cone& { return *piece.normals[i]; };
  std::vector<Vec3> out;
  // P_T t with a component along n_h (a: against it, approached; b: along
  // it, kept apart), for a cone of directions n_h (the formulas of the
  // header); false when the sign is not certified.
  auto single = [&](const Cone& nh, bool a) {
    if (kept.size() == 1) {
      // n_k x (n_k x n_h) = sum_i sum_j l_i l_j g_i x (g_j x n_h): the terms
      // (i, j) and (j, i) share the weight l_i l_j, so their sum generates.
      const std::vector<Vec3>& gk = cone(kept[0]).generators();
      for (std::size_t i = 0; i < gk.size(); ++i)
        for (std::size_t j = i; j < gk.size(); ++j)
          for (const Vec3& gl : nh.generators()) {
            Vec3 e = cross3(gk[i], cross3(gk[j], gl));
            if (j != i) {
              const Vec3 f = cross3(gk[j], cross3(gk[i], gl));
              for (std::size_t c = 0; c < 3; ++c) e[c] += f[c];
            }
            out.push_back(a ? e : negate3(e));
          }
      return true;
    }
    const Cone &k1 = cone(kept[0]), &k2 = cone(kept[1]);
    const auto s = certified_sign(nh, k1, k2);
    if (!s) return false;
    if (*s == 0) return true;  // P_T n_h = 0 everywhere: no motion reaches h
    const Rational sign(a ? -*s : *s);
    for (const Vec3& gi : k1.generators())
      for (const Vec3& gj : k2.generators()) out.push_back(scaled(sign, cross3(gi, gj)));
    return true;
  };
  if (kept.empty() || kept.size() > 2) return std::nullopt;
  if (!along.empty()) {
    // The part's point moves along w (b: away from the vertex, -w; the
    // caller gives the cone with its sign): P_T t with a component along w.
    for (const Cone& w : along)
      if (!single(w, false)) return std::nullopt;
    return out;
  }
  if (approach) {
    for (std::size_t h : made)
      if (!single(cone(h), true)) return std::nullopt;
    return out;
  }
  if (made.size() == 1) {
    if (!single(cone(made[0]), false)) return std::nullopt;
    return out;
  }
  if (made.size() == 2 && kept.size() == 1) {
    const Cone &nk = cone(kept[0]), &h2 = cone(made[0]), &h3 = cone(made[1]);
    const auto s = certified_sign(nk, h2, h3);
    if (!s || *s == 0) return std::nullopt;
    const Rational sign(*s);
    for (const Vec3& gi : nk.generators()) {
      for (const Vec3& g : h2.generators()) out.push_back(scaled(sign, cross3(gi, g)));
      for (const Vec3& g : h3.generators()) out.push_back(scaled(-sign, cross3(gi, g)));
    }
    return out;
  }
  return std::nullopt;
}

bool is_subset(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> x = a, y = b;
  std::sort(x.begin(), x.end());
  std::sort(y.begin(), y.end());
  return x.size() < y.size() && std::includes(y.begin(), y.end(), x.begin(), x.end());
}

bool pieces_meet(const StateOperators& a, const OperatorPiece& p) {
  return std::any_of(a.pieces.begin(), a.pieces.end(),
                     [&](const OperatorPiece& q) { return ranges_overlap(q.range, p.range); });
}

}  // namespace

bool some_velocity_balanced(const Cone& k, const Vec3& t, const VelocityUncertainty& p) {
  const Vec3 s = negate3(t);
  if (k.contains(s)) return true;
  const Rational tt = norm2(t);
  const Vec3 p2{p.p_x * p.p_x, p.p_y * p.p_y, p.p_q * p.p_q};
  if (sgn(p2[0]) == 0 || sgn(p2[1]) == 0 || sgn(p2[2]) == 0) {
    return std::none_of(k.normals().begin(), k.normals().end(), [&](const Vec3& a) {
      return sign_plus_sqrt(dot3(a, t), Rational(-1), tt * p_norm2(p, a)) > 0;
    });
  }
  auto m_dot = [&](const Vec3& a, const Vec3& b) -> Rational {
    return a[0] * b[0] / p2[0] + a[1] * b[1] / p2[1] + a[2] * b[2] / p2[2];
  };
  auto minv_dot = [&](const Vec3& a, const Vec3& b) -> Rational {
    return a[0] * b[0] * p2[0] + a[1] * b[1] * p2[1] + a[2] * b[2] * p2[2];
  };
  const Rational ss = m_dot(s, s);
  if (ss <= tt) return true;  // the apex
  for (const Vec3& g : k.generators()) {
    const Rational gs = m_dot(g, s);
    if (sgn(gs) <= 0) continue;
    if (ss - gs * gs / m_dot(g, g) <= tt) return true;
  }
  for (const Vec3& a : k.normals()) {
    const Rational as = dot3(a, s), aa = minv_dot(a, a);
    const Rational value = as * as / aa;
    if (value > tt) continue;
    const Rational k_step = as / aa;
    const Vec3 w{s[0] - k_step * a[0] * p2[0], s[1] - k_step * a[1] * p2[1],
                 s[2] - k_step * a[2] * p2[2]};
    if (k.contains(w)) return true;
  }
  return false;
}

std::vector<TurnRange> split_range(const TurnRange& range, const Rational& step) {
  // Rotations of short t: the ends moved outward, the cuts back, by at most
  // 2e-6 rad, so that the rotated vectors keep small numbers.
  const Rational delta(1, 1000000);
  auto shorter = [&](const Turn& t, bool lower) {
    if (sgn(t.w) == 0) return Turn{Rational(1), Rational(0)};
    const Rational x = t.u / t.w;
    return Turn::from_t(lower ? simplest_rational(x - delta, x) : simplest_rational(x, x + delta));
  };
  const Turn from = range.whole ? Turn{} : shorter(range.from, true);
  const Turn to = range.whole ? Turn{} : shorter(range.to, false);
  std::vector<TurnRange> out;
  Turn cur = from;
  bool first = range.whole;  // the whole circle: from the identity back to it
  while (first || !within(cur, to, step)) {
    first = false;
    const Turn next = shorter(cur.turned(step), true);
    out.push_back({cur, next, false});
    cur = next;
  }
  out.push_back({cur, to, false});
  return out;
}

OperatorModel::OperatorModel(const ContactModel& model, const Topology& topo, const Envelopes& cur)
    : model_(model),
      topo_(topo),
      cur_(cur),
      velocity_(velocity_uncertainty(model.task())),
      reaction_(reaction_uncertainty(model.task())),
      built_(topo.states.states.size()),
      joined_(topo.states.states.size(), 0),
      float_built_(topo.states.states.size()) {}

OperatorModel::~OperatorModel() = default;

int OperatorModel::size() const {
  return static_cast<int>(built_.size());
}

StateOperators& OperatorModel::pieces_of(int id) const {
  std::optional<StateOperators>& slot = built_[static_cast<std::size_t>(id)];
  if (slot) return *slot;
  const Task& task = model_.task();
  const PrimaryState& s = topo_.states.states[static_cast<std::size_t>(id)];
  StateOperators so;
  so.state = s.id;
  so.contacts = s.contacts;
  for (const StatePiece& p : realization_pieces(topo_, cur_, s.id)) {
    for (const TurnRange& sub : split_range(p.range, Rational(1, 8))) {
      if (!may_realize(model_, cur_, s.contacts, sub)) {
        ++stats_.unrealizable;
        continue;
      }
      OperatorPiece op;
      op.range = sub;
      std::vector<Vec3> all;
      bool whole = false;
      for (int h : s.contacts) {
        auto f =
            world_contact_reaction(model_, reaction_, s.contacts, h, sub, task.friction, task.rho);
        if (f)
          all.insert(all.end(), f->begin(), f->end());
        else
          whole = true;
        auto n =
            world_contact_reaction(model_, reaction_, s.contacts, h, sub, Rational(0), task.rho);
        op.normals.push_back(n ? std::optional<Cone>(Cone::from_generators(*n)) : std::nullopt);
      }
      op.reaction = whole ? Cone::whole_space() : Cone::from_generators(all);
      so.pieces.push_back(std::move(op));
    }
  }
  stats_.pieces += static_cast<long>(so.pieces.size());
  slot = std::move(so);
  return *slot;
}

// Group A of `lower` and `upper` (nested contact sets) in one direction, on
// the upper state's sub-pieces that meet the lower state's.
std::optional<Transition> OperatorModel::transition(int lower_id, int upper_id,
                                                    bool approach) const {
  const StateOperators& lower = pieces_of(lower_id);
  const StateOperators& upper = pieces_of(upper_id);
  const auto& nb = topo_.states.graph.neighbours(upper.state);
  const bool joined = std::find(nb.begin(), nb.end(), lower.state) != nb.end();
  std::vector<std::size_t> kept, made;
  for (std::size_t i = 0; i < upper.contacts.size(); ++i) {
    const bool in_lower = std::find(lower.contacts.begin(), lower.contacts.end(),
                                    upper.contacts[i]) != lower.contacts.end();
    (in_lower ? kept : made).push_back(i);
  }
  // The along condition (STATES.md S18, decision 0024): where the upper
  // state pins a vertex on a vertex at an end of a kept contact's edge, the
  // lower state reaches it (case a) only by that contact's point sliding to
  // the end, and leaves it (b) only by its sliding away; either of the
  // ending contacts when two do.
  std::vector<std::pair<int, int>> slides;  // (basic contact, sign toward the pin)
  for (const VertexPin& pin : vertex_pins(model_, upper.contacts))
    for (std::size_t i : kept) {
      const int id = upper.contacts[i];
      const int sign = along_sign(model_, model_.contacts()[static_cast<std::size_t>(id)], pin);
      if (sign != 0) slides.emplace_back(id, approach ? sign : -sign);
    }
  Transition tr;
  tr.to = approach ? upper.state : lower.state;
  tr.approach = approach;
  std::vector<Vec3> gens;
  bool met = false;
  for (const OperatorPiece& piece : upper.pieces) {
    if (!pieces_meet(lower, piece)) continue;
    met = true;
    std::vector<Cone> along;
    bool bounded = true;  // the edges' directions have a bound (as their normals)
    for (const auto& [id, sign] : slides) {
      auto w = world_contact_tangent(model_, reaction_, upper.contacts, id, piece.range, sign,
                                     model_.task().rho);
      bounded = bounded && w.has_value();
      if (w) along.push_back(Cone::from_generators(*w));
    }
    auto g = bounded ? transition_generators(piece, kept, made, along, approach) : std::nullopt;
    if (!g) {
      tr.whole = tr.degenerate = true;
      break;
    }
    const Cone sub = Cone::from_generators(*g);
    gens.insert(gens.end(), sub.generators().begin(), sub.generators().end());
  }
  if (!met && !joined) return std::nullopt;
  if (!met) tr.whole = true;  // G-Nom joins them where no piece shows it
  if (!tr.whole) tr.generators = Cone::from_generators(gens);
  if (!tr.whole && tr.generators.is_zero()) return std::nullopt;
  return tr;
}

const StateOperators& OperatorModel::state(int id) const {
  StateOperators& so = pieces_of(id);
  if (joined_[static_cast<std::size_t>(id)]) return so;
  std::vector<Transition> list;
  for (const PrimaryState& other : topo_.states.states) {
    std::optional<Transition> tr;
    if (is_subset(so.contacts, other.contacts)) tr = transition(id, other.id, true);
    if (is_subset(other.contacts, so.contacts)) tr = transition(other.id, id, false);
    if (!tr) continue;
    ++stats_.transitions;
    if (tr->degenerate) ++stats_.degenerate;
    list.push_back(std::move(*tr));
  }
  // `so` stays valid: built_ has a slot per state from the start.
  so.transitions = std::move(list);
  joined_[static_cast<std::size_t>(id)] = 1;
  return so;
}

const OperatorModel::Stats& OperatorModel::stats() const {
  for (int id = 0; id < size(); ++id) state(id);
  return stats_;
}

bool OperatorModel::stays(int id, const Vec3& t, Phase phase) const {
  const StateOperators& so = pieces_of(id);
  return std::any_of(so.pieces.begin(), so.pieces.end(), [&](const OperatorPiece& p) {
    if (phase == Phase::One) return p.reaction.contains(negate3(t));
    return some_velocity_balanced(p.reaction, t, velocity_);
  });
}

bool OperatorModel::frees(int id, const Vec3& t, Phase phase) const {
  const StateOperators& so = pieces_of(id);
  return std::any_of(so.pieces.begin(), so.pieces.end(), [&](const OperatorPiece& p) {
    return std::all_of(p.normals.begin(), p.normals.end(), [&](const std::optional<Cone>& n) {
      return !n || some_positive(*n, t, phase, velocity_);
    });
  });
}

bool OperatorModel::moves(const Transition& tr, const Vec3& t, Phase phase) const {
  return tr.whole || some_positive(tr.generators, t, phase, velocity_);
}

Outcomes OperatorModel::outcomes(int id, const Vec3& t, Phase phase) const {
  Outcomes out;
  out.self = stays(id, t, phase);
  out.free = frees(id, t, phase);
  for (const Transition& tr : state(id).transitions)
    if (moves(tr, t, phase) && (out.states.empty() || out.states.back() != tr.to))
      out.states.push_back(tr.to);
  return out;
}

// ---------------------------------------------------------------------------
// The float build of outcomes.

namespace {

using D3 = std::array<double, 3>;

struct FloatCone {
  std::vector<D3> generators, normals;
  bool whole = false;
};

D3 to_d(const Vec3& v) {
  return {v[0].get_d(), v[1].get_d(), v[2].get_d()};
}

FloatCone to_float(const Cone& c) {
  FloatCone f;
  f.whole = c.is_whole_space();
  for (const Vec3& g : c.generators()) f.generators.push_back(to_d(g));
  for (const Vec3& a : c.normals()) f.normals.push_back(to_d(a));
  return f;
}

double dot_d(const D3& a, const D3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

bool contains_d(const FloatCone& c, const D3& x) {
  return std::all_of(c.normals.begin(), c.normals.end(),
                     [&](const D3& a) { return dot_d(a, x) >= 0; });
}

double p_norm_d(const D3& p2, const D3& e) {
  return std::sqrt(p2[0] * e[0] * e[0] + p2[1] * e[1] * e[1] + p2[2] * e[2] * e[2]);
}

bool some_positive_d(const FloatCone& c, const D3& t, Phase phase, const D3& p2) {
  const double tn = std::sqrt(dot_d(t, t));
  return std::any_of(c.generators.begin(), c.generators.end(), [&](const D3& e) {
    const double a = dot_d(t, e);
    return phase == Phase::One ? a > 0 : a + tn * p_norm_d(p2, e) > 0;
  });
}

// some_velocity_balanced in double.
bool balanced_d(const FloatCone& k, const D3& t, const D3& p2) {
  const D3 s{-t[0], -t[1], -t[2]};
  if (contains_d(k, s)) return true;
  const double tt = dot_d(t, t);
  if (p2[0] == 0 || p2[1] == 0 || p2[2] == 0) {
    return std::none_of(k.normals.begin(), k.normals.end(), [&](const D3& a) {
      return dot_d(a, t) - std::sqrt(tt) * p_norm_d(p2, a) > 0;
    });
  }
  auto m_dot = [&](const D3& a, const D3& b) {
    return a[0] * b[0] / p2[0] + a[1] * b[1] / p2[1] + a[2] * b[2] / p2[2];
  };
  auto minv_dot = [&](const D3& a, const D3& b) {
    return a[0] * b[0] * p2[0] + a[1] * b[1] * p2[1] + a[2] * b[2] * p2[2];
  };
  const double ss = m_dot(s, s);
  if (ss <= tt) return true;
  for (const D3& g : k.generators) {
    const double gs = m_dot(g, s);
    if (gs <= 0) continue;
    if (ss - gs * gs / m_dot(g, g) <= tt) return true;
  }
  for (const D3& a : k.normals) {
    const double as = dot_d(a, s), aa = minv_dot(a, a);
    if (as * as / aa > tt) continue;
    const double step = as / aa;
    const D3 w{s[0] - step * a[0] * p2[0], s[1] - step * a[1] * p2[1], s[2] - step * a[2] * p2[2]};
    if (contains_d(k, w)) return true;
  }
  return false;
}

}  // namespace

struct OperatorModel::FloatState {
  struct Piece {
    FloatCone reaction;
    std::vector<std::optional<FloatCone>> normals;
  };
  struct Move {
    int to = -1;
    bool whole = false;
    FloatCone generators;
  };
  std::vector<Piece> pieces;
  std::vector<Move> moves;
};

const OperatorModel::FloatState& OperatorModel::float_state(int id) const {
  std::unique_ptr<FloatState>& slot = float_built_[static_cast<std::size_t>(id)];
  if (slot) return *slot;
  const StateOperators& so = state(id);
  auto fs = std::make_unique<FloatState>();
  for (const OperatorPiece& p : so.pieces) {
    FloatState::Piece fp;
    fp.reaction = to_float(p.reaction);
    for (const std::optional<Cone>& n : p.normals)
      fp.normals.push_back(n ? std::optional<FloatCone>(to_float(*n)) : std::nullopt);
    fs->pieces.push_back(std::move(fp));
  }
  for (const Transition& tr : so.transitions)
    fs->moves.push_back({tr.to, tr.whole, tr.whole ? FloatCone{} : to_float(tr.generators)});
  slot = std::move(fs);
  return *slot;
}

Outcomes OperatorModel::outcomes_float(int id, const Vec3& t, Phase phase) const {
  const FloatState& fs = float_state(id);
  const D3 td = to_d(t);
  const double px = velocity_.p_x.get_d(), py = velocity_.p_y.get_d(), pq = velocity_.p_q.get_d();
  const D3 p2{px * px, py * py, pq * pq};
  Outcomes out;
  for (const FloatState::Piece& p : fs.pieces) {
    if (!out.self)
      out.self = p.reaction.whole ||
                 (phase == Phase::One ? contains_d(p.reaction, {-td[0], -td[1], -td[2]})
                                      : balanced_d(p.reaction, td, p2));
    if (!out.free)
      out.free = std::all_of(p.normals.begin(), p.normals.end(), [&](const auto& n) {
        return !n || some_positive_d(*n, td, phase, p2);
      });
  }
  for (const FloatState::Move& m : fs.moves)
    if ((m.whole || some_positive_d(m.generators, td, phase, p2)) &&
        (out.states.empty() || out.states.back() != m.to))
      out.states.push_back(m.to);
  return out;
}

namespace {

// The three-vertex tests of triangle_outcomes (below) in double.
bool cone_out_d(const FloatCone& c, const std::array<D3, 3>& tri, const D3& p2) {
  return std::all_of(c.generators.begin(), c.generators.end(), [&](const D3& e) {
    return std::all_of(tri.begin(), tri.end(), [&](const D3& v) {
      return dot_d(v, e) + std::sqrt(dot_d(v, v)) * p_norm_d(p2, e) <= 0;
    });
  });
}

bool balance_out_d(const FloatCone& k, const std::array<D3, 3>& tri, const D3& p2) {
  if (k.whole) return false;
  return std::any_of(k.normals.begin(), k.normals.end(), [&](const D3& a) {
    return std::all_of(tri.begin(), tri.end(), [&](const D3& v) {
      return dot_d(a, v) - std::sqrt(dot_d(v, v)) * p_norm_d(p2, a) > 0;
    });
  });
}

}  // namespace

Outcomes OperatorModel::triangle_outcomes_float(int id, const std::array<Vec3, 3>& tri) const {
  const FloatState& fs = float_state(id);
  const std::array<D3, 3> td{to_d(tri[0]), to_d(tri[1]), to_d(tri[2])};
  const double px = velocity_.p_x.get_d(), py = velocity_.p_y.get_d(), pq = velocity_.p_q.get_d();
  const D3 p2{px * px, py * py, pq * pq};
  Outcomes possible;
  possible.self =
      !std::all_of(fs.pieces.begin(), fs.pieces.end(),
                   [&](const FloatState::Piece& pc) { return balance_out_d(pc.reaction, td, p2); });
  possible.free =
      !std::all_of(fs.pieces.begin(), fs.pieces.end(), [&](const FloatState::Piece& pc) {
        return std::any_of(pc.normals.begin(), pc.normals.end(),
                           [&](const auto& n) { return n && cone_out_d(*n, td, p2); });
      });
  for (const FloatState::Move& m : fs.moves)
    if ((m.whole || !cone_out_d(m.generators, td, p2)) &&
        (possible.states.empty() || possible.states.back() != m.to))
      possible.states.push_back(m.to);
  return possible;
}

namespace {

// f(v) = <v, e> + |v| |P e| <= 0 (phase 2 of groups A and C cannot use e at v).
bool never_along(const Vec3& v, const Vec3& e, const VelocityUncertainty& p) {
  return sign_plus_sqrt(dot3(v, e), Rational(1), dot3(v, v) * p_norm2(p, e)) <= 0;
}

bool cone_out(const Cone& c, const std::array<Vec3, 3>& tri, const VelocityUncertainty& p) {
  return std::all_of(c.generators().begin(), c.generators().end(), [&](const Vec3& e) {
    return std::all_of(tri.begin(), tri.end(), [&](const Vec3& v) { return never_along(v, e, p); });
  });
}

// Group B cannot hold on the triangle for this sub-piece: some inward facet
// normal a has <a, v> - |v| |P a| > 0 at the three vertices.
bool balance_out(const Cone& k, const std::array<Vec3, 3>& tri, const VelocityUncertainty& p) {
  if (k.is_whole_space()) return false;
  return std::any_of(k.normals().begin(), k.normals().end(), [&](const Vec3& a) {
    return std::all_of(tri.begin(), tri.end(), [&](const Vec3& v) {
      return sign_plus_sqrt(dot3(a, v), Rational(-1), dot3(v, v) * p_norm2(p, a)) > 0;
    });
  });
}

Vec3 sum3(const Vec3& a, const Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}

void subdivide(const std::array<Vec3, 3>& t, int depth, std::vector<std::array<Vec3, 3>>& out) {
  if (depth == 0) {
    out.push_back(t);
    return;
  }
  // Each midpoint direction scaled to a primitive vector: the same direction.
  const Vec3 ab = primitive(sum3(t[0], t[1])), bc = primitive(sum3(t[1], t[2])),
             ca = primitive(sum3(t[2], t[0]));
  subdivide({t[0], ab, ca}, depth - 1, out);
  subdivide({ab, t[1], bc}, depth - 1, out);
  subdivide({ca, bc, t[2]}, depth - 1, out);
  subdivide({ab, bc, ca}, depth - 1, out);
}

// The contiguous states a triangle's directions may reach (group A): those
// whose transition is not certified out on the whole triangle.
std::vector<int> triangle_states(const StateOperators& so, const std::array<Vec3, 3>& tri,
                                 const VelocityUncertainty& p) {
  std::vector<int> out;
  for (const Transition& tr : so.transitions)
    if ((tr.whole || !cone_out(tr.generators, tri, p)) && (out.empty() || out.back() != tr.to))
      out.push_back(tr.to);
  return out;
}

// Is losing contact certified impossible on the sub-piece for the whole
// triangle (some contact with every generator out)?
bool free_out(const OperatorPiece& pc, const std::array<Vec3, 3>& tri,
              const VelocityUncertainty& p) {
  return std::any_of(pc.normals.begin(), pc.normals.end(),
                     [&](const std::optional<Cone>& n) { return n && cone_out(*n, tri, p); });
}

}  // namespace

Outcomes triangle_outcomes(const OperatorModel& ops, int state, const std::array<Vec3, 3>& tri) {
  const StateOperators& so = ops.state(state);
  const VelocityUncertainty& p = ops.velocity();
  Outcomes possible;
  possible.self = !std::all_of(so.pieces.begin(), so.pieces.end(), [&](const OperatorPiece& pc) {
    return balance_out(pc.reaction, tri, p);
  });
  possible.free = !std::all_of(so.pieces.begin(), so.pieces.end(),
                               [&](const OperatorPiece& pc) { return free_out(pc, tri, p); });
  possible.states = triangle_states(so, tri, p);
  return possible;
}

PieceOutcomes triangle_piece_outcomes(const OperatorModel& ops, int state,
                                      const std::array<Vec3, 3>& tri) {
  const StateOperators& so = ops.state(state);
  const VelocityUncertainty& p = ops.velocity();
  PieceOutcomes out;
  for (const OperatorPiece& pc : so.pieces) {
    out.self.push_back(balance_out(pc.reaction, tri, p) ? 0 : 1);
    out.free.push_back(free_out(pc, tri, p) ? 0 : 1);
  }
  out.states = triangle_states(so, tri, p);
  return out;
}

std::vector<std::array<Vec3, 3>> sphere_triangles(int depth) {
  std::vector<std::array<Vec3, 3>> tris;
  for (int sx : {1, -1})
    for (int sy : {1, -1})
      for (int sz : {1, -1}) {
        std::array<Vec3, 3> t{Vec3{Rational(sx), 0, 0}, Vec3{0, Rational(sy), 0},
                              Vec3{0, 0, Rational(sz)}};
        if (sx * sy * sz < 0) std::swap(t[1], t[2]);  // counter-clockwise from outside
        subdivide(t, depth, tris);
      }
  return tris;
}

std::vector<SphereTriangle> outcome_sphere(const OperatorModel& ops, int state, int depth) {
  const std::vector<std::array<Vec3, 3>> tris = sphere_triangles(depth);
  std::vector<SphereTriangle> out;
  out.reserve(tris.size());
  for (const auto& tri : tris) out.push_back({tri, triangle_outcomes(ops, state, tri)});
  return out;
}

}  // namespace fineplan
