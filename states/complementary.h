// Complementary states (thesis Def 5.2, L2486; STATES.md S2, A12, A30): a
// contact set that occurs only for some deviation of the task, never in the
// nominal one. What is enumerated are the candidates, an outer set (D1): every
// contact set CB that
//   * is not the contact set of any primary state;
//   * is generic: at most three constraints, so that a generic deviated world
//     can realize it. A basic contact is one constraint; a part vertex on a
//     static vertex makes the (up to) four basic contacts vi/o.e(j-1),
//     vi/o.ej, e(i-1)/o.vj, ei/o.vj occur at once (INTERFACE §2) with two
//     constraints. So CB has 1 to 3 basic contacts, or is such a
//     vertex-on-vertex group alone or with one more basic contact (4 or 5
//     contacts). Other sets need a deviation of measure zero, or zero
//     tolerances that keep parallel edges parallel (A30): not enumerated
//     (tests/complementary_test.cpp's deviated worlds would show them);
//   * is a clique of the co-occurrence graph: {h, h'} is an edge when it lies
//     in a primary contact set or its CUr envelope regions meet on some
//     topology cell;
//   * has D(CB) = ∩_{h in CB} CUr_h nonempty: on some topology cell the CUr
//     cell regions of its contacts meet.
// CUr (the robot's observation exact, 5.4.1) is the envelope of the real
// configurations at which a contact can occur under deviation, so every
// generic contact set of a deviated world is a primary one or one of these.
// D(CB) is the outer set of where the state can be (S10: for a complementary
// state DR = D(CB), A12).
//
// Per topology cell the contacts' regions (a certified superset of the union
// of their cuts over the cell's rotations, uncertainty/cell_region.h) are
// intersected: a cell where they meet is a piece of the candidate. The
// intersection is CGAL's regularized one, which drops the parts where regions
// only touch; a step that comes out empty is tested with
// touches_or_intersects instead, so that a touching stays (outer: the rest of
// the set then only needs its regions to meet pairwise). The one such part
// still dropped is a touching of two regions that also overlap elsewhere,
// reached only there by a third one.
//
// Each candidate gets, when one is found, an exact witness configuration
// (x, y, phi) of D(CB): phi a rational rotation of a piece, every contact's
// CUr holding (x, y, phi) by envelope_contains (exact). They are sought from
// the largest sets down (a witness of a set is one of each subset), then at
// the interior point of each piece's intersection at 9 rotations of the cell,
// then in the intersection of the cuts at 2 rotations. Without one the
// candidate stands as an outer answer (counted in the stats).
#pragma once

#include <optional>
#include <vector>

#include "cspace/contact_model.h"
#include "cspace/topology.h"
#include "kernel/orientation.h"
#include "states/observation.h"
#include "states/reaction.h"
#include "uncertainty/envelope.h"

namespace fineplan {

struct ComplementaryWitness {
  Rational x, y;
  Orientation phi;
  int cell = -1;  // the topology cell whose regions gave it
};

struct ComplementaryState {
  int id = -1;                // after the primary states' ids
  std::vector<int> contacts;  // ordered by name
  // Rank of the contacts' nominal C-surface gradients in (x, y, q) at the
  // witness (without one, the number of constraints, 3 - dim): a deviated
  // world's gradients at a real configuration of the state are near them.
  int order = 0;
  // The dimension of its realization in a generic deviated world: 3 minus
  // its constraints, one per basic contact and two for a vertex-on-vertex
  // group of four (2: a C-face, 1: a C-edge, 0: a C-vertex).
  int dim = 0;
  // The topology cells where D(CB) is nonempty, with the orientations of the
  // contacts' envelope cells there (rational, outside the cell's ends; the
  // intersection of the contacts' ranges).
  std::vector<StatePiece> pieces;
  // Pieces whose regions only touch (no interior in common): kept (outer).
  std::vector<bool> touching;
  std::optional<ComplementaryWitness> witness;
};

struct ComplementaryStats {
  long contacts = 0;           // contacts with a CUr envelope cell
  long edges = 0;              // edges of the co-occurrence graph
  long primary_sets = 0;       // distinct contact sets of primary states
  long cliques[4] = {};        // cliques of size 1, 2, 3 tested (index = size)
  long vertex_groups = 0;      // vertex-on-vertex groups of four contacts with CUr
  long vertex_group_sets = 0;  // a group and one more contact, tested
  long cells_tested = 0;       // (set, cell) with a region of every contact
  long cells_after_bbox = 0;   // of those, whose regions' boxes meet
  long cells_nonempty = 0;     // pieces found (nonempty or touching)
  long regions = 0;            // CUr cell regions built
  long unwitnessed = 0;        // candidates without a certified witness
  double seconds_sets = 0, seconds_witnesses = 0;
};

struct ComplementaryStates {
  std::vector<ComplementaryState> states;  // by size, then contact names
  ComplementaryStats stats;
};

// The candidates of `topo`'s task from the CUr envelopes `cur` (envelopes(
// model, topo, Variant::CUr, ...)); ids start at first_id.
ComplementaryStates complementary_states(const ContactModel& model, const Topology& topo,
                                         const Envelopes& cur, int first_id);
// With the StateModel's CUr, ids after its primary states.
ComplementaryStates complementary_states(const StateModel& states);

// Is (x, y, phi) in D(contacts) = ∩ CUr_h? Exact (envelope_contains).
bool in_realization_domain(const ContactModel& model, const Envelopes& cur,
                           const std::vector<int>& contacts, const Rational& x, const Rational& y,
                           const Orientation& phi);

}  // namespace fineplan
