// Exact polygon predicates (kernel/polygon.h): named degenerate cases, and a
// randomized cross-check of interiors_overlap against a second, independent
// method (ear-clipping triangulations and a separating-axis test per pair of
// triangles), with a fixed seed.
#include "kernel/polygon.h"

#include <gtest/gtest.h>

#include <array>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace fineplan {
namespace {

Point2 P(long x, long y) {
  return {Rational(x), Rational(y)};
}
Point2 P(const Rational& x, const Rational& y) {
  return {x, y};
}

Polygon rect(long x0, long y0, long x1, long y1) {
  return {P(x0, y0), P(x1, y0), P(x1, y1), P(x0, y1)};
}

Polygon translated(Polygon p, const Rational& dx, const Rational& dy) {
  for (Point2& v : p) {
    v.x += dx;
    v.y += dy;
  }
  return p;
}

Polygon reversed(Polygon p) {
  return Polygon(p.rbegin(), p.rend());
}

Polygon rotated_start(const Polygon& p, std::size_t k) {
  Polygon r;
  for (std::size_t i = 0; i < p.size(); ++i) r.push_back(p[(i + k) % p.size()]);
  return r;
}

// An L: the unit square [0,2]^2 without its upper-right quarter.
Polygon l_shape() {
  return {P(0, 0), P(2, 0), P(2, 1), P(1, 1), P(1, 2), P(0, 2)};
}

// ---------------------------------------------------------------------------
// Basic predicates.

TEST(PolygonPredicates, OrientationSign) {
  EXPECT_EQ(orientation_sign(P(0, 0), P(1, 0), P(0, 1)), 1);
  EXPECT_EQ(orientation_sign(P(0, 0), P(0, 1), P(1, 0)), -1);
  EXPECT_EQ(orientation_sign(P(0, 0), P(1, 1), P(3, 3)), 0);
  // Exact where double would round: (1/3, 1/3) is on the line y = x.
  EXPECT_EQ(orientation_sign(P(0, 0), P(1, 1), P(Rational(1, 3), Rational(1, 3))), 0);
  const Rational tiny("1/100000000000000000000000000000");
  EXPECT_EQ(orientation_sign(P(0, 0), P(1, 1), P(Rational(1, 3), Rational(1, 3) + tiny)), 1);
}

TEST(PolygonPredicates, TwiceSignedArea) {
  EXPECT_EQ(twice_signed_area(rect(0, 0, 2, 3)), 12);
  EXPECT_EQ(twice_signed_area(reversed(rect(0, 0, 2, 3))), -12);
  EXPECT_EQ(twice_signed_area(l_shape()), 6);
}

TEST(PolygonPredicates, OnClosedSegment) {
  EXPECT_TRUE(on_closed_segment(P(0, 0), P(0, 0), P(2, 2)));
  EXPECT_TRUE(on_closed_segment(P(2, 2), P(0, 0), P(2, 2)));
  EXPECT_TRUE(on_closed_segment(P(1, 1), P(0, 0), P(2, 2)));
  EXPECT_FALSE(on_closed_segment(P(3, 3), P(0, 0), P(2, 2)));
  EXPECT_FALSE(on_closed_segment(P(1, 0), P(0, 0), P(2, 2)));
  EXPECT_TRUE(on_closed_segment(P(1, 1), P(1, 1), P(1, 1)));
  EXPECT_FALSE(on_closed_segment(P(1, 2), P(1, 1), P(1, 1)));
}

TEST(PolygonPredicates, SegmentIntersection) {
  EXPECT_TRUE(segments_cross_properly(P(0, 0), P(2, 2), P(0, 2), P(2, 0)));
  EXPECT_FALSE(segments_cross_properly(P(0, 0), P(2, 0), P(1, 0), P(1, 2)));  // T-touch
  EXPECT_TRUE(closed_segments_intersect(P(0, 0), P(2, 0), P(1, 0), P(1, 2)));
  EXPECT_FALSE(segments_cross_properly(P(0, 0), P(2, 0), P(1, 0), P(3, 0)));  // collinear
  EXPECT_TRUE(closed_segments_intersect(P(0, 0), P(2, 0), P(1, 0), P(3, 0)));
  EXPECT_TRUE(closed_segments_intersect(P(0, 0), P(2, 0), P(2, 0), P(3, 5)));
  EXPECT_FALSE(closed_segments_intersect(P(0, 0), P(2, 0), P(3, 0), P(4, 0)));
  EXPECT_FALSE(closed_segments_intersect(P(0, 0), P(2, 0), P(0, 1), P(2, 1)));
}

TEST(PolygonPredicates, LocateConvexAndNonConvex) {
  const Polygon l = l_shape();
  EXPECT_EQ(locate(P(Rational(1, 2), Rational(1, 2)), l), PointInPolygon::Inside);
  EXPECT_EQ(locate(P(Rational(3, 2), Rational(3, 2)), l), PointInPolygon::Outside);  // the notch
  EXPECT_EQ(locate(P(1, 1), l), PointInPolygon::Boundary);               // reflex vertex
  EXPECT_EQ(locate(P(Rational(3, 2), 1), l), PointInPolygon::Boundary);  // notch edge
  EXPECT_EQ(locate(P(0, 2), l), PointInPolygon::Boundary);               // vertex
  EXPECT_EQ(locate(P(3, 1), l), PointInPolygon::Outside);                // ray through a vertex
  EXPECT_EQ(locate(P(-1, 1), l), PointInPolygon::Outside);
  EXPECT_EQ(locate(P(Rational(1, 2), 1), l),
            PointInPolygon::Inside);  // level with the reflex vertex
  EXPECT_EQ(locate(P(Rational(1, 2), 1), reversed(l)), PointInPolygon::Inside);
}

// ---------------------------------------------------------------------------
// Simplicity.

TEST(PolygonSimple, ConvexAndStraightVertexAreSimple) {
  EXPECT_TRUE(is_simple(rect(0, 0, 1, 1)));
  EXPECT_TRUE(is_simple(l_shape()));
  // A straight vertex (1, 0) between collinear edges is allowed.
  EXPECT_TRUE(is_simple({P(0, 0), P(1, 0), P(2, 0), P(2, 2), P(0, 2)}));
  EXPECT_TRUE(is_simple(reversed(l_shape())));
}

TEST(PolygonSimple, BowTieNamesCrossingEdges) {
  EdgeConflict c;
  EXPECT_FALSE(is_simple({P(0, 0), P(2, 2), P(2, 0), P(0, 2)}, &c));
  EXPECT_EQ(c.first, 0u);
  EXPECT_EQ(c.second, 2u);
}

TEST(PolygonSimple, FoldBackIsNotSimple) {
  EdgeConflict c;
  // Edge 1 (2,0)->(1,0) folds back onto edge 0.
  EXPECT_FALSE(is_simple({P(0, 0), P(2, 0), P(1, 0), P(1, 2)}, &c));
  EXPECT_EQ(c.first, 0u);
  EXPECT_EQ(c.second, 1u);
  // Fold at vertex 0 (between the last and the first edge).
  EXPECT_FALSE(is_simple({P(0, 0), P(3, 0), P(3, 3), P(2, 0)}, &c));
  // Degenerate triangles fold.
  EXPECT_FALSE(is_simple({P(0, 0), P(1, 0), P(2, 0)}));
  EXPECT_FALSE(is_simple({P(0, 0), P(2, 0), P(1, 0)}));
}

TEST(PolygonSimple, TouchingVertexAndEdgeIsNotSimple) {
  EdgeConflict c;
  // Vertex 4 (1, 0) touches edge 0.
  EXPECT_FALSE(is_simple({P(0, 0), P(2, 0), P(2, 2), P(1, 2), P(1, 0), P(0, 2)}, &c));
  // Two non-consecutive vertices at the same point (figure eight).
  EXPECT_FALSE(is_simple({P(0, 0), P(1, 1), P(2, 0), P(2, 2), P(1, 1), P(0, 2)}));
  // Zero-length edge.
  EXPECT_FALSE(is_simple({P(0, 0), P(1, 0), P(1, 0), P(0, 1)}, &c));
  EXPECT_EQ(c.first, 1u);
  EXPECT_EQ(c.second, 1u);
  EXPECT_FALSE(is_simple({P(0, 0), P(1, 0), P(0, 1), P(0, 0)}, &c));
  EXPECT_EQ(c.first, 3u);
  EXPECT_FALSE(is_simple({P(0, 0), P(1, 0)}));
}

// ---------------------------------------------------------------------------
// Degenerate cases of interiors_overlap, named after the case.

struct OverlapCase {
  std::string name;
  Polygon p, q;
  bool overlap;
};

std::vector<OverlapCase> overlap_cases() {
  const Rational half(1, 2);
  std::vector<OverlapCase> cases = {
      {"disjoint", rect(0, 0, 1, 1), rect(2, 0, 3, 1), false},
      {"flush_full_edge", rect(0, 0, 1, 1), rect(1, 0, 2, 1), false},
      {"flush_partial_edge", rect(0, 0, 2, 2), rect(2, 1, 3, 5), false},
      {"flush_shifted", rect(0, 0, 2, 1), rect(1, 1, 3, 2), false},
      {"vertex_on_vertex", rect(0, 0, 1, 1), rect(1, 1, 2, 2), false},
      {"t_touch_vertex_on_edge", rect(0, 0, 4, 1), {P(1, 2), P(2, 1), P(3, 2)}, false},
      {"t_touch_edge_into_edge", rect(0, 0, 4, 1), rect(1, 1, 2, 3), false},
      {"identical", rect(0, 0, 1, 1), rect(0, 0, 1, 1), true},
      {"identical_reindexed", l_shape(), rotated_start(l_shape(), 3), true},
      {"identical_reversed", l_shape(), reversed(l_shape()), true},
      {"identical_with_straight_vertex",
       rect(0, 0, 2, 2),
       {P(0, 0), P(1, 0), P(2, 0), P(2, 2), P(0, 2)},
       true},
      {"nested_strictly", rect(0, 0, 10, 10), rect(2, 2, 3, 3), true},
      {"nested_flush_corner", rect(0, 0, 10, 10), rect(0, 0, 3, 3), true},
      {"nested_flush_side", rect(0, 0, 10, 10), rect(0, 2, 10, 3), true},
      {"overlap_proper_cross", rect(0, 0, 2, 2), rect(1, 1, 3, 3), true},
      {"cross_no_vertex_inside", rect(0, 1, 3, 2), rect(1, 0, 2, 3), true},
      {"l_notch_square_fits", l_shape(), rect(1, 1, 2, 2), false},
      {"l_notch_square_fits_far", l_shape(), rect(1, 1, 3, 3), false},
      {"l_notch_square_too_big", l_shape(), translated(rect(1, 1, 2, 2), -half, 0), true},
      {"l_notch_triangle_vertex_in_corner", l_shape(), {P(1, 1), P(2, 2), P(1, 2)}, false},
      {"l_notch_diagonal_edge", l_shape(), {P(2, 1), P(1, 2), P(2, 2)}, false},
      {"l_notch_triangle_flush_on_diagonal", l_shape(), {P(2, 1), P(3, 3), P(0, 3)}, false},
      {"l_notch_triangle_overlaps", l_shape(), translated({P(3, 0), P(3, 3), P(0, 3)}, -half, 0),
       true},
      // A triangle whose vertices all lie on the L's boundary, spanning the
      // notch: its edge from (2,1) to (1,2) stays outside, but the edge
      // (0,0)-(2,1) runs inside the L.
      {"triangle_vertices_on_boundary", l_shape(), {P(0, 0), P(2, 1), P(1, 2)}, true},
      {"tiny_overlap", rect(0, 0, 1, 1),
       translated(rect(0, 0, 1, 1), Rational(1) - Rational("1/1000000000000000000000000"), 0),
       true},
      {"tiny_gap", rect(0, 0, 1, 1),
       translated(rect(0, 0, 1, 1), Rational(1) + Rational("1/1000000000000000000000000"), 0),
       false},
      // Two combs interleaving exactly: teeth flush on both sides.
      {"interleaved_combs",
       {P(0, 0), P(5, 0), P(5, 1), P(4, 1), P(4, 3), P(3, 3), P(3, 1), P(2, 1), P(2, 3), P(1, 3),
        P(1, 1), P(0, 1)},
       {P(0, 1), P(1, 1), P(1, 3), P(2, 3), P(2, 1), P(3, 1), P(3, 3), P(4, 3), P(4, 1), P(5, 1),
        P(5, 4), P(0, 4)},
       false},
      {"triangle_apex_in_edge_midpoint", rect(0, 0, 2, 2), {P(1, 2), P(3, 3), P(0, 3)}, false},
      {"diamond_in_square_touching_sides",
       rect(0, 0, 2, 2),
       {P(1, 0), P(2, 1), P(1, 2), P(0, 1)},
       true},
      {"diamond_around_square_corners",
       {P(1, -1), P(3, 1), P(1, 3), P(-1, 1)},
       rect(0, 0, 2, 2),
       true},
  };
  return cases;
}

class InteriorsOverlapCase : public ::testing::TestWithParam<OverlapCase> {};

TEST_P(InteriorsOverlapCase, MatchesExpectedInBothOrders) {
  const OverlapCase& c = GetParam();
  ASSERT_TRUE(is_simple(c.p)) << c.name;
  ASSERT_TRUE(is_simple(c.q)) << c.name;
  EXPECT_EQ(interiors_overlap(c.p, c.q), c.overlap) << c.name;
  EXPECT_EQ(interiors_overlap(c.q, c.p), c.overlap) << c.name;
  EXPECT_EQ(interiors_overlap(reversed(c.p), c.q), c.overlap) << c.name;
  EXPECT_EQ(interiors_overlap(rotated_start(c.p, 1), reversed(c.q)), c.overlap) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Degenerate, InteriorsOverlapCase, ::testing::ValuesIn(overlap_cases()),
                         [](const ::testing::TestParamInfo<OverlapCase>& info) {
                           return info.param.name;
                         });

// ---------------------------------------------------------------------------
// The brute-force oracle: triangulate both polygons by ear clipping and test
// every pair of triangles with the separating-axis theorem. Open interiors of
// two polygons meet iff the open interiors of some pair of their triangles
// meet (the triangle edges are a null set); for two convex polygons the open
// interiors are disjoint iff the closed outer half-plane of some edge of one
// holds the whole other one.

using Triangle = std::array<Point2, 3>;

Rational cross3(const Point2& a, const Point2& b, const Point2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

bool in_closed_triangle(const Point2& p, const Point2& a, const Point2& b, const Point2& c) {
  return cross3(a, b, p) >= 0 && cross3(b, c, p) >= 0 && cross3(c, a, p) >= 0;
}

// Ear clipping of a simple polygon; straight vertices are dropped first. An
// ear is a strictly convex vertex whose closed triangle holds no other vertex.
bool triangulate(Polygon poly, std::vector<Triangle>& out) {
  Rational area = 0;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Point2& a = poly[k];
    const Point2& b = poly[(k + 1) % poly.size()];
    area += a.x * b.y - a.y * b.x;
  }
  if (area < 0) poly = Polygon(poly.rbegin(), poly.rend());
  auto drop_straight = [&poly] {
    bool changed = true;
    while (changed && poly.size() > 3) {
      changed = false;
      for (std::size_t k = 0; k < poly.size(); ++k) {
        const std::size_t n = poly.size();
        if (cross3(poly[(k + n - 1) % n], poly[k], poly[(k + 1) % n]) == 0) {
          poly.erase(poly.begin() + static_cast<long>(k));
          changed = true;
          break;
        }
      }
    }
  };
  drop_straight();
  while (poly.size() > 3) {
    const std::size_t n = poly.size();
    bool clipped = false;
    for (std::size_t k = 0; k < n && !clipped; ++k) {
      const Point2& a = poly[(k + n - 1) % n];
      const Point2& b = poly[k];
      const Point2& c = poly[(k + 1) % n];
      if (cross3(a, b, c) <= 0) continue;
      bool empty = true;
      for (std::size_t j = 0; j < n && empty; ++j) {
        if (j == k || j == (k + 1) % n || j == (k + n - 1) % n) continue;
        if (in_closed_triangle(poly[j], a, b, c)) empty = false;
      }
      if (!empty) continue;
      out.push_back({a, b, c});
      poly.erase(poly.begin() + static_cast<long>(k));
      clipped = true;
    }
    if (!clipped) return false;
    drop_straight();
  }
  if (cross3(poly[0], poly[1], poly[2]) <= 0) return false;
  out.push_back({poly[0], poly[1], poly[2]});
  return true;
}

// Open interiors of two counter-clockwise triangles meet.
bool triangles_overlap(const Triangle& s, const Triangle& t) {
  auto separates = [](const Triangle& a, const Triangle& b) {
    for (int e = 0; e < 3; ++e) {
      const Point2& p = a[e];
      const Point2& q = a[(e + 1) % 3];
      if (cross3(p, q, b[0]) <= 0 && cross3(p, q, b[1]) <= 0 && cross3(p, q, b[2]) <= 0) {
        return true;
      }
    }
    return false;
  };
  return !separates(s, t) && !separates(t, s);
}

bool brute_force_overlap(const Polygon& p, const Polygon& q) {
  std::vector<Triangle> tp, tq;
  EXPECT_TRUE(triangulate(p, tp));
  EXPECT_TRUE(triangulate(q, tq));
  for (const Triangle& s : tp) {
    for (const Triangle& t : tq) {
      if (triangles_overlap(s, t)) return true;
    }
  }
  return false;
}

TEST(InteriorsOverlapOracle, AgreesOnNamedCases) {
  for (const OverlapCase& c : overlap_cases()) {
    EXPECT_EQ(brute_force_overlap(c.p, c.q), c.overlap) << c.name;
  }
}

// Random simple polygons on a small integer grid (so that flush edges, shared
// vertices and vertices on edges are frequent): grid points sorted by angle
// around a centre that is collinear with no two grid points.
class RandomPolygons {
 public:
  explicit RandomPolygons(unsigned seed) : rng_(seed) {}

