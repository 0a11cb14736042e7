// The contact space at one rational orientation (INTERFACE §4 `slice`):
// every maximal open segment of the C-obstacle boundary with a constant
// contact set, and every point between them, with exact coordinates.
#pragma once

#include <memory>
#include <vector>

#include "cspace/contact_model.h"
#include "cspace/policy.h"

namespace fineplan {

template <class FT>
struct Pt {
  FT x{}, y{};
};

template <class P>
struct Slice {
  using FT = typename P::FT;
  struct Vertex {
    Pt<FT> at;
    std::vector<int> contacts;  // ordered by name
  };
  struct Edge {
    Pt<FT> from, to;            // from < to lexicographically
    std::vector<int> contacts;  // ordered by name
  };
  // The orientation: rational, or (event slices) the root t* of root_poly.
  Orientation orientation;
  std::shared_ptr<const AlgebraicReal> root;  // set iff the orientation is irrational
  std::vector<Vertex> vertices;               // sorted by (x, y)
  std::vector<Edge> edges;                    // sorted by (from, to)
};

// At a fixed orientation every C-surface is a line and the C-obstacle is the
// union, over pairs of convex pieces, of convex Minkowski sums (one
// half-plane per piece edge, its offset the support of the other piece).
// Boundary candidates are the basic contacts whose patch lies on such a sum's
// edge (the vertex or edge is extreme in the edge's normal direction); along
// each candidate line the open pieces between breakpoints (ends, crossings
// with other candidates, vertex-on-vertex points) are classified at their
// midpoints, the breakpoints themselves too, and equal neighbours merged.
template <class P>
Slice<P> compute_slice(const ContactModel& model, const Orientation& phi);

// The slice at an algebraic orientation t* = tan(phi/2) (an event slice):
// the same construction with every number in Q(t*) and every sign exact.
Slice<RootPolicy> compute_slice_at_root(const ContactModel& model,
                                        const std::shared_ptr<const AlgebraicReal>& t);

}  // namespace fineplan
