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

// ---- The point tests of the states, per arithmetic -----------------------------
// StatePoints<A>::Point is a slice point as the states compare it; same(),
// on_segment() (open: without the ends), may_meet() (the boxes of two
// segments meet) and limit() (a cell vertex's C-edge curve at a bounding
// event) are the only places where the two builds differ.
template <class A>
struct StatePoints;

template <>
struct StatePoints<ExactArithmetic> {
  // A filter for the exact tests: doubles within a relative 1e-15 of the
  // coordinates (RootNumber::approx). Two points that are equal have
  // approximations within 2e-15 of their magnitude, far inside the
  // tolerance, so a test refused by the filter is certainly false; the rest
  // are decided exactly. Beyond 1e300 a double may overflow and the filter
  // refuses nothing.
  struct Approx {
    double x, y;
  };
  struct Point {
    RPt p;
    Approx a;
  };
  static Point make(const Pt<RootNumber>& p) { return {p, {p.x.approx(), p.y.approx()}}; }
  static Point make(const Pt<Rational>& p) { return make(RPt{RootNumber(p.x), RootNumber(p.y)}); }
  static Point midpoint(const Point& a, const Point& b) {
    return make(RPt{(a.p.x + b.p.x) / 2, (a.p.y + b.p.y) / 2});
  }
  static const RPt& coords(const Point& p) { return p.p; }

  static bool exactly_same(const RPt& a, const RPt& b) {
    return (a.x - b.x).sign() == 0 && (a.y - b.y).sign() == 0;
  }
  static bool exactly_on_segment(const RPt& p, const RPt& a, const RPt& b, bool open) {
    RootNumber dx = b.x - a.x, dy = b.y - a.y, px = p.x - a.x, py = p.y - a.y;
    if ((dx * py - dy * px).sign() != 0) return false;
    RootNumber k = dx * px + dy * py, len = dx * dx + dy * dy;
    if (len.sign() == 0) return !open && exactly_same(p, a);
    int s0 = k.sign(), s1 = (len - k).sign();
    return open ? (s0 > 0 && s1 > 0) : (s0 >= 0 && s1 >= 0);
  }
  static bool in_range(Approx a) { return std::abs(a.x) < 1e300 && std::abs(a.y) < 1e300; }
  static double tolerance(Approx a, Approx b) {
    return 1e-9 * (1 + std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y)}));
  }
  static bool may_be_same(Approx a, Approx b) {
    if (!in_range(a) || !in_range(b)) return true;
    const double tol = tolerance(a, b);
    return std::abs(a.x - b.x) <= tol && std::abs(a.y - b.y) <= tol;
  }
  // p may lie on the closed segment [a, b]: inside its bounding box.
  static bool may_be_on(Approx p, Approx a, Approx b) {
    if (!in_range(p) || !in_range(a) || !in_range(b)) return true;
    const double tol = tolerance(a, b) + tolerance(p, p);
    return p.x >= std::min(a.x, b.x) - tol && p.x <= std::max(a.x, b.x) + tol &&
           p.y >= std::min(a.y, b.y) - tol && p.y <= std::max(a.y, b.y) + tol;
  }

  // The exact tests behind the filters above (predicates "states.same_point",
  // "states.on_segment"): a refusal is certain.
  static bool same(const Point& p, const Point& q) {
    static thread_local PredicateStats stats("states.same_point");
    return filtered(
        stats, [&]() { return may_be_same(p.a, q.a) ? std::nullopt : std::optional<bool>(false); },
        [&]() { return exactly_same(p.p, q.p); });
  }
  static bool on_segment(const Point& p, const Point& a, const Point& b, bool open) {
    static thread_local PredicateStats stats("states.on_segment");
    return filtered(
        stats,
        [&]() { return may_be_on(p.a, a.a, b.a) ? std::nullopt : std::optional<bool>(false); },
        [&]() { return exactly_on_segment(p.p, a.p, b.p, open); });
  }
  // The segments' boxes may meet (a refusal is certain, as above).
  static bool may_meet(const Point& a1, const Point& a2, const Point& b1, const Point& b2) {
    const Approx &p1 = a1.a, &p2 = a2.a, &q1 = b1.a, &q2 = b2.a;
    const double tol = tolerance(p1, p2) + tolerance(q1, q2);
    return !(std::max(p1.x, p2.x) + tol < std::min(q1.x, q2.x) ||
             std::max(q1.x, q2.x) + tol < std::min(p1.x, p2.x) ||
             std::max(p1.y, p2.y) + tol < std::min(q1.y, q2.y) ||
             std::max(q1.y, q2.y) + tol < std::min(p1.y, p2.y));
  }

  // An event, as the limits need it.
  struct At {
    bool infinite;
    std::shared_ptr<const AlgebraicReal> theta;
  };
  static At at(const OrientationValue& v) {
    return {v.infinite, v.infinite ? nullptr : std::make_shared<const AlgebraicReal>(v.t)};
  }
  static RootNumber limit(const Poly& n, const Poly& d, const At& at) {
    if (at.infinite) {
      // t -> +-inf: the ratio of the leading terms (deg n <= deg d on a
      // bounded boundary).
      if (n.size() < d.size()) return RootNumber(0);
      if (n.size() == d.size()) return RootNumber(Rational(n.back() / d.back()));
      throw std::logic_error("primary_states: a C-edge curve is unbounded at t = inf");
    }
    if (at.theta->sign_at(d) != 0) return RootNumber::ratio(at.theta, n, d);
    // Both vanish at the event (the two lines become parallel there): cancel
    // their common factor, the limit of the curve.
    Poly g = qpoly::gcd(n, d);
    Poly n2 = qpoly::divmod(n, g).first, d2 = qpoly::divmod(d, g).first;
    if (at.theta->sign_at(d2) == 0)
      throw std::logic_error("primary_states: a C-edge curve has a pole at an event");
    return RootNumber::ratio(at.theta, n2, d2);
  }
  static Point limit_point(const CEdgeCurve& cv, const At& at) {
    return make(RPt{limit(cv.nx, cv.d, at), limit(cv.ny, cv.d, at)});
  }
};

