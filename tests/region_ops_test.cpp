// The Boolean operations and queries of cell regions (uncertainty/cell_region.h)
// against exact pointwise membership of their operands: at every probe point
// (a rational grid, random rational points with explicit seeds, and points
// bisected onto the operands' and the result's boundaries) the side of the
// result (inside, on the boundary, outside; contains and on_boundary) is
// decided from the operands' sides:
//   intersection: outside if either is, inside if both are, on the boundary
//     if one is on it and the other inside, on it or outside if both are on
//     theirs (the regularized intersection drops where they only touch);
//   union: inside if either is, outside if both are, on the boundary if one
//     is on it and the other outside, on it or inside if both are on theirs;
// so A∩B contains p ⟺ A and B contain p, and A∪B contains p ⟺ A or B does,
// at every point not on a boundary (those are counted apart). Components:
// every point of a region is in exactly one of them, on the same side of it,
// none elsewhere, no two touch, and their number is the known one (regions
// touching at a point are one). interior_point is inside and off the boundary, bbox holds
// every point of the region. On regions of the fixtures' envelope cells
// (overlapping pairs and triples, and copies moved far away), on random
// swept segments, and on stadiums and discs whose boundaries the grid hits
// (touching along a segment, tangent at a point, overlapping in a square).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "kernel/task.h"
#include "tests/support/fixtures.h"
#include "uncertainty/cell_region.h"
#include "uncertainty/envelope.h"

