#include "uncertainty/cell_region.h"

// CGAL's circle-segment Boolean operations are included here only (compile
// time, DESIGN §10).
#include <CGAL/Arr_overlay_2.h>
#include <CGAL/Boolean_set_operations_2/Gps_polygon_validation.h>
#include <CGAL/Cartesian.h>
#include <CGAL/General_polygon_set_2.h>
#include <CGAL/Gps_circle_segment_traits_2.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/gmpxx.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "kernel/certified.h"

namespace fineplan {
namespace {

using K = CGAL::Cartesian<Rational>;
using Traits = CGAL::Gps_circle_segment_traits_2<K>;
using GSet = CGAL::General_polygon_set_2<Traits>;
using GPolygon = Traits::General_polygon_2;
using GPwh = Traits::General_polygon_with_holes_2;
using Curve = Traits::Curve_2;
using XCurve = Traits::X_monotone_curve_2;
using RPoint = K::Point_2;
using OPoint = Traits::Point_2;
using CoordNT = Traits::CoordNT;
using Circle = K::Circle_2;
using Line = K::Line_2;

RPoint rp(const Point2& p) {
  return {p.x, p.y};
}
OPoint op(const Point2& p) {
  return {p.x, p.y};
}
Point2 add(const Point2& a, const Point2& b) {
  return {a.x + b.x, a.y + b.y};
}
Point2 sub(const Point2& a, const Point2& b) {
  return {a.x - b.x, a.y - b.y};
}
Point2 scale(const Point2& a, const Rational& k) {
  return {a.x * k, a.y * k};
}
Rational dot(const Point2& a, const Point2& b) {
  return a.x * b.x + a.y * b.y;
}
Rational cross(const Point2& a, const Point2& b) {
  return a.x * b.y - a.y * b.x;
}
Point2 perp(const Point2& a) {
  return {-a.y, a.x};
}
const Point2& next_vertex(const Polygon& poly, int i) {
  return poly[static_cast<std::size_t>(i + 1) % poly.size()];
}

// A rational s >= sqrt(q) with s - sqrt(q) <= room, of small denominator.
Rational sqrt_above(const Rational& q, const Rational& room) {
  RationalBounds b = sqrt_bounds(q, room / 4);
  return simplest_rational(b.hi, b.hi + room / 2);
}
// A rational s <= sqrt(q) with sqrt(q) - s <= room.
Rational sqrt_below(const Rational& q, const Rational& room) {
  RationalBounds b = sqrt_bounds(q, room / 4);
  return simplest_rational(b.lo - room / 2, b.lo);
}

// An exact pseudo-angle of a non-zero direction, increasing with its angle in
// [0, 2 pi): the quadrant plus a monotone rational inside it.
Rational pseudo_angle(const Point2& d) {
  Rational ax = abs(d.x), ay = abs(d.y), s = ax + ay;
  if (sign(d.y) >= 0 && sign(d.x) > 0) return d.y / s;
  if (sign(d.x) <= 0 && sign(d.y) > 0) return 1 + ax / s;
  if (sign(d.y) <= 0 && sign(d.x) < 0) return 2 + ay / s;
  return 3 + ax / s;
}

// The rotation taking `from` to `to`: tan of half of it is (u : w).
Turn relative(const Turn& from, const Turn& to) {
  Turn d{to.u * from.w - to.w * from.u, to.w * from.w + to.u * from.u};
  if (sign(d.w) < 0 || (sign(d.w) == 0 && sign(d.u) < 0)) d = {-d.u, -d.w};
  return d;
}

bool same_direction(const Point2& a, const Point2& b) {
  return sign(cross(a, b)) == 0 && sign(dot(a, b)) > 0;
}

// The range cut at the axis rotations 0, 90, 180, 270 degrees inside it: pieces
// of at most a quarter turn, counter-clockwise.
std::vector<std::pair<Turn, Turn>> quarter_pieces(const TurnRange& range) {
  const Turn axes[4] = {{Rational(0), Rational(1)},
                        {Rational(1), Rational(1)},
                        {Rational(1), Rational(0)},
                        {Rational(-1), Rational(1)}};
  std::vector<std::pair<Turn, Turn>> out;
  if (range.whole) {
    for (int k = 0; k < 4; ++k) out.emplace_back(axes[k], axes[(k + 1) % 4]);
    return out;
  }
  const Point2 d1 = range.from.direction(), d2 = range.to.direction();
  // Ordered counter-clockwise by their rotation from `from`.
  std::vector<std::pair<Rational, Turn>> cuts;
  if (!same_direction(d1, d2)) {
    for (const Turn& a : axes) {
      const Point2 da = a.direction();
      if (same_direction(da, d1) || same_direction(da, d2)) continue;
      if (!direction_in_arc(d1, d2, da)) continue;
      cuts.emplace_back(pseudo_angle(relative(range.from, a).direction()), a);
    }
  }
  std::sort(cuts.begin(), cuts.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  Turn at = range.from;
  for (const auto& c : cuts) {
    out.emplace_back(at, c.second);
    at = c.second;
  }
  out.emplace_back(at, range.to);
  return out;
}

// A rotation strictly between lo and hi (at most a quarter turn apart).
Turn between(const Turn& lo, const Turn& hi) {
  Turn d = relative(lo, hi);  // tan(delta / 2) = d.u / d.w in (0, 1]
  Rational t = d.u / d.w;
  return lo.turned(simplest_rational(t / 3, t / 2));
}

struct Builder {
  Rational r, room, tangent_budget;
  bool validate = false;
  Traits traits;
  std::vector<GPolygon> polys;
  std::vector<Point2> disc_centres;
  RegionStats stats;

  // The excess of the shape being thickened over the exact one (the tangent
  // triangle's), added to the thickening's own.
  Rational base_excess{0};
  // r itself grown (a zero radius becomes a small one, for the region to have
  // an interior where the swept set is thin).
  Rational grown{0};
  void note_excess(const Rational& e) {
    if (grown + base_excess + e > stats.slack) stats.slack = grown + base_excess + e;
  }

  void keep(GPolygon&& p) {
    if (validate && !CGAL::is_valid_polygon(p, traits))
      throw std::logic_error("cell region: an invalid primitive polygon");
    polys.push_back(std::move(p));
    ++stats.primitives;
  }

  void append(GPolygon& pg, const Curve& c) const {
    std::vector<boost::variant<OPoint, XCurve>> parts;
    traits.make_x_monotone_2_object()(c, std::back_inserter(parts));
    for (const auto& o : parts)
      if (const XCurve* xc = boost::get<XCurve>(&o)) pg.push_back(*xc);
  }

  // disc(c, r), once per centre.
  void corner(const Point2& c) {
    if (sign(r) <= 0) return;
    for (const Point2& q : disc_centres)
      if (q == c) return;
    disc_centres.push_back(c);
    GPolygon pg;
    append(pg, Curve(Circle(rp(c), r * r, CGAL::COUNTERCLOCKWISE)));
    keep(std::move(pg));
  }

  // A convex polygon, counter-clockwise, with rational vertices.
  void convex(const std::vector<Point2>& pts) {
    GPolygon pg;
    for (std::size_t k = 0; k < pts.size(); ++k)
      append(pg, Curve(rp(pts[k]), rp(pts[(k + 1) % pts.size()])));
    keep(std::move(pg));
  }

  // [p, q] ⊕ disc(r) without its end discs: the rectangle of half-width
  // k |q - p| >= r (k rational, rounded up within the room).
  void band(const Point2& p, const Point2& q) {
    if (sign(r) <= 0 || p == q) return;
    const Point2 d = sub(q, p), n = perp(d);
    const Rational l2 = dot(d, d);
    RationalBounds len = sqrt_bounds(l2);
    Rational k = simplest_rational(r / len.lo, (r + room / 2) / len.hi);
    note_excess(k * len.hi - r);
    convex({sub(p, scale(n, k)), sub(q, scale(n, k)), add(q, scale(n, k)), add(p, scale(n, k))});
    corner(p);
    corner(q);
  }

  // The arc about c from c + u1 to c + u2 (counter-clockwise, at most a
  // quarter turn, |u1|^2 = |u2|^2 = R2) ⊕ disc(r): the annular sector of radii
  // rounded outward and the discs at the arc's ends.
  void arc_band(const Point2& c, const Point2& u1, const Point2& u2, const Rational& R2) {
    corner(add(c, u1));
    corner(add(c, u2));
    if (sign(r) <= 0 || sign(R2) == 0 || same_direction(u1, u2)) return;
    const Rational above = sqrt_above(R2, room / 2);
    const Rational outer = above + r;
    note_excess(above - sqrt_bounds(R2).lo);
    const Rational below = sqrt_below(R2, room / 2);
    const Rational inner = below - r;
    note_excess(sqrt_bounds(R2).hi - below);
    auto on = [&](const Point2& u, const Rational& rho) {
      const Rational g = rho * rho / R2;  // c + u sqrt(g) lies on the circle of radius rho
      return OPoint(CoordNT(c.x, u.x, g), CoordNT(c.y, u.y, g));
    };
    const RPoint rc = rp(c);
    const OPoint o1 = on(u1, outer), o2 = on(u2, outer);
    GPolygon pg;
    append(pg, Curve(Circle(rc, outer * outer, CGAL::COUNTERCLOCKWISE), o1, o2));
    if (sign(inner) > 0) {
      const OPoint i1 = on(u1, inner), i2 = on(u2, inner);
      append(pg, Curve(Line(rc, rp(add(c, u2))), o2, i2));
      append(pg, Curve(Circle(rc, inner * inner, CGAL::CLOCKWISE), i2, i1));
      append(pg, Curve(Line(rc, rp(add(c, u1))), i1, o1));
    } else {
      append(pg, Curve(Line(rc, rp(add(c, u2))), o2, op(c)));
      append(pg, Curve(Line(rc, rp(add(c, u1))), op(c), o1));
    }
    keep(std::move(pg));
  }

  // Type 1: the segment [a1, a2] translated along the arc from P1 to P2
  // (about the origin, counter-clockwise, at most a quarter turn, no direction
  // inside where the arc's tangent is parallel to the segment): two arcs and
  // two translated copies of the segment, exact.
  void translated_piece(const Point2& a1, const Point2& a2, const Point2& P1, const Point2& P2,
                        const Rational& R2) {
    if (same_direction(P1, P2)) return;
    const Point2 d = sub(a2, a1);
    const int s = sign(dot(d, add(P1, P2)));
    GPolygon pg;
    if (s < 0) {  // the region lies inside the circle about a1 along its arc
      append(pg,
             Curve(Circle(rp(a1), R2, CGAL::COUNTERCLOCKWISE), op(add(a1, P1)), op(add(a1, P2))));
      append(pg, Curve(rp(add(a1, P2)), rp(add(a2, P2))));
      append(pg, Curve(Circle(rp(a2), R2, CGAL::CLOCKWISE), op(add(a2, P2)), op(add(a2, P1))));
      append(pg, Curve(rp(add(a2, P1)), rp(add(a1, P1))));
    } else {
      append(pg, Curve(rp(add(a1, P1)), rp(add(a2, P1))));
      append(pg,
             Curve(Circle(rp(a2), R2, CGAL::COUNTERCLOCKWISE), op(add(a2, P1)), op(add(a2, P2))));
      append(pg, Curve(rp(add(a2, P2)), rp(add(a1, P2))));
      append(pg, Curve(Circle(rp(a1), R2, CGAL::CLOCKWISE), op(add(a1, P2)), op(add(a1, P1))));
    }
    keep(std::move(pg));
  }

  // Type 1 near a tangent direction: [a1, a2] ⊕ the tangent triangle of the
  // arc piece, and its boundary ⊕ disc(r).
  void tangent_piece(const Point2& a1, const Point2& a2, const Point2& P1, const Point2& T,
                     const Point2& P2) {
    ++stats.tangent_pieces;
    std::vector<RPoint> pts, corners;
    for (const Point2& a : {a1, a2})
      for (const Point2& q : {P1, T, P2}) pts.push_back(rp(add(a, q)));
    // Counter-clockwise, collinear points dropped.
    CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(corners));
    std::vector<Point2> hull;
    for (const RPoint& c : corners) hull.push_back({c.x(), c.y()});
    convex(hull);
    for (std::size_t k = 0; k < hull.size(); ++k) band(hull[k], hull[(k + 1) % hull.size()]);
  }

  // Type 1 over an arc piece of at most a quarter turn from rotation lo to hi.
  void translated(const Point2& a1, const Point2& a2, const Point2& v, const Turn& lo,
                  const Turn& hi, const Rational& R2) {
    const Point2 P1 = lo.apply(v), P2 = hi.apply(v), d = sub(a2, a1);
    const int s1 = sign(dot(d, P1)), s2 = sign(dot(d, P2));
    if (s1 * s2 >= 0) {
      translated_piece(a1, a2, P1, P2, R2);
      return;
    }
    // The tangent triangle's apex T = (P1 + P2) R2 / (R2 + P1.P2); it lies
    // sqrt(|T|^2) - sqrt(R2) <= (|T|^2 - R2) / (2 sqrt(R2)) beyond the arc and
    // no point of the triangle is farther from it.
    const Rational c = R2 + dot(P1, P2);
    const Point2 T = scale(add(P1, P2), R2 / c);
    const Rational excess = (dot(T, T) - R2) / (2 * sqrt_below(R2, R2 / 1000));
    if (excess <= tangent_budget) {
      note_excess(excess);
      base_excess = excess;
      tangent_piece(a1, a2, P1, T, P2);
      base_excess = 0;
      return;
    }
    const Turn m = between(lo, hi);
    translated(a1, a2, v, lo, m, R2);
    translated(a1, a2, v, m, hi, R2);
    // The copy of the segment at the cut is boundary when the cut is the
    // tangent direction itself.
    if (sign(dot(d, m.apply(v))) == 0) band(add(a1, m.apply(v)), add(a2, m.apply(v)));
  }

  // Type 2: the segment [n, e] (|n| < |e|, the distance from the origin
  // increasing along it) turned about c from rotation lo to hi (at most a
  // quarter turn): two turned copies and the arcs of its ends, exact.
  void turned_piece(const Point2& c, const Point2& n, const Point2& e, const Turn& lo,
                    const Turn& hi) {
    const Point2 n1 = add(c, lo.apply(n)), e1 = add(c, lo.apply(e)), n2 = add(c, hi.apply(n)),
                 e2 = add(c, hi.apply(e));
    if (e1 == e2) return;
    GPolygon pg;
    append(pg, Curve(rp(n1), rp(e1)));
    append(pg, Curve(Circle(rp(c), dot(e, e), CGAL::COUNTERCLOCKWISE), op(e1), op(e2)));
    append(pg, Curve(rp(e2), rp(n2)));
    if (sign(dot(n, n)) > 0)
      append(pg, Curve(Circle(rp(c), dot(n, n), CGAL::CLOCKWISE), op(n2), op(n1)));
    keep(std::move(pg));
  }
};

}  // namespace

struct CellRegion::Impl {
  GSet set;
  RegionStats stats;
};

CellRegion::CellRegion() : impl_(std::make_unique<Impl>()) {}
CellRegion::~CellRegion() = default;
CellRegion::CellRegion(const CellRegion& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
CellRegion& CellRegion::operator=(const CellRegion& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
CellRegion::CellRegion(CellRegion&&) noexcept = default;
CellRegion& CellRegion::operator=(CellRegion&&) noexcept = default;

bool CellRegion::contains(const Point2& p) const {
  return impl_->set.oriented_side(op(p)) != CGAL::ON_NEGATIVE_SIDE;
}

const RegionStats& CellRegion::stats() const {
  return impl_->stats;
}

namespace {
// Every boundary cycle of the set: the outer boundary of each polygon, then
// its holes.
template <class F>
void for_each_cycle(const GSet& set, F&& f) {
  std::vector<GPwh> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  for (const GPwh& p : parts) {
    if (!p.is_unbounded()) f(p.outer_boundary(), false);
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) f(*h, true);
  }
}

// The result's polygons, holes, arcs and segments into st.
void count_boundary(const GSet& set, RegionStats& st) {
  st.polygons = st.holes = st.arcs = st.segments = 0;
  for_each_cycle(set, [&](const GPolygon& pg, bool hole) {
    ++(hole ? st.holes : st.polygons);
    for (auto it = pg.curves_begin(); it != pg.curves_end(); ++it)
      ++(it->is_circular() ? st.arcs : st.segments);
  });
}
}  // namespace

std::vector<std::vector<RegionCurve>> CellRegion::boundary() const {
  std::vector<std::vector<RegionCurve>> out;
  for_each_cycle(impl_->set, [&](const GPolygon& pg, bool) {
    std::vector<RegionCurve> curves;
    for (auto it = pg.curves_begin(); it != pg.curves_end(); ++it) {
      RegionCurve rc;
      rc.x1 = CGAL::to_double(it->source().x());
      rc.y1 = CGAL::to_double(it->source().y());
      rc.x2 = CGAL::to_double(it->target().x());
      rc.y2 = CGAL::to_double(it->target().y());
      if (it->is_circular()) {
        const Circle& circ = it->supporting_circle();
        rc.arc = true;
        rc.cx = CGAL::to_double(circ.center().x());
        rc.cy = CGAL::to_double(circ.center().y());
        rc.radius = std::sqrt(CGAL::to_double(circ.squared_radius()));
        rc.ccw = it->orientation() == CGAL::COUNTERCLOCKWISE;
      }
      curves.push_back(rc);
    }
    out.push_back(std::move(curves));
  });
  return out;
}

// --- Boolean operations and queries ---------------------------------------

namespace {

// The arrangement of the set as CGAL's Boolean operations hold it (the base
// class's, without General_polygon_set_2's downcast).
using Aos = GSet::Base::Arrangement_on_surface_2;
const Aos& arrangement_of(const GSet& set) {
  return static_cast<const GSet::Base&>(set).arrangement();
}

CellRegion::Impl combined(const CellRegion::Impl& a, const CellRegion::Impl& b) {
  CellRegion::Impl out;
  out.stats.primitives = a.stats.primitives + b.stats.primitives;
  out.stats.tangent_pieces = a.stats.tangent_pieces + b.stats.tangent_pieces;
  out.stats.slack = std::max(a.stats.slack, b.stats.slack);
  return out;
}

// Rational bounds of a one-root number a0 + a1 sqrt(root).
RationalBounds bounds_of(const CoordNT& v) {
  if (!v.is_extended() || sign(v.a1()) == 0) return {v.a0(), v.a0()};
  const RationalBounds s = sqrt_bounds(v.root());
  Rational lo = v.a0() + v.a1() * s.lo, hi = v.a0() + v.a1() * s.hi;
  if (hi < lo) std::swap(lo, hi);
  return {lo, hi};
}

bool less(const CoordNT& a, const CoordNT& b) {
  return CGAL::compare(a, b) == CGAL::SMALLER;
}

// A rational of small denominator in the middle third of a rational gap
// strictly between lo < hi, checked exactly; nullopt when their bounds
// overlap (lo and hi closer than the bounds' width, 1e-30).
std::optional<Rational> strictly_between(const CoordNT& lo, const CoordNT& hi) {
  const Rational a = bounds_of(lo).hi, b = bounds_of(hi).lo;
  if (!(a < b)) return std::nullopt;
  const Rational third = (b - a) / 3;
  Rational m = simplest_rational(a + third, b - third);
  if (!less(lo, CoordNT(m)) || !less(CoordNT(m), hi)) return std::nullopt;
  return m;
}

// Is the x-monotone arc on the upper half of its circle?
bool is_upper(const XCurve& c) {
  return (c.orientation() == CGAL::COUNTERCLOCKWISE) != c.is_directed_right();
}

// The curve's y at x0, strictly inside its x-range (not vertical).
CoordNT y_at(const XCurve& c, const Rational& x0) {
  if (c.is_linear()) {
    const Line l = c.supporting_line();
    return CoordNT(Rational(-(l.a() * x0 + l.c()) / l.b()));
  }
  const Circle circ = c.supporting_circle();
  const Rational dx = x0 - circ.center().x();
  const Rational d = circ.squared_radius() - dx * dx;
  return CoordNT(circ.center().y(), Rational(is_upper(c) ? 1 : -1), d);
}

// Does the closed set of an arrangement of a regularized set hold the
// feature (every feature does once redundant edges are gone; checked)?
bool holds(Aos::Halfedge_const_handle h) {
  return h->face()->contained() || h->twin()->face()->contained();
}
bool holds(Aos::Vertex_const_handle v) {
  if (v->is_isolated()) return v->face()->contained();
  auto c = v->incident_halfedges(), first = c;
  do
    if (c->face()->contained()) return true;
  while (++c != first);
  return false;
}

// The overlay of two sets' arrangements, recording whether their closed sets
// meet: two contained faces overlap, or a feature of one's closed set lies on
// a feature of the other's. (CGAL's own test, oriented_side of two sets with
// Gps_do_intersect_functor, misses two boundary curves that meet at a point
// inside both, such as tangent circles: it reports them disjoint.)
struct MeetOverlay {
  using FaceC = Aos::Face_const_handle;
  using VertexC = Aos::Vertex_const_handle;
  using HalfedgeC = Aos::Halfedge_const_handle;
  bool closed = false;

  void create_face(FaceC f1, FaceC f2, Aos::Face_handle) {
    closed = closed || (f1->contained() && f2->contained());
  }
  void create_vertex(VertexC v1, VertexC v2, Aos::Vertex_handle) {
    closed = closed || (holds(v1) && holds(v2));
  }
  void create_vertex(VertexC v1, HalfedgeC h2, Aos::Vertex_handle) {
    closed = closed || (holds(v1) && holds(h2));
  }
  void create_vertex(HalfedgeC h1, VertexC v2, Aos::Vertex_handle) {
    closed = closed || (holds(h1) && holds(v2));
  }
  void create_vertex(HalfedgeC h1, HalfedgeC h2, Aos::Vertex_handle) {
    closed = closed || (holds(h1) && holds(h2));
  }
  void create_vertex(FaceC f1, VertexC v2, Aos::Vertex_handle) {
    closed = closed || (f1->contained() && holds(v2));
  }
  void create_vertex(VertexC v1, FaceC f2, Aos::Vertex_handle) {
    closed = closed || (holds(v1) && f2->contained());
  }
  void create_edge(HalfedgeC h1, HalfedgeC h2, Aos::Halfedge_handle) {
    closed = closed || (holds(h1) && holds(h2));
  }
  void create_edge(HalfedgeC h1, FaceC f2, Aos::Halfedge_handle) {
    closed = closed || (holds(h1) && f2->contained());
  }
  void create_edge(FaceC f1, HalfedgeC h2, Aos::Halfedge_handle) {
    closed = closed || (f1->contained() && holds(h2));
  }
};

}  // namespace

bool CellRegion::on_boundary(const Point2& p) const {
  return impl_->set.oriented_side(op(p)) == CGAL::ON_ORIENTED_BOUNDARY;
}

bool CellRegion::is_empty() const {
  const Aos& arr = arrangement_of(impl_->set);
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f)
    if (f->contained()) return false;
  return true;
}

bool CellRegion::intersects(const CellRegion& other) const {
  return impl_->set.do_intersect(other.impl_->set);
}

bool CellRegion::touches_or_intersects(const CellRegion& other) const {
  if (is_empty() || other.is_empty()) return false;
  Aos res;
  MeetOverlay meet;
  CGAL::overlay(arrangement_of(impl_->set), arrangement_of(other.impl_->set), res, meet);
  return meet.closed;
}

CellRegion intersection(const CellRegion& a, const CellRegion& b) {
  CellRegion out;
  *out.impl_ = combined(*a.impl_, *b.impl_);
  out.impl_->set.intersection(a.impl_->set, b.impl_->set);
  count_boundary(out.impl_->set, out.impl_->stats);
  return out;
}

CellRegion region_union(const CellRegion& a, const CellRegion& b) {
  CellRegion out;
  *out.impl_ = combined(*a.impl_, *b.impl_);
  out.impl_->set.join(a.impl_->set, b.impl_->set);
  count_boundary(out.impl_->set, out.impl_->stats);
  return out;
}

std::vector<CellRegion> CellRegion::components() const {
  std::vector<GPwh> parts;
  impl_->set.polygons_with_holes(std::back_inserter(parts));
  std::vector<CellRegion> out;
  for (const GPwh& p : parts) {
    CellRegion c;
    c.impl_->stats = impl_->stats;
    c.impl_->set.insert(p);
    count_boundary(c.impl_->set, c.impl_->stats);
    out.push_back(std::move(c));
  }
  return out;
}

std::optional<RegionBox> CellRegion::bbox() const {
  if (is_empty()) return std::nullopt;
  const Aos& arr = arrangement_of(impl_->set);
  std::optional<RegionBox> box;
  auto take = [&](const RationalBounds& x, const RationalBounds& y) {
    if (!box) {
      box = RegionBox{x.lo, y.lo, x.hi, y.hi};
      return;
    }
    box->xmin = std::min(box->xmin, x.lo);
    box->xmax = std::max(box->xmax, x.hi);
    box->ymin = std::min(box->ymin, y.lo);
    box->ymax = std::max(box->ymax, y.hi);
  };
  // The x-extremes are vertices (the curves are x-monotone); a y-extreme is
  // a vertex or the top or bottom point of an arc's circle inside its x-range.
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v)
    take(bounds_of(v->point().x()), bounds_of(v->point().y()));
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
    const XCurve& c = e->curve();
    if (!c.is_circular()) continue;
    const Circle circ = c.supporting_circle();
    const CoordNT cx(circ.center().x());
    if (less(cx, c.left().x()) || less(c.right().x(), cx)) continue;
    const RationalBounds r = sqrt_bounds(circ.squared_radius());
    const Rational y = circ.center().y();
    const RationalBounds x{circ.center().x(), circ.center().x()};
    take(x, is_upper(c) ? RationalBounds{y + r.lo, y + r.hi} : RationalBounds{y - r.hi, y - r.lo});
  }
  const Rational room(1, 1000000000);
  box->xmin = simplest_rational(box->xmin - room, box->xmin);
  box->ymin = simplest_rational(box->ymin - room, box->ymin);
  box->xmax = simplest_rational(box->xmax, box->xmax + room);
  box->ymax = simplest_rational(box->ymax, box->ymax + room);
  return box;
}