  Polygon star(int grid) {
    for (;;) {
      std::uniform_int_distribution<int> count(3, 8), coord(0, grid);
      const int k = count(rng_);
      Polygon pts;
      while (static_cast<int>(pts.size()) < k) {
        Point2 v = P(coord(rng_), coord(rng_));
        bool seen = false;
        for (const Point2& w : pts) seen = seen || w == v;
        if (!seen) pts.push_back(v);
      }
      const Point2 c{Rational(grid, 2) + Rational(1, 7), Rational(grid, 2) + Rational(1, 13)};
      auto half = [&c](const Point2& v) { return v.y > c.y || (v.y == c.y && v.x > c.x) ? 0 : 1; };
      std::sort(pts.begin(), pts.end(), [&](const Point2& a, const Point2& b) {
        if (half(a) != half(b)) return half(a) < half(b);
        return cross3(c, a, b) > 0;
      });
      if (is_simple(pts) && twice_signed_area(pts) != 0) return pts;
    }
  }

  Polygon with_straight_vertices(Polygon p) {
    std::bernoulli_distribution insert(0.3);
    Polygon out;
    for (std::size_t k = 0; k < p.size(); ++k) {
      out.push_back(p[k]);
      if (insert(rng_)) {
        const Point2& b = p[(k + 1) % p.size()];
        out.push_back({(p[k].x + b.x) / 2, (p[k].y + b.y) / 2});
      }
    }
    return out;
  }

  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