namespace fineplan {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

Rational frac(long p, long q) {
  Rational out(p, q);
  out.canonicalize();
  return out;
}

std::string str(const Point2& p) {
  std::string out = "(";
  out += p.x.get_str();
  out += ", ";
  out += p.y.get_str();
  out += ")";
  return out;
}

enum class Side { Out, On, In };

Side side(const CellRegion& r, const Point2& p) {
  if (!r.contains(p)) return Side::Out;
  return r.on_boundary(p) ? Side::On : Side::In;
}

const char* name(Side s) {
  return s == Side::Out ? "outside" : s == Side::On ? "on the boundary" : "inside";
}

// The sides the intersection (union) may have at a point where the operands
// have sides a and b.
bool intersection_allows(Side a, Side b, Side r) {
  if (a == Side::Out || b == Side::Out) return r == Side::Out;
  if (a == Side::In && b == Side::In) return r == Side::In;
  if (a == Side::On && b == Side::On) return r != Side::In;
  return r == Side::On;
}
bool union_allows(Side a, Side b, Side r) {
  if (a == Side::In || b == Side::In) return r == Side::In;
  if (a == Side::Out && b == Side::Out) return r == Side::Out;
  if (a == Side::On && b == Side::On) return r != Side::Out;
  return r == Side::On;
}

struct Tally {
  int points = 0, strict = 0, boundary = 0;  // boundary: on an operand's boundary
  int in_both = 0, in_one = 0;               // strict points inside both / exactly one
  int mismatches = 0, box_misses = 0;
  std::vector<std::string> reports;
  void report(const std::string& s) {
    if (reports.size() < 6) reports.push_back(s);
  }
};

bool in_box(const std::optional<RegionBox>& b, const Point2& p) {
  return b && b->xmin <= p.x && p.x <= b->xmax && b->ymin <= p.y && p.y <= b->ymax;
}

// The oracle: the claimed intersection `in` and union `un` of a and b at p.
void probe(const CellRegion& a, const CellRegion& b, const CellRegion& in, const CellRegion& un,
           const std::optional<RegionBox>& in_bbox, const std::optional<RegionBox>& un_bbox,
           const Point2& p, Tally& t) {
  const Side sa = side(a, p), sb = side(b, p), si = side(in, p), su = side(un, p);
  ++t.points;
  if (sa == Side::On || sb == Side::On) {
    ++t.boundary;
  } else {
    ++t.strict;
    if (sa == Side::In && sb == Side::In) ++t.in_both;
    if ((sa == Side::In) != (sb == Side::In)) ++t.in_one;
  }
  if (!intersection_allows(sa, sb, si)) {
    ++t.mismatches;
    t.report("intersection " + std::string(name(si)) + " at " + str(p) + " (operands " + name(sa) +
             ", " + name(sb) + ")");
  }
  if (!union_allows(sa, sb, su)) {
    ++t.mismatches;
    t.report("union " + std::string(name(su)) + " at " + str(p) + " (operands " + name(sa) + ", " +
             name(sb) + ")");
  }
  if ((si != Side::Out && !in_box(in_bbox, p)) || (su != Side::Out && !in_box(un_bbox, p))) {
    ++t.box_misses;
    t.report("a point of the result outside its bbox: " + str(p));
  }
}

// A box around both (the union's bbox, or the given one), grown by `grow` of
// its size on every side.
RegionBox grown(const RegionBox& b, const Rational& grow) {
  const Rational dx = (b.xmax - b.xmin) * grow, dy = (b.ymax - b.ymin) * grow;
  return {b.xmin - dx, b.ymin - dy, b.xmax + dx, b.ymax + dy};
}

// The probe points: an n x n rational grid over `box`, `random` rational
// points in it (seeded), and points bisected (to 2^-40 of the ray) onto the
// boundaries of each region of `onto` along `rays` rays from `from`, both
// ends of each bracket.
std::vector<Point2> probe_points(const RegionBox& box, int n, int random, unsigned seed,
                                 const std::vector<const CellRegion*>& onto,
                                 const std::optional<Point2>& from, int rays) {
  std::vector<Point2> out;
  const Rational w = box.xmax - box.xmin, h = box.ymax - box.ymin;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      out.push_back({box.xmin + w * frac(i, n), box.ymin + h * frac(j, n)});
  std::mt19937_64 rng(seed);
  const long den = 1L << 20;
  std::uniform_int_distribution<long> unit(0, den);
  for (int k = 0; k < random; ++k)
    out.push_back({box.xmin + w * frac(unit(rng), den), box.ymin + h * frac(unit(rng), den)});
  if (!from) return out;
  std::uniform_real_distribution<double> angle(0, 2 * 3.14159265358979);
  const double reach = std::max(w.get_d(), h.get_d());
  for (const CellRegion* r : onto) {
    for (int k = 0; k < rays; ++k) {
      const double a = angle(rng);
      const Point2 dir{frac(std::lround(std::cos(a) * reach * 4096), 4096),
                       frac(std::lround(std::sin(a) * reach * 4096), 4096)};
      auto at = [&](const Rational& s) { return Point2{from->x + s * dir.x, from->y + s * dir.y}; };
      Rational lo(0), hi(1);
      if (r->contains(at(lo)) == r->contains(at(hi))) continue;
      const bool in_lo = r->contains(at(lo));
      for (int it = 0; it < 40; ++it) {
        const Rational mid = (lo + hi) / 2;
        (r->contains(at(mid)) == in_lo ? lo : hi) = mid;
      }
      out.push_back(at(lo));
      out.push_back(at(hi));
    }
  }
  return out;
}

// Checks a ∩ b and a ∪ b (computed here) at the probe points; returns the
// intersection.
CellRegion check_pair(const CellRegion& a, const CellRegion& b, const std::vector<Point2>& points,
                      Tally& t) {
  CellRegion in = intersection(a, b), un = region_union(a, b);
  const auto in_bbox = in.bbox(), un_bbox = un.bbox();
  for (const Point2& p : points) probe(a, b, in, un, in_bbox, un_bbox, p, t);
  // intersects is the intersection's nonemptiness, both ways round.
  EXPECT_EQ(a.intersects(b), !in.is_empty());
  EXPECT_EQ(b.intersects(a), !in.is_empty());
  if (!in.is_empty()) {
    EXPECT_TRUE(a.touches_or_intersects(b));
  }
  // The slack and the counts of the construction carry through.
  EXPECT_EQ(in.stats().slack, std::max(a.stats().slack, b.stats().slack));
  EXPECT_EQ(un.stats().slack, std::max(a.stats().slack, b.stats().slack));
  EXPECT_EQ(un.stats().primitives, a.stats().primitives + b.stats().primitives);
  return in;
}

// Components of r at the probe points: each point of r in exactly one, on
// the same side of it as of r, none outside r; no two touch.
struct ComponentTally {
  int points_in = 0, misses = 0;
  std::vector<std::string> reports;
};
void check_components(const CellRegion& r, const std::vector<CellRegion>& comps,
                      const std::vector<Point2>& points, ComponentTally& t) {
  for (const Point2& p : points) {
    const Side s = side(r, p);
    int holding = 0, same_side = 0;
    for (const CellRegion& c : comps) {
      const Side sc = side(c, p);
      holding += sc != Side::Out ? 1 : 0;
      same_side += sc != Side::Out && sc == s ? 1 : 0;
    }
    const bool ok = s == Side::Out ? holding == 0 : holding == 1 && same_side == 1;
    if (s != Side::Out) ++t.points_in;
    if (!ok) {
      ++t.misses;
      if (t.reports.size() < 6)
        t.reports.push_back(std::string("region ") + name(s) + " at " + str(p) + ": in " +
                            std::to_string(holding) + " components, on the same side of " +
                            std::to_string(same_side));
    }
  }
  for (std::size_t i = 0; i < comps.size(); ++i) {
    EXPECT_FALSE(comps[i].is_empty());
    EXPECT_EQ(comps[i].stats().polygons, 1);
    EXPECT_EQ(comps[i].stats().slack, r.stats().slack);
    for (std::size_t j = i + 1; j < comps.size(); ++j) {
      if (comps[i].touches_or_intersects(comps[j])) {
        ++t.misses;
        t.reports.push_back("components " + std::to_string(i) + " and " + std::to_string(j) +
                            " touch");
      }
    }
  }
}

// interior_point: present iff nonempty, inside and off the boundary, in the
// bbox.
void check_interior_point(const CellRegion& r, const std::string& what) {
  const std::optional<Point2> p = r.interior_point();
  if (r.is_empty()) {
    EXPECT_FALSE(p.has_value()) << what;
    EXPECT_FALSE(r.bbox().has_value()) << what;
    return;
  }
  ASSERT_TRUE(p.has_value()) << what;
  EXPECT_TRUE(r.contains(*p)) << what << " " << str(*p);
  EXPECT_FALSE(r.on_boundary(*p)) << what << " " << str(*p);
  EXPECT_TRUE(in_box(r.bbox(), *p)) << what << " " << str(*p);
}

void expect_clean(const Tally& t, const std::string& what) {
  for (const std::string& r : t.reports) ADD_FAILURE() << what << ": " << r;
  EXPECT_EQ(t.mismatches, 0) << what;
  EXPECT_EQ(t.box_misses, 0) << what;
}

// --- Hand-made regions whose boundaries the grid hits ----------------------

// [a, b] ⊕ disc(r) (a == b: a disc), one rotation: a stadium whose straight
// sides are exact when b - a is axis-parallel of integer length.
CellRegion stadium(const Point2& a, const Point2& b, const Rational& r) {
  const Point2 zero{Rational(0), Rational(0)};
  return swept_segment_region({a, zero, b, zero, TurnRange{Turn{}, Turn{}, false}, r},
                              frac(1, 1000));
}

Point2 pt(long x, long y) {
  return {Rational(x), Rational(y)};
}

// S1 = [(0,0),(4,0)] ⊕ disc(1); S2 = S1 moved up by 2 (touching it along
// y = 1, 0 <= x <= 4); S3 = [(2,-2),(2,4)] ⊕ disc(1) (crossing both: S1 ∩ S3
// is the square [1,3] x [-1,1]); D = the disc of radius 1 about (26/5, 8/5),
// tangent to S1's right cap at (23/5, 4/5), inside both boundary arcs.
struct Hand {
  CellRegion s1 = stadium(pt(0, 0), pt(4, 0), Rational(1));
  CellRegion s2 = stadium(pt(0, 2), pt(4, 2), Rational(1));
  CellRegion s3 = stadium(pt(2, -2), pt(2, 4), Rational(1));
  Point2 dc{frac(26, 5), frac(8, 5)};
  CellRegion d = stadium(dc, dc, Rational(1));
};

TEST(RegionOps, HandMadeRegionsOnTheGrid) {
  const Hand h;
  const RegionBox box{Rational(-2), Rational(-3), Rational(7), Rational(6)};
  // A 1/4 grid: it hits every straight side and the caps' extreme points.
  const std::vector<Point2> points =
      probe_points(box, kSanitized ? 18 : 36, 400, 71, {}, std::nullopt, 0);
  Tally t;
  const CellRegion s13 = check_pair(h.s1, h.s3, points, t);
  const CellRegion s12 = check_pair(h.s1, h.s2, points, t);
  const CellRegion s23 = check_pair(h.s2, h.s3, points, t);
  const CellRegion s1d = check_pair(h.s1, h.d, points, t);
  const CellRegion s123 = check_pair(s13, h.s2, points, t);
  expect_clean(t, "stadiums");
  EXPECT_GT(t.boundary, 100) << "the grid should hit the boundaries";
  EXPECT_GT(t.in_both, 10);

  // S1 ∩ S3 is the square; its box is exact (the sides are rational).
  EXPECT_EQ(s13.components().size(), 1u);
  const auto b13 = s13.bbox();
  ASSERT_TRUE(b13.has_value());
  EXPECT_EQ(b13->xmin, 1);
  EXPECT_EQ(b13->xmax, 3);
  EXPECT_EQ(b13->ymin, -1);
  EXPECT_EQ(b13->ymax, 1);
  EXPECT_EQ(s13.stats().arcs, 0);
  EXPECT_EQ(s13.stats().segments, 4);
  // S1's box: [-1, 5] x [-1, 1]; D's: [21/5, 31/5] x [3/5, 13/5].
  const auto b1 = h.s1.bbox(), bd = h.d.bbox();
  ASSERT_TRUE(b1 && bd);
  EXPECT_TRUE(b1->xmin == -1 && b1->xmax == 5 && b1->ymin == -1 && b1->ymax == 1);
  EXPECT_TRUE(bd->xmin == frac(21, 5) && bd->xmax == frac(31, 5) && bd->ymin == frac(3, 5) &&
              bd->ymax == frac(13, 5));

  // S1 and S2 touch along a segment: no intersection, the closed sets meet,
  // the union is one region with the shared side inside it.
  EXPECT_TRUE(s12.is_empty());
  EXPECT_FALSE(h.s1.intersects(h.s2));
  EXPECT_TRUE(h.s1.touches_or_intersects(h.s2));
  EXPECT_TRUE(h.s2.touches_or_intersects(h.s1));
  const CellRegion u12 = region_union(h.s1, h.s2);
  EXPECT_EQ(u12.components().size(), 1u);
  EXPECT_TRUE(u12.contains(pt(2, 1)) && !u12.on_boundary(pt(2, 1)));
  EXPECT_TRUE(h.s1.on_boundary(pt(2, 1)) && h.s2.on_boundary(pt(2, 1)));

  // S1 and D are tangent at one point inside both boundary arcs.
  const Point2 tangent{frac(23, 5), frac(4, 5)};
  EXPECT_TRUE(h.s1.on_boundary(tangent));
  EXPECT_TRUE(h.d.on_boundary(tangent));
  EXPECT_TRUE(s1d.is_empty());
  EXPECT_FALSE(s1d.contains(tangent));
  EXPECT_FALSE(h.s1.intersects(h.d));
  EXPECT_TRUE(h.s1.touches_or_intersects(h.d));
  EXPECT_TRUE(h.d.touches_or_intersects(h.s1));
  const CellRegion u1d = region_union(h.s1, h.d);
  EXPECT_EQ(u1d.components().size(), 1u) << "regions touching at a point are one component";
  EXPECT_TRUE(u1d.on_boundary(tangent));
  // S1 and D moved right by 10 are two.
  const CellRegion d10 = stadium({h.dc.x + 10, h.dc.y}, {h.dc.x + 10, h.dc.y}, Rational(1));
  const CellRegion u1d10 = region_union(h.s1, d10);
  EXPECT_EQ(u1d10.components().size(), 2u);
  // Moved a little apart, they neither touch nor intersect.
  const Point2 far_c{frac(26, 5) + frac(1, 1000000), frac(8, 5)};
  const CellRegion d_apart = stadium(far_c, far_c, Rational(1));
  EXPECT_FALSE(h.s1.touches_or_intersects(d_apart));
  // A little closer, they intersect.
  const Point2 near_c{frac(26, 5) - frac(1, 1000000), frac(8, 5)};
  const CellRegion d_close = stadium(near_c, near_c, Rational(1));
  EXPECT_TRUE(h.s1.intersects(d_close));
  EXPECT_FALSE(intersection(h.s1, d_close).is_empty());

  // Three stadiums crossing: one component; S1 ∩ S3 ∩ S2 is empty (S1 ∩ S2 is).
  const CellRegion u123 = region_union(region_union(h.s1, h.s2), h.s3);
  EXPECT_EQ(u123.components().size(), 1u);
  EXPECT_TRUE(s123.is_empty());
  ComponentTally ct;
  check_components(u1d, u1d.components(), points, ct);
  check_components(u1d10, u1d10.components(), points, ct);
  check_components(u123, u123.components(), points, ct);
  for (const std::string& r : ct.reports) ADD_FAILURE() << r;
  EXPECT_EQ(ct.misses, 0);

  for (const CellRegion* r :
       {&h.s1, &h.s2, &h.s3, &h.d, &s13, &s12, &s23, &s1d, &u12, &u1d, &u1d10, &u123})
    check_interior_point(*r, "hand-made");
  // The empty region.
  const CellRegion none;
  EXPECT_TRUE(none.is_empty());
  EXPECT_FALSE(none.intersects(h.s1));
  EXPECT_FALSE(none.touches_or_intersects(h.s1));
  EXPECT_TRUE(none.components().empty());
  EXPECT_TRUE(intersection(none, h.s1).is_empty());
  EXPECT_EQ(region_union(none, h.s1).components().size(), 1u);
  check_interior_point(none, "empty");
  RecordProperty("points", t.points);
  RecordProperty("boundary_points", t.boundary);
  std::cout << "hand-made: " << t.points << " probes (" << t.strict << " strict, " << t.boundary
            << " on an operand's boundary, " << t.in_both << " inside both)\n";
}

// The oracle can fail: a union passed off as the intersection, an operand
// as the union, a component missing, are all caught.
TEST(RegionOps, OracleCatchesWrongResults) {
  const Hand h;
  const RegionBox box{Rational(-2), Rational(-3), Rational(7), Rational(6)};
  const std::vector<Point2> points =
      probe_points(box, kSanitized ? 18 : 36, 400, 72, {}, std::nullopt, 0);
  const CellRegion in = intersection(h.s1, h.s3), un = region_union(h.s1, h.s3);
  Tally right, swapped, operand, boxed;
  for (const Point2& p : points) {
    probe(h.s1, h.s3, in, un, in.bbox(), un.bbox(), p, right);
    probe(h.s1, h.s3, un, in, un.bbox(), in.bbox(), p, swapped);
    probe(h.s1, h.s3, in, h.s1, in.bbox(), h.s1.bbox(), p, operand);
    probe(h.s1, h.s3, in, un, in.bbox(), in.bbox(), p, boxed);  // the union in the square's box
  }
  EXPECT_EQ(right.mismatches + right.box_misses, 0);
  EXPECT_GT(swapped.mismatches, 0);
  EXPECT_GT(operand.mismatches, 0);
  EXPECT_EQ(boxed.mismatches, 0);
  EXPECT_GT(boxed.box_misses, 0);
  // S1 and a copy moved by 10: two components; one missing, or one twice,
  // is caught.
  const CellRegion far = stadium(pt(10, 0), pt(14, 0), Rational(1));
  const CellRegion u = region_union(h.s1, far);
  const RegionBox wide{Rational(-2), Rational(-3), Rational(16), Rational(3)};
  const std::vector<Point2> spread =
      probe_points(wide, kSanitized ? 18 : 36, 400, 73, {}, std::nullopt, 0);
  std::vector<CellRegion> comps = u.components();
  ASSERT_EQ(comps.size(), 2u);
  ComponentTally good;
  check_components(u, comps, spread, good);
  EXPECT_EQ(good.misses, 0);
  comps.pop_back();
  ComponentTally missing;
  check_components(u, comps, spread, missing);
  EXPECT_GT(missing.misses, 0);
  comps.push_back(comps.front());
  ComponentTally twice;
  check_components(u, comps, spread, twice);
  EXPECT_GT(twice.misses, 0);
}

// --- Random swept segments -------------------------------------------------

Turn random_turn(std::mt19937_64& rng) {
  const long q = std::uniform_int_distribution<long>(1, 9)(rng);
  const long p = std::uniform_int_distribution<long>(-3 * q, 3 * q)(rng);
  return Turn::from_t(frac(p, q));
}

Point2 random_point(std::mt19937_64& rng, long range) {
  std::uniform_int_distribution<long> c(-range * 8, range * 8);
  return {frac(c(rng), 8), frac(c(rng), 8)};
}

SweptSegment random_sweep(std::mt19937_64& rng) {
  static const long taus[][2] = {{0, 1}, {1, 60}, {1, 7}, {1, 2}, {1, 1}, {3, 1}};
  static const long rs[][2] = {{1, 20}, {1, 2}, {2, 1}};
  SweptSegment s;
  const bool translation = std::uniform_int_distribution<int>(0, 1)(rng) == 0;
  if (translation) {
    s.c1 = random_point(rng, 6);
    do s.c2 = random_point(rng, 6);
    while (s.c2 == s.c1);
    s.v1 = s.v2 = random_point(rng, 4);
  } else {
    s.c1 = s.c2 = random_point(rng, 3);
    s.v1 = random_point(rng, 5);
    do s.v2 = random_point(rng, 5);
    while (s.v2 == s.v1);
  }
  const Turn from = random_turn(rng);
  const int k = std::uniform_int_distribution<int>(0, 5)(rng);
  s.theta = {from, from.turned(frac(taus[k][0], taus[k][1])), false};
  const int j = std::uniform_int_distribution<int>(0, 2)(rng);
  s.r = frac(rs[j][0], rs[j][1]);
  return s;
}

TEST(RegionOps, RandomSweptPairs) {
  std::mt19937_64 rng(20270101);
  const int pairs = kSanitized ? 4 : 24;
  Tally t;
  int nonempty = 0, empty = 0, components = 0;
  for (int k = 0; k < pairs; ++k) {
    const CellRegion a = swept_segment_region(random_sweep(rng), frac(1, 1000));
    const CellRegion b = swept_segment_region(random_sweep(rng), frac(1, 1000));
    const CellRegion un = region_union(a, b);
    const std::optional<Point2> from = a.interior_point();
    std::vector<Point2> points =
        probe_points(grown(*un.bbox(), frac(1, 10)), kSanitized ? 8 : 24, kSanitized ? 40 : 300,
                     300 + k, {&a, &b}, from, kSanitized ? 4 : 16);
    // And around the intersection, if any (it can be small).
    if (const auto ib = intersection(a, b).bbox()) {
      const std::vector<Point2> close = probe_points(grown(*ib, frac(1, 2)), kSanitized ? 8 : 12,
                                                     kSanitized ? 40 : 100, 400 + k, {}, from, 0);
      points.insert(points.end(), close.begin(), close.end());
    }
    const int before = t.mismatches + t.box_misses;
    const CellRegion in = check_pair(a, b, points, t);
    (in.is_empty() ? empty : nonempty) += 1;
    check_interior_point(a, "random a");
    check_interior_point(in, "random a ∩ b");
    check_interior_point(un, "random a ∪ b");
    const std::vector<CellRegion> comps = un.components();
    components += static_cast<int>(comps.size());
    ComponentTally ct;
    check_components(un, comps, points, ct);
    for (const std::string& r : ct.reports) ADD_FAILURE() << "pair " << k << ": " << r;
    EXPECT_EQ(ct.misses, 0);
    // Overlapping interiors join into fewer components.
    if (a.intersects(b)) {
      EXPECT_LT(comps.size(), a.components().size() + b.components().size());
    }
    for (const CellRegion& c : comps) check_interior_point(c, "random component");
    if (t.mismatches + t.box_misses > before) ADD_FAILURE() << "pair " << k;
  }
  expect_clean(t, "random pairs");
  EXPECT_GT(nonempty, 0);
  EXPECT_GT(empty, 0);
  EXPECT_GT(t.in_both, nonempty * 5);
  EXPECT_GT(t.in_one, pairs * 10);
  RecordProperty("points", t.points);
  std::cout << "random pairs: " << nonempty << " intersecting, " << empty << " not, " << t.points
            << " probes (" << t.in_both << " inside both, " << t.in_one << " inside one, "
            << t.boundary << " on a boundary), " << components << " union components\n";
}

// --- The fixtures' envelope cells ------------------------------------------

struct Picked {
  std::string name;
  SweptSegment sweep;
  CellRegion region;
};

SweptSegment moved(SweptSegment s, const Rational& dx) {
  s.c1.x += dx;
  s.c2.x += dx;
  return s;
}

class FixtureRegions : public ::testing::TestWithParam<testing_support::Fixture> {};

TEST_P(FixtureRegions, OverlappingCellRegions) {
  const auto& f = GetParam();
  ContactModel model{load_task(f.task.string())};
  Topology topo = topology(model);
  const Rational slack = default_envelope_slack(model.task());
  Envelopes cu = envelopes(model, topo, Variant::CU, slack);
  // The topology cells by how many envelope cells they have, most first.
  std::map<int, int> count;
  for (const ContactEnvelope& env : cu.contacts)
    for (const EnvelopeCell& cell : env.cells) ++count[cell.topology_cell];
  std::vector<std::pair<int, int>> order;
  for (const auto& [cell, n] : count) order.emplace_back(-n, cell);
  std::sort(order.begin(), order.end());
  // Three regions of one topology cell, of different contacts: a, b meeting
  // a, c meeting a ∩ b (or at least a and b).
  std::vector<Picked> picked;
  int tried = 0;
  for (const auto& entry : order) {
    if (picked.size() == 3 || ++tried > 6) break;
    // At most 16 of its envelope cells, spread over the contacts (both types).
    std::vector<std::pair<const ContactEnvelope*, const EnvelopeCell*>> here;
    for (const ContactEnvelope& env : cu.contacts)
      for (const EnvelopeCell& cell : env.cells)
        if (cell.topology_cell == entry.second) here.emplace_back(&env, &cell);
    std::vector<Picked> cands;
    const std::size_t stride = (here.size() + 15) / 16;
    for (std::size_t k = 0; k < here.size(); k += stride) {
      const SweptSegment s = contact_sweep(model, *here[k].first, here[k].second->theta);
      cands.push_back({here[k].first->name, s, swept_segment_region(s, slack)});
    }
    for (std::size_t i = 0; i < cands.size() && picked.size() < 3; ++i) {
      for (std::size_t j = i + 1; j < cands.size() && picked.size() < 3; ++j) {
        if (!cands[i].region.intersects(cands[j].region)) continue;
        if (picked.empty()) picked = {cands[i], cands[j]};
        const CellRegion ab = intersection(cands[i].region, cands[j].region);
        for (std::size_t k = j + 1; k < cands.size(); ++k) {
          if (ab.intersects(cands[k].region)) {
            picked = {cands[i], cands[j], cands[k]};
            break;
          }
        }
      }
    }
  }
  ASSERT_GE(picked.size(), 2u) << f.name << ": no two overlapping cell regions";
  const CellRegion& a = picked[0].region;
  const CellRegion& b = picked[1].region;
  const CellRegion ab = intersection(a, b);
  const std::optional<Point2> from = ab.interior_point();
  ASSERT_TRUE(from.has_value());
  std::vector<const CellRegion*> regions{&a, &b, &ab};
  if (picked.size() == 3) regions.push_back(&picked[2].region);
  const CellRegion all = region_union(region_union(a, b), *regions.back());
  // Probes over the union's box and, denser, over the intersection's.
  const int n = kSanitized ? 8 : 24, random = kSanitized ? 60 : 500, rays = kSanitized ? 6 : 24;
  std::vector<Point2> points =
      probe_points(grown(*all.bbox(), frac(1, 20)), n, random, 17, regions, from, rays);
  const std::vector<Point2> close =
      probe_points(grown(*ab.bbox(), frac(1, 2)), n, random, 18, {}, std::nullopt, 0);
  points.insert(points.end(), close.begin(), close.end());

  Tally t;
  check_pair(a, b, points, t);
  CellRegion abc;
  if (picked.size() == 3) {
    const CellRegion& c = picked[2].region;
    check_pair(a, c, points, t);
    check_pair(b, c, points, t);
    abc = check_pair(ab, c, points, t);
    EXPECT_FALSE(abc.is_empty());
    check_interior_point(abc, f.name + " a ∩ b ∩ c");
    // The triple directly: strictly inside all three ⟹ inside, outside one
    // ⟹ outside.
    for (const Point2& p : points) {
      const Side sa = side(a, p), sb = side(b, p), sc = side(c, p), s = side(abc, p);
      if (sa == Side::In && sb == Side::In && sc == Side::In) {
        EXPECT_EQ(s, Side::In) << str(p);
      }
      if (sa == Side::Out || sb == Side::Out || sc == Side::Out) {
        EXPECT_EQ(s, Side::Out) << str(p);
      }
    }
  }
  expect_clean(t, f.name);
  EXPECT_GT(t.in_both, 20) << f.name;
  EXPECT_GT(t.in_one, 20) << f.name;
  for (const CellRegion* r : regions) check_interior_point(*r, f.name);
  check_interior_point(all, f.name + " union");

  // Components: a, b and their union are one each; a copy of a moved far
  // away makes two, two copies three, and a meets neither.
  const Rational far = 10 * (all.bbox()->xmax - all.bbox()->xmin) + 1000;
  const CellRegion a1 = swept_segment_region(moved(picked[0].sweep, far), slack);
  const CellRegion a2 = swept_segment_region(moved(picked[0].sweep, -far), slack);
  EXPECT_EQ(a.components().size(), 1u);
  EXPECT_EQ(b.components().size(), 1u);
  const CellRegion uab = region_union(a, b);
  EXPECT_EQ(uab.components().size(), 1u);
  EXPECT_TRUE(intersection(a, a1).is_empty());
  EXPECT_FALSE(a.intersects(a1));
  EXPECT_FALSE(a.touches_or_intersects(a1));
  const CellRegion two = region_union(a, a1);
  const CellRegion three = region_union(two, a2);
  const std::vector<CellRegion> comps2 = two.components(), comps3 = three.components();
  EXPECT_EQ(comps2.size(), 2u);
  EXPECT_EQ(comps3.size(), 3u);
  // Probes around a and its copies (the copies' probes are a's moved).
  std::vector<Point2> spread = points;
  for (const Point2& p : points) {
    spread.push_back({p.x + far, p.y});
    spread.push_back({p.x - far, p.y});
  }
  ComponentTally ct;
  check_components(uab, uab.components(), points, ct);
  check_components(two, comps2, spread, ct);
  check_components(three, comps3, spread, ct);
  for (const std::string& r : ct.reports) ADD_FAILURE() << f.name << ": " << r;
  EXPECT_EQ(ct.misses, 0);
  for (const CellRegion& c : comps3) check_interior_point(c, f.name + " component");
  // Each copy's components hold its moved probes: the one of a moved by far
  // holds exactly the points of a moved.
  int moved_checks = 0;
  for (const Point2& p : points) {
    const bool in_a = a.contains(p);
    EXPECT_EQ(a1.contains({p.x + far, p.y}), in_a) << str(p);
    moved_checks += in_a ? 1 : 0;
  }
  EXPECT_GT(moved_checks, 0);

  RecordProperty("points", t.points);
  std::cout << f.name << ": " << picked.size() << " regions (";
  for (const Picked& p : picked) std::cout << p.name << " ";
  std::cout << "), " << t.points << " probes (" << t.in_both << " inside both, " << t.in_one
            << " inside one, " << t.boundary << " on a boundary), " << ct.points_in
            << " component probes\n";
}

std::vector<testing_support::Fixture> ops_fixtures() {
  std::vector<testing_support::Fixture> out = testing_support::fixtures();
  if (kSanitized)
    std::erase_if(out, [](const testing_support::Fixture& f) { return f.name != "block_corner"; });
  return out;
}

INSTANTIATE_TEST_SUITE_P(Fixtures, FixtureRegions,
                         ::testing::ValuesIn(testing_support::split_long(ops_fixtures(), false)),
                         testing_support::ParamName{});
INSTANTIATE_TEST_SUITE_P(Long, FixtureRegions,
                         ::testing::ValuesIn(testing_support::split_long(ops_fixtures(), true)),
                         testing_support::ParamName{});

}  // namespace
}  // namespace fineplan
