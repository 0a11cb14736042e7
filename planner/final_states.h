// The final states of a task (thesis 6.1.3, figs 6.4-6.5; STATES.md P4):
// the goal's primary state, from `goal.configuration` (as locate) or
// `goal.contacts`, and every primary state whose contact set contains the
// goal's (the contact sets that also count as done). The goal must determine
// the configuration (fig. 6.4, "insuficientemente especificado"): every final
// state must be a C-vertex (dimension 0), else the goal is refused.
//
// What "done" then certifies: the executor stops when its candidate set holds
// a final state, i.e. when the observation is one the goal can produce (in
// DC and DG of a final state): the real configuration is within the
// observation error of a final state's realization domain.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "cspace/topology.h"

namespace fineplan {

// A goal the planner cannot use; the message says why and what to change.
struct GoalRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct FinalStates {
  int goal_state = -1;             // the located state (-1 for a goal by contacts)
  std::vector<int> goal_contacts;  // basic-contact ids, by name
  std::vector<int> states;         // ascending
};

FinalStates final_states(const ContactModel& model, const Topology& topo);

}  // namespace fineplan