std::optional<Point2> CellRegion::interior_point() const {
  if (is_empty()) return std::nullopt;
  const Aos& arr = arrangement_of(impl_->set);
  std::vector<CoordNT> xs;
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v) xs.push_back(v->point().x());
  std::sort(xs.begin(), xs.end(), less);
  xs.erase(std::unique(xs.begin(), xs.end(),
                       [](const CoordNT& a, const CoordNT& b) {
                         return CGAL::compare(a, b) == CGAL::EQUAL;
                       }),
           xs.end());
  // The slabs between consecutive vertices' x, widest first: no vertex is
  // inside one, so every curve that meets it spans it and they do not cross
  // there.
  std::vector<std::size_t> slabs;
  for (std::size_t k = 0; k + 1 < xs.size(); ++k) slabs.push_back(k);
  auto width = [&](std::size_t k) { return CGAL::to_double(xs[k + 1]) - CGAL::to_double(xs[k]); };
  std::stable_sort(slabs.begin(), slabs.end(),
                   [&](std::size_t a, std::size_t b) { return width(a) > width(b); });
  for (std::size_t k : slabs) {
    const std::optional<Rational> x0 = strictly_between(xs[k], xs[k + 1]);
    if (!x0) continue;
    const CoordNT cx0(*x0);
    std::vector<CoordNT> ys;
    for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
      const XCurve& c = e->curve();
      if (less(c.left().x(), cx0) && less(cx0, c.right().x())) ys.push_back(y_at(c, *x0));
    }
    std::sort(ys.begin(), ys.end(), less);
    std::optional<Point2> best;
    double tallest = -1;
    for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
      const double h = CGAL::to_double(ys[j + 1]) - CGAL::to_double(ys[j]);
      if (h <= tallest) continue;
      const std::optional<Rational> y = strictly_between(ys[j], ys[j + 1]);
      if (!y) continue;
      const Point2 p{*x0, *y};
      if (impl_->set.oriented_side(op(p)) != CGAL::ON_POSITIVE_SIDE) continue;
      best = p;
      tallest = h;
    }
    if (best && contains(*best) && !on_boundary(*best)) return best;
  }
  throw std::logic_error("cell region: no interior point found in a nonempty region");
}

