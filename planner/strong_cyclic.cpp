#include "planner/strong_cyclic.h"

#include <algorithm>
#include <cstddef>
#include <functional>

namespace fineplan {
namespace {

using Index = std::size_t;

Index at(int i) {
  return static_cast<Index>(i);
}

bool valid_in(const ChoiceModel::Action& a, const ChoiceModel& m, const std::vector<char>& in) {
  if (a.dead) return false;
  return std::all_of(a.next.begin(), a.next.end(),
                     [&](int s) { return m.goal[at(s)] != 0 || in[at(s)] != 0; });
}

}  // namespace

StrongCyclicPlan strong_cyclic(const ChoiceModel& m,
                               const std::function<bool(int, int, int)>& better) {
  const int n = m.size();
  std::vector<char> in(at(n));
  for (int s = 0; s < n; ++s) in[at(s)] = m.goal[at(s)] == 0 ? 1 : 0;
  std::vector<int> dist(at(n), -1);
  for (;;) {
    // Backward layers from the goal through the actions that stay in S ∪ goal.
    std::fill(dist.begin(), dist.end(), -1);
    for (int s = 0; s < n; ++s)
      if (m.goal[at(s)] != 0) dist[at(s)] = 0;
    for (int layer = 1;; ++layer) {
      std::vector<int> added;
      for (int s = 0; s < n; ++s) {
        if (in[at(s)] == 0 || dist[at(s)] >= 0) continue;
        for (const ChoiceModel::Action& a : m.actions[at(s)])
          if (valid_in(a, m, in) && std::any_of(a.next.begin(), a.next.end(), [&](int t) {
                return dist[at(t)] >= 0 && dist[at(t)] < layer;
              })) {
            added.push_back(s);
            break;
          }
      }
      if (added.empty()) break;
      for (int s : added) dist[at(s)] = layer;
    }
    bool changed = false;
    for (int s = 0; s < n; ++s)
      if (in[at(s)] != 0 && dist[at(s)] < 0) {
        in[at(s)] = 0;
        changed = true;
      }
    if (!changed) break;
  }
  StrongCyclicPlan plan;
  plan.action.assign(at(n), -1);
  plan.distance = dist;
  for (int s = 0; s < n; ++s) {
    if (in[at(s)] == 0) continue;
    const std::vector<ChoiceModel::Action>& acts = m.actions[at(s)];
    int best = -1;
    for (int a = 0; a < static_cast<int>(acts.size()); ++a) {
      const ChoiceModel::Action& act = acts[at(a)];
      if (!valid_in(act, m, in)) continue;
      const bool progress = std::any_of(act.next.begin(), act.next.end(), [&](int t) {
        return dist[at(t)] >= 0 && dist[at(t)] < dist[at(s)];
      });
      if (!progress) continue;
      if (best < 0 || (better && better(s, a, best))) best = a;
    }
    plan.action[at(s)] = best;  // exists: s entered S at layer dist[s]
  }
  return plan;
}

std::vector<Blocker> blockers(const ChoiceModel& m, const StrongCyclicPlan& plan, int node) {
  std::vector<Blocker> out;
  const std::vector<ChoiceModel::Action>& acts = m.actions[at(node)];
  for (int a = 0; a < static_cast<int>(acts.size()); ++a) {
    Blocker b;
    b.action = a;
    b.dead = acts[at(a)].dead;
    for (int t : acts[at(a)].next)
      if (m.goal[at(t)] == 0 && !plan.covers(t)) b.outside.push_back(t);
    out.push_back(std::move(b));
  }
  return out;
}

std::vector<int> reachable(const ChoiceModel& m, const std::vector<int>& action,
                           const std::vector<int>& from) {
  std::vector<char> seen(at(m.size()));
  std::vector<int> stack;
  for (int s : from)
    if (seen[at(s)] == 0) {
      seen[at(s)] = 1;
      stack.push_back(s);
    }
  while (!stack.empty()) {
    const int s = stack.back();
    stack.pop_back();
    const int a = action[at(s)];
    if (a < 0) continue;
    for (int t : m.actions[at(s)][at(a)].next)
      if (seen[at(t)] == 0) {
        seen[at(t)] = 1;
        stack.push_back(t);
      }
  }
  std::vector<int> out;
  for (int s = 0; s < m.size(); ++s)
    if (seen[at(s)] != 0) out.push_back(s);
  return out;
}

std::vector<Circuit> circuits(const ChoiceModel& m, const std::vector<int>& action,
                              const std::vector<int>& nodes) {
  // Tarjan's algorithm on the plan's graph restricted to `nodes`.
  const int n = m.size();
  std::vector<char> member(at(n));
  for (int s : nodes) member[at(s)] = 1;
  auto next_of = [&](int s) -> const std::vector<int>& {
    static const std::vector<int> none;
    const int a = action[at(s)];
    return a < 0 ? none : m.actions[at(s)][at(a)].next;
  };
  std::vector<int> index(at(n), -1), low(at(n), 0), stack;
  std::vector<char> on(at(n));
  int counter = 0;
  std::vector<Circuit> out;
  std::function<void(int)> visit = [&](int s) {
    index[at(s)] = low[at(s)] = counter++;
    stack.push_back(s);
    on[at(s)] = 1;
    for (int t : next_of(s)) {
      if (member[at(t)] == 0) continue;
      if (index[at(t)] < 0) {
        visit(t);
        low[at(s)] = std::min(low[at(s)], low[at(t)]);
      } else if (on[at(t)] != 0) {
        low[at(s)] = std::min(low[at(s)], index[at(t)]);
      }
    }
    if (low[at(s)] != index[at(s)]) return;
    Circuit c;
    for (;;) {
      const int t = stack.back();
      stack.pop_back();
      on[at(t)] = 0;
      c.nodes.push_back(t);
      if (t == s) break;
    }
    std::sort(c.nodes.begin(), c.nodes.end());
    const std::vector<int>& own = next_of(s);
    const bool cycle = c.nodes.size() > 1 || std::find(own.begin(), own.end(), s) != own.end();
    if (!cycle) return;
    c.closed = std::all_of(c.nodes.begin(), c.nodes.end(), [&](int u) {
      const std::vector<int>& nx = next_of(u);
      return std::all_of(nx.begin(), nx.end(), [&](int t) {
        return std::binary_search(c.nodes.begin(), c.nodes.end(), t);
      });
    });
    out.push_back(std::move(c));
  };
  for (int s : nodes)
    if (index[at(s)] < 0) visit(s);
  std::sort(out.begin(), out.end(),
            [](const Circuit& a, const Circuit& b) { return a.nodes < b.nodes; });
  return out;
}

}  // namespace fineplan
