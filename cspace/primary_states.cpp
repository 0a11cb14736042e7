#include "cspace/primary_states.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

#include "cspace/c_edge_curve.h"
#include "cspace/classify.h"
#include "kernel/polynomial.h"
#include "kernel/predicate.h"

namespace fineplan {
namespace {

using Poly = QPoly;

using RPt = Pt<RootNumber>;

RootNumber limit(const Poly& n, const Poly& d, const OrientationValue& at,
                 const std::shared_ptr<const AlgebraicReal>& theta) {
  if (at.infinite) {
    // t -> +-inf: the ratio of the leading terms (deg n <= deg d on a bounded
    // boundary).
    if (n.size() < d.size()) return RootNumber(0);
    if (n.size() == d.size()) return RootNumber(Rational(n.back() / d.back()));
    throw std::logic_error("primary_states: a C-edge curve is unbounded at t = inf");
  }
  if (theta->sign_at(d) != 0) return RootNumber::ratio(theta, n, d);
  // Both vanish at the event (the two lines become parallel there): cancel
  // their common factor, the limit of the curve.
  Poly g = qpoly::gcd(n, d);
  Poly n2 = qpoly::divmod(n, g).first, d2 = qpoly::divmod(d, g).first;
  if (theta->sign_at(d2) == 0)
    throw std::logic_error("primary_states: a C-edge curve has a pole at an event");
  return RootNumber::ratio(theta, n2, d2);
}

RPt lift_point(const Pt<Rational>& p) {
  return {RootNumber(p.x), RootNumber(p.y)};
}

bool same(const RPt& a, const RPt& b) {
  return (a.x - b.x).sign() == 0 && (a.y - b.y).sign() == 0;
}

// p on the segment [a, b]; open excludes the ends.
bool on_segment(const RPt& p, const RPt& a, const RPt& b, bool open) {
  RootNumber dx = b.x - a.x, dy = b.y - a.y, px = p.x - a.x, py = p.y - a.y;
  if ((dx * py - dy * px).sign() != 0) return false;
  RootNumber k = dx * px + dy * py, len = dx * dx + dy * dy;
  if (len.sign() == 0) return !open && same(p, a);
  int s0 = k.sign(), s1 = (len - k).sign();
  return open ? (s0 > 0 && s1 > 0) : (s0 >= 0 && s1 >= 0);
}

// A filter for the exact tests below: doubles within a relative 1e-15 of the
// coordinates (RootNumber::approx). Two points that are equal have
// approximations within 2e-15 of their magnitude, far inside the tolerance, so
// a test refused by the filter is certainly false; the rest are decided
// exactly. Beyond 1e300 a double may overflow and the filter refuses nothing.
struct Approx {
  double x, y;
};
Approx approx(const RPt& p) {
  return {p.x.approx(), p.y.approx()};
}
bool in_range(Approx a) {
  return std::abs(a.x) < 1e300 && std::abs(a.y) < 1e300;
}
double tolerance(Approx a, Approx b) {
  return 1e-9 * (1 + std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y)}));
}
bool may_be_same(Approx a, Approx b) {
  if (!in_range(a) || !in_range(b)) return true;
  const double tol = tolerance(a, b);
  return std::abs(a.x - b.x) <= tol && std::abs(a.y - b.y) <= tol;
}
// p may lie on the closed segment [a, b]: inside its bounding box.
bool may_be_on(Approx p, Approx a, Approx b) {
  if (!in_range(p) || !in_range(a) || !in_range(b)) return true;
  const double tol = tolerance(a, b) + tolerance(p, p);
  return p.x >= std::min(a.x, b.x) - tol && p.x <= std::max(a.x, b.x) + tol &&
         p.y >= std::min(a.y, b.y) - tol && p.y <= std::max(a.y, b.y) + tol;
}

