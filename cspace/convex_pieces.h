// Convex decomposition of a simple polygon (for the C-obstacle as a union of
// convex Minkowski sums, Lozano-Perez 1983; DESIGN §3).
#pragma once

#include <vector>

#include "kernel/geometry.h"

namespace fineplan {

// Pieces as lists of the polygon's own vertex indices, counter-clockwise.
// Every piece is convex; together they tile the polygon; a piece edge between
// consecutive original vertices (i, i+1 mod n) is an edge of the polygon, any
// other piece edge is a diagonal. Straight vertices (collinear neighbours) lie
// in the pieces whose edges run through them. A convex polygon is one piece.
// CGAL's approximate (Hertel-Mehlhorn) convex partition, exact predicates.
std::vector<std::vector<int>> convex_pieces(const Polygon& polygon);

}  // namespace fineplan
