#include "planner/approach.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <utility>

#include "cspace/classify.h"
#include "cspace/policy.h"
#include "kernel/certified.h"
#include "planner/forward.h"

namespace fineplan {
namespace {

using Index = std::size_t;

Rational cross2(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// The convex hull, counter-clockwise, collinear points dropped (Andrew's
// monotone chain; a handful of exact points).
std::vector<Point2> hull(std::vector<Point2> p) {
  std::sort(p.begin(), p.end(), [](const Point2& a, const Point2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  p.erase(std::unique(p.begin(), p.end(),
                      [](const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }),
          p.end());
  if (p.size() < 3) return p;
  std::vector<Point2> h(2 * p.size());
  Index k = 0;
  for (Index i = 0; i < p.size(); ++i) {
    while (k >= 2 && sgn(cross2(h[k - 2], h[k - 1], p[i])) <= 0) --k;
    h[k++] = p[i];
  }
  for (Index i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && sgn(cross2(h[k - 2], h[k - 1], p[i - 1])) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

bool in_convex(const std::vector<Point2>& poly, const Point2& q) {
  if (poly.size() < 3) return false;
  for (Index i = 0; i < poly.size(); ++i)
    if (sgn(cross2(poly[i], poly[(i + 1) % poly.size()], q)) < 0) return false;
  return true;
}

// A point of the contact's cut for the arc's rotations theta: the nominal
// contact at the edge's first end, turned by theta's first rotation.
Point2 cut_point(const ContactModel& model, const BasicContact& c, const TurnRange& theta) {
  const Task& task = model.task();
  const Polygon& a = task.statics.at(static_cast<Index>(c.object)).vertices;
  const Polygon& b = task.moving.vertices;
  const Turn r = theta.whole ? Turn{} : theta.from;
  const Point2 fixed = a.at(static_cast<Index>(c.fixed));
  const Point2 moving = r.apply(b.at(static_cast<Index>(c.moving)));
  return {fixed.x - moving.x, fixed.y - moving.y};
}

// Does the contact's CU over the observed orientations phi meet the convex
// polygon (or segment, or point) `poly`?
bool cu_meets(const ContactModel& model, const ContactEnvelope& env,
              const std::vector<Point2>& given, const TurnRange& phi) {
  // Its hull, so that a box of no size (no tolerance) is a point or a segment.
  const std::vector<Point2> poly = hull(given);
  const TurnRange theta = arc_over(env, phi);
  const BasicContact& c = model.contacts().at(static_cast<Index>(env.contact));
  if (in_convex(poly, cut_point(model, c, theta))) return true;
  if (poly.size() == 1) return cut_meets_segment(model, env, poly[0], poly[0], theta);
  for (Index i = 0; i < poly.size(); ++i)
    if (cut_meets_segment(model, env, poly[i], poly[(i + 1) % poly.size()], theta)) return true;
  return false;
}

std::vector<int> contacts_meeting(const ContactModel& model, const Envelopes& cu,
                                  const std::vector<Point2>& poly, const TurnRange& phi) {
  std::vector<int> out;
  for (const ContactEnvelope& env : cu.contacts)
    if (cu_meets(model, env, poly, phi)) out.push_back(env.contact);
  return out;
}

std::vector<Point2> box(const Point2& lo, const Point2& hi) {
  return {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
}

// The box x phi misses CcI and its first corner, at phi's first orientation,
// is of class `want`: the whole box is (it is connected).
bool box_is(const ContactModel& model, const Envelopes& cu, const Point2& lo, const Point2& hi,
            const TurnRange& phi, ConfigClass want) {
  const std::vector<Point2> b = box(lo, hi);
  if (!contacts_meeting(model, cu, b, phi).empty()) return false;
  const Turn& f = phi.from;
  if (sgn(f.w) == 0) return false;
  return classify<ExactPolicy>(model, lo.x, lo.y, Orientation::from_t(f.u / f.w)).kind == want;
}

struct Prism {
  Rational n;  // N >= |t|
  std::vector<Point2> swept;
  std::array<Point2, 2> start_box, end_box;
  TurnRange start_phi, phi;
  bool ok = false;
};

Prism prism(const Task& task, const Configuration& start, const Vec3& t, const Rational& s) {
  Prism p;
  const Uncertainty& u = task.uncertainty;
  const Rational& r = u.robot_position;
  p.n = speed_bound(t);
  const VelocityBox v = velocity_box(t, velocity_uncertainty(task));
  p.start_box = {Point2{start.x - r, start.y - r}, Point2{start.x + r, start.y + r}};
  p.end_box = {Point2{start.x - r + s * v[0][0], start.y - r + s * v[1][0]},
               Point2{start.x + r + s * v[0][1], start.y + r + s * v[1][1]}};
  std::vector<Point2> pts;
  for (const auto& b : {p.start_box, p.end_box})
    for (const Point2& q : box(b[0], b[1])) pts.push_back(q);
  p.swept = hull(pts);
  const Rational slack(1, 1000000000);
  const Rational delta = degrees_to_radians_bounds(u.robot_orientation, slack).hi;
  const Rational &lo_q = v[2][0], &hi_q = v[2][1];
  const Rational down = delta + s * (sgn(lo_q) < 0 ? -lo_q : Rational(0)) / task.rho;
  const Rational up = delta + s * (sgn(hi_q) > 0 ? hi_q : Rational(0)) / task.rho;
  if (down >= 1 || up >= 1) return p;  // radians: more than the approach is for
  const auto tau_d = tan_half_up(down, slack), tau_u = tan_half_up(up, slack);
  const auto tau_0 = tan_half_up(delta, slack);
  if (!tau_d || !tau_u || !tau_0) return p;
  const Turn phi0 = Turn::of(start.phi);
  p.phi = {phi0.turned(-*tau_d), phi0.turned(*tau_u), false};
  p.start_phi = {phi0.turned(-*tau_0), phi0.turned(*tau_0), false};
  p.ok = true;
  return p;
}

// The primary states whose contact set lies in k (ascending).
std::vector<int> states_within(const Topology& topo, const std::vector<int>& k) {
  std::vector<int> out;
  for (const PrimaryState& s : topo.states.states) {
    if (s.contacts.empty()) continue;
    const bool inside = std::all_of(s.contacts.begin(), s.contacts.end(), [&](int c) {
      return std::find(k.begin(), k.end(), c) != k.end();
    });
    if (inside) out.push_back(s.id);
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool end_in_obstacle(const ContactModel& model, const Envelopes& cu, const Prism& p) {
  return p.ok && box_is(model, cu, p.end_box[0], p.end_box[1], p.phi, ConfigClass::Obstacle);
}

// The approach along t from a start whose box is in ClI (best_approach checks
// it once).
std::optional<Approach> along(const ContactModel& model, const Topology& topo, const Envelopes& cu,
                              const Configuration& start, const Vec3& t) {
  const Task& task = model.task();
  // The travel: doubling while the end box is still in ClI, then in steps of
  // 1 (of s; |t| mm) from the last free travel to the first that puts it in
  // CiI (at most 64 steps after the first touch), then bisection back
  // towards the shortest such travel (any S that passes is a valid claim;
  // the test is not monotone).
  auto free_at = [&](const Rational& s) {
    const Prism p = prism(task, start, t, s);
    return p.ok && box_is(model, cu, p.end_box[0], p.end_box[1], p.phi, ConfigClass::Free);
  };
  Rational lo(0), hi(1);
  while (hi <= 4096 && free_at(hi)) {
    lo = hi;
    hi *= 2;
  }
  if (hi > 4096) return std::nullopt;
  const Rational from = lo;
  int touched = -1;
  bool found = false;
  for (int k = 1; k <= 4096 && !found; ++k) {
    hi = from + k;
    if (touched < 0 && free_at(hi)) {
      lo = hi;
      continue;
    }
    if (touched < 0) touched = k;
    if (k - touched > 64) break;
    if (end_in_obstacle(model, cu, prism(task, start, t, hi))) {
      found = true;
      break;
    }
    lo = hi;
  }
  if (!found) return std::nullopt;
  for (int i = 0; i < 8; ++i) {
    const Rational mid = (lo + hi) / 2;
    (end_in_obstacle(model, cu, prism(task, start, t, mid)) ? hi : lo) = mid;
  }
  const Prism p = prism(task, start, t, hi);
  Approach a;
  a.start = start;
  a.direction = t;
  a.travel = hi;
  a.speed_bound = p.n;
  a.swept = p.swept;
  a.end = p.end_box;
  a.orientations = p.phi;
  a.contacts = contacts_meeting(model, cu, p.swept, p.phi);
  for (int c : a.contacts)
    a.contact_names.push_back(model.contacts().at(static_cast<Index>(c)).name);
  a.states = states_within(topo, a.contacts);
  if (a.states.empty()) return std::nullopt;
  return a;
}

}  // namespace

bool start_certainly_free(const ContactModel& model, const Envelopes& cu,
                          const Configuration& start) {
  const Prism p =
      prism(model.task(), start, Vec3{Rational(1), Rational(0), Rational(0)}, Rational(0));
  return p.ok && box_is(model, cu, p.start_box[0], p.start_box[1], p.start_phi, ConfigClass::Free);
}

std::vector<Vec3> approach_directions(const Configuration& start,
                                      const std::optional<Configuration>& goal) {
  std::vector<Vec3> out;
  for (int a = -2; a <= 2; ++a)
    for (int b = -2; b <= 2; ++b)
      if ((a != 0 || b != 0) && std::gcd(a, b) == 1)
        out.push_back({Rational(a), Rational(b), Rational(0)});
  if (!goal) return out;
  // Heuristic order only (doubles): the claims are decided exactly later.
  const Rational dx = goal->x - start.x, dy = goal->y - start.y;
  const double gx = dx.get_d(), gy = dy.get_d();
  auto cosine = [&](const Vec3& t) {
    const double x = t[0].get_d(), y = t[1].get_d();
    return (x * gx + y * gy) / std::hypot(x, y);
  };
  std::stable_sort(out.begin(), out.end(),
                   [&](const Vec3& a, const Vec3& b) { return cosine(a) > cosine(b); });
  return out;
}

std::optional<Approach> best_approach(const ContactModel& model, const Topology& topo,
                                      const Envelopes& cu, const Configuration& start,
                                      const std::optional<Configuration>& goal, std::string* why) {
  if (!start_certainly_free(model, cu, start)) {
    if (why != nullptr)
      *why =
          "the start is not certainly free (ClI, 4.58): its box of robot_position and "
          "robot_orientation meets some contact's CU, or lies in the obstacle";
    return std::nullopt;
  }
  std::optional<Approach> best;
  for (const Vec3& t : approach_directions(start, goal)) {
    std::optional<Approach> a = along(model, topo, cu, start, t);
    if (!a) continue;
    if (!best || a->states.size() < best->states.size() ||
        (a->states.size() == best->states.size() && a->contacts.size() < best->contacts.size()))
      best = std::move(a);
    if (best->states.size() == 1 && best->contacts.size() == 1) break;  // none can do better
  }
  if (!best && why != nullptr)
    *why =
        "no straight approach from the start reaches a contact within 4096 mm for every "
        "deviation and velocity";
  return best;
}

std::string check_approach(const ContactModel& model, const Topology& topo, const Envelopes& cu,
                           const Vec3& t, const Rational& travel, const std::vector<int>& contacts,
                           const std::vector<int>& states) {
  const Task& task = model.task();
  if (!task.start) return "the task has no start";
  const Configuration& start = *task.start;
  if (sgn(t[0]) == 0 && sgn(t[1]) == 0 && sgn(t[2]) == 0) return "the approach direction is zero";
  if (sgn(travel) <= 0) return "the approach travel is not positive";
  if (!start_certainly_free(model, cu, start))
    return "the approach's start box is not certainly free (ClI)";
  const Prism p = prism(task, start, t, travel);
  if (!end_in_obstacle(model, cu, p))
    return "the approach's end box (after the claimed travel) is not certainly in the obstacle "
           "(CiI): some path may not have touched yet";
  const std::vector<int> k = contacts_meeting(model, cu, p.swept, p.phi);
  for (int c : k)
    if (std::find(contacts.begin(), contacts.end(), c) == contacts.end())
      return "the approach may first touch " + model.contacts().at(static_cast<Index>(c)).name +
             ", which it does not claim";
  const std::vector<int> s = states_within(topo, contacts);
  for (int id : s)
    if (std::find(states.begin(), states.end(), id) == states.end())
      return "the approach's first state may be s" + std::to_string(id) +
             ", which it does not claim";
  return {};
}

}  // namespace fineplan
