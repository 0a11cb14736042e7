#include "planner/verify.h"

#include <algorithm>
#include <cstddef>
#include <map>
#include <optional>
#include <stdexcept>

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

namespace {

constexpr int kMaxNodeId = 1000000;

std::string nid(int c) {
  std::string out = std::to_string(c);
  out.insert(out.begin(), 'n');
  return out;
}

}  // namespace

std::optional<std::vector<int>> unheld_candidate_set(const std::vector<std::vector<char>>& adj,
                                                     int t,
                                                     const std::vector<std::vector<int>>& nodes) {
  std::vector<int> nb;
  for (Index u = 0; u < adj.size(); ++u)
    if (static_cast<int>(u) != t && adj[at(t)][u] != 0) nb.push_back(static_cast<int>(u));
  if (nb.size() > 20)
    throw std::length_error("confusable with " + std::to_string(nb.size()) +
                            " states: too many for the check of its candidate sets");
  for (unsigned long mask = 0; mask < (1UL << nb.size()); ++mask) {
    std::vector<int> set{t};
    bool clique = true;
    for (Index i = 0; i < nb.size() && clique; ++i) {
      if ((mask >> i & 1UL) == 0) continue;
      for (int u : set) clique = clique && (u == t || adj[at(u)][at(nb[i])] != 0);
      set.push_back(nb[i]);
    }
    if (!clique) continue;
    std::sort(set.begin(), set.end());
    if (std::none_of(nodes.begin(), nodes.end(),
                     [&](const std::vector<int>& node) { return subset(set, node); }))
      return set;
  }
  return std::nullopt;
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
  // 2. Node ids (each once) and their candidates (non-final states).
  std::map<int, const PlanClaims::Node*> node_of;
  std::vector<std::vector<int>> holding(at(n));  // per state, the nodes that hold it
  for (const PlanClaims::Node& node : plan.nodes) {
    ++v.checked;
    // Ids index the goal's choice model below: bounded, so a file cannot make
    // it huge.
    if (node.id < 0 || node.id > kMaxNodeId)
      return fail("node " + std::to_string(node.id) + ": not a node id (0 to " +
                  std::to_string(kMaxNodeId) + ")");
    if (!node_of.emplace(node.id, &node).second)
      return fail("node " + nid(node.id) + ": listed twice");
    if (node.candidates.empty() ||
        !std::is_sorted(node.candidates.begin(), node.candidates.end()) ||
        std::adjacent_find(node.candidates.begin(), node.candidates.end()) != node.candidates.end())
      return fail("node " + nid(node.id) + ": its candidates are not an ascending list of states");
    for (int c : node.candidates) {
      if (c < 0 || c >= n || final[at(c)] != 0)
        return fail("node " + nid(node.id) + ": candidate " + std::to_string(c) +
                    " is not a non-final state");
      holding[at(c)].push_back(node.id);
    }
  }
  // 3. Each node's claims.
  for (const PlanClaims::Node& node : plan.nodes) {
    const std::string where = "node " + nid(node.id) + ": ";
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
    for (int t : node.outcomes.states)
      if (t < 0 || t >= n) return fail(where + "outcome " + std::to_string(t) + ": no such state");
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
    // Its successors: every node that holds a non-final outcome.
    ++v.checked;
    std::vector<int> next;
    for (int t : node.outcomes.states)
      if (final[at(t)] == 0) next.insert(next.end(), holding[at(t)].begin(), holding[at(t)].end());
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    if (next != node.next)
      return fail(where + "its successors are not the nodes that hold its non-final outcomes");
  }
  // 4. The initial states: the approach's first states, or every non-final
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
    const std::string wrong =
        check_approach(model, states.topology(), states.cu(), plan.approach->direction,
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
  // 5. Coverage, by brute force over what the executor may see: for every
  // initial state and every non-final outcome t of a node, every set of
  // states that holds t and is pairwise configuration-confusable (a
  // candidate set `estimate` may return with t true) lies in some node.
  const std::vector<std::vector<char>> adj = confusability_graph(n, confusable, finals);
  std::vector<int> must = initial;
  for (const PlanClaims::Node& node : plan.nodes)
    for (int t : node.outcomes.states)
      if (final[at(t)] == 0) must.push_back(t);
  std::sort(must.begin(), must.end());
  must.erase(std::unique(must.begin(), must.end()), must.end());
  std::vector<std::vector<int>> held;
  for (const PlanClaims::Node& node : plan.nodes) held.push_back(node.candidates);
  for (int t : must) {
    ++v.checked;
    std::optional<std::vector<int>> set;
    try {
      set = unheld_candidate_set(adj, t, held);
    } catch (const std::length_error& e) {
      return fail("state " + sid(t) + ": " + e.what());
    }
    if (set) {
      const bool first_state = std::find(initial.begin(), initial.end(), t) != initial.end();
      return fail("the candidate set {" + list(*set) + "} of state " + sid(t) +
                  (first_state ? (plan.approach ? " (a first state of the approach)" : "")
                               : " (an outcome of the plan)") +
                  " lies in no node: the plan does not cover it");
    }
  }
  // 6. The graph: a choice model with the plan's one action per node, node
  // ids as given, one goal node after them.
  int goal = 0;
  for (const PlanClaims::Node& node : plan.nodes) goal = std::max(goal, node.id + 1);
  ChoiceModel model;
  model.goal.assign(at(goal + 1), 0);
  model.goal[at(goal)] = 1;
  model.actions.resize(at(goal + 1));
  std::vector<int> action(at(goal + 1), -1);
  std::vector<int> nodes;
  for (const PlanClaims::Node& node : plan.nodes) {
    std::vector<int> next = node.next;
    if (std::any_of(node.outcomes.states.begin(), node.outcomes.states.end(),
                    [&](int t) { return final[at(t)] != 0; }))
      next.push_back(goal);
    model.actions[at(node.id)].push_back({next, false});
    action[at(node.id)] = 0;
    nodes.push_back(node.id);
  }
  std::sort(nodes.begin(), nodes.end());
  for (int c : nodes) {
    ++v.checked;
    const std::vector<int> reach = reachable(model, action, {c});
    if (std::find(reach.begin(), reach.end(), goal) == reach.end()) {
      std::vector<int> trapped;
      for (int d : reach)
        if (d != goal) trapped.push_back(d);
      std::string names;
      for (int d : trapped) {
        if (!names.empty()) names += ' ';
        names += nid(d);
      }
      return fail("hard circuit: from " + nid(c) + " the plan's outcomes stay in " + names +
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