// The float build: points identical within 1e-6 mm, on a segment when within
// 1e-6 mm of its line and of its extent (docs/decisions/0007).
template <>
struct StatePoints<FloatArithmetic> {
  static constexpr double kPointTol = 1e-6;
  using Point = Pt<double>;
  static Point make(const Pt<double>& p) { return p; }
  static Point midpoint(const Point& a, const Point& b) {
    return {(a.x + b.x) / 2, (a.y + b.y) / 2};
  }
  static const Point& coords(const Point& p) { return p; }
  static bool same(const Point& a, const Point& b) {
    return std::abs(a.x - b.x) <= kPointTol && std::abs(a.y - b.y) <= kPointTol;
  }
  static bool on_segment(const Point& p, const Point& a, const Point& b, bool open) {
    const double dx = b.x - a.x, dy = b.y - a.y, px = p.x - a.x, py = p.y - a.y;
    const double len = std::hypot(dx, dy);
    if (len <= kPointTol) return !open && same(p, a);
    if (std::abs(dx * py - dy * px) > kPointTol * len) return false;
    const double k = (dx * px + dy * py) / len;  // mm along the segment
    return open ? (k > kPointTol && k < len - kPointTol)
                : (k >= -kPointTol && k <= len + kPointTol);
  }
  static bool may_meet(const Point& /*a1*/, const Point& /*a2*/, const Point& /*b1*/,
                       const Point& /*b2*/) {
    return true;
  }

