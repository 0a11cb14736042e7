// The brute force over triples of basic contacts that finds every C-vertex
// of a task independently of slice, sweep, critical_orientations and
// primary_states (issue 3, item 7), and the topology's C-vertices in the same
// terms; moved here from c_vertex_brute_test.cpp so that random_diff_test
// runs the same reference (header-only). How it works: c_vertex_brute_test.cpp.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "backend/interval.h"
#include "cspace/classify.h"
#include "cspace/contact_model.h"
#include "cspace/primary_states.h"
#include "cspace/sweep.h"
#include "kernel/algebraic.h"
#include "kernel/root_number.h"
#include "kernel/task.h"
#include "tests/support/vertex_pair.h"

namespace fineplan::testing_support::brute {

using Poly = std::vector<Rational>;  // c0 + c1 t + ...
using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// ---- Polynomials ------------------------------------------------------------------

inline Poly padd(Poly a, const Poly& b) {
  if (a.size() < b.size()) a.resize(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) a[i] += b[i];
  return a;
}
inline Poly psub(Poly a, const Poly& b) {
  if (a.size() < b.size()) a.resize(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) a[i] -= b[i];
  return a;
}
inline Poly pmul(const Poly& a, const Poly& b) {
  Poly r(a.size() + b.size() - 1);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  return r;
}
inline Poly pscale(Poly a, const Rational& k) {
  for (Rational& c : a) c *= k;
  return a;
}
inline bool pzero(const Poly& p) {
  return std::all_of(p.begin(), p.end(), [](const Rational& c) { return sgn(c) == 0; });
}
// The coefficient of t^k (0 beyond the stored ones).
inline Rational coefficient(const Poly& p, std::size_t k) {
  return k < p.size() ? p[k] : Rational(0);
}
inline Rational evaluate(const Poly& p, const Rational& t) {
  Rational v(0);
  for (auto it = p.rbegin(); it != p.rend(); ++it) v = v * t + *it;
  return v;
}

// Certified enclosures (CGAL's self-protected intervals) at a root r of t:
// a sign they decide is exact; the undecided ones are decided exactly.
using Iv = CGAL::Interval_nt<true>;
inline Iv to_iv(const Rational& q) {
  const Interval i = to_interval(q);
  return {i.inf(), i.sup()};
}
class Signs {
 public:
  explicit Signs(const AlgebraicReal& r) : r_(r), q_(r.rational_value()) {
    if (q_) {
      t_ = to_iv(*q_);
    } else {
      const auto [lo, hi] = r.bounds(Rational(Integer(1), Integer(1) << 40));
      t_ = Iv(to_iv(lo).inf(), to_iv(hi).sup());
    }
  }
  Iv enclose(const Poly& p) const {
    Iv v(0);
    for (auto it = p.rbegin(); it != p.rend(); ++it) v = v * t_ + to_iv(*it);
    return v;
  }
  // The sign of a polynomial at r, v an enclosure of its value and exact()
  // the polynomial itself.
  template <class Exact>
  int sign(const Iv& v, const Exact& exact) const {
    if (v.inf() > 0) return 1;
    if (v.sup() < 0) return -1;
    const auto& p = exact();
    return q_ ? sgn(evaluate(p, *q_)) : r_.sign_at(p);
  }
  int sign(const Poly& p) const {
    return sign(enclose(p), [&]() -> const Poly& { return p; });
  }

