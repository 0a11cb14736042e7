// Primary states and their nominal graph G-Nom (thesis 5.2-5.3.1, DESIGN §4).
//
// A primary state is a connected component of the nominal configurations that
// share one contact set (definitions 5.1-5.2, section 5.2.4). Over the
// certified sweep, the pieces are the elements of each cell's slice (an edge
// sweeps a piece of a C-face over the open interval, a vertex a piece of a
// C-edge curve) and of each event slice; a cell element and an event element
// with the same contact set belong to one state when the event element meets
// the element's closure at that event (its limit there). G-Nom joins two
// states when the closure of one meets the other (5.3.1).
#pragma once

#include <vector>

#include "cspace/c_edge_curve.h"
#include "cspace/gnom.h"
#include "cspace/sweep.h"

namespace fineplan {

template <class A>
struct BasicPrimaryState {
  int id = 0;
  std::vector<int> contacts;  // ordered by name
  int order = 0;              // rank of the C-surface gradients (5.2)
  int dim = 0;                // 2: C-face, 1: C-edge, 0: C-vertex
  // The orientations the state occupies: from the first to the last cell or
  // event of the sweep it meets, in the order of phi (a cell contributes its
  // bounding event: the span is the closure). lo_from_minus_infinity: lo is
  // phi = -180 deg (t = -inf). On the whole circle the order is circular:
  // `wraps` says the span runs from lo up through phi = 180 deg to hi
  // (lo > hi), `whole_circle` that the state meets every orientation.
  BasicOrientationValue<A> lo, hi;
  bool lo_from_minus_infinity = false;
  bool wraps = false, whole_circle = false;
  // Where a sample configuration lies: a cell (cell >= 0) or an event slice.
  int cell = -1, event = -1;
  bool on_edge = false;  // the sample's element: an edge (else a vertex)
  int element = 0;       // index of that edge or vertex in its slice
};

template <class A>
struct BasicPrimaryStates {
  std::vector<BasicPrimaryState<A>> states;
  GNom graph;  // vertex i is states[i]
  // For every slice element, its state: cells[c].edges[j] -> state, etc.
  std::vector<std::vector<int>> cell_edge_state, cell_vertex_state;
  std::vector<std::vector<int>> event_edge_state, event_vertex_state;
  // Each cell vertex as a curve over its cell (2.62-2.97): cells[c].vertices[j]
  // is at (nx / d, ny / d) of cell_vertex_curve[c][j] for every t of the cell.
  std::vector<std::vector<CEdgeCurve>> cell_vertex_curve;
};

using PrimaryState = BasicPrimaryState<ExactArithmetic>;
using PrimaryStates = BasicPrimaryStates<ExactArithmetic>;

// Instantiated for ExactArithmetic and FloatArithmetic (the float build takes
// every sign of a point test with a tolerance, cspace/primary_states.cpp).
template <class A>
BasicPrimaryStates<A> basic_primary_states(const ContactModel& model, const BasicSweep<A>& sweep);
inline PrimaryStates primary_states(const ContactModel& model, const Sweep& sweep) {
  return basic_primary_states<ExactArithmetic>(model, sweep);
}

}  // namespace fineplan
