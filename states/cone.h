// Polyhedral cones of R^3 with rational data (STATES.md D5): the direction
// sets of chapter 5 (reaction cones, friction cones in C3, operator sets) are
// finite unions of such cones.
//
// A Cone is held in both representations, each computed exactly from the
// other:
//   V: generators, the cone is their nonnegative combinations;
//   H: inward normals a, the cone is {x : a . x >= 0 for every a} (an
//      equality a . x = 0 is the pair a, -a).
// Every vector is stored as a primitive integer vector (the same direction,
// scaled by a positive rational), so equal directions compare equal. The
// generators are the extreme rays, and for a cone that is not pointed also
// both directions of a basis of its lineality space; the normals are the
// facets (and, for a cone of dimension < 3, both normals of the plane or line
// it spans).
//
// In three dimensions both conversions are small enumerations (the cones of
// chapter 5 have at most a few dozen generators): a facet of a cone of
// dimension 3 is spanned by two independent generators, so its normal is
// +-(g_i x g_j) for some pair; an extreme ray is on two independent facet
// planes, so it is +-(a_i x a_j). Each candidate is kept when every
// generator (resp. normal) is on its side: O(k^3) exact sign tests, no linear
// program. tests/cone_test.cpp checks membership, emptiness and intersection
// against CGAL's exact linear-programming solver.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "states/wrench.h"

namespace fineplan {

// v scaled by a positive rational to a primitive integer vector (0 stays 0).
Vec3 primitive(const Vec3& v);
Vec3 cross3(const Vec3& a, const Vec3& b);
Rational dot3(const Vec3& a, const Vec3& b);
Vec3 negate3(const Vec3& v);

class Cone {
 public:
  // {0}.
  Cone();
  // The nonnegative combinations of `generators` (zero vectors are ignored).
  static Cone from_generators(const std::vector<Vec3>& generators);
  // {x : a . x >= 0 for every a in `normals`} (zero normals are ignored).
  static Cone from_normals(const std::vector<Vec3>& normals);
  static Cone whole_space();

  bool contains(const Vec3& x) const;
  // Does the cone hold x in its relative interior (every facet strict, the
  // equalities held)?
  bool contains_in_relative_interior(const Vec3& x) const;
  bool is_zero() const { return dimension_ == 0; }
  bool is_whole_space() const { return dimension_ == 3 && lineality_ == 3; }
  // The dimension of its linear span (0 to 3).
  int dimension() const { return dimension_; }
  // The dimension of its lineality space (0: pointed).
  int lineality() const { return lineality_; }
  bool pointed() const { return lineality_ == 0; }

  const std::vector<Vec3>& generators() const { return generators_; }
  const std::vector<Vec3>& normals() const { return normals_; }

  // A nonzero vector of the relative interior (the sum of the generators, or
  // of a basis of the span when the cone is a linear space); the zero vector
  // for {0}.
  Vec3 interior_direction() const;

  friend Cone intersection(const Cone& a, const Cone& b);
  // The positive hull of the union.
  friend Cone positive_hull(const Cone& a, const Cone& b);
  friend bool operator==(const Cone& a, const Cone& b);

 private:
  // The enumeration on all of `g` (canonical) at once.
  static Cone direct(const std::vector<Vec3>& g);
  // When some c has c . g > 0 for every generator (found by a guess): the
  // pointed cone from the convex hull of the central projection.
  static std::optional<Cone> pointed_hull(const std::vector<Vec3>& g);

  std::vector<Vec3> generators_, normals_;
  int dimension_ = 0, lineality_ = 0;
};

// Rank of a set of vectors of Q^3 (exact).
int rank3(const std::vector<Vec3>& vectors);

// "[P, Q, R]" with exact rationals, for messages.
std::string to_string(const Vec3& v);

}  // namespace fineplan