 private:
  const AlgebraicReal& r_;
  std::optional<Rational> q_;
  Iv t_;
};

// (1 + t^2)(k0 + k1 cos + k2 sin), cos = (1 - t^2)/(1 + t^2), sin = 2t/(1 + t^2).
inline Poly lift(const Rational& k0, const Rational& k1, const Rational& k2) {
  return {k0 + k1, 2 * k2, k0 - k1};
}
// A form a x + b y + c with a, b, c polynomials in t (times 1 + t^2).
struct LineT {
  Poly a, b, c;
};
inline LineT lift(const TrigAffine<Rational>& f) {
  return {lift(f.ax[0], f.ax[1], f.ax[2]), lift(f.ay[0], f.ay[1], f.ay[2]),
          lift(f.b[0], f.b[1], f.b[2])};
}
// At t = inf (phi = 180 deg: cos = -1, sin = 0) the form is k0 - k1: the
// coefficient of t^2 of the lifted one (the lifted form divided by t^2, at
// s = 1/t = 0).
inline std::array<Rational, 3> at_infinity(const LineT& l) {
  return {coefficient(l.a, 2), coefficient(l.b, 2), coefficient(l.c, 2)};
}

// ---- Rigid-motion necessary conditions for two contacts at once ---------------------

// Squared distances between points and closed segments (a point is a segment
// with equal ends), exact.
struct Segment {
  Point2 p, q;
};
inline Rational dist2(const Point2& a, const Point2& b) {
  const Rational dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}
inline Rational dist2(const Point2& a, const Segment& s) {
  const Rational dx = s.q.x - s.p.x, dy = s.q.y - s.p.y;
  const Rational len = dx * dx + dy * dy;
  if (sgn(len) == 0) return dist2(a, s.p);
  Rational k = ((a.x - s.p.x) * dx + (a.y - s.p.y) * dy) / len;
  if (k < 0) k = 0;
  if (k > 1) k = 1;
  return dist2(a, Point2{s.p.x + k * dx, s.p.y + k * dy});
}
inline int orient(const Point2& a, const Point2& b, const Point2& c) {
  return sgn((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}
inline bool on_segment(const Point2& a, const Segment& s) {
  return orient(s.p, s.q, a) == 0 && std::min(s.p.x, s.q.x) <= a.x &&
         a.x <= std::max(s.p.x, s.q.x) && std::min(s.p.y, s.q.y) <= a.y &&
         a.y <= std::max(s.p.y, s.q.y);
}
inline bool intersect(const Segment& s, const Segment& u) {
  const int o1 = orient(s.p, s.q, u.p), o2 = orient(s.p, s.q, u.q);
  const int o3 = orient(u.p, u.q, s.p), o4 = orient(u.p, u.q, s.q);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return on_segment(u.p, s) || on_segment(u.q, s) || on_segment(s.p, u) || on_segment(s.q, u);
}
// [min, max] of |p - q|^2 over p in s, q in u: the minimum is 0 when they
// meet, else attained with an end of one of them; the maximum (of a convex
// function over a product of segments) at two ends.
inline std::pair<Rational, Rational> dist2_range(const Segment& s, const Segment& u) {
  Rational lo(0), hi(0);
  if (!intersect(s, u)) lo = std::min({dist2(s.p, u), dist2(s.q, u), dist2(u.p, s), dist2(u.q, s)});
  for (const Point2* a : {&s.p, &s.q})
    for (const Point2* b : {&u.p, &u.q}) hi = std::max(hi, dist2(*a, *b));
  return {lo, hi};
}

// A contact touches at one point: on its static feature (the edge of a type-1
// contact, the vertex of a type-2 one) in the world, and on its moving feature
// (the vertex, the edge) in the part's frame. Two contacts occurring at one
// configuration touch at points at the same distance in both frames (the part
// moves rigidly), so the ranges of that distance over the two static features
// and over the two moving features meet. A C-vertex's contacts all occur there
// (classify: a contact occurs only with its point on the closed edge), so no
// triple of its contacts fails this test.
struct Features {
  Segment world, part;
};
inline Features features(const Task& task, const BasicContact& c) {
  const auto& A = task.statics[c.object].vertices;
  const auto& B = task.moving.vertices;
  if (c.type == ContactType::VertexOnEdge)
    return {{A[c.fixed], A[(c.fixed + 1) % A.size()]}, {B[c.moving], B[c.moving]}};
  return {{A[c.fixed], A[c.fixed]}, {B[c.moving], B[(c.moving + 1) % B.size()]}};
}
inline bool compatible(const Features& f, const Features& g) {
  const auto [wlo, whi] = dist2_range(f.world, g.world);
  const auto [plo, phi] = dist2_range(f.part, g.part);
  return wlo <= phi && plo <= whi;
}

// ---- The brute force --------------------------------------------------------------------

// A configuration (x, y, t) found by the brute force. x = nx(t)/d(t), y =
// ny(t)/d(t) for finite t; at t = inf, the rationals x, y (nx, ny constant,
// d = 1).
struct Found {
  std::vector<int> contacts;  // of the classification, ordered by name
  OrientationValue at;
  std::optional<Rational> t;  // at, when rational (and finite)
  Poly nx, ny, d;
  std::array<int, 3> triple{};  // the first triple that gave it
  bool c_vertex = false;
  int order = 0;
};

// Its coordinates as numbers of Q(theta) for theta = its t (nullptr: t is
// rational or inf, and the coordinates rational).
inline std::pair<RootNumber, RootNumber> coordinates(
    const Found& f, const std::shared_ptr<const AlgebraicReal>& theta) {
  if (f.at.infinite) return {RootNumber(f.nx[0]), RootNumber(f.ny[0])};
  if (f.t) {
    const Rational d = evaluate(f.d, *f.t);
    return {RootNumber(Rational(evaluate(f.nx, *f.t) / d)),
            RootNumber(Rational(evaluate(f.ny, *f.t) / d))};
  }
  return {RootNumber::ratio(theta, f.nx, f.d), RootNumber::ratio(theta, f.ny, f.d)};
}

struct BruteStats {
  std::size_t triples = 0, compatible = 0, nonzero = 0, roots = 0, on_patches = 0, points = 0,
              c_vertices = 0;
  double seconds = 0;
};

class BruteForce {
 public:
  explicit BruteForce(const ContactModel& m) : m_(m) {
    for (const BasicContact& c : m_.contacts()) {
      surf_.push_back(lift(c.surface.exact));
      along_.push_back(lift(c.along.exact));
      feat_.push_back(features(m_.task(), c));
    }
    const auto& w = m_.task().orientation_window;
    if (w) {
      // [lower, upper] in the order of phi in (-180, 180], t = inf last.
      EXPECT_LE((*w)[0], (*w)[1]);
      if ((*w)[0].is_infinite()) {
        no_finite_ = true;
      } else {
        lo_ = (*w)[0].t();
        if (!(*w)[1].is_infinite()) hi_ = (*w)[1].t();
      }
      infinity_ = (*w)[1].is_infinite();
    }
  }

  // Every C-vertex in the window, each once, sorted by orientation.
  std::vector<Found> run(BruteStats& st) {
    const auto t0 = Clock::now();
    const int n = static_cast<int>(m_.contacts().size());
    std::vector<std::vector<char>> ok(n, std::vector<char>(n, 0));
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) ok[i][j] = ok[j][i] = compatible(feat_[i], feat_[j]);
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        st.triples += n - j - 1;
        if (!ok[i][j]) continue;
        const LineT &li = surf_[i], &lj = surf_[j];
        // The 2x2 minors of rows i, j (columns (b, c), (a, c), (a, b)).
        const Poly m1 = psub(pmul(li.b, lj.c), pmul(lj.b, li.c));
        const Poly m2 = psub(pmul(li.a, lj.c), pmul(lj.a, li.c));
        const Poly m3 = psub(pmul(li.a, lj.b), pmul(lj.a, li.b));
        for (int k = j + 1; k < n; ++k) {
          if (!ok[i][k] || !ok[j][k]) continue;
          ++st.compatible;
          const LineT& lk = surf_[k];
          const Poly det = padd(psub(pmul(lk.a, m1), pmul(lk.b, m2)), pmul(lk.c, m3));
          // det = 0 for every t: wherever the three surfaces share a point,
          // two of the lines meet in one point near it (else all three
          // normals (a, b) are parallel there and the gradients in (x, y, q)
          // have rank <= 2), the third passes through it for every nearby t,
          // and the three surfaces share the curve (x(t), y(t), phi(t)) whose
          // tangent (with dq/dt > 0) is orthogonal to all three gradients:
          // rank <= 2 again. A C-vertex has three contacts with independent
          // gradients; their det is not identically zero and vanishes at it
          // (the rows (a, b, c) are orthogonal to (x, y, 1)), so it is found
          // from that triple.
          if (pzero(det)) continue;
          ++st.nonzero;
          triple({i, j, k}, det, st);
        }
      }
    std::vector<Found> out;
    for (Group& g : groups_)
      for (Found& f : g.found) {
        st.points++;
        if (f.c_vertex) out.push_back(std::move(f));
      }
    st.c_vertices = out.size();
    st.seconds = seconds_since(t0);
    return out;
  }

 private:
  // The points found at one orientation, with their coordinates in Q(theta).
  struct Group {
    OrientationValue at;
    std::shared_ptr<const AlgebraicReal> theta;  // irrational t only
    std::vector<Found> found;
    std::vector<std::pair<RootNumber, RootNumber>> xy;
  };

  std::vector<AlgebraicReal> finite_roots(const Poly& det) const {
    if (no_finite_) return {};
    if (lo_ && hi_) return AlgebraicReal::real_roots_in(det, *lo_, *hi_);
    std::vector<AlgebraicReal> r = AlgebraicReal::real_roots(det);
    if (lo_) std::erase_if(r, [&](const AlgebraicReal& x) { return x.compare(*lo_) < 0; });
    return r;
  }

  void triple(const std::array<int, 3>& ids, const Poly& det, BruteStats& st) {
    for (const AlgebraicReal& r : finite_roots(det)) {
      ++st.roots;
      finite_root(ids, r, st);
    }
    if (infinity_ && sgn(coefficient(det, 6)) == 0) {
      ++st.roots;
      infinite_root(ids, st);
    }
  }

  void finite_root(const std::array<int, 3>& ids, const AlgebraicReal& r, BruteStats& st) {
    const Signs at(r);
    Found f;
    bool found = false;
    for (auto [p, q] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 2}}) {
      const LineT &lp = surf_[ids[p]], &lq = surf_[ids[q]];
      Poly d = psub(pmul(lp.a, lq.b), pmul(lq.a, lp.b));
      if (at.sign(d) == 0) continue;
      f.nx = psub(pmul(lp.b, lq.c), pmul(lq.b, lp.c));
      f.ny = psub(pmul(lq.a, lp.c), pmul(lp.a, lq.c));
      f.d = std::move(d);
      found = true;
      break;
    }
    if (!found) return;  // three parallel lines: no single common point
    const int sd = at.sign(f.d);
    const Iv nx = at.enclose(f.nx), ny = at.enclose(f.ny), d = at.enclose(f.d);
    for (int id : ids) {
      // along / length2 in [0, 1], with (1 + t^2) d along = P = A nx + B ny + C d
      // and (1 + t^2) d length2 = L: sign(along) = sign(P) sign(d), etc.
      const LineT& a = along_[id];
      const Iv Pi = at.enclose(a.a) * nx + at.enclose(a.b) * ny + at.enclose(a.c) * d;
      const Iv Li = at.enclose(Poly{1, 0, 1}) * d * to_iv(m_.contacts()[id].length2);
      std::optional<Poly> P;
      auto exact_P = [&]() -> const Poly& {
        if (!P) P = padd(padd(pmul(a.a, f.nx), pmul(a.b, f.ny)), pmul(a.c, f.d));
        return *P;
      };
      if (at.sign(Pi, exact_P) * sd < 0) return;
      auto exact_PL = [&]() {
        return psub(exact_P(), pscale(pmul(Poly{1, 0, 1}, f.d), m_.contacts()[id].length2));
      };
      if (at.sign(Pi - Li, exact_PL) * sd > 0) return;
    }
    // The point is on the three lines: (1 + t^2) d F = 0 (a self-check of
    // Cramer's rule; identically zero for the two lines it used).
    for (int id : ids) {
      const LineT& l = surf_[id];
      const Poly fv = padd(padd(pmul(l.a, f.nx), pmul(l.b, f.ny)), pmul(l.c, f.d));
      if (!pzero(fv)) {
        EXPECT_EQ(r.sign_at(fv), 0) << "the point is not on the line of " << m_.contacts()[id].name;
      }
    }
    ++st.on_patches;
    f.at = {false, r};
    f.t = r.rational_value();
    f.triple = ids;
    add(std::move(f));
  }

  void infinite_root(const std::array<int, 3>& ids, BruteStats& st) {
    std::array<std::array<Rational, 3>, 3> row;
    for (int k = 0; k < 3; ++k) row[k] = at_infinity(surf_[ids[k]]);
    Found f;
    bool found = false;
    for (auto [p, q] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 2}}) {
      const auto &lp = row[p], &lq = row[q];
      const Rational d = lp[0] * lq[1] - lq[0] * lp[1];
      if (sgn(d) == 0) continue;
      f.nx = {Rational((lp[1] * lq[2] - lq[1] * lp[2]) / d)};
      f.ny = {Rational((lq[0] * lp[2] - lp[0] * lq[2]) / d)};
      f.d = {Rational(1)};
      found = true;
      break;
    }
    if (!found) return;
    const Rational &x = f.nx[0], &y = f.ny[0];
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(sgn(row[k][0] * x + row[k][1] * y + row[k][2]), 0);
      const auto a = at_infinity(along_[ids[k]]);
      const Rational v = a[0] * x + a[1] * y + a[2];
      if (sgn(v) < 0 || v > m_.contacts()[ids[k]].length2) return;
    }
    ++st.on_patches;
    f.at = OrientationValue::at_infinity();
    f.triple = ids;
    add(std::move(f));
  }

  // Classifies a new point (once per distinct (t, x, y)).
  void add(Found f) {
    auto it = std::lower_bound(groups_.begin(), groups_.end(), f.at,
                               [](const Group& g, const OrientationValue& v) { return g.at < v; });
    if (it == groups_.end() || compare(it->at, f.at) != 0) {
      Group g;
      g.at = f.at;
      if (!f.at.infinite && !f.t) g.theta = std::make_shared<const AlgebraicReal>(f.at.t);
      it = groups_.insert(it, std::move(g));
    }
    Group& g = *it;
    auto xy = coordinates(f, g.theta);
    for (const auto& [x, y] : g.xy)
      if ((x - xy.first).sign() == 0 && (y - xy.second).sign() == 0) return;
    Classification c;
    if (f.at.infinite) {
      c = classify<ExactPolicy>(m_, f.nx[0], f.ny[0], Orientation::infinity());
    } else if (f.t) {
      c = classify<ExactPolicy>(m_, *xy.first.rational_value(), *xy.second.rational_value(),
                                Orientation::from_t(*f.t));
    } else {
      c = classify_at_root(m_, xy.first, xy.second, g.theta);
    }
    f.c_vertex = c.kind == ConfigClass::Contact && c.order == 3;
    f.order = c.order;
    f.contacts = std::move(c.contacts);
    if (f.c_vertex) {
      // The triple's three contacts are among them (all three occur there).
      for (int id : f.triple)
        EXPECT_NE(std::find(f.contacts.begin(), f.contacts.end(), id), f.contacts.end())
            << m_.contacts()[id].name;
    }
    g.found.push_back(std::move(f));
    g.xy.push_back(std::move(xy));
  }

  const ContactModel& m_;
  std::vector<LineT> surf_, along_;
  std::vector<Features> feat_;
  bool no_finite_ = false, infinity_ = true;
  std::optional<Rational> lo_, hi_;
  std::vector<Group> groups_;  // sorted by orientation
};

