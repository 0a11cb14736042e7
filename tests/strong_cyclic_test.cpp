// The search for complete contingent plans (planner/strong_cyclic.h) against
// brute force on random small nondeterministic models (explicit seeds): a node
// is covered by the search iff some assignment of actions to nodes, checked
// directly (every node reachable from it has a live action whose outcomes are
// goal nodes or reachable nodes, and the goal is reachable from each of them
// through the assignment), exists; the search's own assignment passes that
// check from every covered node at once; the circuits it reports are the
// cycles of the assignment, none closed. Plus the textbook cases: a hard
// circuit (a closed cycle) is not covered, a soft one is.
#include <gtest/gtest.h>

#include <cstddef>
#include <random>
#include <vector>

#include "planner/strong_cyclic.h"

namespace fineplan {
namespace {

using Index = std::size_t;
Index at(int i) {
  return static_cast<Index>(i);
}

// Does the assignment (per node an action index, -1 none) solve the model from
// `from`? Checked by a forward search and, per reached node, a path to a goal.
bool solves(const ChoiceModel& m, const std::vector<int>& action, const std::vector<int>& from) {
  const std::vector<int> reach = reachable(m, action, from);
  for (int s : reach) {
    if (m.goal[at(s)] != 0) continue;
    const int a = action[at(s)];
    if (a < 0 || m.actions[at(s)][at(a)].dead) return false;
  }
  for (int s : reach) {
    if (m.goal[at(s)] != 0) continue;
    const std::vector<int> from_s = reachable(m, action, {s});
    bool goal = false;
    for (int t : from_s) goal = goal || m.goal[at(t)] != 0;
    if (!goal) return false;
  }
  return true;
}

// Every assignment, by odometer: is one of them a solution from `node`?
bool brute_covered(const ChoiceModel& m, int node) {
  const int n = m.size();
  std::vector<int> action(at(n), -1);
  for (;;) {
    if (solves(m, action, {node})) return true;
    int i = 0;
    for (; i < n; ++i) {
      const int options = static_cast<int>(m.actions[at(i)].size());
      if (m.goal[at(i)] != 0 || options == 0) continue;
      if (++action[at(i)] < options) break;
      action[at(i)] = -1;
    }
    if (i == n) return false;
  }
}

ChoiceModel random_model(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> nodes(2, 6), count(0, 3), coin(0, 9);
  ChoiceModel m;
  const int n = nodes(rng);
  m.goal.assign(at(n), 0);
  m.goal[0] = 1;
  if (coin(rng) == 0) m.goal[1] = 1;
  m.actions.resize(at(n));
  for (int s = 0; s < n; ++s) {
    if (m.goal[at(s)] != 0) continue;
    const int k = count(rng);
    for (int a = 0; a < k; ++a) {
      ChoiceModel::Action act;
      act.dead = coin(rng) == 0;
      for (int t = 0; t < n; ++t)
        if (coin(rng) < 3) act.next.push_back(t);
      if (act.next.empty()) act.next.push_back(std::uniform_int_distribution<int>(0, n - 1)(rng));
      m.actions[at(s)].push_back(act);
    }
  }
  return m;
}

TEST(StrongCyclic, AgreesWithBruteForceOnRandomModels) {
  std::mt19937_64 rng(20261221);
  int covered = 0, uncovered = 0, soft = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const ChoiceModel m = random_model(rng);
    const StrongCyclicPlan plan = strong_cyclic(m);
    std::vector<int> mine;
    for (int s = 0; s < m.size(); ++s) {
      if (m.goal[at(s)] != 0) {
        EXPECT_EQ(plan.distance[at(s)], 0);
        continue;
      }
      const bool brute = brute_covered(m, s);
      ASSERT_EQ(plan.covers(s), brute) << "trial " << trial << " node " << s;
      if (brute) {
        mine.push_back(s);
        ++covered;
      } else {
        ++uncovered;
      }
    }
    // The search's assignment solves every covered node at once, and its
    // circuits are soft (each can be left).
    EXPECT_TRUE(solves(m, plan.action, mine)) << "trial " << trial;
    for (const Circuit& c : circuits(m, plan.action, reachable(m, plan.action, mine))) {
      EXPECT_FALSE(c.closed) << "trial " << trial;
      ++soft;
    }
  }
  // The draws exercise both answers and cycles.
  EXPECT_GT(covered, 100);
  EXPECT_GT(uncovered, 100);
  EXPECT_GT(soft, 10);
}

TEST(StrongCyclic, HardCircuitIsRejectedSoftCircuitIsKept) {
  // 1 -> {2}, 2 -> {1}: closed, no goal: nothing covered; the circuit is hard.
  ChoiceModel hard;
  hard.goal = {1, 0, 0};
  hard.actions = {{}, {{{2}, false}}, {{{1}, false}}};
  const StrongCyclicPlan none = strong_cyclic(hard);
  EXPECT_FALSE(none.covers(1));
  EXPECT_FALSE(none.covers(2));
  const std::vector<int> forced{-1, 0, 0};
  const std::vector<Circuit> cs = circuits(hard, forced, {1, 2});
  ASSERT_EQ(cs.size(), 1U);
  EXPECT_TRUE(cs[0].closed);
  const std::vector<Blocker> why = blockers(hard, none, 1);
  ASSERT_EQ(why.size(), 1U);
  EXPECT_EQ(why[0].outside, std::vector<int>{2});
  // 1 -> {0, 2}, 2 -> {1}: the cycle can be left toward the goal 0: soft.
  ChoiceModel soft = hard;
  soft.actions[1] = {{{0, 2}, false}};
  const StrongCyclicPlan plan = strong_cyclic(soft);
  EXPECT_TRUE(plan.covers(1));
  EXPECT_TRUE(plan.covers(2));
  EXPECT_EQ(plan.distance[1], 1);
  EXPECT_EQ(plan.distance[2], 2);
  const std::vector<Circuit> cs2 = circuits(soft, plan.action, {1, 2});
  ASSERT_EQ(cs2.size(), 1U);
  EXPECT_FALSE(cs2[0].closed);
  // A dead action is never chosen.
  soft.actions[1][0].dead = true;
  EXPECT_FALSE(strong_cyclic(soft).covers(1));
}

}  // namespace
}  // namespace fineplan