  struct At {
    bool infinite;
    double t;
  };
  static At at(const BasicOrientationValue<FloatArithmetic>& v) { return {v.infinite, v.t}; }
  static double eval(const std::vector<double>& c, double t) {
    double v = 0;
    for (auto it = c.rbegin(); it != c.rend(); ++it) v = v * t + *it;
    return v;
  }
  static std::vector<double> derivative(const std::vector<double>& c) {
    std::vector<double> d;
    for (std::size_t i = 1; i < c.size(); ++i) d.push_back(c[i] * static_cast<double>(i));
    return d;
  }
  // n / d at the event in double: the value when |d| > 1e-9 x the magnitude
  // of its terms there; otherwise L'Hopital (n and d vanish together on a
  // bounded curve) with the first derivative of d that does not. At t = inf
  // the ratio of the leading coefficients (NaN when undefined: no test holds).
  static double limit(const Poly& nq, const Poly& dq, const At& at) {
    std::vector<double> n, d, m;
    for (const Rational& c : nq) n.push_back(c.get_d());
    for (const Rational& c : dq) {
      d.push_back(c.get_d());
      m.push_back(std::abs(c.get_d()));
    }
    if (at.infinite) {
      if (d.empty()) return std::nan("");
      const std::size_t k = d.size() - 1;
      return k < n.size() ? n[k] / d[k] : 0.0;
    }
    for (int order = 0; order < 5 && !d.empty(); ++order) {
      const double dv = eval(d, at.t);
      if (std::abs(dv) > 1e-9 * std::max(eval(m, std::abs(at.t)), 1e-300))
        return eval(n, at.t) / dv;
      n = derivative(n);
      d = derivative(d);
      m = derivative(m);
    }
    return std::nan("");
  }
  static Point limit_point(const CEdgeCurve& cv, const At& at) {
    return {limit(cv.nx, cv.d, at), limit(cv.ny, cv.d, at)};
  }
};

