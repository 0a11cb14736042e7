// The normal-direction bounds of the thesis (3.9, 3.13, 4.27-4.29, 4.40-4.42):
// the largest deviation of the outward normal of an edge of nominal length l
// whose two end points each lie within a disc of radius eps is arcsin(2 eps / l).
//
// Representation (decision 0009): the exact sin^2 of the bound, 4 eps^2 / l^2,
// which is rational, and the angle in radians as a certified RationalBounds
// (outer() = hi >= the true arcsine: the bound for every set that must contain
// the truth). An edge with 2 eps >= l has no bound (exists() is false); the task
// file refuses that for the shape and measurement tolerances alone, not for the
// composed eps_a of 4.27 / 4.40 / 4.41 (decision 0009).
#pragma once

#include <optional>
#include <vector>

#include "kernel/certified.h"
#include "kernel/task.h"
#include "uncertainty/position.h"

namespace fineplan {

struct NormalBound {
  Rational eps;                         // the tolerance of each end point, mm
  Rational length2;                     // l^2 of the nominal edge, exact
  Rational sin2;                        // 4 eps^2 / l^2, exact: sin^2 of the bound when < 1
  std::optional<RationalBounds> angle;  // arcsin(2 eps / l), radians; nullopt: none
  bool exists() const { return angle.has_value(); }
};

// arcsin(2 eps / l) for edge k (vertex k to k+1) of a polygon.
NormalBound normal_bound(const Polygon& polygon, int edge, const Rational& eps,
                         const Rational& slack = default_slack());

// Per edge of one static object: the shape alone (3.9 with its eps_v), the
// direct measurement (3.13, when measured) and the composed eps_a of 3.24 /
// 3.25 that chapter 4 uses (4.27 for a type-1 contact's edge l_a; 4.40, 4.41
// for the edges l_a1 = edge j-1 and l_a2 = edge j at a type-2 contact's vertex j).
struct StaticNormalBounds {
  std::vector<NormalBound> shape;
  std::vector<NormalBound> measurement;  // empty when not measured
  std::vector<NormalBound> composed;     // with eps_a
};

// Per edge of the moving part, with eps_v (3.9; 4.28 and 4.29 for the edges
// l_b1 = edge i-1 and l_b2 = edge i at a type-1 contact's vertex i; 4.42 for a
// type-2 contact's edge l_b).
std::vector<NormalBound> moving_normal_bounds(const Task& task,
                                              const Rational& slack = default_slack());
StaticNormalBounds static_normal_bounds(const StaticObject& object,
                                        const Rational& slack = default_slack());

}  // namespace fineplan
