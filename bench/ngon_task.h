// The generated tasks of the benchmarks (header-only): a convex moving n-gon
// with exact rational vertices against a notched static block.
#pragma once

#include <cmath>
#include <numbers>
#include <string>

#include "kernel/geometry.h"
#include "kernel/rational.h"

namespace fineplan::bench {

// A convex n-gon with rational vertices on the circle of radius `radius`:
// ((1 - s^2) / (1 + s^2), 2 s / (1 + s^2)) * radius with s a rational near
// tan(theta_k / 2), theta_k = pi (2k + 1) / n (never pi for even n, so s is
// finite). The angles increase with k, so the polygon is convex and CCW.
inline Polygon rational_ngon(int n, long radius) {
  constexpr long D = 1000;
  Polygon out;
  for (int k = 0; k < n; ++k) {
    const double theta = std::numbers::pi * (2 * k + 1) / n;
    const Rational s(static_cast<long>(std::lround(std::tan(theta / 2) * D)), D);
    const Rational s2 = s * s;
    Rational x = radius * (1 - s2) / (1 + s2), y = 2 * radius * s / (1 + s2);
    x.canonicalize();
    y.canonicalize();
    out.push_back({x, y});
  }
  return out;
}

// Vertices of the moving n-gon of the gonN tasks: radius 20.
inline Polygon moving_ngon(int n) {
  return rational_ngon(n, 20);
}

// A 160 x 50 block whose top (y = 0) has a 44 mm wide, 30 mm deep
// rectangular notch, counter-clockwise.
inline Polygon notch_block() {
  const int v[8][2] = {{-80, -50}, {80, -50},  {80, 0},  {22, 0},
                       {22, -30},  {-22, -30}, {-22, 0}, {-80, 0}};
  Polygon out;
  for (const auto& p : v) out.push_back({Rational(p[0]), Rational(p[1])});
  return out;
}

// [[x, y], ...] with exact rational strings.
inline std::string polygon_yaml(const Polygon& p) {
  std::string s = "[";
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (i) s += ", ";
    s += "[";
    s += to_string(p[i].x);
    s += ", ";
    s += to_string(p[i].y);
    s += "]";
  }
  return s + "]";
}

}  // namespace fineplan::bench