CellRegion swept_segment_region(const SweptSegment& s, const Rational& slack, bool validate) {
  if (sign(slack) <= 0) throw std::invalid_argument("cell region: the slack must be positive");
  if (sign(s.r) < 0) throw std::invalid_argument("cell region: negative radius");
  const bool translation = s.v1 == s.v2;
  if (!translation && !(s.c1 == s.c2))
    throw std::invalid_argument("cell region: neither a translation nor a turn");
  Builder b;
  b.r = s.r;
  b.room = slack / 4;
  if (sign(s.r) == 0) {
    // W can be a segment or have whiskers, which a regularized polygon set
    // cannot hold: thicken by an eighth of the slack.
    b.r = slack / 8;
    b.grown = b.r;
    b.room = slack / 8;
    b.note_excess(Rational(0));
  }
  b.tangent_budget = slack / 2;
  b.validate = validate;
  const auto pieces = quarter_pieces(s.theta);
  if (translation) {
    const Point2 &a1 = s.c1, &a2 = s.c2, &v = s.v1;
    const Rational R2 = dot(v, v);
    if (sign(R2) == 0 || a1 == a2) {
      // A point moving along the arc, or a segment that does not turn: one of
      // the two shapes below with the other degenerate.
      if (sign(R2) == 0) {
        b.band(add(a1, v), add(a2, v));
        b.corner(add(a1, v));
      } else {
        for (const auto& [lo, hi] : pieces) b.arc_band(a1, lo.apply(v), hi.apply(v), R2);
      }
    } else {
      for (const auto& [lo, hi] : pieces) {
        b.translated(a1, a2, v, lo, hi, R2);
        b.arc_band(a1, lo.apply(v), hi.apply(v), R2);
        b.arc_band(a2, lo.apply(v), hi.apply(v), R2);
      }
      // The segment's copies at the range's ends, and at a quarter cut where
      // the arc's tangent is parallel to the segment (the extreme copy).
      const Point2 d = sub(a2, a1);
      for (std::size_t k = 0; k < pieces.size(); ++k) {
        const Point2 P = pieces[k].first.apply(v);
        if ((k == 0 && !s.theta.whole) || sign(dot(d, P)) == 0) b.band(add(a1, P), add(a2, P));
      }
      if (!s.theta.whole) {
        const Point2 P = pieces.back().second.apply(v);
        b.band(add(a1, P), add(a2, P));
      }
    }
  } else {
    const Point2& c = s.c1;
    const Point2 &u1 = s.v1, &u2 = s.v2, e = sub(u2, u1);
    const Rational e2 = dot(e, e);
    // The foot of the perpendicular from c: the nearest point of the line.
    const Rational t = sign(e2) == 0 ? Rational(0) : Rational(-dot(u1, e) / e2);
    const Point2 f = add(u1, scale(e, t));
    std::vector<std::pair<Point2, Point2>> halves;  // (near, far)
    std::vector<Point2> traced{u1, u2};
    if (sign(e2) == 0) {
      halves.emplace_back(u1, u1);
    } else if (sign(t) > 0 && t < 1) {
      halves.emplace_back(f, u1);
      halves.emplace_back(f, u2);
      traced.push_back(f);
    } else if (sign(t) <= 0) {
      halves.emplace_back(u1, u2);
    } else {
      halves.emplace_back(u2, u1);
    }
    for (const auto& [lo, hi] : pieces) {
      if (sign(e2) > 0)
        for (const auto& [n, far] : halves) b.turned_piece(c, n, far, lo, hi);
      for (const Point2& q : traced) b.arc_band(c, lo.apply(q), hi.apply(q), dot(q, q));
    }
    if (!s.theta.whole) {
      for (const Turn& at : {pieces.front().first, pieces.back().second})
        b.band(add(c, at.apply(u1)), add(c, at.apply(u2)));
    }
  }
  CellRegion out;
  out.impl_->set.join(b.polys.begin(), b.polys.end());
  out.impl_->stats = b.stats;
  count_boundary(out.impl_->set, out.impl_->stats);
  return out;
}