struct UnionFind {
  std::vector<int> parent;
  int add() {
    parent.push_back(static_cast<int>(parent.size()));
    return parent.back();
  }
  int find(int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

// The elements of one slice as StatePoints (the exact build lifts rational
// slices into Q(t*)).
template <class A>
struct Elements {
  using Point = typename StatePoints<A>::Point;
  std::vector<Point> vertex;
  std::vector<std::vector<int>> vertex_set;
  std::vector<std::pair<Point, Point>> edge;
  std::vector<std::vector<int>> edge_set;
};

template <class A, class P>
Elements<A> elements_of(const Slice<P>& s) {
  using SP = StatePoints<A>;
  Elements<A> e;
  for (const auto& v : s.vertices) {
    e.vertex.push_back(SP::make(v.at));
    e.vertex_set.push_back(v.contacts);
  }
  for (const auto& x : s.edges) {
    e.edge.push_back({SP::make(x.from), SP::make(x.to)});
    e.edge_set.push_back(x.contacts);
  }
  return e;
}

template <class A>
Elements<A> elements_of(const BasicEventSlice<A>& e) {
  if constexpr (A::exact) {
    if (!e.rational) return elements_of<A>(*e.algebraic);
  }
  return elements_of<A>(*e.rational);
}

// The order (5.2) of the contact at (x, y) of an event slice.
int order_at_event(const ContactModel& model, const BasicEventSlice<ExactArithmetic>& e,
                   const RPt& p) {
  if (e.rational)
    return classify<ExactPolicy>(model, *p.x.rational_value(), *p.y.rational_value(),
                                 e.rational->orientation)
        .order;
  return classify_at_root(model, p.x, p.y, e.algebraic->root).order;
}
int order_at_event(const ContactModel& model, const BasicEventSlice<FloatArithmetic>& e,
                   const Pt<double>& p) {
  return classify<FloatPolicy>(model, Rational(p.x), Rational(p.y), e.rational->orientation).order;
}

template <class A>
BasicPrimaryStates<A> build_states(const ContactModel& model, const BasicSweep<A>& sweep) {
  using SP = StatePoints<A>;
  using Policy = typename A::Policy;
  using Point = typename SP::Point;
  BasicPrimaryStates<A> out;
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
  std::vector<Elements<A>> ev_elements(ne);
  for (std::size_t k = 0; k < ne; ++k) {
    ev_elements[k] = elements_of(sweep.events[k]);
    const Elements<A>& el = ev_elements[k];
    for (std::size_t j = 0; j < el.vertex.size(); ++j)
      ev_vnode[k].push_back(node(el.vertex_set[j], 0, -1, static_cast<int>(k), false, j));
    for (std::size_t j = 0; j < el.edge.size(); ++j)
      ev_enode[k].push_back(node(el.edge_set[j], 1, -1, static_cast<int>(k), true, j));
    // Within the slice: an edge's closure holds its end vertices.
    for (std::size_t j = 0; j < el.edge.size(); ++j)
      for (std::size_t v = 0; v < el.vertex.size(); ++v)
        if (SP::same(el.vertex[v], el.edge[j].first) || SP::same(el.vertex[v], el.edge[j].second))
          adjacent.push_back({ev_enode[k][j], ev_vnode[k][v]});
  }
  const bool whole = !model.task().orientation_window.has_value();
  for (std::size_t c = 0; c < nc; ++c) {
    const BasicCell<A>& cell = sweep.cells[c];
    const auto& sl = cell.slice;
    const Rational ts = cell.sample.t();
    for (std::size_t j = 0; j < sl.vertices.size(); ++j)
      cell_vnode[c].push_back(node(sl.vertices[j].contacts, 1, c, -1, false, j));
    for (std::size_t j = 0; j < sl.edges.size(); ++j)
      cell_enode[c].push_back(node(sl.edges[j].contacts, 2, c, -1, true, j));
    // Each vertex as a curve over the cell.
    std::vector<CEdgeCurve> curves;
    for (const auto& v : sl.vertices) {
      // The curve of the task's exact C-surfaces in both builds (the float
      // build evaluates it in double, StatePoints<FloatArithmetic>::limit).
      auto cv = vertex_curve(model, v.contacts, ts);
      if (!cv) {
        // Exact: impossible (the sample is not an event). The float build may
        // sample at an event it missed: no curve, no limit (NaN, no test holds).
        if constexpr (A::exact)
          throw std::logic_error("primary_states: a vertex with parallel contact lines");
        curves.emplace_back();
        continue;
      }
      if constexpr (A::exact) {
        const Rational d = qpoly::eval(cv->d, ts);
        if (qpoly::eval(cv->nx, ts) / d != v.at.x || qpoly::eval(cv->ny, ts) / d != v.at.y)
          throw std::logic_error("primary_states: a vertex is not on its contacts' lines");
      }
      curves.push_back(std::move(*cv));
    }
    out.cell_vertex_curve.push_back(curves);
    // Cell vertex index by its point (exact, or within the float policy's eps).
    std::map<std::pair<int, int>, int> vertex_at;
    auto equal = [](const auto& p, const auto& q) {
      return Policy::compare(p.x, q.x) == 0 && Policy::compare(p.y, q.y) == 0;
    };
    for (std::size_t j = 0; j < sl.edges.size(); ++j) {
      for (std::size_t v = 0; v < sl.vertices.size(); ++v) {
        const auto& p = sl.vertices[v].at;
        const bool at_from = equal(p, sl.edges[j].from);
        if (at_from || equal(p, sl.edges[j].to)) {
          adjacent.push_back({cell_enode[c][j], cell_vnode[c][v]});
          vertex_at[{static_cast<int>(j), at_from ? 0 : 1}] = static_cast<int>(v);
        }
      }
    }
    // The two events bounding the cell.
    const std::size_t lo_event = whole ? (c == 0 ? ne - 1 : c - 1) : c;
    const std::size_t hi_event = whole ? c : c + 1;
    for (std::size_t k : {lo_event, hi_event}) {
      const auto at = SP::at(sweep.events[k].event.at);
      std::vector<Point> lim;
      for (const CEdgeCurve& cv : curves) lim.push_back(SP::limit_point(cv, at));
      const Elements<A>& el = ev_elements[k];
      auto relate = [&](int cell_node, int event_node) {
        adjacent.push_back({cell_node, event_node});
        if (nodes[cell_node].contacts == nodes[event_node].contacts) uf.join(cell_node, event_node);
      };
      for (std::size_t v = 0; v < curves.size(); ++v) {
        for (std::size_t x = 0; x < el.vertex.size(); ++x)
          if (SP::same(lim[v], el.vertex[x])) relate(cell_vnode[c][v], ev_vnode[k][x]);
        for (std::size_t x = 0; x < el.edge.size(); ++x)
          if (SP::on_segment(lim[v], el.edge[x].first, el.edge[x].second, true))
            relate(cell_vnode[c][v], ev_enode[k][x]);
      }
      for (std::size_t j = 0; j < sl.edges.size(); ++j) {
        const auto i1 = vertex_at.find({static_cast<int>(j), 0});
        const auto i2 = vertex_at.find({static_cast<int>(j), 1});
        if (i1 == vertex_at.end() || i2 == vertex_at.end()) {
          if constexpr (A::exact)
            throw std::logic_error("primary_states: an edge without its ends");
          continue;  // the float slice's ends missed its vertices
        }
        const Point& p1 = lim[i1->second];
        const Point& p2 = lim[i2->second];
        for (std::size_t x = 0; x < el.vertex.size(); ++x)
          if (SP::on_segment(el.vertex[x], p1, p2, false)) relate(cell_enode[c][j], ev_vnode[k][x]);
        for (std::size_t x = 0; x < el.edge.size(); ++x) {
          const auto& [q1, q2] = el.edge[x];
          // The segments' boxes must meet for any of the three tests to hold.
          if (!SP::may_meet(p1, p2, q1, q2)) continue;
          if (SP::on_segment(p1, q1, q2, true) || SP::on_segment(p2, q1, q2, true) ||
              SP::on_segment(SP::midpoint(q1, q2), p1, p2, false))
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
      BasicPrimaryState<A> s;
      s.id = it->second;
      s.contacts = nodes[n].contacts;
      s.dim = -1;
      out.states.push_back(s);
    }
    state_of[n] = it->second;
    BasicPrimaryState<A>& s = out.states[it->second];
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
      const BasicCell<A>& c = sweep.cells[p / 2];
      return std::make_pair(low ? c.lo : c.hi, low && c.from_minus_infinity);
    }
    return std::make_pair(sweep.events[(pos - (whole ? 1 : 0)) / 2].event.at, false);
  };
  for (std::size_t s = 0; s < out.states.size(); ++s) {
    if (out.states[s].whole_circle) {
      out.states[s].lo = out.states[s].hi = BasicOrientationValue<A>::at_infinity();
      out.states[s].lo_from_minus_infinity = true;
      continue;
    }
    auto lo = value_at(span[s].first, true), hi = value_at(span[s].second, false);
    out.states[s].lo = lo.first;
    out.states[s].lo_from_minus_infinity = lo.second;
    out.states[s].hi = hi.first;
  }
  // Orders at each state's sample element.
  for (BasicPrimaryState<A>& s : out.states) {
    if (s.cell >= 0) {
      using FT = typename Policy::FT;
      const auto& sl = sweep.cells[s.cell].slice;
      Pt<FT> p = s.on_edge ? Pt<FT>{(sl.edges[s.element].from.x + sl.edges[s.element].to.x) / 2,
                                    (sl.edges[s.element].from.y + sl.edges[s.element].to.y) / 2}
                           : sl.vertices[s.element].at;
      s.order = classify<Policy>(model, Policy::to_rational(p.x), Policy::to_rational(p.y),
                                 sweep.cells[s.cell].sample)
                    .order;
    } else {
      const Elements<A>& el = ev_elements[s.event];
      const Point p = s.on_edge ? SP::midpoint(el.edge[s.element].first, el.edge[s.element].second)
                                : el.vertex[s.element];
      s.order = order_at_event(model, sweep.events[s.event], SP::coords(p));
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

}  // namespace

template <class A>
BasicPrimaryStates<A> basic_primary_states(const ContactModel& model, const BasicSweep<A>& sweep) {
  return build_states(model, sweep);
}

template BasicPrimaryStates<ExactArithmetic> basic_primary_states<ExactArithmetic>(
    const ContactModel&, const BasicSweep<ExactArithmetic>&);
template BasicPrimaryStates<FloatArithmetic> basic_primary_states<FloatArithmetic>(
    const ContactModel&, const BasicSweep<FloatArithmetic>&);

}  // namespace fineplan
