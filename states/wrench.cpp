#include "states/wrench.h"

#include <cstddef>

namespace fineplan {
namespace {

Point2 rotate(const Point2& v, const Rational& c, const Rational& s) {
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

const Point2& vertex(const Polygon& poly, int i) {
  return poly[static_cast<std::size_t>(i) % poly.size()];
}

}  // namespace

Vec3 wrench(const Point2& h, const Point2& f, const Rational& rho) {
  return {f.x, f.y, cross(h, f) / rho};
}

ContactFrame contact_frame(const ContactModel& model, const BasicContact& contact,
                           const Rational& x, const Rational& y, const Orientation& phi) {
  const Task& task = model.task();
  const Rational c = phi.cos(), s = phi.sin();
  const Point2 p{x, y};
  const Polygon& part = task.moving.vertices;
  const Polygon& obj = task.statics[static_cast<std::size_t>(contact.object)].vertices;
  ContactFrame out;
  if (contact.type == ContactType::VertexOnEdge) {
    const Point2& a1 = vertex(obj, contact.fixed);
    const Point2& a2 = vertex(obj, contact.fixed + 1);
    out.normal = {a2.y - a1.y, a1.x - a2.x};  // nu_a = (d_y, -d_x)
    out.lever = rotate(vertex(part, contact.moving), c, s);
    out.point = {p.x + out.lever.x, p.y + out.lever.y};
  } else {
    const Point2& b1 = vertex(part, contact.moving);
    const Point2& b2 = vertex(part, contact.moving + 1);
    const Point2 nu_b{b2.y - b1.y, b1.x - b2.x};  // (g_y, -g_x)
    const Point2 turned = rotate(nu_b, c, s);
    out.normal = {-turned.x, -turned.y};
    out.point = vertex(obj, contact.fixed);
    out.lever = {out.point.x - p.x, out.point.y - p.y};
  }
  return out;
}

Vec3 form_gradient(const TrigAffine<Rational>& f, const Rational& x, const Rational& y,
                   const Orientation& phi, const Rational& rho) {
  const Rational c = phi.cos(), s = phi.sin();
  const Line<Rational> l = at_orientation(f, c, s);
  return {l.a, l.b, phi_derivative(f, c, s).at(x, y) / rho};
}

Vec3 c_surface_normal(const BasicContact& contact, const Rational& x, const Rational& y,
                      const Orientation& phi, const Rational& rho) {
  return form_gradient(contact.surface.exact, x, y, phi, rho);
}

FrictionCone friction_cone(const ContactFrame& frame, const Rational& mu, const Rational& rho) {
  const Point2& n = frame.normal;
  const Point2 jn = perp(n);
  FrictionCone out;
  out.normal = wrench(frame.lever, n, rho);
  out.friction = wrench(frame.lever, jn, rho);
  out.edges[0] = wrench(frame.lever, {n.x - mu * jn.x, n.y - mu * jn.y}, rho);
  out.edges[1] = wrench(frame.lever, {n.x + mu * jn.x, n.y + mu * jn.y}, rho);
  return out;
}

Vec3 to_gripper_frame(const Vec3& g, const Orientation& phi) {
  const Rational c = phi.cos(), s = phi.sin();
  const Point2 f = rotate({g[0], g[1]}, c, -s);
  return {f.x, f.y, g[2]};
}

Vec3 to_world_frame(const Vec3& g, const Orientation& phi) {
  const Rational c = phi.cos(), s = phi.sin();
  const Point2 f = rotate({g[0], g[1]}, c, s);
  return {f.x, f.y, g[2]};
}

}  // namespace fineplan