// ---- The topology's C-vertices --------------------------------------------------------

struct TopoVertex {
  int state = 0, event = 0;
  std::vector<int> contacts;
  int order = 0;
  OrientationValue at;
  std::shared_ptr<const AlgebraicReal> theta;  // irrational event only
  RootNumber x, y;
};

inline TopoVertex topo_vertex(const Sweep& sw, const PrimaryState& s) {
  TopoVertex v;
  v.state = s.id;
  v.event = s.event;
  v.contacts = s.contacts;
  v.order = s.order;
  const EventSlice& e = sw.events[s.event];
  v.at = e.event.at;
  if (e.rational) {
    const auto& p = e.rational->vertices.at(s.element).at;
    v.x = RootNumber(p.x);
    v.y = RootNumber(p.y);
  } else {
    v.theta = e.algebraic->root;
    const auto& p = e.algebraic->vertices.at(s.element).at;
    v.x = p.x;
    v.y = p.y;
  }
  return v;
}

inline bool same_point(const Found& f, const TopoVertex& v) {
  if (compare(f.at, v.at) != 0) return false;
  if (!f.at.infinite && !f.t && !v.theta) return false;  // cannot be: equal orientations
  const auto [x, y] = coordinates(f, v.theta);
  return (x - v.x).sign() == 0 && (y - v.y).sign() == 0;
}