// same() and on_segment() behind the filters above (predicates
// "states.same_point", "states.on_segment"): a refusal is certain.
bool same_filtered(const RPt& p, Approx pa, const RPt& q, Approx qa) {
  static thread_local PredicateStats stats("states.same_point");
  return filtered(
      stats, [&]() { return may_be_same(pa, qa) ? std::nullopt : std::optional<bool>(false); },
      [&]() { return same(p, q); });
}
bool on_segment_filtered(const RPt& p, Approx pa, const RPt& a, Approx aa, const RPt& b, Approx ba,
                         bool open) {
  static thread_local PredicateStats stats("states.on_segment");
  return filtered(
      stats, [&]() { return may_be_on(pa, aa, ba) ? std::nullopt : std::optional<bool>(false); },
      [&]() { return on_segment(p, a, b, open); });
}

struct UnionFind {
  std::vector<int> parent;
  int add() {
    parent.push_back(static_cast<int>(parent.size()));
    return parent.back();
  }
  int find(int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

// The elements of one slice, in Q(t*) (rational slices are lifted).
struct Elements {
  std::vector<RPt> vertex;
  std::vector<Approx> vertex_approx;
  std::vector<std::pair<Approx, Approx>> edge_approx;
  std::vector<std::vector<int>> vertex_set;
  std::vector<std::pair<RPt, RPt>> edge;
  std::vector<std::vector<int>> edge_set;
};

template <class P>
Elements elements_of(const Slice<P>& s) {
  Elements e;
  for (const auto& v : s.vertices) {
    if constexpr (std::is_same_v<typename P::FT, Rational>)
      e.vertex.push_back(lift_point(v.at));
    else
      e.vertex.push_back(v.at);
    e.vertex_set.push_back(v.contacts);
  }
  for (const auto& x : s.edges) {
    if constexpr (std::is_same_v<typename P::FT, Rational>)
      e.edge.push_back({lift_point(x.from), lift_point(x.to)});
    else
      e.edge.push_back({x.from, x.to});
    e.edge_set.push_back(x.contacts);
  }
  for (const RPt& v : e.vertex) e.vertex_approx.push_back(approx(v));
  for (const auto& [a, b] : e.edge) e.edge_approx.push_back({approx(a), approx(b)});
  return e;
}

}  // namespace

PrimaryStates primary_states(const ContactModel& model, const Sweep& sweep) {
  PrimaryStates out;
  UnionFind uf;
  std::vector<std::pair<int, int>> adjacent;  // element node pairs
  struct Node {
    std::vector<int> contacts;
    int dim;
    int cell, event;
    bool edge;
    int element;
  };
  std::vector<Node> nodes;
  auto node = [&](std::vector<int> set, int dim, int cell, int event, bool edge, int element) {
    nodes.push_back({std::move(set), dim, cell, event, edge, element});
    return uf.add();
  };
  // Nodes of every slice element.
  const std::size_t nc = sweep.cells.size(), ne = sweep.events.size();
  std::vector<std::vector<int>> cell_vnode(nc), cell_enode(nc), ev_vnode(ne), ev_enode(ne);
  std::vector<Elements> ev_elements(ne);
  for (std::size_t k = 0; k < ne; ++k) {
    const EventSlice& e = sweep.events[k];
    ev_elements[k] = e.rational ? elements_of(*e.rational) : elements_of(*e.algebraic);
    const Elements& el = ev_elements[k];
    for (std::size_t j = 0; j < el.vertex.size(); ++j)
      ev_vnode[k].push_back(node(el.vertex_set[j], 0, -1, static_cast<int>(k), false, j));
    for (std::size_t j = 0; j < el.edge.size(); ++j)
      ev_enode[k].push_back(node(el.edge_set[j], 1, -1, static_cast<int>(k), true, j));
    // Within the slice: an edge's closure holds its end vertices.
    for (std::size_t j = 0; j < el.edge.size(); ++j)
      for (std::size_t v = 0; v < el.vertex.size(); ++v)
        if (same(el.vertex[v], el.edge[j].first) || same(el.vertex[v], el.edge[j].second))
          adjacent.push_back({ev_enode[k][j], ev_vnode[k][v]});
  }
  const bool whole = !model.task().orientation_window.has_value();
  for (std::size_t c = 0; c < nc; ++c) {
    const Cell& cell = sweep.cells[c];
    const auto& sl = cell.slice;
    const Rational ts = cell.sample.t();
    for (std::size_t j = 0; j < sl.vertices.size(); ++j)
      cell_vnode[c].push_back(node(sl.vertices[j].contacts, 1, c, -1, false, j));
    for (std::size_t j = 0; j < sl.edges.size(); ++j)
      cell_enode[c].push_back(node(sl.edges[j].contacts, 2, c, -1, true, j));
    // Each vertex as a curve over the cell.
    std::vector<CEdgeCurve> curves;
    for (const auto& v : sl.vertices) {
      auto cv = vertex_curve(model, v.contacts, ts);
      if (!cv) throw std::logic_error("primary_states: a vertex with parallel contact lines");
      const Rational d = qpoly::eval(cv->d, ts);
      if (qpoly::eval(cv->nx, ts) / d != v.at.x || qpoly::eval(cv->ny, ts) / d != v.at.y)
        throw std::logic_error("primary_states: a vertex is not on its contacts' lines");
      curves.push_back(std::move(*cv));
    }
    out.cell_vertex_curve.push_back(curves);
    std::map<std::pair<int, int>, int> vertex_at;  // cell vertex index by its exact point
    for (std::size_t j = 0; j < sl.edges.size(); ++j) {
      for (std::size_t v = 0; v < sl.vertices.size(); ++v) {
        const auto& p = sl.vertices[v].at;
        if ((p.x == sl.edges[j].from.x && p.y == sl.edges[j].from.y) ||
            (p.x == sl.edges[j].to.x && p.y == sl.edges[j].to.y)) {
          adjacent.push_back({cell_enode[c][j], cell_vnode[c][v]});
          vertex_at[{static_cast<int>(j),
                     (p.x == sl.edges[j].from.x && p.y == sl.edges[j].from.y) ? 0 : 1}] =
              static_cast<int>(v);
        }
      }
    }
    // The two events bounding the cell.
    const std::size_t lo_event = whole ? (c == 0 ? ne - 1 : c - 1) : c;
    const std::size_t hi_event = whole ? c : c + 1;
    for (std::size_t k : {lo_event, hi_event}) {
      const OrientationValue& at = sweep.events[k].event.at;
      std::shared_ptr<const AlgebraicReal> theta;
      if (!at.infinite) theta = std::make_shared<const AlgebraicReal>(at.t);
      std::vector<RPt> lim;
      std::vector<Approx> lim_approx;
      for (const CEdgeCurve& cv : curves) {
        lim.push_back({limit(cv.nx, cv.d, at, theta), limit(cv.ny, cv.d, at, theta)});
        lim_approx.push_back(approx(lim.back()));
      }
      const Elements& el = ev_elements[k];
      auto relate = [&](int cell_node, int event_node) {
        adjacent.push_back({cell_node, event_node});
        if (nodes[cell_node].contacts == nodes[event_node].contacts) uf.join(cell_node, event_node);
      };
      for (std::size_t v = 0; v < curves.size(); ++v) {
        for (std::size_t x = 0; x < el.vertex.size(); ++x)
          if (same_filtered(lim[v], lim_approx[v], el.vertex[x], el.vertex_approx[x]))
            relate(cell_vnode[c][v], ev_vnode[k][x]);
        for (std::size_t x = 0; x < el.edge.size(); ++x)
          if (on_segment_filtered(lim[v], lim_approx[v], el.edge[x].first, el.edge_approx[x].first,
                                  el.edge[x].second, el.edge_approx[x].second, true))
            relate(cell_vnode[c][v], ev_enode[k][x]);
      }
      for (std::size_t j = 0; j < sl.edges.size(); ++j) {
        const int v1 = vertex_at.at({static_cast<int>(j), 0});
        const int v2 = vertex_at.at({static_cast<int>(j), 1});
        const RPt& p1 = lim[v1];
        const RPt& p2 = lim[v2];
        const Approx a1 = lim_approx[v1], a2 = lim_approx[v2];
        for (std::size_t x = 0; x < el.vertex.size(); ++x)
          if (on_segment_filtered(el.vertex[x], el.vertex_approx[x], p1, a1, p2, a2, false))
            relate(cell_enode[c][j], ev_vnode[k][x]);
        for (std::size_t x = 0; x < el.edge.size(); ++x) {
          const auto& [q1, q2] = el.edge[x];
          const auto& [b1, b2] = el.edge_approx[x];
          // The segments' boxes must meet for any of the three tests to hold.
          const double tol = tolerance(a1, a2) + tolerance(b1, b2);
          if (std::max(a1.x, a2.x) + tol < std::min(b1.x, b2.x) ||
              std::max(b1.x, b2.x) + tol < std::min(a1.x, a2.x) ||
              std::max(a1.y, a2.y) + tol < std::min(b1.y, b2.y) ||
              std::max(b1.y, b2.y) + tol < std::min(a1.y, a2.y))
            continue;
          RPt mid{(q1.x + q2.x) / 2, (q1.y + q2.y) / 2};
          if (on_segment(p1, q1, q2, true) || on_segment(p2, q1, q2, true) ||
              on_segment(mid, p1, p2, false))
            relate(cell_enode[c][j], ev_enode[k][x]);
        }
      }
    }
  }
  // States: the components.
  std::map<int, int> state_of_root;
  std::vector<int> state_of(nodes.size());
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    int r = uf.find(static_cast<int>(n));
    auto [it, inserted] = state_of_root.emplace(r, static_cast<int>(out.states.size()));
    if (inserted) {
      PrimaryState s;
      s.id = it->second;
      s.contacts = nodes[n].contacts;
      s.dim = -1;
      out.states.push_back(s);
    }
    state_of[n] = it->second;
    PrimaryState& s = out.states[it->second];
    if (nodes[n].dim > s.dim) {
      s.dim = nodes[n].dim;
      s.cell = nodes[n].cell;
      s.event = nodes[n].event;
      s.on_edge = nodes[n].edge;
      s.element = nodes[n].element;
    }
  }
  // Orientation spans, in the sweep's order: cells and events interleave.
  auto position = [&](const Node& n) {
    // cell c lies between its bounding events; order key 2*index (+1 for cells)
    if (n.cell >= 0) return 2 * n.cell + (whole ? 0 : 1);
    return 2 * n.event + (whole ? 1 : 0);
  };
  const int positions = static_cast<int>(nc + ne);
  std::vector<std::vector<bool>> occupied(out.states.size(), std::vector<bool>(positions));
  for (std::size_t n = 0; n < nodes.size(); ++n) occupied[state_of[n]][position(nodes[n])] = true;
  // The span: from the first to the last position occupied; on the whole
  // circle the positions are circular (event t = inf, the last, is followed by
  // cell 0 from t = -inf), so the span is the complement of the longest
  // circular run of unoccupied positions, and may pass through phi = 180 deg.
  std::vector<std::pair<int, int>> span(out.states.size());
  for (std::size_t st = 0; st < out.states.size(); ++st) {
    const auto& occ = occupied[st];
    int first = 0, last = positions - 1;
    while (!occ[first]) ++first;
    while (!occ[last]) --last;
    if (whole) {
      // Longest run of false, circularly; the span starts after it.
      int best_len = 0, best_end = -1;  // the run ends just before best_end
      for (int start = 0; start < positions; ++start) {
        if (occ[start] || !occ[(start + positions - 1) % positions]) continue;
        int len = 0;
        while (len < positions && !occ[(start + len) % positions]) ++len;
        if (len > best_len) {
          best_len = len;
          best_end = (start + len) % positions;
        }
      }
      if (best_len == 0) {
        out.states[st].whole_circle = true;
      } else {
        first = best_end;
        last = (best_end - best_len - 1 + 2 * positions) % positions;
        out.states[st].wraps = first > last;
      }
    }
    span[st] = {first, last};
  }
  auto value_at = [&](int pos, bool low) {
    // A cell position is open: report its bounding event on that side.
    int p = pos - (whole ? 0 : 1);
    if (p % 2 == 0) {  // a cell (whole: cell p/2; window: shifted)
      const Cell& c = sweep.cells[p / 2];
      return std::make_pair(low ? c.lo : c.hi, low && c.from_minus_infinity);
    }
    return std::make_pair(sweep.events[(pos - (whole ? 1 : 0)) / 2].event.at, false);
  };
  for (std::size_t s = 0; s < out.states.size(); ++s) {
    if (out.states[s].whole_circle) {
      out.states[s].lo = out.states[s].hi = OrientationValue::at_infinity();
      out.states[s].lo_from_minus_infinity = true;
      continue;
    }
    auto lo = value_at(span[s].first, true), hi = value_at(span[s].second, false);
    out.states[s].lo = lo.first;
    out.states[s].lo_from_minus_infinity = lo.second;
    out.states[s].hi = hi.first;
  }
  // Orders at each state's sample element.
  for (PrimaryState& s : out.states) {
    if (s.cell >= 0) {
      const auto& sl = sweep.cells[s.cell].slice;
      Pt<Rational> p =
          s.on_edge ? Pt<Rational>{(sl.edges[s.element].from.x + sl.edges[s.element].to.x) / 2,
                                   (sl.edges[s.element].from.y + sl.edges[s.element].to.y) / 2}
                    : sl.vertices[s.element].at;
      s.order = classify<ExactPolicy>(model, p.x, p.y, sweep.cells[s.cell].sample).order;
    } else {
      const EventSlice& e = sweep.events[s.event];
      const Elements& el = ev_elements[s.event];
      RPt p = s.on_edge ? RPt{(el.edge[s.element].first.x + el.edge[s.element].second.x) / 2,
                              (el.edge[s.element].first.y + el.edge[s.element].second.y) / 2}
                        : el.vertex[s.element];
      if (e.rational) {
        s.order = classify<ExactPolicy>(model, *p.x.rational_value(), *p.y.rational_value(),
                                        e.rational->orientation)
                      .order;
      } else {
        s.order = classify_at_root(model, p.x, p.y, e.algebraic->root).order;
      }
    }
  }
  // G-Nom.
  out.graph = GNom(static_cast<int>(out.states.size()));
  for (auto [a, b] : adjacent) {
    int sa = state_of[a], sb = state_of[b];
    if (sa != sb) out.graph.add_edge(sa, sb);
  }
  // Element -> state maps.
  out.cell_edge_state.resize(nc);
  out.cell_vertex_state.resize(nc);
  out.event_edge_state.resize(ne);
  out.event_vertex_state.resize(ne);
  for (std::size_t c = 0; c < nc; ++c) {
    for (int n : cell_enode[c]) out.cell_edge_state[c].push_back(state_of[n]);
    for (int n : cell_vnode[c]) out.cell_vertex_state[c].push_back(state_of[n]);
  }
  for (std::size_t k = 0; k < ne; ++k) {
    for (int n : ev_enode[k]) out.event_edge_state[k].push_back(state_of[n]);
    for (int n : ev_vnode[k]) out.event_vertex_state[k].push_back(state_of[n]);
  }
  return out;
}

}  // namespace fineplan
