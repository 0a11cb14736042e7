// The check of a plan file (`fineplan verify`, issue 13), independent of the
// search: every claim of the plan is recomputed from the task, in order, and
// the first false one is reported. A plan edited by hand, or made for other
// tolerances, fails there.
//   1. the goal nodes are the task's final states (planner/final_states.h);
//   2. per node: its candidates hold the state and every configuration-
//      confusable one (node_candidates); its direction lies in its triangle;
//      its margin is at most the recomputed one; for every candidate the
//      triangle's label (triangle_outcomes, certified on the whole triangle)
//      has neither self nor free and its states are among the node's claimed
//      outcomes, and the exact pointwise outcomes at the direction
//      (OperatorModel::outcomes, a different test) are among that label;
//      its successors are the claimed non-final outcome states, each with a
//      node;
//   3. every non-final primary state has a node (the plan is universal);
//   4. the plan's graph: from every node some path reaches the goal (no hard
//      circuit), and its cycles are the claimed soft circuits.
#pragma once

#include <string>
#include <vector>

#include "planner/plan.h"

namespace fineplan {

struct PlanClaims {
  int depth = 0, max_repeats = 0;
  std::vector<int> goal_nodes;
  struct Node {
    int id = -1;
    std::vector<int> candidates;
    std::array<Vec3, 3> vertices;
    Vec3 direction;
    Rational margin_sin2;
    Outcomes outcomes;
    std::vector<int> next;
  };
  std::vector<Node> nodes;
  std::vector<std::vector<int>> circuits;
};

PlanClaims claims_of(const TaskPlan& plan);

struct Verdict {
  bool valid = false;
  std::string first_false;  // the first false claim, in words
  long checked = 0;         // claims checked
};

Verdict verify_plan(const StateModel& states, const OperatorModel& ops,
                    const Confusable& confusable, const PlanClaims& plan);

}  // namespace fineplan
