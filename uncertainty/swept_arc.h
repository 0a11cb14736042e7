// The exact predicate behind every position envelope of chapter 4 (DESIGN §5):
// does a point that turns about a centre, through a closed range of rational
// rotations, come within a rational distance r of a segment?
//
// Both kinds of CUl reduce to it. A type-1 contact (vertex b on edge [a1, a2])
// at observed configuration (p, phi) is possible iff some rotation theta of
// [phi - E, phi + E] puts p + R(theta) b within eps_prpgv + eps_a of the edge
// (4.1-4.3 with 3.27 and 3.40: the segment ⊕ disc ⊕ (-arc) of 4.14-4.26). A
// type-2 contact (edge [b1, b2] on vertex a) is possible iff R(-theta)(a - p)
// comes within the same distance of [b1, b2] (4.4-4.6, 4.33-4.39).
//
// Rotations are rational: R(u:w) with tan(theta/2) = u/w has rational cos and
// sin, so a rotated rational point is rational and every sign below is exact;
// the only irrational quantity, the radius |v| of the turning point, enters
// through its square (sign of a + b sqrt(d) decided by squaring).
#pragma once

#include "kernel/certified.h"
#include "kernel/geometry.h"
#include "kernel/orientation.h"
#include "kernel/rational.h"

namespace fineplan {

// A rotation by theta with tan(theta/2) = u / w (homogeneous, (u, w) != 0):
// cos = (w^2 - u^2) / (w^2 + u^2), sin = 2uw / (w^2 + u^2). w = 0 is 180 deg.
struct Turn {
  Rational u{0}, w{1};

  static Turn of(const Orientation& phi);
  static Turn from_t(const Rational& t) { return {t, Rational(1)}; }
  Rational cos() const;
  Rational sin() const;
  // This rotation followed by one of tan(alpha/2) = tau (alpha may be negative:
  // tau < 0). Exact: (u + tau w : w - tau u).
  Turn turned(const Rational& tau) const;
  // The inverse rotation, -theta.
  Turn inverse() const { return {-u, w}; }
  Point2 apply(const Point2& v) const;
  // The full-angle direction (cos, sin) scaled by w^2 + u^2: (w^2 - u^2, 2uw).
  Point2 direction() const;
  // Its angle in radians, in double (2 atan2(u, w)): for pictures, the float
  // builds and test output, never for a decision of the exact build.
  double radians() const;
};

// A closed range of rotations, counter-clockwise from `from` to `to` (less
// than a full turn), or every rotation.
struct TurnRange {
  Turn from, to;
  bool whole = false;
};

// Is the rotation t in the closed range?
bool turn_in(const TurnRange& range, const Turn& t);
// Do the closed ranges meet?
bool ranges_overlap(const TurnRange& a, const TurnRange& b);

// Sign of a + b sqrt(d), d >= 0, exactly.
int sign_plus_sqrt(const Rational& a, const Rational& b, const Rational& d);

// Is direction w in the counter-clockwise arc of directions from d1 to d2
// (closed; d1, d2, w non-zero)?
bool direction_in_arc(const Point2& d1, const Point2& d2, const Point2& w);

// The rotation's angle in degrees, in (-180, 180], as certified bounds
// (hi - lo <= slack; exactly 0 for the identity).
RationalBounds degrees_bounds(const Turn& t, const Rational& slack);

// Squared distance from q to the closed segment [s1, s2].
Rational distance2_to_segment(const Point2& q, const Point2& s1, const Point2& s2);

// Is there theta in `range` with dist(c + R(theta) v, [s1, s2]) <= r (r >= 0)?
// Exact and complete: the minimum of that distance over the arc is attained
// at an end of the arc, where the turning point is nearest or farthest from a
// segment end (direction ±(s - c)), where its tangent is parallel to the
// segment (direction ±normal), or where the circle crosses the segment; each
// candidate is tested exactly (proof in swept_arc.cpp).
bool arc_within(const Point2& c, const Point2& v, const TurnRange& range, const Point2& s1,
                const Point2& s2, const Rational& r);

// The float build of arc_within (DESIGN §9): the same candidates evaluated in
// double, every sign taken as computed (no filter, no fallback); the arc runs
// counter-clockwise from angle `from` to `to` (radians), or is whole. For the
// benchmarks and the count of wrong answers only.
struct DoublePoint {
  double x, y;
};
bool arc_within_double(DoublePoint c, DoublePoint v, double from, double to, bool whole,
                       DoublePoint s1, DoublePoint s2, double r);

// Is there theta in `range` with dist(R(theta) seg_a, seg_b) <= r, the segment
// [a1, a2] turned about the origin? (Two segments are within r iff an end of
// one is within r of the other or they cross; a crossing that appears while
// the segment turns starts with an end touching the other one.)
bool turning_segment_within(const Point2& a1, const Point2& a2, const TurnRange& range,
                            const Point2& b1, const Point2& b2, const Rational& r);

// Do the closed segments [a1, a2] and [b1, b2] meet?
bool segments_meet(const Point2& a1, const Point2& a2, const Point2& b1, const Point2& b2);

}  // namespace fineplan
