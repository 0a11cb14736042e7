// Exact predicates on rational polygons: orientation, area, point location,
// simplicity, and whether the open interiors of two polygons meet.
//
// Everything is decided exactly with Rational; nothing passes through double.
// interiors_overlap is the independent overlap oracle of the test suites: it
// uses plane geometry only, no configuration-space reasoning.
#pragma once

#include <cstddef>
#include <optional>

#include "kernel/geometry.h"

namespace fineplan {

// Sign of the cross product (b - a) x (c - a): +1 when a, b, c make a left
// (counter-clockwise) turn, -1 for a right turn, 0 when collinear.
int orientation_sign(const Point2& a, const Point2& b, const Point2& c);

// Twice the signed (shoelace) area: > 0 for a counter-clockwise polygon.
Rational twice_signed_area(const Polygon& polygon);

// Squared Euclidean distance |b - a|^2.
Rational squared_distance(const Point2& a, const Point2& b);

// Whether p lies on the closed segment [a, b] (endpoints included). For a == b
// this is p == a.
bool on_closed_segment(const Point2& p, const Point2& a, const Point2& b);

// Whether the closed segments [a, b] and [c, d] share at least one point.
bool closed_segments_intersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

// Whether [a, b] and [c, d] cross properly: they are not collinear and meet in
// exactly one point that is interior to both segments.
bool segments_cross_properly(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

enum class PointInPolygon { Inside, Boundary, Outside };

// Where p lies with respect to the closed region bounded by `polygon`: on an
// edge or vertex (Boundary), else by the winding number (non-zero: Inside).
// Works for any simple polygon, convex or not, of either orientation.
PointInPolygon locate(const Point2& p, const Polygon& polygon);

// Two edges (by index; edge k runs from vertex k to vertex k+1 mod n) that
// meet where they must not. first <= second; first == second names a
// zero-length edge.
struct EdgeConflict {
  std::size_t first = 0, second = 0;
};

// The first conflict in lexicographic order of (first, second), or nullopt
// when the polygon is simple: edges meet only at the shared endpoint of
// consecutive edges. A straight vertex (consecutive edges collinear, same
// direction) is allowed; an edge folding back onto its predecessor
// (collinear, opposite direction) is a conflict, as is a zero-length edge.
// Polygons with fewer than 3 vertices have no conflict but are not simple.
std::optional<EdgeConflict> find_self_intersection(const Polygon& polygon);

// find_self_intersection found nothing and there are at least 3 vertices.
// When not simple and `conflict` is given, stores the conflict there (left
// unchanged for fewer than 3 vertices).
bool is_simple(const Polygon& polygon, EdgeConflict* conflict = nullptr);

// Whether the open interiors of p and q intersect. Exact in every degenerate
// case: touching edges, flush collinear overlapping edges, vertex on vertex,
// vertex on edge, identical polygons, one inside the other, non-convex.
// Precondition: p and q are simple with non-zero area (either orientation).
bool interiors_overlap(const Polygon& p, const Polygon& q);

}  // namespace fineplan
