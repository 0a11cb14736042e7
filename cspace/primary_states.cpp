#include "cspace/primary_states.h"

#include <map>
#include <numeric>
#include <stdexcept>

#include "cspace/classify.h"

namespace fineplan {
namespace {

using Poly = std::vector<Rational>;  // c0 + c1 t + ...

void trim(Poly& p) {
  while (!p.empty() && p.back() == 0) p.pop_back();
}
Poly add(const Poly& a, const Poly& b, int sb = 1) {
  Poly r(std::max(a.size(), b.size()));
  for (std::size_t i = 0; i < a.size(); ++i) r[i] += a[i];
  for (std::size_t i = 0; i < b.size(); ++i) r[i] += sb * b[i];
  trim(r);
  return r;
}
Poly mul(const Poly& a, const Poly& b) {
  if (a.empty() || b.empty()) return {};
  Poly r(a.size() + b.size() - 1);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  trim(r);
  return r;
}
std::pair<Poly, Poly> divmod(Poly a, const Poly& b) {
  Poly q(a.size() >= b.size() ? a.size() - b.size() + 1 : 0);
  while (!a.empty() && a.size() >= b.size()) {
    Rational f = a.back() / b.back();
    const std::size_t shift = a.size() - b.size();
    q[shift] = f;
    for (std::size_t i = 0; i < b.size(); ++i) a[shift + i] -= f * b[i];
    a.pop_back();
    trim(a);
  }
  trim(q);
  return {q, a};
}
Poly gcd(Poly a, Poly b) {
  while (!b.empty()) {
    Poly r = divmod(a, b).second;
    a = std::move(b);
    b = std::move(r);
  }
  return a;
}
Rational eval(const Poly& p, const Rational& t) {
  Rational v = 0;
  for (std::size_t k = p.size(); k-- > 0;) v = v * t + p[k];
  return v;
}

// (1 + t^2) times a coefficient k0 + cos k1 + sin k2 of a line at t.
Poly lift(const Rational& k0, const Rational& k1, const Rational& k2) {
  Poly p{k0 + k1, 2 * k2, k0 - k1};
  trim(p);
  return p;
}

struct LinePolys {
  Poly a, b, c;
};
LinePolys line_polys(const BasicContact& k) {
  const auto& f = k.surface.exact;
  return {lift(f.ax[0], f.ax[1], f.ax[2]), lift(f.ay[0], f.ay[1], f.ay[2]),
          lift(f.b[0], f.b[1], f.b[2])};
}

using RPt = Pt<RootNumber>;

// A cell vertex as a curve over its cell: the intersection of two lines of
// its contact set, x = nx / d, y = ny / d (Cramer, thesis 2.62-2.97).
struct Curve {
  Poly nx, ny, d;
};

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
  Poly g = gcd(n, d);
  Poly n2 = divmod(n, g).first, d2 = divmod(d, g).first;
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
    std::vector<Curve> curves;
    for (const auto& v : sl.vertices) {
      bool found = false;
      for (std::size_t i = 0; i < v.contacts.size() && !found; ++i)
        for (std::size_t j = i + 1; j < v.contacts.size() && !found; ++j) {
          LinePolys p = line_polys(model.contacts()[v.contacts[i]]);
          LinePolys q = line_polys(model.contacts()[v.contacts[j]]);
          Poly d = add(mul(p.a, q.b), mul(q.a, p.b), -1);
          if (eval(d, ts) == 0) continue;
          Curve cv{add(mul(p.b, q.c), mul(q.b, p.c), -1), add(mul(q.a, p.c), mul(p.a, q.c), -1), d};
          if (eval(cv.nx, ts) / eval(d, ts) != v.at.x || eval(cv.ny, ts) / eval(d, ts) != v.at.y)
            throw std::logic_error("primary_states: a vertex is not on its contacts' lines");
          curves.push_back(std::move(cv));
          found = true;
        }
      if (!found) throw std::logic_error("primary_states: a vertex with parallel contact lines");
    }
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
      for (const Curve& cv : curves)
        lim.push_back({limit(cv.nx, cv.d, at, theta), limit(cv.ny, cv.d, at, theta)});
      const Elements& el = ev_elements[k];
      auto relate = [&](int cell_node, int event_node) {
        adjacent.push_back({cell_node, event_node});
        if (nodes[cell_node].contacts == nodes[event_node].contacts) uf.join(cell_node, event_node);
      };
      for (std::size_t v = 0; v < curves.size(); ++v) {
        for (std::size_t x = 0; x < el.vertex.size(); ++x)
          if (same(lim[v], el.vertex[x])) relate(cell_vnode[c][v], ev_vnode[k][x]);
        for (std::size_t x = 0; x < el.edge.size(); ++x)
          if (on_segment(lim[v], el.edge[x].first, el.edge[x].second, true))
            relate(cell_vnode[c][v], ev_enode[k][x]);
      }
      for (std::size_t j = 0; j < sl.edges.size(); ++j) {
        const RPt& p1 = lim[vertex_at.at({static_cast<int>(j), 0})];
        const RPt& p2 = lim[vertex_at.at({static_cast<int>(j), 1})];
        for (std::size_t x = 0; x < el.vertex.size(); ++x)
          if (on_segment(el.vertex[x], p1, p2, false)) relate(cell_enode[c][j], ev_vnode[k][x]);
        for (std::size_t x = 0; x < el.edge.size(); ++x) {
          const auto& [q1, q2] = el.edge[x];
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
  std::vector<std::pair<int, int>> span(out.states.size(), {1 << 30, -1});
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    auto& sp = span[state_of[n]];
    sp.first = std::min(sp.first, position(nodes[n]));
    sp.second = std::max(sp.second, position(nodes[n]));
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
  out.graph = GNom(out.states.size());
  for (auto [a, b] : adjacent) {
    int sa = state_of[a], sb = state_of[b];
    if (sa != sb) boost::add_edge(sa, sb, out.graph);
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
