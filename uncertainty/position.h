// Position uncertainty of the thesis's chapter 3 (3.8-3.47): the sources of
// every static object and of the moving part, and their compositions into the
// disc radii and orientation bounds that chapter 4 uses (ε_a, ε_pg, ε_φg,
// ε_prpgv, ε_φrφg).
//
// Representation (docs/decisions/0009-uncertainty-sources.md):
// * lengths are exact Rationals in mm: every composition of 3.24-3.42 is a sum;
// * angles are exact Rationals in degrees (the task file's unit), and beside
//   each one its value in radians as a certified RationalBounds [lo, hi] with
//   hi - lo <= the requested slack; outer() = hi is the bound that every set
//   that must contain the truth is built from (the true angle is <= hi), inner()
//   = lo the one for sets that must be guaranteed;
// * quantities that need a square root or an arcsine (d_M of 3.15) are
//   certified bounds likewise.
#pragma once

#include <optional>
#include <vector>

#include "kernel/certified.h"
#include "kernel/task.h"

namespace fineplan {

// CU: every source. CUr (thesis 5.4.1): the deviations of the observation of
// the robot's current position and orientation are zero (δ_pr = δ_φr = 0), so
// ε_pr and ε_φr vanish from the observation terms of 3.41 and 3.42. The robot's
// error at grasp time stays inside ε_pg (3.29) and ε_φg (3.30): it is a
// deviation of the part in the gripper, not of the observation (decision 0009).
enum class Variant { CU, CUr };

// An angle: exact in degrees, certified in radians.
struct Angle {
  Rational degrees;
  RationalBounds radians;  // lo <= degrees * pi / 180 <= hi
};

// The moving part (the grasped object).
struct MovingUncertainty {
  Variant variant = Variant::CU;
  // Sources (mm; angles in degrees / radians).
  Rational eps_v;   // (3.8) shape: each vertex within this disc
  Rational eps_pp;  // (3.14) feeder placement before the grasp
  Rational eps_pd;  // (3.2.5) slip in translation
  Angle eps_phi_d;  // (3.2.5) slip in rotation about the grasp point
  Rational eps_pr;  // (3.10) robot position (observation); 0 in CUr
  Angle eps_phi_r;  // (3.11) robot orientation (observation); 0 in CUr
  // Compositions.
  Rational eps_pg;     // (3.29) eps_pr + eps_pp + eps_pd: the part in the gripper
  Angle eps_phi_g;     // (3.30) eps_phi_r + eps_phi_d
  Rational eps_prpgv;  // (3.41) eps_pr + eps_pg + eps_v: the disc of 3.40
  Angle eps_phirphig;  // (3.42) eps_phi_r + eps_phi_g: the arc of 3.40
  // (3.15) the feeder's orientation deviation arcsin(2 eps_pp / d_M), d_M the
  // largest distance between two vertices; radians, hi = outer. nullopt when
  // 2 eps_pp >= d_M (no bound). The thesis does not add it to eps_phi_g.
  std::optional<RationalBounds> eps_phi_p;
  Rational d_max2;  // d_M^2, exact
};

// One static object, after its own `uncertainty:` overrides.
struct StaticSources {
  Rational eps_v;                 // (3.8) static_shape
  Rational eps_pp;                // (3.14) static_placement
  std::optional<Rational> eps_m;  // (3.12) static_measurement, when given
  // (3.24) eps_v + eps_pp, or (3.25) eps_m when the object is measured.
  Rational eps_a;
  // (3.15) orientation deviation of the placement, arcsin(2 eps_pp / d_M)
  // (radians, hi = outer); nullopt when 2 eps_pp >= d_M or when measured.
  std::optional<RationalBounds> eps_phi_p;
  Rational d_max2;  // d_M^2 of the object, exact
};

// The composed sources of a whole task.
struct PositionUncertainty {
  MovingUncertainty moving;
  std::vector<StaticSources> statics;  // in task order
};

// Degrees, exactly, with its certified value in radians (hi - lo <= slack).
Angle make_angle(const Rational& degrees, const Rational& slack = default_slack());

// The largest squared distance between two vertices of a polygon (d_M^2 of 3.15).
Rational max_vertex_distance2(const Polygon& polygon);

// arcsin(c / sqrt(length2)), c >= 0, length2 > 0, in radians: the common form
// of 3.9, 3.13, 3.15, 4.27-4.29, 4.31, 4.40-4.42, 4.45. Certified: lo <= true
// <= hi, hi - lo <= slack; the outer bound hi is taken at c / RNDD(sqrt(length2))
// (a larger argument), the inner lo at c / RNDU(sqrt(length2)). Exactly [0, 0]
// for c = 0; nullopt when c^2 >= length2 (the arcsine of >= 1: no bound exists).
std::optional<RationalBounds> arcsin_over_length(const Rational& c, const Rational& length2,
                                                 const Rational& slack = default_slack());

MovingUncertainty moving_uncertainty(const Task& task, Variant variant = Variant::CU,
                                     const Rational& slack = default_slack());
StaticSources static_sources(const StaticObject& object, const Rational& slack = default_slack());
PositionUncertainty position_uncertainty(const Task& task, Variant variant = Variant::CU,
                                         const Rational& slack = default_slack());

}  // namespace fineplan
