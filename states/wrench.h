// Forces in C3 (thesis 2.4-2.5, STATES.md F1-F6): the generalized force of a
// force acting at a point of the moving part, the C3 normal of a basic
// contact and its friction cone.
//
// A force f acting at the point z of the moving part, whose reference point is
// at p, is the generalized force (2.99)
//     W_h(f) = (f_x, f_y, (h x f) / rho),   h = z - p,
// the torque taken about the reference point, counter-clockwise positive, and
// divided by the metric length rho (2.98). The pairing of W_h(f) with a twist
// V = (dx, dy, rho dphi) is the power f . (velocity of z).
//
// fineplan's C-surface functions (cspace/c_surface.h) are not normalized, and
// their gradient in (x, y, q = rho phi) is, at every configuration, exactly the
// generalized force of the contact's unnormalized normal force n = dF/dp
// (STATES.md D2):
//   type 1 `vI/OBJ.eJ` (vertex b on static edge [a1, a2]): n = nu_a = (d_y, -d_x),
//     d = a2 - a1, z = p + R(phi) b, h = R(phi) b;
//   type 2 `eI/OBJ.vJ` (edge [b1, b2] on static vertex a): n = -R(phi) nu_b,
//     nu_b = (g_y, -g_x), g = b2 - b1, z = a, h = a - p.
// n is the direction in which the static object pushes the moving part. The
// Coulomb cone (2.5.1) is spanned by n - mu J n and n + mu J n (J: +90 deg);
// |J n| = |n|, so the edges are rational at a rational configuration: no
// arctan, no square root. In C3 the cone is the planar sector
// cone{W_h(n - mu J n), W_h(n + mu J n)}, spanned by the normal W_h(n) and the
// friction vector m = W_h(J n) = (-n_y, n_x, (h . n) / rho). The thesis's
// (2.118) prints m = (-n_y, n_x, -(h . n) / rho); that sign contradicts its
// own normal torque (2.111, 2.117) and friction force (2.109-2.110): only with
// W_h(J n) is W_h(n) x m parallel to (h_y, -h_x, rho), the rotation about the
// contact point that L1329 asserts (STATES.md D3, A1; tests/wrench_test.cpp
// pins the difference).
//
// Frames (STATES.md D4): the sensor sits in the gripper, so observed forces are
// in the gripper frame, g_B = (R(-phi) f, tau / rho); the torque about the
// reference point does not depend on the frame.
#pragma once

#include <array>

#include "cspace/contact_model.h"
#include "kernel/geometry.h"
#include "kernel/orientation.h"
#include "kernel/rational.h"

namespace fineplan {

// A vector of C3 or F3: (x, y, q) or (f_x, f_y, f_tau = tau / rho).
using Vec3 = std::array<Rational, 3>;

// J v: v turned by +90 degrees.
inline Point2 perp(const Point2& v) {
  return {-v.y, v.x};
}
// The scalar cross product a x b = a_x b_y - a_y b_x.
inline Rational cross(const Point2& a, const Point2& b) {
  return a.x * b.y - a.y * b.x;
}

// W_h(f) (2.99): the generalized force of f acting at lever h from the
// reference point.
Vec3 wrench(const Point2& h, const Point2& f, const Rational& rho);

// The planar data of a basic contact at a configuration, in the world frame.
struct ContactFrame {
  Point2 normal;  // n = dF/dp: the push of the static object on the part (unnormalized)
  Point2 point;   // z, the contact point (on the C-surface; the point of the
                  // moving vertex for type 1, the static vertex for type 2)
  Point2 lever;   // h = z - p
};

// At the configuration (x, y, phi), rational. On the C-surface z is the point
// of contact; elsewhere the same formulas (the point the contact would have).
ContactFrame contact_frame(const ContactModel& model, const BasicContact& contact,
                           const Rational& x, const Rational& y, const Orientation& phi);

// The gradient of the contact's C-surface function in (x, y, q = rho phi), from
// its CForm: (dF/dx, dF/dy, (dF/dphi) / rho). Equal to W_h(n) (STATES.md D2).
Vec3 c_surface_normal(const BasicContact& contact, const Rational& x, const Rational& y,
                      const Orientation& phi, const Rational& rho);
// The same gradient of any C-surface-type form (a contact's `along`, say).
Vec3 form_gradient(const TrigAffine<Rational>& f, const Rational& x, const Rational& y,
                   const Orientation& phi, const Rational& rho);

// The friction cone of one contact in C3 (F4, F5): the planar sector between
// `edges[0]` = W_h(n - mu J n) (clockwise of the normal) and `edges[1]` =
// W_h(n + mu J n); with mu = 0 both edges are the normal.
struct FrictionCone {
  Vec3 normal;    // W_h(n) = the C-surface gradient
  Vec3 friction;  // m = W_h(J n)
  std::array<Vec3, 2> edges;
};

FrictionCone friction_cone(const ContactFrame& frame, const Rational& mu, const Rational& rho);

// The planar force of a world-frame generalized force seen in the gripper
// frame (world rotated by phi): (R(-phi) (g_x, g_y), g_tau).
Vec3 to_gripper_frame(const Vec3& g, const Orientation& phi);
// The inverse: (R(phi) (g_x, g_y), g_tau).
Vec3 to_world_frame(const Vec3& g, const Orientation& phi);

}  // namespace fineplan
