// The region of a sweep cell as a CGAL circle-segment polygon set (DESIGN §5):
// a certified superset, with rational data only, of the union of a contact's
// cuts CUl over the cell's rotations, for the Boolean operations of chapter 5
// (DR, DC per cell).
//
// Both contact types are a segment moving rigidly with the rotation theta,
// swept over the cell's range and thickened by r = eps_prpgv + eps_a:
//   type 1 (vertex b on edge [a1, a2]): [a1 - R(theta) b, a2 - R(theta) b],
//     the edge translated along the arc of -b (4.14-4.26);
//   type 2 (edge [b1, b2] on vertex a): [a - R(theta) b1, a - R(theta) b2],
//     the moving edge turning about a (cases A and B, 4.33-4.39);
// in both the region is W ⊕ disc(r), W the union of the segments. W itself is
// exact: its pieces are bounded by rational segments and by circles with
// rational centres and squared radii (the ends of the arc are rational
// rotations, the squared distance of a line from a rational point is rational).
// The thickening is W ∪ (∂W ⊕ disc(r)): annular sectors about the arcs with
// radii rounded outward (|c| ± r is irrational), rectangles about the segments
// with a rational half-width rounded up, and the discs of radius r about the
// corners (exact). The one place where W is not exact is where the translated
// edge is tangent to the arc (type 1, a direction where the arc's tangent is
// parallel to the edge: the thesis's tangent lines of 4.21-4.26, at irrational
// offsets): there the arc piece is replaced by its tangent triangle, and the
// piece is halved until the triangle lies within the slack of the arc.
//
// The exact predicate of the cut (cut_contains, uncertainty/swept_arc.h) is
// the independent check: every point it accepts is in the region, and every
// rational point of the region is within the region's slack of the cut
// (tests/cell_region_test.cpp).
//
// The Boolean operations (intersection, region_union, components) are CGAL's
// regularized ones: a region is a closed regular set (the closure of its
// interior), and so is every result. A union is the exact union. An
// intersection is the closure of the interior of the exact intersection: where
// the operands only touch (at boundary points, or along a boundary curve from
// opposite sides) that part is dropped, and the result can be empty while the
// closed sets meet. A certified outer set (DR, chapter 5) that must keep such
// a touching (a realization of measure zero) tests touches_or_intersects,
// which decides whether the closed sets meet; intersects decides whether the
// interiors meet, i.e. whether the intersection is nonempty
// (tests/region_ops_test.cpp checks all of it pointwise).
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "kernel/geometry.h"
#include "kernel/rational.h"
#include "uncertainty/envelope.h"
#include "uncertainty/swept_arc.h"

namespace fineplan {

// The set: the union over theta in `theta` of [c1 + R(theta) v1, c2 + R(theta) v2]
// ⊕ disc(r), where either v1 == v2 (a translated segment) or c1 == c2 (a
// segment turning about c1).
struct SweptSegment {
  Point2 c1, v1, c2, v2;
  TurnRange theta;
  Rational r;
};

// A boundary curve of the region, in doubles (for pictures): a segment, or an
// arc of the circle (cx, cy, radius) from source to target, counter-clockwise
// when `ccw`.
struct RegionCurve {
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  bool arc = false;
  double cx = 0, cy = 0, radius = 0;
  bool ccw = true;
};

// Of an intersection or a union, primitives and tangent_pieces add the
// operands' and slack is the larger of theirs; a component keeps its region's.
struct RegionStats {
  int primitives = 0;      // discs, rectangles, sectors, sweep pieces joined
  int tangent_pieces = 0;  // arc pieces bounded by their tangent triangle
  int polygons = 0, holes = 0, arcs = 0, segments = 0;  // of the result
  // mm: every point of the region is within this of the exact set. A union
  // lies within it of the union of the exact sets; an intersection within it
  // of each operand's exact set (in their intersection with both grown by it,
  // which can be farther than that from their exact intersection where they
  // cross at a shallow angle).
  Rational slack;
};

// A rational box [xmin, xmax] x [ymin, ymax].
struct RegionBox {
  Rational xmin, ymin, xmax, ymax;
};

class CellRegion {
 public:
  CellRegion();  // the empty region
  ~CellRegion();
  CellRegion(const CellRegion&);
  CellRegion& operator=(const CellRegion&);
  CellRegion(CellRegion&&) noexcept;
  CellRegion& operator=(CellRegion&&) noexcept;

