#include "uncertainty/velocity.h"

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <vector>

#include "uncertainty/position.h"

namespace fineplan {
namespace {

Rational dot(const Vector3& a, const Vector3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Does some s > 0 put s d in the closed ellipsoid sum_i (x_i - c_i)^2 / e2_i <= 1
// (e2_i = 0 meaning x_i = c_i)? Exact.
bool ray_meets_ellipsoid(const Vector3& d, const Vector3& c, const Vector3& e2) {
  std::vector<std::size_t> free;   // e2_i > 0
  std::optional<Rational> forced;  // s fixed by a coordinate with e2_i = 0
  for (std::size_t i = 0; i < 3; ++i) {
    if (e2[i] > 0) {
      free.push_back(i);
      continue;
    }
    if (d[i] == 0) {
      if (c[i] != 0) return false;
      continue;
    }
    const Rational s = c[i] / d[i];
    if (s <= 0) return false;
    if (forced && *forced != s) return false;
    forced = s;
  }
  if (forced) {
    Rational sum = 0;
    for (std::size_t i : free) {
      const Rational r = *forced * d[i] - c[i];
      sum += r * r / e2[i];
    }
    return sum <= 1;
  }
  // s^2 A - 2 s B + C <= 0 for some s > 0, over the free coordinates.
  Rational a = 0, b = 0, cc = -1;
  for (std::size_t i : free) {
    a += d[i] * d[i] / e2[i];
    b += d[i] * c[i] / e2[i];
    cc += c[i] * c[i] / e2[i];
  }
  if (cc < 0) return true;              // the origin is inside: every small s > 0 works
  if (cc == 0) return b > 0 || a == 0;  // the origin on the boundary: d must point in
  if (a == 0) return false;             // the quadratic is the constant C > 0
  return b > 0 && b * b >= a * cc;
}

}  // namespace

VelocityUncertainty velocity_uncertainty(const Task& task) {
  const auto& p = task.uncertainty.velocity;
  return {p[0], p[1], p[2]};
}

VelocityCone velocity_cone(const VelocityUncertainty& u, const Vector3& commanded) {
  VelocityCone cone;
  cone.axis = commanded;
  cone.norm2 = dot(commanded, commanded);
  if (cone.norm2 == 0) throw std::invalid_argument("velocity_cone: the commanded velocity is 0");
  // (4.51)-(4.53) squared: eps_i^2 = p_i^2 |V_o|^2, rational.
  const Vector3 p2{u.p_x * u.p_x, u.p_y * u.p_y, u.p_q * u.p_q};
  for (std::size_t i = 0; i < 3; ++i) cone.eps2[i] = p2[i] * cone.norm2;
  // (4.54) divided by |V_o|^2 (a positive factor).
  const Rational& vx = commanded[0];
  const Rational& vy = commanded[1];
  const Rational& vq = commanded[2];
  const Rational& n2 = cone.norm2;
  cone.form[0][0] = n2 * p2[1] * p2[2] - p2[2] * vy * vy - p2[1] * vq * vq;
  cone.form[1][1] = n2 * p2[0] * p2[2] - p2[2] * vx * vx - p2[0] * vq * vq;
  cone.form[2][2] = n2 * p2[0] * p2[1] - p2[0] * vy * vy - p2[1] * vx * vx;
  cone.form[0][1] = cone.form[1][0] = vx * vy * p2[2];
  cone.form[0][2] = cone.form[2][0] = vx * vq * p2[1];
  cone.form[1][2] = cone.form[2][1] = vy * vq * p2[0];
  // The ellipsoid holds the origin iff sum_i V_io^2 / eps_i^2 <= 1 (and every
  // coordinate with eps_i = 0 has V_io = 0).
  Rational c = -1;
  bool origin = true;
  for (std::size_t i = 0; i < 3; ++i) {
    if (cone.eps2[i] > 0) {
      c += commanded[i] * commanded[i] / cone.eps2[i];
    } else if (commanded[i] != 0) {
      origin = false;
    }
  }
  cone.everything = origin && c < 0;
  return cone;
}

bool VelocityCone::contains(const Vector3& v) const {
  if (v[0] == 0 && v[1] == 0 && v[2] == 0) return false;
  if (everything) return true;
  if (eps2[0] > 0 && eps2[1] > 0 && eps2[2] > 0) {
    // The thesis's form: Q(V) = (B^2 - A C) eps_x^2 eps_y^2 eps_q^2 / |V_o|^4 with
    // A, B, C of the ray test below, so Q >= 0 is tangency-or-inside; the nappe of
    // V_o is B > 0.
    Rational q = 0;
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) q += v[i] * form[i][j] * v[j];
    }
    Rational b = 0;
    for (std::size_t i = 0; i < 3; ++i) b += v[i] * axis[i] / eps2[i];
    return q >= 0 && b > 0;
  }
  return ray_meets_ellipsoid(v, axis, eps2);
}

std::optional<CircularCone> circular_cone(const VelocityUncertainty& u, const Vector3& commanded,
                                          const Rational& slack) {
  const Rational norm2 = dot(commanded, commanded);
  if (norm2 == 0) throw std::invalid_argument("circular_cone: the commanded velocity is 0");
  if (u.p_x != u.p_y) return std::nullopt;
  CircularCone cone;
  if (u.p_x == 0 && u.p_q == 0) {
    cone.scale = 1;
  } else if (u.p_x > 0 && u.p_q > 0) {
    cone.scale = u.p_x / u.p_q;  // (4.55)
  } else {
    return std::nullopt;
  }
  cone.axis = {commanded[0], commanded[1], cone.scale * commanded[2]};
  // The ball of radius p_x |V_o| about V'_o subtends sin alpha = radius / |V'_o|.
  const Rational axis2 = dot(cone.axis, cone.axis);
  cone.sin2 = u.p_x * u.p_x * norm2 / axis2;
  if (cone.sin2 < 1) {
    // alpha = arcsin(sqrt(sin2)) = arcsin(p_x |V_o| / |V'_o|) written as
    // arcsin(c / sqrt(l^2)) with c = 1 and l^2 = 1 / sin2: outer = hi.
    // alpha = arcsin(sqrt(sin2)) = arcsin(1 / sqrt(1 / sin2)): outer = hi
    // (arcsin_over_length rounds the argument up for hi); exactly 0 for sin2 = 0.
    cone.half_angle = cone.sin2 == 0 ? RationalBounds{Rational(0), Rational(0)}
                                     : *arcsin_over_length(Rational(1), 1 / cone.sin2, slack);
  }
  return cone;
}

bool CircularCone::contains(const Vector3& v) const {
  const Vector3 w{v[0], v[1], scale * v[2]};
  const Rational w2 = dot(w, w);
  if (w2 == 0) return false;
  if (sin2 >= 1) return true;
  const Rational d = dot(w, axis);
  // angle <= alpha  <=>  w . a > 0 and (w . a)^2 >= cos^2(alpha) |w|^2 |a|^2.
  return d > 0 && d * d >= (1 - sin2) * w2 * dot(axis, axis);
}

}  // namespace fineplan