inline std::string names(const ContactModel& m, const std::vector<int>& ids) {
  std::string s = "{";
  for (std::size_t k = 0; k < ids.size(); ++k) {
    if (k > 0) s += ", ";
    s += m.contacts()[ids[k]].name;
  }
  s += "}";
  return s;
}
inline std::string describe(const ContactModel& m, const Found& f) {
  std::ostringstream o;
  const auto [x, y] =
      coordinates(f, f.at.infinite || f.t ? nullptr : std::make_shared<AlgebraicReal>(f.at.t));
  o << names(m, f.contacts) << " (order " << f.order << ") at t = " << f.at.to_string(20)
    << ", (x, y) = (" << x.to_decimal(20) << ", " << y.to_decimal(20) << "), from the triple "
    << names(m, {f.triple.begin(), f.triple.end()});
  return o.str();
}
inline std::string describe(const ContactModel& m, const TopoVertex& v) {
  std::ostringstream o;
  o << "state " << v.state << " " << names(m, v.contacts) << " (order " << v.order << ") at event "
    << v.event << ", t = " << v.at.to_string(20) << ", (x, y) = (" << v.x.to_decimal(20) << ", "
    << v.y.to_decimal(20) << ")";
  return o.str();
}

}  // namespace fineplan::testing_support::brute