 private:
  std::mt19937 rng_;
};

TEST(InteriorsOverlapOracle, RandomizedCrossCheck) {
  RandomPolygons gen(20240611u);
  int overlapping = 0, disjoint = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Polygon p = gen.star(6);
    Polygon q;
    switch (gen.pick(0, 4)) {
      case 0:  // an independent polygon
        q = gen.star(6);
        break;
      case 1:  // a translate of p by a grid vector: flush edges, shared vertices
        q = translated(p, gen.pick(-3, 3), gen.pick(-3, 3));
        break;
      case 2:  // the same polygon, written differently
        q = rotated_start(gen.with_straight_vertices(p), static_cast<std::size_t>(gen.pick(0, 5)));
        if (gen.pick(0, 1)) q = reversed(q);
        break;
      case 3: {  // an axis-aligned rectangle on the grid
        const int x0 = gen.pick(0, 5), y0 = gen.pick(0, 5);
        q = rect(x0, y0, x0 + gen.pick(1, 3), y0 + gen.pick(1, 3));
        break;
      }
      default:  // a half-grid translate
        q = translated(gen.star(6), Rational(gen.pick(-4, 4), 2), Rational(gen.pick(-4, 4), 2));
        break;
    }
    if (gen.pick(0, 2) == 0) p = gen.with_straight_vertices(p);
    ASSERT_TRUE(is_simple(p));
    ASSERT_TRUE(is_simple(q));
    const bool expected = brute_force_overlap(p, q);
    ASSERT_EQ(interiors_overlap(p, q), expected) << "trial " << trial;
    ASSERT_EQ(interiors_overlap(q, p), expected) << "trial " << trial;
    (expected ? overlapping : disjoint)++;
  }
  // Both answers must be well represented for the check to mean something.
  EXPECT_GT(overlapping, 500);
  EXPECT_GT(disjoint, 500);
}

