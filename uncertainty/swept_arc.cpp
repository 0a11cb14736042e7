#include "uncertainty/swept_arc.h"

#include "backend/interval.h"
#include "kernel/certified.h"
#include "kernel/predicate.h"

#include <cmath>

namespace fineplan {

Turn Turn::of(const Orientation& phi) {
  return {Rational(phi.u()), Rational(phi.w())};
}

Rational Turn::cos() const {
  return (w * w - u * u) / (w * w + u * u);
}
Rational Turn::sin() const {
  return 2 * u * w / (w * w + u * u);
}
Turn Turn::turned(const Rational& tau) const {
  return {u + tau * w, w - tau * u};
}
Point2 Turn::apply(const Point2& v) const {
  Rational c = cos(), s = sin();
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}
Point2 Turn::direction() const {
  return {w * w - u * u, 2 * u * w};
}
double Turn::radians() const {
  return 2 * std::atan2(u.get_d(), w.get_d());
}

// Why the candidates suffice. f(theta) = dist^2(z(theta), S), z = c + R(theta) v
// on the circle of radius rho = |v| about c, S the segment: the squared
// distance to a convex set is C^1 with gradient 2 (z - pi(z)), pi the nearest
// point, so on the closed arc f is least at an end or where
// (z - pi(z)) . z' = 0, z' perpendicular to z - c. Then z - pi(z) = 0 (the
// circle meets S: candidate 4), or z - pi(z) is parallel to z - c: pi(z) an
// end s of S puts z on the line through c and s (candidate 2), pi(z) inside S
// makes z - pi(z) normal to S, so z - c = ±rho n/|n| (candidate 3, where
// pi(z) inside S means that the projection of c falls inside S). Each test is
// sound on its own (it exhibits a point within r), so the disjunction is exact.
//
// The same code runs twice: first with CGAL's interval numbers (every sign
// must be certain, else Uncertain is thrown), then, only when a sign was
// uncertain, with rationals (predicate "swept_arc.arc_within").
namespace {

struct Uncertain {};

int sgn_of(const Rational& q) {
  return sign(q);
}
int sgn_of(double q) {
  return (q > 0) - (q < 0);
}
int sgn_of(const Interval& q) {
  auto s = certain_sign(q);
  if (!s) throw Uncertain{};
  return *s;
}

template <class NT>
struct V2 {
  NT x, y;
};
// On V2<NT> and on Point2 alike.
template <class V>
V vsub(const V& a, const V& b) {
  return {a.x - b.x, a.y - b.y};
}
template <class V>
auto vcross(const V& a, const V& b) {
  return decltype(a.x)(a.x * b.y - a.y * b.x);
}
template <class V>
auto vdot(const V& a, const V& b) {
  return decltype(a.x)(a.x * b.x + a.y * b.y);
}

template <class NT>
int sign_sqrt(const NT& a, const NT& b, const NT& d) {
  int sa = sgn_of(a), sb = sgn_of(b);
  if (sb == 0 || sgn_of(d) == 0) return sa;
  if (sa == 0 || sa == sb) return sb;
  int c = sgn_of(NT(a * a - b * b * d));
  if (c == 0) return 0;
  return c > 0 ? sa : sb;
}

// The half of the circle, counted counter-clockwise from d1, that w lies in:
// 0 for angles in [0, pi), 1 for [pi, 2 pi).
template <class V>
int half_of(const V& d1, const V& w) {
  int cr = sgn_of(vcross(d1, w)), dt = sgn_of(vdot(d1, w));
  return (cr > 0 || (cr == 0 && dt > 0)) ? 0 : 1;
}

// Is w in the counter-clockwise arc from d1 to d2, given w's signs against d1
// and d2 and the half d2 lies in: w's half first, then, in the same half,
// whether w is at or before d2.
bool in_arc(int cross_d1_w, int dot_d1_w, int cross_w_d2, int half2) {
  int hw = (cross_d1_w > 0 || (cross_d1_w == 0 && dot_d1_w > 0)) ? 0 : 1;
  if (hw != half2) return hw < half2;
  return cross_w_d2 >= 0;
}

template <class NT>
NT dist2_seg(const V2<NT>& q, const V2<NT>& s1, const V2<NT>& s2) {
  V2<NT> g = vsub(s2, s1), d = vsub(q, s1);
  NT gg = vdot(g, g), lam = vdot(d, g);
  if (sgn_of(gg) == 0 || sgn_of(lam) <= 0) return vdot(d, d);
  if (sgn_of(NT(lam - gg)) >= 0) {
    V2<NT> e = vsub(q, s2);
    return vdot(e, e);
  }
  NT c = vcross(g, d);
  return c * c / gg;
}

// The arc's end directions d1 = R(from) v, d2 = R(to) v (exact or enclosed).
template <class NT>
bool arc_within_t(const V2<NT>& c, const V2<NT>& v, bool whole, const V2<NT>& d1, const V2<NT>& d2,
                  const V2<NT>& s1, const V2<NT>& s2, const NT& r) {
  const NT r2 = r * r;
  const NT P = vdot(v, v);
  const int half2 = whole ? 0 : half_of(d1, d2);
  auto in_range = [&](const V2<NT>& w) {
    if (whole) return true;
    return in_arc(sgn_of(vcross(d1, w)), sgn_of(vdot(d1, w)), sgn_of(vcross(w, d2)), half2);
  };
  // 1. The ends of the arc (the whole circle has none).
  if (!whole) {
    if (sgn_of(NT(dist2_seg(V2<NT>{c.x + d1.x, c.y + d1.y}, s1, s2) - r2)) <= 0) return true;
    if (sgn_of(NT(dist2_seg(V2<NT>{c.x + d2.x, c.y + d2.y}, s1, s2) - r2)) <= 0) return true;
  }
  if (sgn_of(P) == 0) return sgn_of(NT(dist2_seg(c, s1, s2) - r2)) <= 0;
  // 2. The points of the circle nearest to and farthest from each end s.
  for (const V2<NT>* s : {&s1, &s2}) {
    V2<NT> d = vsub(*s, c);
    NT D = vdot(d, d);
    if (sgn_of(D) == 0) {
      if (sgn_of(NT(P - r2)) <= 0) return true;
      continue;
    }
    // Nearest: |z - s| = |sqrt(D) - sqrt(P)| <= r  <=>  D + P - r^2 <= 2 sqrt(DP).
    if (in_range(d)) {
      NT X = D + P - r2;
      if (sgn_of(X) <= 0 || sgn_of(NT(X * X - 4 * D * P)) <= 0) return true;
    }
    // Farthest: sqrt(D) + sqrt(P) <= r.
    if (in_range(V2<NT>{-d.x, -d.y})) {
      NT X = r2 - D - P;
      if (sgn_of(X) >= 0 && sgn_of(NT(X * X - 4 * D * P)) >= 0) return true;
    }
  }
  // 3. Where the tangent of the circle is parallel to the segment.
  V2<NT> g = vsub(s2, s1);
  NT gg = vdot(g, g);
  if (sgn_of(gg) == 0) return false;  // a point: candidate 2 covered it
  NT lam = vdot(vsub(c, s1), g);
  if (sgn_of(lam) >= 0 && sgn_of(NT(lam - gg)) <= 0) {
    V2<NT> n{g.y, -g.x};
    NT m = vdot(n, vsub(c, s1)), Q = P * gg, W = r2 * gg;
    for (int sigma : {1, -1}) {
      if (!in_range(V2<NT>{sigma * n.x, sigma * n.y})) continue;
      // (m + sigma sqrt(Q))^2 <= W  <=>  m^2 + Q - W + 2 sigma m sqrt(Q) <= 0.
      if (sign_sqrt(NT(m * m + Q - W), NT(2 * sigma * m), Q) <= 0) return true;
    }
  }
  // 4. Where the circle meets the segment: s1 + lam g with gg lam^2 + B lam + C = 0.
  V2<NT> e = vsub(s1, c);
  NT B = 2 * vdot(g, e), C = vdot(e, e) - P;
  NT disc = B * B - 4 * gg * C;
  if (sgn_of(disc) < 0) return false;
  for (int sigma : {1, -1}) {
    // lam = (-B + sigma sqrt(disc)) / (2 gg) in [0, 1].
    if (sign_sqrt(NT(-B), NT(sigma), disc) < 0) continue;
    if (sign_sqrt(NT(2 * gg + B), NT(-sigma), disc) < 0) continue;
    if (whole) return true;
    // z - c = e + lam g = base + root sqrt(disc).
    NT k0 = -B / (2 * gg), k1 = NT(sigma) / (2 * gg);
    V2<NT> base{e.x + k0 * g.x, e.y + k0 * g.y}, root{k1 * g.x, k1 * g.y};
    int c1 = sign_sqrt(vcross(d1, base), vcross(d1, root), disc);
    int o1 = sign_sqrt(vdot(d1, base), vdot(d1, root), disc);
    int c2 = -sign_sqrt(vcross(d2, base), vcross(d2, root), disc);  // cross(w, d2)
    if (in_arc(c1, o1, c2, half2)) return true;
  }
  return false;
}

V2<Rational> exact_v(const Point2& p) {
  return {p.x, p.y};
}
V2<Interval> interval_v(const Point2& p) {
  return {to_interval(p.x), to_interval(p.y)};
}
// R(u:w) v enclosed: ((w^2 - u^2) v + 2uw Jv) / (w^2 + u^2).
V2<Interval> interval_turn(const Turn& t, const V2<Interval>& v) {
  Interval u = to_interval(t.u), w = to_interval(t.w);
  Interval n = w * w + u * u, c = (w * w - u * u) / n, s = 2 * u * w / n;
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

}  // namespace

bool turn_in(const TurnRange& range, const Turn& t) {
  if (range.whole) return true;
  return direction_in_arc(range.from.direction(), range.to.direction(), t.direction());
}

bool ranges_overlap(const TurnRange& a, const TurnRange& b) {
  if (a.whole || b.whole) return true;
  return turn_in(a, b.from) || turn_in(b, a.from);
}

int sign_plus_sqrt(const Rational& a, const Rational& b, const Rational& d) {
  return sign_sqrt<Rational>(a, b, d);
}

bool direction_in_arc(const Point2& d1, const Point2& d2, const Point2& w) {
  return in_arc(sign(vcross(d1, w)), sign(vdot(d1, w)), sign(vcross(w, d2)), half_of(d1, d2));
}

Rational distance2_to_segment(const Point2& q, const Point2& s1, const Point2& s2) {
  return dist2_seg(exact_v(q), exact_v(s1), exact_v(s2));
}

RationalBounds degrees_bounds(const Turn& t, const Rational& slack) {
  const Point2 d = t.direction();
  if (sign(d.y) == 0 && sign(d.x) > 0) return {Rational(0), Rational(0)};
  return atan2_degrees_bounds(d.y, d.x, slack);
}

bool arc_within(const Point2& c, const Point2& v, const TurnRange& range, const Point2& s1,
                const Point2& s2, const Rational& r) {
  static thread_local PredicateStats stats("swept_arc.arc_within");
  return filtered(
      stats,
      [&]() -> std::optional<bool> {
        ProtectRounding guard;
        try {
          V2<Interval> iv = interval_v(v);
          V2<Interval> d1 = range.whole ? iv : interval_turn(range.from, iv);
          V2<Interval> d2 = range.whole ? iv : interval_turn(range.to, iv);
          return arc_within_t<Interval>(interval_v(c), iv, range.whole, d1, d2, interval_v(s1),
                                        interval_v(s2), to_interval(r));
        } catch (const Uncertain&) {
          return std::nullopt;
        } catch (const CGAL::Uncertain_conversion_exception&) {
          return std::nullopt;
        }
      },
      [&]() {
        Point2 d1 = range.whole ? v : range.from.apply(v), d2 = range.whole ? v : range.to.apply(v);
        return arc_within_t<Rational>(exact_v(c), exact_v(v), range.whole, exact_v(d1), exact_v(d2),
                                      exact_v(s1), exact_v(s2), r);
      });
}

bool arc_within_double(DoublePoint c, DoublePoint v, double from, double to, bool whole,
                       DoublePoint s1, DoublePoint s2, double r) {
  auto turn = [&](double th) {
    return V2<double>{std::cos(th) * v.x - std::sin(th) * v.y,
                      std::sin(th) * v.x + std::cos(th) * v.y};
  };
  return arc_within_t<double>({c.x, c.y}, {v.x, v.y}, whole, turn(from), turn(to), {s1.x, s1.y},
                              {s2.x, s2.y}, r);
}

bool segments_meet(const Point2& a1, const Point2& a2, const Point2& b1, const Point2& b2) {
  auto orient = [](const Point2& p, const Point2& q, const Point2& r) {
    return sign(vcross(vsub(q, p), vsub(r, p)));
  };
  auto on = [](const Point2& p, const Point2& q, const Point2& r) {  // r on [p, q], collinear
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  int o1 = orient(a1, a2, b1), o2 = orient(a1, a2, b2), o3 = orient(b1, b2, a1),
      o4 = orient(b1, b2, a2);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  if (o1 == 0 && on(a1, a2, b1)) return true;
  if (o2 == 0 && on(a1, a2, b2)) return true;
  if (o3 == 0 && on(b1, b2, a1)) return true;
  if (o4 == 0 && on(b1, b2, a2)) return true;
  return false;
}

bool turning_segment_within(const Point2& a1, const Point2& a2, const TurnRange& range,
                            const Point2& b1, const Point2& b2, const Rational& r) {
  const Point2 origin{Rational(0), Rational(0)};
  if (arc_within(origin, a1, range, b1, b2, r) || arc_within(origin, a2, range, b1, b2, r))
    return true;
  TurnRange back{range.to.inverse(), range.from.inverse(), range.whole};
  if (arc_within(origin, b1, back, a1, a2, r) || arc_within(origin, b2, back, a1, a2, r))
    return true;
  Turn at = range.whole ? Turn{} : range.from;
  return segments_meet(at.apply(a1), at.apply(a2), b1, b2);
}

}  // namespace fineplan
