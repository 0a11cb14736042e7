// Velocity uncertainty (thesis 3.4, 4.3, 4.49-4.55): the commanded generalized
// velocity V_o = (V_x, V_y, V_q) of C3 (V_q = rho dphi/dt, 4.49) is realized as
// any V in the ellipsoid (4.50)
//     sum_i (V_i - V_io)^2 / eps_i^2 <= 1,  eps_i = p_i |V_o|   (4.51-4.53)
// (closed: the thesis writes < 1; the closure is the safe superset). Its
// directions form the elliptic cone of 4.54.
//
// Representation (decision 0009): the cone by its exact quadratic form (every
// coefficient rational, since |V_o|^2 is), with the nappe that contains V_o; and
// when p_x = p_y (the thesis's frequent case) its circular reduction by the
// change of scale V'_q = (p_x / p_q) V_q of 4.55: a circular cone about the
// scaled V'_o with exact sin^2 of its half-angle and the half-angle as a
// certified RationalBounds in radians (outer() = hi >= the true half-angle).
#pragma once

#include <array>
#include <optional>

#include "kernel/certified.h"
#include "kernel/task.h"

namespace fineplan {

using Vector3 = std::array<Rational, 3>;

struct VelocityUncertainty {
  Rational p_x, p_y, p_q;  // relative errors (4.51-4.53)
};

VelocityUncertainty velocity_uncertainty(const Task& task);

// The set of directions of the realizable velocities for one commanded V_o.
struct VelocityCone {
  Vector3 axis;    // V_o
  Rational norm2;  // |V_o|^2
  Vector3 eps2;    // eps_i^2 = p_i^2 |V_o|^2 (4.51-4.53)
  // 4.54 as printed, scaled by 1/|V_o|^2: Q(V) = V^T form V; symmetric.
  std::array<Vector3, 3> form;
  // Some positive multiple of V lies in the closed ellipsoid (4.50):
  // Q(V) >= 0 and V lies on V_o's nappe (sum_i V_i V_io / eps_i^2 > 0); the
  // zero direction is excluded. Every direction when the ellipsoid holds the
  // origin (some p_i >= 1 can make it so). Exact. A zero eps_i forces V_i's
  // ratio: directions are then tested against the degenerate ellipsoid exactly.
  bool contains(const Vector3& v) const;
  bool everything = false;  // the ellipsoid holds the origin
};

// Throws std::invalid_argument when V_o = 0 (no direction is commanded).
VelocityCone velocity_cone(const VelocityUncertainty& u, const Vector3& commanded);

// The circular reduction (4.55), for p_x = p_y: in the scaled coordinates
// (V_x, V_y, s V_q), s = p_x / p_q, the ellipsoid is the ball of radius
// p_x |V_o| about the scaled V'_o, and the directions are the circular cone of
// axis V'_o and half-angle alpha, sin^2 alpha = p_x^2 |V_o|^2 / |V'_o|^2.
struct CircularCone {
  Rational scale;  // s = p_x / p_q (1 when p_x = p_y = p_q, or all zero)
  Vector3 axis;    // V'_o = (V_xo, V_yo, s V_qo)
  Rational sin2;   // sin^2 alpha, exact
  // alpha in radians, hi = outer; nullopt when sin2 >= 1 (every direction).
  std::optional<RationalBounds> half_angle;
  // The scaled direction (V_x, V_y, s V_q) makes an angle <= alpha with V'_o.
  bool contains(const Vector3& v) const;
};

// nullopt unless p_x = p_y and either p_x, p_q > 0, or p_x = p_y = p_q = 0 (the
// scale s would be 0 or infinite otherwise). Throws when V_o = 0.
std::optional<CircularCone> circular_cone(const VelocityUncertainty& u, const Vector3& commanded,
                                          const Rational& slack = default_slack());

}  // namespace fineplan