// locate against the triangulation: a point is Inside iff it is strictly
// inside a triangle or on a diagonal, which we avoid by sampling off-grid.
TEST(LocateOracle, RandomizedCrossCheck) {
  RandomPolygons gen(7u);
  for (int trial = 0; trial < 300; ++trial) {
    const Polygon p = gen.star(6);
    std::vector<Triangle> tris;
    ASSERT_TRUE(triangulate(p, tris));
    for (int s = 0; s < 20; ++s) {
      const Point2 x{Rational(gen.pick(-2, 50), 7), Rational(gen.pick(-2, 50), 7)};
      bool inside_some = false, on_some_closed = false;
      for (const Triangle& t : tris) {
        if (in_closed_triangle(x, t[0], t[1], t[2])) on_some_closed = true;
        if (cross3(t[0], t[1], x) > 0 && cross3(t[1], t[2], x) > 0 && cross3(t[2], t[0], x) > 0) {
          inside_some = true;
        }
      }
      const PointInPolygon loc = locate(x, p);
      if (inside_some) {
        EXPECT_EQ(loc, PointInPolygon::Inside);
      }
      if (!on_some_closed) {
        EXPECT_EQ(loc, PointInPolygon::Outside);
      }
    }
  }
}

// The sweep of find_self_intersection against every pair, on random vertex
// lists of a small grid (many are not simple: crossings, touchings, folds,
// collinear overlaps): the same first conflict in lexicographic order.
std::optional<EdgeConflict> every_pair_conflict(const Polygon& p) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    if (p[i] == p[(i + 1) % n]) return EdgeConflict{i, i};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const Point2 &a = p[i], &b = p[(i + 1) % n], &c = p[j], &d = p[(j + 1) % n];
      bool meet = false;
      if (j == i + 1) {
        meet = orientation_sign(a, b, d) == 0 && on_closed_segment(d, a, b);
        meet = meet || (orientation_sign(a, b, d) == 0 && on_closed_segment(a, c, d));
      } else if (i == 0 && j == n - 1) {
        meet = orientation_sign(c, d, b) == 0 &&
               (on_closed_segment(b, c, d) || on_closed_segment(c, a, b));
      } else {
        meet = closed_segments_intersect(a, b, c, d);
      }
      if (meet) return EdgeConflict{i, j};
    }
  return std::nullopt;
}

