#include "planner/plan.h"

#include <algorithm>
#include <cstddef>
#include <functional>
#include <iterator>
#include <map>
#include <optional>
#include <utility>

#include "planner/maximal_cliques.h"

namespace fineplan {
namespace {

using Index = std::size_t;
Index at(int i) {
  return static_cast<Index>(i);
}

void merge_into(Outcomes& into, const Outcomes& o) {
  into.self = into.self || o.self;
  into.free = into.free || o.free;
  std::vector<int> u;
  std::set_union(into.states.begin(), into.states.end(), o.states.begin(), o.states.end(),
                 std::back_inserter(u));
  into.states = std::move(u);
}

}  // namespace

Vec3 triangle_centre(const std::array<Vec3, 3>& tri) {
  Vec3 c;
  for (const Vec3& v : tri)
    for (Index i = 0; i < 3; ++i) c[i] += v[i];
  return primitive(c);
}

bool in_triangle(const Vec3& t, const std::array<Vec3, 3>& tri) {
  for (Index i = 0; i < 3; ++i)
    if (sgn(dot3(cross3(tri[i], tri[(i + 1) % 3]), t)) < 0) return false;
  return true;
}

Rational margin_sin2(const Vec3& t, const std::array<Vec3, 3>& tri) {
  std::optional<Rational> best;
  const Rational tt = dot3(t, t);
  for (Index i = 0; i < 3; ++i) {
    const Vec3 n = cross3(tri[i], tri[(i + 1) % 3]);
    const Rational d = dot3(n, t);
    const Rational s2 = d * d / (tt * dot3(n, n));
    if (!best || s2 < *best) best = s2;
  }
  return *best;
}

std::vector<std::vector<char>> confusability_graph(int n, const Confusable& confusable,
                                                   const FinalStates& finals) {
  std::vector<char> final(at(n));
  for (int f : finals.states)
    if (f >= 0 && f < n) final[at(f)] = 1;
  std::vector<std::vector<char>> adj(at(n), std::vector<char>(at(n), 0));
  for (const ConfusablePair& p : confusable.pairs) {
    if (!p.config || p.i < 0 || p.j < 0 || p.i >= n || p.j >= n || p.i == p.j) continue;
    if (final[at(p.i)] == 0 && final[at(p.j)] == 0)
      adj[at(p.i)][at(p.j)] = adj[at(p.j)][at(p.i)] = 1;
  }
  return adj;
}

std::vector<std::vector<int>> observation_nodes(const StateModel& states,
                                                const Confusable& confusable,
                                                const FinalStates& finals) {
  const int n = static_cast<int>(states.states().size());
  std::vector<char> final(at(n));
  for (int f : finals.states) final[at(f)] = 1;
  const std::vector<std::vector<char>> adj = confusability_graph(n, confusable, finals);
  std::vector<int> all;
  for (int s = 0; s < n; ++s)
    if (final[at(s)] == 0) all.push_back(s);
  return maximal_cliques(adj, all);
}

TaskPlan plan_task(const StateModel& states, const OperatorModel& ops, const Confusable& confusable,
                   const PlanOptions& options, const std::function<void(int, int)>& progress) {
  TaskPlan plan;
  plan.finals = final_states(states.model(), states.topology());
  plan.depth = options.depth;
  plan.max_repeats = options.max_repeats;
  plan.float_labels = options.float_labels;
  plan.sphere = sphere_triangles(options.depth);
  const int n = ops.size();
  const Index ntri = plan.sphere.size();
  // Every state's label on every triangle (DG-Nom).
  std::vector<std::vector<Outcomes>> label(at(n));
  plan.dgnom.assign(at(n), Outcomes{});
  for (int s = 0; s < n; ++s) {
    if (progress) progress(s, n);
    label[at(s)].reserve(ntri);
    for (const auto& tri : plan.sphere) {
      label[at(s)].push_back(options.float_labels ? ops.triangle_outcomes_float(s, tri)
                                                  : triangle_outcomes(ops, s, tri));
      merge_into(plan.dgnom[at(s)], label[at(s)].back());
    }
  }
  if (progress) progress(n, n);
  std::vector<Rational> margins;
  margins.reserve(ntri);
  for (const auto& tri : plan.sphere) margins.push_back(margin_sin2(triangle_centre(tri), tri));

  std::vector<char> final(at(n));
  for (int f : plan.finals.states) final[at(f)] = 1;
  plan.node_states = observation_nodes(states, confusable, plan.finals);
  const int m = static_cast<int>(plan.node_states.size());
  std::vector<std::vector<int>> containing(at(n));
  for (int c = 0; c < m; ++c)
    for (int s : plan.node_states[at(c)]) containing[at(s)].push_back(c);
  // The choice model: node c for every maximal clique, node m the goal; an
  // outcome state t leads to every node that holds t (the executor's
  // candidate set holds t and lies in one of them), a final one to the goal.
  // The actions of a node: one per distinct union label, each with its best
  // triangle.
  ChoiceModel model;
  model.goal.assign(at(m + 1), 0);
  model.goal[at(m)] = 1;
  model.actions.resize(at(m + 1));
  std::vector<std::vector<int>> action_triangle(at(m));
  std::vector<std::vector<Outcomes>> action_outcomes(at(m));
  auto successors = [&](const std::vector<int>& outcome_states) {
    std::vector<int> next;
    bool goal = false;
    for (int t : outcome_states) {
      if (final[at(t)] != 0) {
        goal = true;
        continue;
      }
      next.insert(next.end(), containing[at(t)].begin(), containing[at(t)].end());
    }
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    if (goal) next.push_back(m);
    return next;
  };
  for (int c = 0; c < m; ++c) {
    std::map<std::pair<std::pair<bool, bool>, std::vector<int>>, int> seen;
    for (Index k = 0; k < ntri; ++k) {
      Outcomes u;
      for (int s : plan.node_states[at(c)]) merge_into(u, label[at(s)][k]);
      const auto key = std::make_pair(std::make_pair(u.self, u.free), u.states);
      const auto it = seen.find(key);
      if (it != seen.end()) {
        int& best = action_triangle[at(c)][at(it->second)];
        if (margins[k] > margins[at(best)]) best = static_cast<int>(k);
        continue;
      }
      seen.emplace(key, static_cast<int>(model.actions[at(c)].size()));
      ChoiceModel::Action a;
      a.dead = u.self || u.free;
      a.next = successors(u.states);
      model.actions[at(c)].push_back(std::move(a));
      action_triangle[at(c)].push_back(static_cast<int>(k));
      action_outcomes[at(c)].push_back(std::move(u));
    }
  }
  const StrongCyclicPlan sc = strong_cyclic(model, [&](int c, int a, int b) {
    const Index na = model.actions[at(c)][at(a)].next.size();
    const Index nb = model.actions[at(c)][at(b)].next.size();
    if (na != nb) return na < nb;
    return margins[at(action_triangle[at(c)][at(a)])] > margins[at(action_triangle[at(c)][at(b)])];
  });
  // The initial states: the approach's first states, or every non-final one.
  const ContactModel& cm = states.model();
  if (cm.task().start && !options.universal) {
    std::string why;
    plan.approach =
        best_approach(cm, states.topology(), states.cu(), *cm.task().start,
                      cm.task().goal ? cm.task().goal->configuration : std::nullopt, &why);
    plan.approach_note = why;
  } else {
    plan.approach_note =
        cm.task().start ? "a universal plan was asked for" : "the task has no start";
  }
  if (plan.approach) {
    for (int s : plan.approach->states)
      if (final[at(s)] == 0) plan.initial.push_back(s);
  } else {
    for (int s = 0; s < n; ++s)
      if (final[at(s)] == 0) plan.initial.push_back(s);
  }
  // The nodes the plan must cover first, and what it may meet from them:
  // every successor of every action.
  std::vector<int> first = successors(plan.initial);
  if (!first.empty() && first.back() == m) first.pop_back();
  std::vector<char> relevant(at(m), 0);
  {
    std::vector<int> stack = first;
    for (int c : stack) relevant[at(c)] = 1;
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      for (const ChoiceModel::Action& a : model.actions[at(c)])
        for (int d : a.next)
          if (d < m && relevant[at(d)] == 0) {
            relevant[at(d)] = 1;
            stack.push_back(d);
          }
    }
  }
  plan.covers_initial =
      std::all_of(first.begin(), first.end(), [&](int c) { return sc.covers(c); });
  std::vector<int> covered;
  for (int c = 0; c < m; ++c) {
    if (relevant[at(c)] == 0) continue;
    const std::vector<int>& members = plan.node_states[at(c)];
    if (!sc.covers(c)) {
      plan.uncovered.push_back(c);
      // The triangle with the fewest blocking facts.
      NodeBlock best;
      Index best_count = 0;
      for (const Blocker& b : blockers(model, sc, c)) {
        const int k = action_triangle[at(c)][at(b.action)];
        NodeBlock nb;
        nb.node = c;
        nb.triangle = k;
        nb.direction = triangle_centre(plan.sphere[at(k)]);
        for (int s : members) {
          if (label[at(s)][at(k)].self) nb.sticks.push_back(s);
          if (label[at(s)][at(k)].free) nb.frees.push_back(s);
        }
        // The outcome states some of whose nodes have no plan.
        for (int t : action_outcomes[at(c)][at(b.action)].states)
          if (final[at(t)] == 0 && std::any_of(containing[at(t)].begin(), containing[at(t)].end(),
                                               [&](int d) { return !sc.covers(d); }))
            nb.outside.push_back(t);
        const Index count = nb.sticks.size() + nb.frees.size() + nb.outside.size();
        if (best.node < 0 || count < best_count) {
          best = std::move(nb);
          best_count = count;
        }
      }
      if (best.node < 0) best.node = c;
      plan.blocks.push_back(std::move(best));
      continue;
    }
    covered.push_back(c);
    const int a = sc.action[at(c)];
    const int k = action_triangle[at(c)][at(a)];
    PlanNode node;
    node.id = c;
    node.candidates = members;
    node.triangle = k;
    node.vertices = plan.sphere[at(k)];
    node.direction = triangle_centre(node.vertices);
    node.margin_sin2 = margins[at(k)];
    for (int s : node.candidates) node.labels.push_back(label[at(s)][at(k)]);
    node.outcomes = action_outcomes[at(c)][at(a)];
    for (int d : model.actions[at(c)][at(a)].next)
      if (d < m) node.next.push_back(d);
    node.distance = sc.distance[at(c)];
    plan.nodes.push_back(std::move(node));
  }
  for (const Circuit& c : circuits(model, sc.action, covered))
    plan.circuits.push_back({c.nodes, c.closed});
  return plan;
}

}  // namespace fineplan
