// The check of a plan file (`fineplan verify`, issue 13), independent of the
// search: every claim of the plan is recomputed from the task, in order, and
// the first false one is reported. A plan edited by hand, or made for other
// tolerances, fails there.
//   1. the goal nodes are the task's final states (planner/final_states.h);
//   2. node ids are distinct; each node's candidates are non-final states;
//   3. per node: its direction lies in its triangle; its margin is at most the
//      recomputed one; for every candidate the triangle's label
//      (triangle_outcomes, certified on the whole triangle) has neither self
//      nor free and its states are among the node's claimed outcomes, and the
//      exact pointwise outcomes at the direction (OperatorModel::outcomes, a
//      different test) are among that label; its successors are the plan's
//      nodes that hold a non-final outcome;
//   4. the approach (planner/approach.h, check_approach): from the task's
//      start, along its direction, the start box is in ClI, the end box after
//      its travel in CiI, and every contact whose CU meets the swept prism is
//      claimed, with every state made of claimed contacts. Its non-final
//      first states are the initial states; without an approach, every
//      non-final state is (a universal plan);
//   5. coverage, by brute force instead of the search's maximal cliques: for
//      every initial state and every non-final outcome t of a node, every set
//      of states holding t and pairwise configuration-confusable (what
//      `estimate` may return with t true) lies in some node;
//   6. the plan's graph: from every node some path reaches the goal (no hard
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

// The first set of states (ascending, found by brute force over the subsets
// of t's neighbours in `adj`, at most 20) that holds t, is pairwise adjacent
// in `adj` (a candidate set `estimate` may return with t true) and lies in
// none of `nodes`; nullopt when each lies in one. Throws std::length_error
// when t has more than 20 neighbours.
std::optional<std::vector<int>> unheld_candidate_set(const std::vector<std::vector<char>>& adj,
                                                     int t,
                                                     const std::vector<std::vector<int>>& nodes);

Verdict verify_plan(const StateModel& states, const OperatorModel& ops,
                    const Confusable& confusable, const PlanClaims& plan);

}  // namespace fineplan
