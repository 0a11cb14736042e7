// Numerical, independent references for the envelope checks (header-only):
// the least distance of a turning point to a segment by dense sampling and
// golden-section refinement in long double, and the tightness check of the
// envelope cuts built on it. The envelope code decides these exactly by
// another route (uncertainty/swept_arc.h); these are what it is checked
// against.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "uncertainty/envelope.h"
#include "uncertainty/swept_arc.h"

namespace fineplan::testing_support {

inline long double seg_dist(long double px, long double py, long double ax, long double ay,
                            long double bx, long double by) {
  long double gx = bx - ax, gy = by - ay, dx = px - ax, dy = py - ay;
  long double gg = gx * gx + gy * gy;
  long double lam = gg > 0 ? (dx * gx + dy * gy) / gg : 0;
  lam = std::clamp(lam, 0.0L, 1.0L);
  long double ex = dx - lam * gx, ey = dy - lam * gy;
  return std::sqrt(ex * ex + ey * ey);
}

// min over theta in [t0, t1] of dist(c + R(theta) v, seg), sampled and refined.
inline long double min_distance(const Point2& c, const Point2& v, long double t0, long double t1,
                                const Point2& s1, const Point2& s2) {
  const long double cx = c.x.get_d(), cy = c.y.get_d(), vx = v.x.get_d(), vy = v.y.get_d();
  const long double ax = s1.x.get_d(), ay = s1.y.get_d(), bx = s2.x.get_d(), by = s2.y.get_d();
  auto f = [&](long double th) {
    long double x = cx + std::cos(th) * vx - std::sin(th) * vy;
    long double y = cy + std::sin(th) * vx + std::cos(th) * vy;
    return seg_dist(x, y, ax, ay, bx, by);
  };
  const int n = 4000;
  long double best = f(t0), best_t = t0;
  for (int k = 0; k <= n; ++k) {
    long double th = t0 + (t1 - t0) * k / n;
    long double d = f(th);
    if (d < best) best = d, best_t = th;
  }
  long double lo = std::max(t0, best_t - (t1 - t0) / n), hi = std::min(t1, best_t + (t1 - t0) / n);
  for (int it = 0; it < 200; ++it) {
    long double m1 = lo + (hi - lo) * 0.381966L, m2 = hi - (hi - lo) * 0.381966L;
    if (f(m1) < f(m2))
      hi = m2;
    else
      lo = m1;
  }
  return std::min(best, f((lo + hi) / 2));
}

inline long double turn_angle(const Turn& t) {
  return 2 *
         std::atan2(static_cast<long double>(t.u.get_d()), static_cast<long double>(t.w.get_d()));
}

struct Tightness {
  int checked = 0;          // boundary points found
  int inside_too_far = 0;   // just inside, but no witness within r + slack
  int outside_witness = 0;  // 1e-6 mm further out, yet a witness within r
};

// Tightness of every cut of `env`: points of its boundary, found by exact
// bisection (cut_contains) along random rays from a point of the nominal
// patch, are realizable — the least distance over the arc and the edge, found
// numerically, is within r + slack, i.e. deviations within the bounds
// (|delta| <= E, the vertex's and the edge point's discs) put the contact
// there — and points 1e-6 mm further out are not (their least distance
// exceeds r). `reach`: a distance beyond every cut from any patch point.
inline Tightness check_tightness(const ContactModel& model, const Envelopes& env, double reach,
                                 unsigned long seed, int rays = 3) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ang(0, 2 * std::numbers::pi), unit(0, 1);
  Tightness out;
  auto at = [](const Polygon& p, int i) {
    return p[static_cast<std::size_t>(i % static_cast<int>(p.size()))];
  };
  for (const ContactEnvelope& e : env.contacts) {
    const BasicContact& c = model.contacts()[static_cast<std::size_t>(e.contact)];
    const Polygon& A = model.task().statics[static_cast<std::size_t>(c.object)].vertices;
    const Polygon& B = model.task().moving.vertices;
    for (Rational t : {Rational(0), Rational(1, 9)}) {
      Turn turn = Turn::from_t(t);
      TurnRange theta = arc_at(e, turn);
      long double t0 = turn_angle(theta.from), t1 = turn_angle(theta.to);
      if (t1 < t0) t1 += 2 * std::numbers::pi;
      Rational k(static_cast<long>(unit(rng) * 64), 64);
      k.canonicalize();
      Point2 p0;
      std::function<long double(double, double)> least;
      if (c.type == ContactType::VertexOnEdge) {
        Point2 a1 = at(A, c.fixed), a2 = at(A, c.fixed + 1), b = at(B, c.moving);
        Point2 rb = turn.apply(b);
        p0 = {a1.x + k * (a2.x - a1.x) - rb.x, a1.y + k * (a2.y - a1.y) - rb.y};
        least = [=](double x, double y) {
          return min_distance(Point2{Rational(x), Rational(y)}, b, t0, t1, a1, a2);
        };
      } else {
        Point2 a = at(A, c.fixed), b1 = at(B, c.moving), b2 = at(B, c.moving + 1);
        Point2 rb = turn.apply(Point2{b1.x + k * (b2.x - b1.x), b1.y + k * (b2.y - b1.y)});
        p0 = {a.x - rb.x, a.y - rb.y};
        least = [=](double x, double y) {
          return min_distance(Point2{Rational(0), Rational(0)},
                              Point2{a.x - Rational(x), a.y - Rational(y)}, -t1, -t0, b1, b2);
        };
      }
      if (!cut_contains(model, e, p0, theta)) {
        ++out.inside_too_far;  // the nominal patch must be inside
        continue;
      }
      for (int j = 0; j < rays; ++j) {
        double a = ang(rng);
        Rational dx(std::cos(a)), dy(std::sin(a));
        Rational lo(0), hi(reach);
        if (cut_contains(model, e, {p0.x + hi * dx, p0.y + hi * dy}, theta)) continue;
        while (hi - lo > Rational(1, 1 << 30)) {
          Rational m = (lo + hi) / 2;
          (cut_contains(model, e, {p0.x + m * dx, p0.y + m * dy}, theta) ? lo : hi) = m;
        }
        const double r = e.r.get_d(), sl = e.slack.get_d();
        double xin = Rational(p0.x + lo * dx).get_d(), yin = Rational(p0.y + lo * dy).get_d();
        out.inside_too_far += least(xin, yin) > r + sl + 1e-8;
        Rational beyond = hi + Rational(1, 1000000);
        double xo = Rational(p0.x + beyond * dx).get_d(), yo = Rational(p0.y + beyond * dy).get_d();
        out.outside_witness += least(xo, yo) <= r - 1e-8;
        ++out.checked;
      }
    }
  }
  return out;
}

}  // namespace fineplan::testing_support
