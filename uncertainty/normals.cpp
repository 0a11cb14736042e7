#include "uncertainty/normals.h"

#include <cstddef>
#include <stdexcept>

namespace fineplan {

NormalBound normal_bound(const Polygon& polygon, int edge, const Rational& eps,
                         const Rational& slack) {
  const auto n = static_cast<int>(polygon.size());
  if (edge < 0 || edge >= n) throw std::out_of_range("normal_bound: no such edge");
  const Point2& a = polygon[static_cast<std::size_t>(edge)];
  const Point2& b = polygon[static_cast<std::size_t>((edge + 1) % n)];
  NormalBound out;
  out.eps = eps;
  const Rational dx = b.x - a.x;
  const Rational dy = b.y - a.y;
  out.length2 = dx * dx + dy * dy;
  if (out.length2 == 0) throw std::domain_error("normal_bound: zero-length edge");
  out.sin2 = 4 * eps * eps / out.length2;
  // (3.9) arcsin(2 eps / l); outer = hi (arcsin_over_length).
  out.angle = arcsin_over_length(2 * eps, out.length2, slack);
  return out;
}

namespace {

std::vector<NormalBound> per_edge(const Polygon& polygon, const Rational& eps,
                                  const Rational& slack) {
  std::vector<NormalBound> out;
  out.reserve(polygon.size());
  for (int k = 0; k < static_cast<int>(polygon.size()); ++k)
    out.push_back(normal_bound(polygon, k, eps, slack));
  return out;
}

}  // namespace

std::vector<NormalBound> moving_normal_bounds(const Task& task, const Rational& slack) {
  // (3.9), (4.28), (4.29), (4.42): eps_v of the moving part.
  return per_edge(task.moving.vertices, task.uncertainty.moving_shape, slack);
}

StaticNormalBounds static_normal_bounds(const StaticObject& object, const Rational& slack) {
  const StaticSources s = static_sources(object, slack);
  StaticNormalBounds out;
  out.shape = per_edge(object.vertices, s.eps_v, slack);                      // (3.9)
  if (s.eps_m) out.measurement = per_edge(object.vertices, *s.eps_m, slack);  // (3.13)
  out.composed = per_edge(object.vertices, s.eps_a, slack);  // (4.27), (4.40), (4.41)
  return out;
}

}  // namespace fineplan
