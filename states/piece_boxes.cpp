#include "states/piece_boxes.h"

#include <algorithm>
#include <cstddef>
#include <optional>

#include "kernel/certified.h"
#include "uncertainty/cell_region.h"

namespace fineplan {
namespace {

using Index = std::size_t;

// The rotation's angle in radians, certified: 2 atan2(u, w) with w >= 0.
RationalBounds angle_bounds(const Turn& t, const Rational& slack) {
  Rational u = t.u, w = t.w;
  if (sgn(w) < 0) {
    u = -u;
    w = -w;
  }
  const RationalBounds a = atan2_bounds(u, w, slack);
  return {a.lo * 2, a.hi * 2};
}

// The slack of the atan and norm bounds here: 2^-40 (radians, mm).
const Rational& bound_slack() {
  static const Rational s = Rational(1) / Rational(Integer(1) << 40);
  return s;
}

Integer ceil_of(const Rational& q) {
  return -floor_of(-q);
}

}  // namespace

bool ConfigBox::meets(const ConfigBox& o) const {
  for (Index i = 0; i < 3; ++i)
    if (hi[i] < o.lo[i] || o.hi[i] < lo[i]) return false;
  return true;
}

bool ConfigBox::contains(const Vec3& c) const {
  for (Index i = 0; i < 3; ++i)
    if (c[i] < lo[i] || hi[i] < c[i]) return false;
  return true;
}

ConfigBox box_hull(const ConfigBox& a, const ConfigBox& b) {
  ConfigBox h = a;
  for (Index i = 0; i < 3; ++i) {
    h.lo[i] = std::min(a.lo[i], b.lo[i]);
    h.hi[i] = std::max(a.hi[i], b.hi[i]);
  }
  return h;
}

std::optional<ConfigBox> box_intersection(const ConfigBox& a, const ConfigBox& b) {
  ConfigBox out = a;
  for (Index i = 0; i < 3; ++i) {
    out.lo[i] = std::max(a.lo[i], b.lo[i]);
    out.hi[i] = std::min(a.hi[i], b.hi[i]);
    if (out.hi[i] < out.lo[i]) return std::nullopt;
  }
  return out;
}

ConfigBox snap_outward(const ConfigBox& box, const Integer& grid) {
  ConfigBox out;
  for (Index i = 0; i < 3; ++i) {
    out.lo[i] = Rational(floor_of(box.lo[i] * grid)) / grid;
    out.hi[i] = Rational(ceil_of(box.hi[i] * grid)) / grid;
  }
  return out;
}

std::array<Rational, 2> q_bounds(const TurnRange& range, const Rational& rho) {
  const Rational& slack = bound_slack();
  if (!range.whole && sgn(range.from.w) != 0 && sgn(range.to.w) != 0) {
    const RationalBounds a = angle_bounds(range.from, slack);
    const RationalBounds b = angle_bounds(range.to, slack);
    if (a.lo <= b.hi) return {rho * a.lo, rho * b.hi};
  }
  return {rho * -4, rho * 4};
}

namespace {

// Adds to `box` the points c + R(theta) v, theta in `theta`: the arc's ends,
// and the axis directions it passes (|v| rounded up).
void add_arc(std::optional<RegionBox>& box, const Point2& c, const Point2& v,
             const TurnRange& theta) {
  auto add = [&](const Rational& x, const Rational& y) {
    if (!box) {
      box = RegionBox{x, y, x, y};
      return;
    }
    box->xmin = std::min(box->xmin, x);
    box->ymin = std::min(box->ymin, y);
    box->xmax = std::max(box->xmax, x);
    box->ymax = std::max(box->ymax, y);
  };
  if (sgn(v.x) == 0 && sgn(v.y) == 0) {
    add(c.x, c.y);
    return;
  }
  const Rational len = norm_bounds(v.x, v.y, bound_slack()).hi;
  const std::array<Point2, 4> axes{
      Point2{Rational(1), Rational(0)}, Point2{Rational(0), Rational(1)},
      Point2{Rational(-1), Rational(0)}, Point2{Rational(0), Rational(-1)}};
  if (theta.whole) {
    for (const Point2& a : axes) add(c.x + len * a.x, c.y + len * a.y);
    return;
  }
  const Point2 d1 = theta.from.apply(v), d2 = theta.to.apply(v);
  add(c.x + d1.x, c.y + d1.y);
  add(c.x + d2.x, c.y + d2.y);
  for (const Point2& a : axes)
    if (direction_in_arc(d1, d2, a)) add(c.x + len * a.x, c.y + len * a.y);
}

// The box of the state's configurations with orientation in `range`: the
// intersection of its contacts' swept boxes; nullopt when they miss.
std::optional<RegionBox> contacts_box(const ContactModel& model, const Envelopes& cur,
                                      const std::vector<int>& contacts, const TurnRange& range) {
  std::optional<RegionBox> box;
  for (int h : contacts) {
    const ContactEnvelope& env = cur.contacts[static_cast<Index>(h)];
    RegionBox b = swept_segment_box(contact_sweep(model, env, arc_over(env, range)));
    // The rounding of tau (EnvelopeCell::slack) widens the cut.
    b.xmin -= env.slack;
    b.ymin -= env.slack;
    b.xmax += env.slack;
    b.ymax += env.slack;
    if (!box) {
      box = b;
      continue;
    }
    box->xmin = std::max(box->xmin, b.xmin);
    box->ymin = std::max(box->ymin, b.ymin);
    box->xmax = std::min(box->xmax, b.xmax);
    box->ymax = std::min(box->ymax, b.ymax);
    if (box->xmax < box->xmin || box->ymax < box->ymin) return std::nullopt;
  }
  return box;
}

}  // namespace

RegionBox swept_segment_box(const SweptSegment& s) {
  std::optional<RegionBox> box;
  add_arc(box, s.c1, s.v1, s.theta);
  add_arc(box, s.c2, s.v2, s.theta);
  box->xmin -= s.r;
  box->ymin -= s.r;
  box->xmax += s.r;
  box->ymax += s.r;
  return *box;
}

bool certainly_penetrating(const ContactModel& model, const Envelopes& cur, const RegionBox& xy,
                           const TurnRange& range) {
  Rational r(0), tau(0);
  for (const ContactEnvelope& env : cur.contacts) {
    if (env.whole_turn) return false;
    r = std::max(r, Rational(env.r + env.slack));
    tau = std::max(tau, env.tau);
  }
  TurnRange theta{Turn{}, Turn{}, true};
  if (!range.whole) theta = {range.from.turned(-tau), range.to.turned(tau), false};
  const Task& task = model.task();
  for (const Point2& b : task.moving.vertices) {
    // Where the vertex is over the box: the box plus the arc of R(theta) b.
    std::optional<RegionBox> arc;
    add_arc(arc, Point2{Rational(0), Rational(0)}, b, theta);
    const std::array<Point2, 4> corners{Point2{xy.xmin + arc->xmin, xy.ymin + arc->ymin},
                                        Point2{xy.xmax + arc->xmax, xy.ymin + arc->ymin},
                                        Point2{xy.xmin + arc->xmin, xy.ymax + arc->ymax},
                                        Point2{xy.xmax + arc->xmax, xy.ymax + arc->ymax}};
    for (std::size_t o = 0; o < task.statics.size(); ++o) {
      const Polygon& poly = task.statics[o].vertices;
      for (const std::vector<int>& piece : model.static_pieces()[o]) {
        bool inside = true;
        for (std::size_t i = 0; i < piece.size() && inside; ++i) {
          const Point2& p = poly[static_cast<Index>(piece[i])];
          const Point2& q = poly[static_cast<Index>(piece[(i + 1) % piece.size()])];
          const Rational nx = p.y - q.y, ny = q.x - p.x;  // inward (counter-clockwise)
          const Rational n2 = nx * nx + ny * ny;
          for (const Point2& k : corners) {
            const Rational d = nx * (k.x - p.x) + ny * (k.y - p.y);
            if (sgn(d) <= 0 || d * d <= r * r * n2) {
              inside = false;
              break;
            }
          }
        }
        if (inside) return true;
      }
    }
  }
  return false;
}

std::vector<std::vector<std::vector<PartBox>>> piece_part_boxes(const ContactModel& model,
                                                                const Envelopes& cur,
                                                                const OperatorModel& ops) {
  const Rational& rho = model.task().rho;
  std::vector<std::vector<std::vector<PartBox>>> out(static_cast<Index>(ops.size()));
  for (int id = 0; id < ops.size(); ++id) {
    const StateOperators& so = ops.state(id);
    for (const OperatorPiece& piece : so.pieces) {
      std::vector<PartBox> parts;
      for (const TurnRange& part : split_range(piece.range, Rational(1, 64))) {
        const std::optional<RegionBox> xy = contacts_box(model, cur, so.contacts, part);
        if (!xy || certainly_penetrating(model, cur, *xy, part)) continue;
        ConfigBox b;
        const auto q = q_bounds(part, rho);
        b.lo = {xy->xmin, xy->ymin, q[0]};
        b.hi = {xy->xmax, xy->ymax, q[1]};
        parts.push_back({part, std::move(b)});
      }
      out[static_cast<Index>(id)].push_back(std::move(parts));
    }
  }
  return out;
}

std::vector<std::vector<std::optional<ConfigBox>>> piece_boxes(const ContactModel& model,
                                                               const Envelopes& cur,
                                                               const OperatorModel& ops) {
  const auto parts = piece_part_boxes(model, cur, ops);
  std::vector<std::vector<std::optional<ConfigBox>>> out(parts.size());
  for (Index id = 0; id < parts.size(); ++id)
    for (const std::vector<PartBox>& piece : parts[id]) {
      std::optional<ConfigBox> box;
      for (const PartBox& b : piece) box = box ? box_hull(*box, b.box) : b.box;
      out[id].push_back(box);
    }
  return out;
}

}  // namespace fineplan
