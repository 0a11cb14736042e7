#include "planner/verify.h"

#include <algorithm>
#include <cstddef>
#include <map>

namespace fineplan {
namespace {

using Index = std::size_t;
Index at(int i) {
  return static_cast<Index>(i);
}

std::string sid(int s) {
  std::string out = std::to_string(s);
  out.insert(out.begin(), 's');
  return out;
}

std::string list(const std::vector<int>& ids) {
  std::string out;
  for (int s : ids) {
    if (!out.empty()) out += ' ';
    out += sid(s);
  }
  return out.empty() ? "none" : out;
}

bool subset(const std::vector<int>& a, const std::vector<int>& b) {
  return std::includes(b.begin(), b.end(), a.begin(), a.end());
}

}  // namespace

PlanClaims claims_of(const TaskPlan& plan) {
  PlanClaims c;
  c.depth = plan.depth;
  c.max_repeats = plan.max_repeats;
  c.goal_nodes = plan.finals.states;
  for (const PlanNode& n : plan.nodes)
    c.nodes.push_back(
        {n.id, n.candidates, n.vertices, n.direction, n.margin_sin2, n.outcomes, n.next});
  for (const PlanCircuit& k : plan.circuits) c.circuits.push_back(k.nodes);
  if (plan.approach)
    c.approach = PlanClaims::ApproachClaim{plan.approach->direction, plan.approach->travel,
                                           plan.approach->contact_names, plan.approach->states};
  return c;
}

Verdict verify_plan(const StateModel& states, const OperatorModel& ops,
                    const Confusable& confusable, const PlanClaims& plan) {
  Verdict v;
  auto fail = [&](const std::string& why) {
    v.valid = false;
    v.first_false = why;
    return v;
  };
  const int n = ops.size();
  // 1. The final states.
  const FinalStates finals = final_states(states.model(), states.topology());
  ++v.checked;
  if (plan.goal_nodes != finals.states)
    return fail("goal_nodes: the plan claims " + list(plan.goal_nodes) +
                ", the task's final states are " + list(finals.states));
  std::vector<char> final(at(n));
  for (int f : finals.states) final[at(f)] = 1;
  // 2. Node ids (each state once).
  std::map<int, const PlanClaims::Node*> node_of;
  for (const PlanClaims::Node& node : plan.nodes) {
    ++v.checked;
    if (node.id < 0 || node.id >= n)
      return fail("node " + std::to_string(node.id) + ": no such state");
    if (final[at(node.id)] != 0)
      return fail("node " + sid(node.id) + ": a final state has no direction");
    if (!node_of.emplace(node.id, &node).second)
      return fail("node " + sid(node.id) + ": listed twice");
  }
  // 3. Each node's claims.
  const std::vector<std::vector<int>> members = node_candidates(states, confusable, finals);
  for (const PlanClaims::Node& node : plan.nodes) {
    const std::string where = "node " + sid(node.id) + ": ";
    ++v.checked;
    if (!std::is_sorted(node.candidates.begin(), node.candidates.end()) ||
        !subset(members[at(node.id)], node.candidates))
      return fail(where + "candidates " + list(node.candidates) + " miss some of " +
                  list(members[at(node.id)]) + " (the states the executor may confuse with it)");
    for (int c : node.candidates)
      if (c < 0 || c >= n || final[at(c)] != 0)
        return fail(where + "candidate " + std::to_string(c) + " is not a non-final state");
    ++v.checked;
    const std::array<Vec3, 3>& tri = node.vertices;
    if (sgn(dot3(cross3(tri[0], tri[1]), tri[2])) <= 0)
      return fail(where + "the triangle is not counter-clockwise seen from outside");
    if (node.direction == Vec3{} || !in_triangle(node.direction, tri))
      return fail(where + "the direction " + to_string(node.direction) + " is not in its triangle");
    ++v.checked;
    if (node.margin_sin2 > margin_sin2(node.direction, tri))
      return fail(where +
                  "the margin is larger than the direction's distance to its triangle's sides");
    ++v.checked;
    if (node.outcomes.self || node.outcomes.free)
      return fail(where + "its outcomes include " + (node.outcomes.self ? "self" : "free"));
    if (!std::is_sorted(node.outcomes.states.begin(), node.outcomes.states.end()))
      return fail(where + "its outcome states are not sorted");
    for (int c : node.candidates) {
      ++v.checked;
      const Outcomes label = triangle_outcomes(ops, c, tri);
      if (label.self)
        return fail(where + "candidate " + sid(c) +
                    " may stay in static equilibrium (self) on the triangle");
      if (label.free)
        return fail(where + "candidate " + sid(c) + " may lose contact (free) on the triangle");
      for (int t : label.states)
        if (!std::binary_search(node.outcomes.states.begin(), node.outcomes.states.end(), t))
          return fail(where + "candidate " + sid(c) + " may move to " + sid(t) +
                      ", which the node's outcomes do not list");
      ++v.checked;
      const Outcomes exact = ops.outcomes(c, node.direction, Phase::Two);
      if (exact.self || exact.free || !subset(exact.states, label.states))
        return fail(where + "candidate " + sid(c) +
                    ": the exact outcomes at the direction are not within the triangle's label "
                    "(an internal inconsistency)");
    }
    ++v.checked;
    std::vector<int> next;
    for (int t : node.outcomes.states) {
      if (t < 0 || t >= n) return fail(where + "outcome " + std::to_string(t) + ": no such state");
      if (final[at(t)] == 0) next.push_back(t);
    }
    if (next != node.next)
      return fail(where + "its successors " + list(node.next) + " are not its non-final outcomes " +
                  list(next));
  }
  for (const PlanClaims::Node& node : plan.nodes)
    for (int t : node.next)
      if (node_of.count(t) == 0)
        return fail("node " + sid(node.id) + ": its outcome " + sid(t) + " has no node");
  // 3. The initial states: the approach's first states, or every non-final
  // state (a universal plan).
  std::vector<int> initial;
  if (plan.approach) {
    const ContactModel& model = states.model();
    ++v.checked;
    if (!model.task().start) return fail("approach: the task has no start");
    std::vector<int> contacts;
    for (const std::string& name : plan.approach->contacts) {
      const auto& all = model.contacts();
      const auto it = std::find_if(all.begin(), all.end(),
                                   [&](const BasicContact& c) { return c.name == name; });
      if (it == all.end()) return fail("approach: no contact " + name + " in the task");
      contacts.push_back(static_cast<int>(it - all.begin()));
    }
    const std::string wrong = check_approach(
        model, states.topology(), states.cu(), *model.task().start, plan.approach->direction,
        plan.approach->travel, contacts, plan.approach->first_states);
    if (!wrong.empty()) return fail("approach: " + wrong);
    for (int s : plan.approach->first_states) {
      if (s < 0 || s >= n)
        return fail("approach: first state " + std::to_string(s) + ": no such state");
      if (final[at(s)] == 0) initial.push_back(s);
    }
  } else {
    for (int s = 0; s < n; ++s)
      if (final[at(s)] == 0) initial.push_back(s);
  }
  for (int s : initial) {
    ++v.checked;
    if (node_of.count(s) == 0)
      return fail("state " + sid(s) + " has no node: the plan does not cover it" +
                  (plan.approach ? " (a first state of the approach)" : ""));
  }
  // 4. The graph: a choice model with the plan's one action per node.
  ChoiceModel model;
  model.goal.assign(at(n), 0);
  model.actions.resize(at(n));
  std::vector<int> action(at(n), -1);
  std::vector<int> nodes;
  for (int f : finals.states) model.goal[at(f)] = 1;
  for (const PlanClaims::Node& node : plan.nodes) {
    model.actions[at(node.id)].push_back({node.outcomes.states, false});
    action[at(node.id)] = 0;
    nodes.push_back(node.id);
  }
  std::sort(nodes.begin(), nodes.end());
  for (int s : nodes) {
    ++v.checked;
    const std::vector<int> reach = reachable(model, action, {s});
    if (std::none_of(reach.begin(), reach.end(), [&](int t) { return final[at(t)] != 0; })) {
      std::vector<int> trapped;
      for (int t : reach)
        if (final[at(t)] == 0) trapped.push_back(t);
      return fail("hard circuit: from " + sid(s) + " the plan's outcomes stay in " + list(trapped) +
                  " and never reach the goal");
    }
  }
  ++v.checked;
  std::vector<std::vector<int>> soft;
  for (const Circuit& c : circuits(model, action, nodes)) soft.push_back(c.nodes);
  std::vector<std::vector<int>> claimed = plan.circuits;
  std::sort(claimed.begin(), claimed.end());
  if (claimed != soft)
    return fail("circuits: the plan claims " + std::to_string(claimed.size()) +
                " soft circuits, its graph has " + std::to_string(soft.size()));
  v.valid = true;
  return v;
}

}  // namespace fineplan
