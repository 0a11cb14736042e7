// Possible contiguity of states under uncertainty (thesis Def 5.6, Prop 5.1;
// STATES.md S6, P2). Two states are contiguous when, for one deviation,
// their realizations join in a connected set; then one contact set strictly
// contains the other (Cor 5.3). Deviations can join states that G-Nom does
// not (L2562: "no puede garantizarse la contigüidad de algunos estados,
// aunque ésta después exista"). The necessary test used here, an outer one:
//   PC(E_i, E_j) := CB_i ⊊ CB_j and some realization pieces of the two
//   states (states/reaction.h: the orientations where every contact of the
//   state can occur under deviation, in runs that hold its nominal
//   realization) meet.
// Every G-Nom edge passes it (the adjacency's orientation is in a piece of
// both); the pairs G-Nom does not join are contiguous only under deviation.
// tests/deviated_world_test.cpp checks that every adjacency of a deviated
// topology between nominal contact sets is listed.
#pragma once

#include <vector>

#include "states/observation.h"

namespace fineplan {

struct Contiguity {
  int lower = -1, upper = -1;  // state ids, CB(lower) ⊊ CB(upper)
  bool nominal = false;        // joined in G-Nom (else only under deviation)
};

// Every possibly contiguous pair, ordered by (lower, upper).
std::vector<Contiguity> possible_contiguity(const StateModel& states);

}  // namespace fineplan