SweptSegment contact_sweep(const ContactModel& model, const ContactEnvelope& env,
                           const TurnRange& theta) {
  const BasicContact& c = model.contacts()[static_cast<std::size_t>(env.contact)];
  const Task& task = model.task();
  const Polygon& B = task.moving.vertices;
  const Polygon& A = task.statics[static_cast<std::size_t>(c.object)].vertices;
  const Point2 zero{Rational(0), Rational(0)};
  if (c.type == ContactType::VertexOnEdge) {
    // p + R(theta) b on [a_j, a_j+1] ⊕ disc(r): p in [a_j, a_j+1] - R(theta) b ⊕ disc(r).
    const Point2 v = sub(zero, B[static_cast<std::size_t>(c.moving)]);
    return {A[static_cast<std::size_t>(c.fixed)], v, next_vertex(A, c.fixed), v, theta, env.r};
  }
  // R(-theta)(a - p) on [b_i, b_i+1] ⊕ disc(r): p in a - R(theta) [b_i, b_i+1] ⊕ disc(r).
  const Point2& a = A[static_cast<std::size_t>(c.fixed)];
  return {a,     sub(zero, B[static_cast<std::size_t>(c.moving)]),
          a,     sub(zero, next_vertex(B, c.moving)),
          theta, env.r};
}