TEST(SelfIntersection, SweepFindsTheFirstConflictOfEveryPair) {
  std::mt19937 rng(20261218u);
  std::uniform_int_distribution<int> count(3, 9), coord(0, 4);
  int simple = 0, conflicts = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    Polygon p;
    const int k = count(rng);
    for (int v = 0; v < k; ++v) p.push_back(P(coord(rng), coord(rng)));
    const auto want = every_pair_conflict(p), got = find_self_intersection(p);
    ASSERT_EQ(want.has_value(), got.has_value()) << trial;
    if (want) {
      EXPECT_EQ(want->first, got->first) << trial;
      EXPECT_EQ(want->second, got->second) << trial;
      ++conflicts;
    } else {
      ++simple;
    }
  }
  EXPECT_GT(simple, 200);
  EXPECT_GT(conflicts, 5000);
}

// A simple polygon of 20 000 vertices (a regular polygon on rational points
// of the unit circle, scaled) is accepted; every pair would be 2e8 tests.
TEST(SelfIntersection, LargeSimplePolygonIsAccepted) {
  Polygon p;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    // t = tan(theta / 2) increasing through (-inf, inf): distinct rational
    // points (1 - t^2, 2t) / (1 + t^2) counter-clockwise around the circle.
    const Rational t(2 * k - n + 1, 2 * 64);
    p.push_back(
        P(Rational((1 - t * t) / (1 + t * t)) * 1000, Rational(2 * t / (1 + t * t)) * 1000));
  }
  EXPECT_TRUE(is_simple(p));
  std::swap(p[10], p[12]);  // a crossing
  EXPECT_FALSE(is_simple(p));
}

}  // namespace
}  // namespace fineplan
