#include "kernel/polygon.h"

#include "backend/interval.h"

#include <algorithm>
#include <vector>

namespace fineplan {

namespace {

Rational cross(const Point2& a, const Point2& b, const Point2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

Rational dot(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  return (b.x - a.x) * (d.x - c.x) + (b.y - a.y) * (d.y - c.y);
}

const Point2& vertex(const Polygon& polygon, std::size_t k) {
  return polygon[k % polygon.size()];
}

}  // namespace

int orientation_sign(const Point2& a, const Point2& b, const Point2& c) {
  return sgn(cross(a, b, c));
}

Rational twice_signed_area(const Polygon& polygon) {
  Rational area = 0;
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Point2& a = polygon[k];
    const Point2& b = vertex(polygon, k + 1);
    area += a.x * b.y - a.y * b.x;
  }
  return area;
}

Rational squared_distance(const Point2& a, const Point2& b) {
  return dot(a, b, a, b);
}

bool on_closed_segment(const Point2& p, const Point2& a, const Point2& b) {
  if (orientation_sign(a, b, p) != 0) return false;
  // Collinear: p is on [a, b] iff it lies in the bounding box.
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

bool segments_cross_properly(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int o1 = orientation_sign(a, b, c), o2 = orientation_sign(a, b, d);
  const int o3 = orientation_sign(c, d, a), o4 = orientation_sign(c, d, b);
  return o1 * o2 < 0 && o3 * o4 < 0;
}

bool closed_segments_intersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  if (segments_cross_properly(a, b, c, d)) return true;
  return on_closed_segment(c, a, b) || on_closed_segment(d, a, b) || on_closed_segment(a, c, d) ||
         on_closed_segment(b, c, d);
}

PointInPolygon locate(const Point2& p, const Polygon& polygon) {
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (on_closed_segment(p, polygon[k], vertex(polygon, k + 1))) return PointInPolygon::Boundary;
  }
  // Winding number (half-open crossing rule); p is on no edge, so every
  // orientation test below is non-zero where it matters.
  int winding = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Point2& a = polygon[k];
    const Point2& b = vertex(polygon, k + 1);
    if (a.y <= p.y) {
      if (b.y > p.y && orientation_sign(a, b, p) > 0) ++winding;
    } else {
      if (b.y <= p.y && orientation_sign(a, b, p) < 0) --winding;
    }
  }
  return winding != 0 ? PointInPolygon::Inside : PointInPolygon::Outside;
}

namespace {

// Do edges i < j of the polygon meet other than in the vertex that
// consecutive edges share?
bool edges_conflict(const Polygon& polygon, std::size_t i, std::size_t j) {
  const std::size_t n = polygon.size();
  const Point2& a = polygon[i];
  const Point2& b = vertex(polygon, i + 1);
  const Point2& c = polygon[j];
  const Point2& d = vertex(polygon, j + 1);
  if (j == i + 1) {
    // Share b == c. Two non-degenerate segments with a common endpoint
    // meet elsewhere only when collinear and pointing back.
    return orientation_sign(a, b, d) == 0 && sgn(dot(a, b, c, d)) < 0;
  }
  if (i == 0 && j == n - 1) {
    // Share a == d (edge n-1 ends where edge 0 starts).
    return orientation_sign(c, d, b) == 0 && sgn(dot(c, d, a, b)) < 0;
  }
  return closed_segments_intersect(a, b, c, d);
}

struct EdgeBox {
  double xlo, xhi, ylo, yhi;
};

}  // namespace

// The edge pairs whose bounding boxes meet, by a sweep over x (boxes from
// certified interval enclosures, so closed overlaps are conservative): each
// is decided exactly by edges_conflict. O(n log n + k) for k such pairs,
// instead of every pair (a 20 000-vertex polygon took minutes). The answer is
// the conflicting pair (i, j) first in lexicographic order, as the plain
// double loop over pairs found it.
std::optional<EdgeConflict> find_self_intersection(const Polygon& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return std::nullopt;
  for (std::size_t i = 0; i < n; ++i) {
    if (polygon[i] == vertex(polygon, i + 1)) return EdgeConflict{i, i};
  }
  std::vector<EdgeBox> box(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = polygon[i];
    const Point2& b = vertex(polygon, i + 1);
    const Interval ax = to_interval(a.x), ay = to_interval(a.y), bx = to_interval(b.x),
                   by = to_interval(b.y);
    box[i] = {std::min(ax.inf(), bx.inf()), std::max(ax.sup(), bx.sup()),
              std::min(ay.inf(), by.inf()), std::max(ay.sup(), by.sup())};
  }
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t p, std::size_t q) { return box[p].xlo < box[q].xlo; });
  std::optional<EdgeConflict> first;
  std::vector<std::size_t> active;
  for (std::size_t e : order) {
    const EdgeBox& be = box[e];
    std::erase_if(active, [&](std::size_t a) { return box[a].xhi < be.xlo; });
    for (std::size_t a : active) {
      if (box[a].yhi < be.ylo || be.yhi < box[a].ylo) continue;
      const std::size_t i = std::min(a, e), j = std::max(a, e);
      if (first && std::pair{first->first, first->second} < std::pair{i, j}) continue;
      if (edges_conflict(polygon, i, j)) first = EdgeConflict{i, j};
    }
    active.push_back(e);
  }
  return first;
}

