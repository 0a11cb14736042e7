// The search for a complete contingent plan over an abstract nondeterministic
// model (thesis 6.2, STATES.md P6; DESIGN §8): nodes, the goal among them,
// and per node its actions, each with the set of nodes it may lead to. An
// action may also be `dead`: one of its outcomes can never be planned (in
// fineplan: the part may stick in a state that is not final, or lose
// contact).
//
// A plan gives an action to every node it can reach; it is valid when
//   (a) no chosen action is dead and every outcome of a chosen action is a
//       goal node or a node of the plan (complete: an AND over outcomes);
//   (b) from every node of the plan some path of possible outcomes reaches
//       the goal. A cycle of the plan's graph is then a *soft circuit*: it
//       can be left (some outcome leads out, toward the goal), and the
//       supervisor bounds its repetitions. A set of nodes that no outcome
//       leaves and that holds no goal is a *hard circuit*; a plan with one is
//       invalid (P9).
// This is strong cyclic planning (Cimatti, Pistore, Roveri, Traverso 2003):
// the largest set S of non-goal nodes with an action whose outcomes stay in
// S ∪ goal, pruned to the nodes from which the goal is reachable through such
// actions, repeated to the fixpoint. The plan picks for each node of S an
// action that leads one step closer to the goal (backward layers), so (b)
// holds by construction; among those the caller's order decides (fineplan:
// fewest outcomes, then the largest margin).
#pragma once

#include <functional>
#include <vector>

namespace fineplan {

struct ChoiceModel {
  struct Action {
    std::vector<int> next;  // node ids it may lead to (goal nodes included)
    bool dead = false;
  };
  std::vector<char> goal;                    // per node
  std::vector<std::vector<Action>> actions;  // per node
  int size() const { return static_cast<int>(goal.size()); }
};

struct StrongCyclicPlan {
  // Per node: the index of its chosen action, or -1 (a goal node, or a node
  // with no valid action).
  std::vector<int> action;
  // Per node: the number of steps of its shortest path to the goal through the
  // plan (0 for goal nodes), or -1 outside the plan.
  std::vector<int> distance;
  bool covers(int node) const { return action[static_cast<std::size_t>(node)] >= 0; }
};

// `better(node, a, b)`: prefer action a to action b of node (both valid and
// making progress); the first valid one otherwise.
StrongCyclicPlan strong_cyclic(const ChoiceModel& model,
                               const std::function<bool(int node, int a, int b)>& better = nullptr);

// Why a node is not covered: per action, the outcomes that block it (nodes
// outside the plan; dead actions are marked).
struct Blocker {
  int action = -1;
  bool dead = false;
  std::vector<int> outside;  // outcomes that are neither goal nodes nor covered
};
std::vector<Blocker> blockers(const ChoiceModel& model, const StrongCyclicPlan& plan, int node);

// The nodes reachable from `from` through the plan's chosen actions
// (including `from`), ascending.
std::vector<int> reachable(const ChoiceModel& model, const std::vector<int>& action,
                           const std::vector<int>& from);

// The strongly connected components of the plan's graph on `nodes` (each
// node's chosen action's outcomes), those with a cycle (more than one node,
// or a node that may lead to itself), each ascending; `closed` when no
// outcome of its nodes leaves it (a hard circuit unless it holds a goal).
struct Circuit {
  std::vector<int> nodes;
  bool closed = false;
};
std::vector<Circuit> circuits(const ChoiceModel& model, const std::vector<int>& action,
                              const std::vector<int>& nodes);

}  // namespace fineplan