CellRegion contacts_cut(const ContactModel& model, const Envelopes& env,
                        const std::vector<int>& contacts, const Turn& phi) {
  std::optional<CellRegion> acc;
  for (int h : contacts) {
    const ContactEnvelope& e = env.contacts[static_cast<std::size_t>(h)];
    if (!orientation_in_envelope(e, phi)) return {};
    CellRegion r =
        swept_segment_region(contact_sweep(model, e, arc_at(e, phi)), env.requested_slack);
    acc = acc ? intersection(*acc, r) : std::move(r);
    if (acc->is_empty()) break;
  }
  return acc ? std::move(*acc) : CellRegion();
}

CellRegion cell_region(const ContactModel& model, const ContactEnvelope& env,
                       const EnvelopeCell& cell, const Rational& slack) {
  return swept_segment_region(contact_sweep(model, env, cell.theta), slack);
}

std::vector<std::vector<RegionStats>> cell_region_stats(
    const ContactModel& model, const Envelopes& env,
    const std::function<void(std::size_t, std::size_t)>& progress) {
  std::size_t total = 0, done = 0;
  for (const ContactEnvelope& e : env.contacts) total += e.cells.size();
  std::vector<std::vector<RegionStats>> out;
  for (const ContactEnvelope& e : env.contacts) {
    out.emplace_back();
    for (const EnvelopeCell& cell : e.cells) {
      out.back().push_back(cell_region(model, e, cell, env.requested_slack).stats());
      if (progress) progress(++done, total);
    }
  }
  return out;
}

}  // namespace fineplan