  // Is p in the closed region? Exact.
  bool contains(const Point2& p) const;
  // Is p on its boundary (in the region, not in its interior)? Exact.
  bool on_boundary(const Point2& p) const;
  bool is_empty() const;
  // Do the interiors meet (is intersection(*this, other) nonempty)?
  bool intersects(const CellRegion& other) const;
  // Do the closed regions meet (also where they only touch)?
  bool touches_or_intersects(const CellRegion& other) const;
  // The connected components of the closed region, one region per polygon
  // with holes of the set (parts that touch at a point are one, its outer
  // boundary or a hole pinched there): every point of the region is in
  // exactly one of them, and no two touch.
  std::vector<CellRegion> components() const;
  // A box containing the region, its sides rounded outward to rationals of
  // small denominator within 1e-9 mm of the region's extremes; nullopt when
  // empty.
  std::optional<RegionBox> bbox() const;
  // A rational point of the interior (not on the boundary), checked exactly
  // before it is returned; nullopt when empty. It lies on a vertical line
  // through a rational x between two vertices of the boundary, between two
  // consecutive crossings of the boundary with it (the widest such slab
  // first, the tallest such gap in it).
  std::optional<Point2> interior_point() const;
  const RegionStats& stats() const;
  // The boundary: one list of curves per outer boundary and per hole.
  std::vector<std::vector<RegionCurve>> boundary() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  friend CellRegion swept_segment_region(const SweptSegment& s, const Rational& slack,
                                         bool validate);
  friend CellRegion intersection(const CellRegion& a, const CellRegion& b);
  friend CellRegion region_union(const CellRegion& a, const CellRegion& b);
};

// The regularized intersection: the closure of the interior of a ∩ b (the
// parts where a and b only touch are dropped; see touches_or_intersects).
// Its slack is the larger of theirs.
CellRegion intersection(const CellRegion& a, const CellRegion& b);
// The union a ∪ b (exact: the union of closed regular sets is regular). Its
// slack is the larger of theirs.
CellRegion region_union(const CellRegion& a, const CellRegion& b);

// The region of a swept segment, within `slack` (> 0) of the exact set.
// `validate` checks every primitive with CGAL's polygon validation (tests).
CellRegion swept_segment_region(const SweptSegment& s, const Rational& slack,
                                bool validate = false);

// The swept segment of a contact's cut for the rotations theta of the arc
// (a cell's theta, or arc_at(env, phi) for one orientation's cut).
SweptSegment contact_sweep(const ContactModel& model, const ContactEnvelope& env,
                           const TurnRange& theta);

// A cell's region: contact_sweep over cell.theta, within `slack` of it (its
// slack does not include the cell's own rounding of tau, cell.slack).
CellRegion cell_region(const ContactModel& model, const ContactEnvelope& env,
                       const EnvelopeCell& cell, const Rational& slack);

// The cut at rotation phi of the intersection over `contacts` of their
// envelopes (Prop 5.5): DC(E) at phi with the CU envelopes, DR(E) at phi with
// CUr. Empty when some contact's envelope misses phi. Within the envelopes'
// requested slack, outward.
CellRegion contacts_cut(const ContactModel& model, const Envelopes& env,
                        const std::vector<int>& contacts, const Turn& phi);

// The regions of every cell of every contact (by contact index, then by
// cell), within the envelopes' requested slack, summarized; `progress` is
// called with (done, total) cells.
std::vector<std::vector<RegionStats>> cell_region_stats(
    const ContactModel& model, const Envelopes& env,
    const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace fineplan
