#include "cspace/c_surface.h"

#include "backend/interval.h"

#include <algorithm>
#include <cmath>

namespace fineplan {
namespace {

Rational dot(const Point2& u, const Point2& v) {
  return u.x * v.x + u.y * v.y;
}
Point2 sub(const Point2& u, const Point2& v) {
  return {u.x - v.x, u.y - v.y};
}
// J v: v rotated by +90 degrees, so that R(phi) v = cos v + sin J v.
Point2 perp(const Point2& v) {
  return {-v.y, v.x};
}

// n . (p + R b - a): the shared shape of both type-1 functions.
TrigAffine<Rational> moved_vertex_against(const Point2& n, const Point2& b, const Point2& a) {
  TrigAffine<Rational> f;
  f.ax = {n.x, 0, 0};
  f.ay = {n.y, 0, 0};
  f.b = {-dot(n, a), dot(n, b), dot(n, perp(b))};
  return f;
}

// (R n) . (a - p - R b1) = (R n) . (a - p) - n . b1: the shape of both type-2
// functions.
TrigAffine<Rational> static_vertex_against(const Point2& n, const Point2& b1, const Point2& a) {
  const Point2 jn = perp(n);
  TrigAffine<Rational> f;
  f.ax = {0, -n.x, -jn.x};
  f.ay = {0, -n.y, -jn.y};
  f.b = {-dot(n, b1), dot(n, a), dot(jn, a)};
  return f;
}

template <class To>
TrigAffine<To> convert(const TrigAffine<Rational>& f, To (*conv)(const Rational&)) {
  TrigAffine<To> g;
  for (int i = 0; i < 3; ++i) {
    g.ax[i] = conv(f.ax[i]);
    g.ay[i] = conv(f.ay[i]);
    g.b[i] = conv(f.b[i]);
  }
  return g;
}

double to_double(const Rational& q) {
  return q.get_d();
}

}  // namespace

CForm CForm::from_exact(const TrigAffine<Rational>& f) {
  CForm out{f, convert<double>(f, &to_double)};
  out.filterable = true;
  auto mag = [&out](const std::array<Rational, 3>& v) {
    // Upper bounds of |coefficient| (interval sups), summed and rounded up.
    ProtectRounding protect;
    Interval m(0);
    for (const Rational& q : v) {
      const Interval i = to_interval(q);
      const double bound = std::max(std::fabs(i.inf()), std::fabs(i.sup()));
      m += Interval(bound, bound);  // the pair form: bound may be inf
      if (!within_relative_bound(q, q.get_d())) out.filterable = false;
    }
    return m.sup();
  };
  out.mag_x = mag(f.ax);
  out.mag_y = mag(f.ay);
  out.mag_b = mag(f.b);
  if (!std::isfinite(out.mag_x + out.mag_y + out.mag_b)) out.filterable = false;
  return out;
}

CForm CForm::negated() const {
  TrigAffine<Rational> g = exact;
  for (int i = 0; i < 3; ++i) {
    g.ax[i] = -g.ax[i];
    g.ay[i] = -g.ay[i];
    g.b[i] = -g.b[i];
  }
  return from_exact(g);
}

TrigAffine<Rational> type1_surface(const Point2& b, const Point2& a1, const Point2& a2) {
  const Point2 d = sub(a2, a1);
  return moved_vertex_against({d.y, -d.x}, b, a1);
}

TrigAffine<Rational> type1_along(const Point2& b, const Point2& a1, const Point2& a2) {
  return moved_vertex_against(sub(a2, a1), b, a1);
}

TrigAffine<Rational> type2_surface(const Point2& b1, const Point2& b2, const Point2& a) {
  const Point2 g = sub(b2, b1);
  return static_vertex_against({g.y, -g.x}, b1, a);
}

TrigAffine<Rational> type2_along(const Point2& b1, const Point2& b2, const Point2& a) {
  return static_vertex_against(sub(b2, b1), b1, a);
}

}  // namespace fineplan