bool is_simple(const Polygon& polygon, EdgeConflict* conflict) {
  if (polygon.size() < 3) return false;
  auto found = find_self_intersection(polygon);
  if (found && conflict) *conflict = *found;
  return !found;
}

// Why interiors_overlap is complete (P, Q simple, non-zero area; int, bd, ext
// are the open interior, the boundary and the open exterior, so that the
// plane is the disjoint union int Q + bd Q + ext Q by the Jordan curve
// theorem, with int Q connected and bd Q = closure(int Q) \ int Q).
//
// (1) A proper crossing of an edge e of P with an edge f of Q at X: since P
//     and Q are simple, near X the boundary of P is e alone and that of Q is f
//     alone, so near X int P and int Q are open half-discs bounded by two
//     transversal lines; they meet. -> overlap.
// (2) Otherwise every point of e on bd Q is an endpoint of e, a vertex of Q,
//     or lies in a collinear overlap of e with an edge of Q whose ends are
//     again endpoints of e or vertices of Q. Splitting e at its endpoints and
//     at the vertices of Q on it gives open pieces s that are connected and
//     either inside bd Q or disjoint from it; in the second case s lies wholly
//     in int Q or wholly in ext Q. So the midpoint of s decides s, and with
//     the split points (vertices of P: tested; vertices of Q: on bd Q) we know
//     for every point of bd P whether it is in int Q. A point of bd P in
//     int Q has a neighbourhood in int Q, and every neighbourhood of a point
//     of bd P meets int P. -> overlap.
// (3) Otherwise bd P misses int Q and bd Q misses int P. Suppose x is in
//     int P and int Q. int P is connected and misses bd Q, so it lies in
//     int Q + ext Q and, meeting int Q, lies in int Q; likewise int Q lies in
//     int P. Hence int P = int Q and bd P = bd Q. Conversely bd P = bd Q
//     gives int P = int Q (the bounded complementary component), which is not
//     empty. So the interiors meet exactly when the boundaries are the same
//     point set, which (2) has decided: every piece and vertex of P on bd Q
//     and every piece and vertex of Q on bd P.
namespace {

enum class BoundaryVerdict { EntersInterior, OnBoundary, Mixed };

// Cases (2) and the bookkeeping for (3): whether some point of bd p lies in
// int q, else whether all of bd p lies on bd q.
BoundaryVerdict classify_boundary(const Polygon& p, const Polygon& q) {
  bool all_on_boundary = true;
  // A point of bd p inside q decides at once; one outside q means that not
  // all of bd p is on bd q.
  auto inside = [&](const Point2& x) {
    const PointInPolygon where = locate(x, q);
    if (where == PointInPolygon::Outside) all_on_boundary = false;
    return where == PointInPolygon::Inside;
  };
  const std::size_t n = p.size();
  std::vector<Rational> splits;
  for (std::size_t k = 0; k < n; ++k) {
    const Point2& a = p[k];
    const Point2& b = vertex(p, k + 1);
    if (inside(a)) return BoundaryVerdict::EntersInterior;
    // Parameters in (0, 1) of the vertices of q on the open edge (a, b).
    const Rational length2 = squared_distance(a, b);
    splits.assign({Rational(0), Rational(1)});
    for (const Point2& w : q) {
      if (w == a || w == b || !on_closed_segment(w, a, b)) continue;
      splits.push_back(dot(a, b, a, w) / length2);
    }
    std::sort(splits.begin(), splits.end());
    splits.erase(std::unique(splits.begin(), splits.end()), splits.end());
    for (std::size_t s = 0; s + 1 < splits.size(); ++s) {
      const Rational t = (splits[s] + splits[s + 1]) / 2;
      const Point2 mid{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
      if (inside(mid)) return BoundaryVerdict::EntersInterior;
    }
  }
  return all_on_boundary ? BoundaryVerdict::OnBoundary : BoundaryVerdict::Mixed;
}

}  // namespace

bool interiors_overlap(const Polygon& p, const Polygon& q) {
  const std::size_t n = p.size(), m = q.size();
  // (1) proper crossings.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < m; ++j) {
      if (segments_cross_properly(p[i], vertex(p, i + 1), q[j], vertex(q, j + 1))) return true;
    }
  }
  // (2) pieces of either boundary inside the other interior.
  const BoundaryVerdict pq = classify_boundary(p, q);
  if (pq == BoundaryVerdict::EntersInterior) return true;
  const BoundaryVerdict qp = classify_boundary(q, p);
  if (qp == BoundaryVerdict::EntersInterior) return true;
  // (3) equal boundaries, equal interiors.
  return pq == BoundaryVerdict::OnBoundary && qp == BoundaryVerdict::OnBoundary;
}

}  // namespace fineplan
