// Where a state's part can be, piece by piece: for every sub-piece of the
// operator sets (states/operators.h: at most 2 atan(1/8) of real gripper
// orientations each), an axis-aligned box of C3 that holds every real gripper
// configuration (x, y, q = rho phi) of the state with its orientation in the
// sub-piece, under every deviation the realization domain keeps (STATES.md
// D9: D(CB) is the intersection of the contacts' CUr).
//
// The box, per part of a sub-piece: x and y are the intersection over the
// state's contacts of the box of the contact's CUr cut swept over the part's
// rotations (widened by tau; swept_segment_box), q is rho times the part's
// angles, certified outward (atan bounds); parts where the part would lie
// inside a static object are left out (certainly_penetrating), and the
// sub-piece's box is the hull of the others. Rational and outer: a
// configuration of the state lies in its sub-piece's box.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "cspace/topology.h"
#include "kernel/rational.h"
#include "states/operators.h"
#include "uncertainty/cell_region.h"
#include "uncertainty/envelope.h"

namespace fineplan {

// A closed axis-aligned box of C3 in (x, y, q = rho phi), lo <= hi.
struct ConfigBox {
  Vec3 lo, hi;
  bool meets(const ConfigBox& o) const;
  bool contains(const Vec3& c) const;
};

// The smallest box holding both.
ConfigBox box_hull(const ConfigBox& a, const ConfigBox& b);

// The intersection of two boxes; nullopt when they do not meet.
std::optional<ConfigBox> box_intersection(const ConfigBox& a, const ConfigBox& b);

// The box rounded outward to multiples of 1 / grid (grid > 0).
ConfigBox snap_outward(const ConfigBox& box, const Integer& grid);

// rho times the angles of the range, certified outward (slack 2^-40 rad); a
// range that crosses 180 deg, or the whole circle, gets [-4 rho, 4 rho].
std::array<Rational, 2> q_bounds(const TurnRange& range, const Rational& rho);

// Per state (by id), per sub-piece of ops.state(id).pieces (in that order),
// its box; nullopt when no configuration of the state has its orientation in
// the sub-piece (certified). Each sub-piece is cut into parts of at most
// 2 atan(1/64) (about 1.8 degrees); a part is left out when its contacts'
// boxes miss each other or when it is certainly_penetrating. `cur`: the CUr
// envelopes the operator model was built on.
std::vector<std::vector<std::optional<ConfigBox>>> piece_boxes(const ContactModel& model,
                                                               const Envelopes& cur,
                                                               const OperatorModel& ops);

// The parts behind piece_boxes: per state, per sub-piece, every part that is
// kept (in order of orientation) with its box; a sub-piece's box is their
// hull, and none when it has no part.
struct PartBox {
  TurnRange range;  // real gripper orientations
  ConfigBox box;
};
std::vector<std::vector<std::vector<PartBox>>> piece_part_boxes(const ContactModel& model,
                                                                const Envelopes& cur,
                                                                const OperatorModel& ops);

// Is every configuration with (x, y) in the box and orientation in `range`
// inside the C-obstacle in every world the tolerances allow? Yes when some
// vertex b of the part lies, over the box and the rotations of `range`
// widened by the largest arc half-width tau of the envelopes, strictly inside
// a convex piece of a static object at more than r from each of its edge
// lines, r the largest eps_prpgv + eps_a (+ rounding) of the envelopes: the
// deviated vertex lies within r of the nominal one on the widened arc, and
// the deviated piece's boundary within eps_a of the nominal one, so b is
// inside the deviated object and the interiors overlap. Exact; false when
// some envelope turns all the way.
bool certainly_penetrating(const ContactModel& model, const Envelopes& cur, const RegionBox& xy,
                           const TurnRange& range);

// The bounding box of a swept segment (uncertainty/cell_region.h): the boxes
// of its two ends' arcs (the ends of the rotation range and the axis
// directions the arc passes, |v| rounded up) widened by r. Outer.
RegionBox swept_segment_box(const SweptSegment& s);

}  // namespace fineplan
