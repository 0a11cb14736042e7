#include "planner/forward.h"

#include <algorithm>
#include <cstddef>

#include "kernel/certified.h"

namespace fineplan {
namespace {

using Index = std::size_t;
using Interval = std::array<Rational, 2>;

// The largest product a b over a in [a0, a1], b in [b0, b1].
Rational max_product(const Interval& a, const Interval& b) {
  return std::max({a[0] * b[0], a[0] * b[1], a[1] * b[0], a[1] * b[1]});
}

}  // namespace

Rational speed_bound(const Vec3& t) {
  const Rational tt = t[0] * t[0] + t[1] * t[1] + t[2] * t[2];
  const RationalBounds b = sqrt_bounds(tt, Rational(1, 1000000));
  return simplest_rational(b.hi, b.hi + Rational(1, 1000000));
}

VelocityBox velocity_box(const Vec3& t, const VelocityUncertainty& p) {
  const Rational n = speed_bound(t);
  const std::array<Rational, 3> rel{p.p_x, p.p_y, p.p_q};
  VelocityBox v;
  for (Index i = 0; i < 3; ++i) v[i] = {t[i] - rel[i] * n, t[i] + rel[i] * n};
  return v;
}

std::optional<ConfigBox> reach_box(const ConfigBox& from, const ConfigBox& to,
                                   const VelocityBox& v) {
  std::array<Interval, 3> d;
  std::array<Rational, 3> most;
  Rational total(0);
  ConfigBox out = to;
  for (Index i = 0; i < 3; ++i) {
    d[i] = {out.lo[i] - from.hi[i], out.hi[i] - from.lo[i]};
    most[i] = max_product(v[i], d[i]);
    total += most[i];
  }
  if (sgn(total) < 0) return std::nullopt;  // <V, c - p> < 0 everywhere
  for (Index k = 0; k < 3; ++k) {
    const Rational others = total - most[k];  // max of sum_{i != k} V_i d_i
    if (sgn(v[k][0]) > 0) {
      // V_k d_k >= -others with V_k in [v0, v1], v0 > 0.
      const Rational dmin = sgn(others) >= 0 ? -others / v[k][0] : -others / v[k][1];
      out.lo[k] = std::max(out.lo[k], Rational(from.lo[k] + dmin));
    } else if (sgn(v[k][1]) < 0) {
      // -|V_k| d_k >= -others: d_k <= others / |V_k|, |V_k| in [-v1, -v0].
      const Rational dmax = sgn(others) >= 0 ? others / -v[k][1] : others / -v[k][0];
      out.hi[k] = std::min(out.hi[k], Rational(from.hi[k] + dmax));
    }
    if (out.hi[k] < out.lo[k]) return std::nullopt;
  }
  return out;
}

}  // namespace fineplan
