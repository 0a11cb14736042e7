// Observation items and the plan's nodes over them (planner/
// observation_items.h, decision 0028), on the default task:
//  - maximal_cliques against brute force over every subset of random graphs;
//  - every point drawn in a kept part box of a sub-piece (states/
//    piece_boxes.h piece_part_boxes, where the state's configurations are)
//    lies in the real box of an item of that state and sub-piece, or is in
//    the nominal C-obstacle at every orientation drawn from the part (exact
//    classification: its slab was left out as certainly penetrating); every
//    observed box is its real box widened by exactly the sensing error;
//  - the candidate set of drawn observations (brute force: every item whose
//    observed box holds the point) lies in some node;
//  - every node is a maximal clique by Helly's theorem, checked directly: its
//    common box is the intersection of its items' observed boxes, and the
//    observed box of no other item meets it.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

#include "cspace/classify.h"
#include "io/task_yaml.h"
#include "planner/final_states.h"
#include "planner/maximal_cliques.h"
#include "planner/observation_items.h"
#include "states/observation.h"
#include "tests/support/default_world.h"
#include "tests/support/deviated_world.h"
#include "tests/support/sanitized.h"

namespace fineplan {
namespace {

using Index = std::size_t;
using testing_support::Sampler;

struct World : testing_support::ItemWorld {
  std::vector<ObservationNode> nodes = observation_item_nodes(items, final_marks);
};

const World& world() {
  static const World w;
  return w;
}

TEST(MaximalCliques, AgreeWithBruteForceOnRandomGraphs) {
  Sampler s(0x0b5e4eULL);
  long cliques = 0;
  for (int g = 0; g < 40; ++g) {
    const int n = 2 + static_cast<int>(s.below(9));
    std::vector<std::vector<char>> adj(static_cast<Index>(n),
                                       std::vector<char>(static_cast<Index>(n)));
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (s.below(10) < 6)
          adj[static_cast<Index>(i)][static_cast<Index>(j)] =
              adj[static_cast<Index>(j)][static_cast<Index>(i)] = 1;
    std::vector<int> all(static_cast<Index>(n));
    for (int i = 0; i < n; ++i) all[static_cast<Index>(i)] = i;
    auto clique = [&](unsigned mask) {
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
          if ((mask >> i & 1U) != 0 && (mask >> j & 1U) != 0 &&
              adj[static_cast<Index>(i)][static_cast<Index>(j)] == 0)
            return false;
      return true;
    };
    std::vector<std::vector<int>> brute;
    for (unsigned mask = 1; mask < (1U << n); ++mask) {
      if (!clique(mask)) continue;
      bool maximal = true;
      for (int k = 0; k < n && maximal; ++k)
        if ((mask >> k & 1U) == 0 && clique(mask | 1U << k)) maximal = false;
      if (!maximal) continue;
      std::vector<int> c;
      for (int i = 0; i < n; ++i)
        if ((mask >> i & 1U) != 0) c.push_back(i);
      brute.push_back(c);
    }
    std::sort(brute.begin(), brute.end());
    EXPECT_EQ(maximal_cliques(adj, all), brute) << "graph " << g;
    cliques += static_cast<long>(brute.size());
  }
  EXPECT_GT(cliques, 40);
}

TEST(ObservationItems, HoldEveryPartOfTheirSubPieceAndWidenBySensingError) {
#ifdef FINEPLAN_SANITIZED
  GTEST_SKIP()
      << "the items of a task take minutes under the sanitizers; the release tests run this";
#endif
  const World& w = world();
  const auto parts = piece_part_boxes(w.model, w.states.cur(), w.ops);
  Sampler s(0x17e45ULL);
  long held_points = 0, penetrating = 0;
  for (Index st = 0; st < parts.size(); ++st)
    for (Index p = 0; p < parts[st].size(); ++p)
      for (const PartBox& part : parts[st][p])
        for (int k = 0; k < 6; ++k) {
          Vec3 c = testing_support::draw_in(part.box, s);
          c[2] = (part.box.lo[2] + part.box.hi[2]) / 2;
          const std::vector<int>& mine = w.items.of_state[st];
          const bool held = std::any_of(mine.begin(), mine.end(), [&](int i) {
            const ObservationItem& it = w.items.items[static_cast<Index>(i)];
            return it.piece == static_cast<int>(p) && it.real.contains(c);
          });
          if (held) {
            ++held_points;
            continue;
          }
          // Left out only where its slab is certainly penetrating: every
          // orientation of the part puts the part inside the obstacle there.
          ++penetrating;
          const Rational t0 = part.range.from.u / part.range.from.w;
          const Rational t1 = part.range.to.u / part.range.to.w;
          const Rational t = t0 + (t1 - t0) * s.unit();
          const Classification cl =
              classify<ExactPolicy>(w.model, c[0], c[1], Orientation::from_t(t));
          ASSERT_EQ(cl.kind, ConfigClass::Obstacle) << "state " << st << " piece " << p << " at "
                                                    << to_string(c[0]) << " " << to_string(c[1]);
        }
  EXPECT_GT(held_points, 1000);
  RecordProperty("penetrating", static_cast<int>(penetrating));
  for (const ObservationItem& it : w.items.items) {
    const std::array<Rational, 3> e{w.items.eps_p, w.items.eps_p, w.items.eps_q};
    for (Index i = 0; i < 3; ++i) {
      EXPECT_EQ(it.observed.lo[i], it.real.lo[i] - e[i]);
      EXPECT_EQ(it.observed.hi[i], it.real.hi[i] + e[i]);
      if (i < 2) {
        EXPECT_LE(it.real.hi[i] - it.real.lo[i], w.items.slab);
      }
    }
  }
  EXPECT_GT(w.items.eps_p, 0);
  EXPECT_GT(w.items.eps_q, 0);
}

TEST(ObservationItemNodes, HoldEveryCandidateSetOfDrawnObservations) {
#ifdef FINEPLAN_SANITIZED
  GTEST_SKIP()
      << "the items of a task take minutes under the sanitizers; the release tests run this";
#endif
  const World& w = world();
  Sampler s(0xca4d1dULL);
  long sets = 0, largest = 0;
  const int draws = 600;
  for (int d = 0; d < draws; ++d) {
    const ObservationItem& at =
        w.items.items[static_cast<Index>(s.below(static_cast<long>(w.items.items.size())))];
    if (w.final_marks[static_cast<Index>(at.state)] != 0) continue;
    const Vec3 c = testing_support::draw_in(at.observed, s);
    std::vector<int> cand;
    for (Index i = 0; i < w.items.items.size(); ++i)
      if (w.final_marks[static_cast<Index>(w.items.items[i].state)] == 0 &&
          w.items.items[i].observed.contains(c))
        cand.push_back(static_cast<int>(i));
    ASSERT_FALSE(cand.empty());
    const bool held = std::any_of(w.nodes.begin(), w.nodes.end(), [&](const ObservationNode& n) {
      return std::includes(n.items.begin(), n.items.end(), cand.begin(), cand.end());
    });
    EXPECT_TRUE(held) << "an observation with " << cand.size() << " candidates in no node";
    largest = std::max(largest, static_cast<long>(cand.size()));
    ++sets;
  }
  EXPECT_GT(sets, draws / 2);
  EXPECT_GT(largest, 1);
}

TEST(ObservationItemNodes, AreMaximalCliquesWithTheirCommonBox) {
#ifdef FINEPLAN_SANITIZED
  GTEST_SKIP()
      << "the items of a task take minutes under the sanitizers; the release tests run this";
#endif
  const World& w = world();
  ASSERT_FALSE(w.nodes.empty());
  for (Index k = 0; k < w.nodes.size(); ++k) {
    const ObservationNode& n = w.nodes[k];
    ConfigBox common = w.items.items[static_cast<Index>(n.items.front())].observed;
    for (int i : n.items) {
      const ObservationItem& it = w.items.items[static_cast<Index>(i)];
      EXPECT_EQ(w.final_marks[static_cast<Index>(it.state)], 0);
      for (Index z = 0; z < 3; ++z) {
        common.lo[z] = std::max(common.lo[z], it.observed.lo[z]);
        common.hi[z] = std::min(common.hi[z], it.observed.hi[z]);
      }
    }
    for (Index z = 0; z < 3; ++z) {
      ASSERT_LE(common.lo[z], common.hi[z]) << "node " << k;
      EXPECT_EQ(common.lo[z], n.common.lo[z]);
      EXPECT_EQ(common.hi[z], n.common.hi[z]);
    }
    for (Index i = 0; i < w.items.items.size(); ++i) {
      const ObservationItem& it = w.items.items[i];
      if (w.final_marks[static_cast<Index>(it.state)] != 0 ||
          std::binary_search(n.items.begin(), n.items.end(), static_cast<int>(i)))
        continue;
      EXPECT_FALSE(it.observed.meets(common)) << "node " << k << " could take item " << i;
    }
  }
}

}  // namespace
}  // namespace fineplan
