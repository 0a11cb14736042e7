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
//   3. the approach (planner/approach.h, check_approach): from the task's
//      start, along its direction, the start box is in ClI, the end box after
//      its travel in CiI, and every contact whose CU meets the swept prism is
//      claimed, with every state made of claimed contacts; then every non-
//      final first state has a node. Without an approach every non-final
//      primary state must have a node (a universal plan);
//   4. the plan's graph: from every node some path reaches the goal (no hard
//      circuit), and its cycles are the claimed soft circuits.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planner/plan.h"

namespace fineplan {

struct PlanClaims {
  int depth = 0, max_repeats = 0;
  std::vector<int> goal_nodes;
  // The approach's claims (planner/approach.h), when the plan has one: the
  // plan's initial states are then its first states.
  struct ApproachClaim {
    Vec3 direction;
    Rational travel;
    std::vector<std::string> contacts;  // basic-contact names
    std::vector<int> first_states;
  };
  std::optional<ApproachClaim> approach;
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
