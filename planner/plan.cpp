#include "planner/plan.h"

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <map>
#include <optional>
#include <utility>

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

std::vector<std::vector<int>> node_candidates(const StateModel& states,
                                              const Confusable& confusable,
                                              const FinalStates& finals) {
  const int n = static_cast<int>(states.states().size());
  std::vector<char> final(at(n));
  for (int f : finals.states) final[at(f)] = 1;
  std::vector<std::vector<int>> out(at(n));
  for (int s = 0; s < n; ++s)
    if (final[at(s)] == 0) out[at(s)].push_back(s);
  for (const ConfusablePair& p : confusable.pairs) {
    if (!p.config || p.i >= n || p.j >= n) continue;
    if (final[at(p.i)] == 0 && final[at(p.j)] == 0) {
      out[at(p.i)].push_back(p.j);
      out[at(p.j)].push_back(p.i);
    }
  }
  for (std::vector<int>& c : out) {
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
  }
  return out;
}

TaskPlan plan_task(const StateModel& states, const OperatorModel& ops, const Confusable& confusable,
                   const PlanOptions& options, const std::function<void(int, int)>& progress) {
  TaskPlan plan;
  plan.finals = final_states(states.model(), states.topology());
  plan.depth = options.depth;
  plan.max_repeats = options.max_repeats;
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
      label[at(s)].push_back(triangle_outcomes(ops, s, tri));
      merge_into(plan.dgnom[at(s)], label[at(s)].back());
    }
  }
  if (progress) progress(n, n);
  std::vector<Rational> margins;
  margins.reserve(ntri);
  for (const auto& tri : plan.sphere) margins.push_back(margin_sin2(triangle_centre(tri), tri));

  std::vector<char> final(at(n));
  for (int f : plan.finals.states) final[at(f)] = 1;
  const std::vector<std::vector<int>> members = node_candidates(states, confusable, plan.finals);
  // The choice model: node s for every state (final ones are the goal); the
  // actions of a node, one per distinct union label, each with its best
  // triangle.
  ChoiceModel model;
  model.goal.assign(at(n), 0);
  model.actions.resize(at(n));
  for (int f : plan.finals.states) model.goal[at(f)] = 1;
  std::vector<std::vector<int>> action_triangle(at(n));
  std::vector<std::vector<Outcomes>> action_outcomes(at(n));
  for (int s = 0; s < n; ++s) {
    if (final[at(s)] != 0) continue;
    std::map<std::pair<std::pair<bool, bool>, std::vector<int>>, int> seen;
    for (Index k = 0; k < ntri; ++k) {
      Outcomes u;
      for (int m : members[at(s)]) merge_into(u, label[at(m)][k]);
      const auto key = std::make_pair(std::make_pair(u.self, u.free), u.states);
      const auto it = seen.find(key);
      if (it != seen.end()) {
        int& best = action_triangle[at(s)][at(it->second)];
        if (margins[k] > margins[at(best)]) best = static_cast<int>(k);
        continue;
      }
      seen.emplace(key, static_cast<int>(model.actions[at(s)].size()));
      ChoiceModel::Action a;
      a.dead = u.self || u.free;
      a.next = u.states;
      model.actions[at(s)].push_back(std::move(a));
      action_triangle[at(s)].push_back(static_cast<int>(k));
      action_outcomes[at(s)].push_back(std::move(u));
    }
  }
  const StrongCyclicPlan sc = strong_cyclic(model, [&](int s, int a, int b) {
    const Index na = model.actions[at(s)][at(a)].next.size();
    const Index nb = model.actions[at(s)][at(b)].next.size();
    if (na != nb) return na < nb;
    return margins[at(action_triangle[at(s)][at(a)])] > margins[at(action_triangle[at(s)][at(b)])];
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
  // What the plan may meet from them: every outcome of every action (DG-Nom
  // over the nodes).
  std::vector<char> relevant(at(n), 0);
  {
    std::vector<int> stack = plan.initial;
    for (int s : stack) relevant[at(s)] = 1;
    while (!stack.empty()) {
      const int s = stack.back();
      stack.pop_back();
      for (const ChoiceModel::Action& a : model.actions[at(s)])
        for (int t : a.next)
          if (final[at(t)] == 0 && relevant[at(t)] == 0) {
            relevant[at(t)] = 1;
            stack.push_back(t);
          }
    }
  }
  plan.covers_initial =
      std::all_of(plan.initial.begin(), plan.initial.end(), [&](int s) { return sc.covers(s); });
  std::vector<int> covered;
  for (int s = 0; s < n; ++s) {
    if (final[at(s)] != 0 || relevant[at(s)] == 0) continue;
    if (!sc.covers(s)) {
      plan.uncovered.push_back(s);
      // The triangle with the fewest blocking facts.
      NodeBlock best;
      Index best_count = 0;
      const std::vector<Blocker> why = blockers(model, sc, s);
      for (const Blocker& b : why) {
        const int k = action_triangle[at(s)][at(b.action)];
        NodeBlock nb;
        nb.node = s;
        nb.triangle = k;
        nb.direction = triangle_centre(plan.sphere[at(k)]);
        for (int m : members[at(s)]) {
          if (label[at(m)][at(k)].self) nb.sticks.push_back(m);
          if (label[at(m)][at(k)].free) nb.frees.push_back(m);
        }
        nb.outside = b.outside;
        const Index count = nb.sticks.size() + nb.frees.size() + nb.outside.size();
        if (best.node < 0 || count < best_count) {
          best = std::move(nb);
          best_count = count;
        }
      }
      if (best.node < 0) best.node = s;
      plan.blocks.push_back(std::move(best));
      continue;
    }
    covered.push_back(s);
    const int a = sc.action[at(s)];
    const int k = action_triangle[at(s)][at(a)];
    PlanNode node;
    node.id = s;
    node.candidates = members[at(s)];
    node.triangle = k;
    node.vertices = plan.sphere[at(k)];
    node.direction = triangle_centre(node.vertices);
    node.margin_sin2 = margins[at(k)];
    for (int m : node.candidates) node.labels.push_back(label[at(m)][at(k)]);
    node.outcomes = action_outcomes[at(s)][at(a)];
    for (int t : node.outcomes.states)
      if (final[at(t)] == 0) node.next.push_back(t);
    node.distance = sc.distance[at(s)];
    plan.nodes.push_back(std::move(node));
  }
  for (const Circuit& c : circuits(model, sc.action, covered))
    plan.circuits.push_back({c.nodes, c.closed});
  return plan;
}

}  // namespace fineplan
