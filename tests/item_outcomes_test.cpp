// One commanded motion from an observation item (planner/item_outcomes.h,
// decision 0028), on the default task, against facts of its geometry:
//  - v1 on the floor near -15 deg (the approach's first contact), pushed
//    down and turned counter-clockwise: the reaction at v1 only adds
//    counter-clockwise torque there, so no item of v1 on the floor that it
//    reaches lies below the start in orientation, and none beyond the few
//    degrees past 0 that the tolerances allow (at 0 the block lies flush:
//    another state); the motion may end flush on the floor (s41);
//  - the block flush on the floor far from the wall, pushed along about
//    (-1, -1, 0): it slides to the corner (the goal is among the outcomes),
//    never to the right of where it starts by more than the potential allows;
//  - pulled up off the floor it may lose contact (blocked or dead).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "io/task_yaml.h"
#include "planner/final_states.h"
#include "planner/item_outcomes.h"
#include "states/observation.h"
#include "tests/support/default_world.h"
#include "tests/support/sanitized.h"

namespace fineplan {
namespace {

using Index = std::size_t;

struct World : testing_support::ItemWorld {
  ItemOutcomes outcomes{ops, items, final_marks, 3};
};

World& world() {
  static World w;
  return w;
}

// The primary state with exactly these contacts (by name).
int state_of(const World& w, const std::vector<std::string>& names) {
  for (const PrimaryState& s : w.topo.states.states) {
    if (s.contacts.size() != names.size()) continue;
    bool all = true;
    for (Index k = 0; k < names.size(); ++k)
      all = all && w.model.contacts()[static_cast<Index>(s.contacts[k])].name == names[k];
    if (all) return s.id;
  }
  return -1;
}

// The item of the state whose real box holds (x, y, q), q = rho phi.
int item_at(const World& w, int state, const Vec3& c) {
  for (int i : w.items.of_state[static_cast<Index>(state)])
    if (w.items.items[static_cast<Index>(i)].real.contains(c)) return i;
  return -1;
}

// The triangle whose centre is nearest in angle to d (double: a choice of
// test input, not a decision).
int triangle_towards(const ItemOutcomes& o, const std::array<double, 3>& d) {
  int best = -1;
  double most = -2;
  for (int k = 0; k < static_cast<int>(o.sphere().size()); ++k) {
    const Vec3& t = o.direction(k);
    const double tx = t[0].get_d(), ty = t[1].get_d(), tq = t[2].get_d();
    const double c =
        (tx * d[0] + ty * d[1] + tq * d[2]) /
        std::sqrt((tx * tx + ty * ty + tq * tq) * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
    if (c > most) {
      most = c;
      best = k;
    }
  }
  return best;
}

// The motion from the item of `state` holding c, commanded along the
// triangle nearest d; `outcome` null (with the reason as a failure) when no
// item holds c, when its own sub-piece is blocked there, or when it is dead.
struct Motion {
  int item = -1;
  const ItemOutcome* outcome = nullptr;
};
Motion motion(World& w, int state, const Vec3& c, const std::array<double, 3>& d) {
  Motion m;
  m.item = item_at(w, state, c);
  if (m.item < 0) {
    ADD_FAILURE() << "no item of state " << state << " holds the configuration";
    return m;
  }
  const int k = triangle_towards(w.outcomes, d);
  if (w.outcomes.blocked(m.item, k)) {
    ADD_FAILURE() << "item " << m.item << " is blocked on its own sub-piece";
    return m;
  }
  const ItemOutcome& o = w.outcomes.of(m.item, k);
  if (o.dead) {
    ADD_FAILURE() << "the motion from item " << m.item << " is dead";
    return m;
  }
  m.outcome = &o;
  return m;
}

TEST(ItemOutcomes, VertexOnTheFloorTurnedUpNeverTurnsDown) {
#ifdef FINEPLAN_SANITIZED
  GTEST_SKIP()
      << "the items of a task take minutes under the sanitizers; the release tests run this";
#endif
  World& w = world();
  const int s18 = state_of(w, {"v1/corner.e2"});
  const int s41 = state_of(w, {"v0/corner.e2", "v1/corner.e2"});
  ASSERT_GE(s18, 0);
  ASSERT_GE(s41, 0);
  // v1 on the floor at tan(phi/2) = -2/15 (about -15.2 deg), centre x = 70.
  const Rational t(-2, 15);
  const Rational c = (1 - t * t) / (1 + t * t), s = 2 * t / (1 + t * t);
  const Vec3 at{Rational(70), 25 * c - 50 * s, w.model.task().rho * Rational(-2653, 10000)};
  const Motion m = motion(w, s18, at, {-1, -5, 2});
  ASSERT_NE(m.outcome, nullptr);
  const ObservationItem& start = w.items.items[static_cast<Index>(m.item)];
  const ItemOutcome& o = *m.outcome;
  const Rational few_degrees = w.model.task().rho * Rational(9, 100);  // about 5 deg
  bool flush = false;
  for (const ItemReach& r : o.reached) {
    const ObservationItem& it = w.items.items[static_cast<Index>(r.item)];
    flush = flush || it.state == s41;
    if (it.state != s18) continue;
    EXPECT_GE(r.part.hi[2], start.real.lo[2]) << "item " << r.item << " below the start";
    EXPECT_GE(r.part.lo[2], start.real.lo[2]);
    EXPECT_LE(it.real.lo[2], few_degrees)
        << "item " << r.item << " far past flush, x from " << it.real.lo[0].get_d() << " to "
        << it.real.hi[0].get_d() << ", y from " << it.real.lo[1].get_d() << " to "
        << it.real.hi[1].get_d();
  }
  EXPECT_TRUE(flush);
  EXPECT_FALSE(o.reached.empty());
}

TEST(ItemOutcomes, FlushOnTheFloorSlidesToTheCorner) {
#ifdef FINEPLAN_SANITIZED
  GTEST_SKIP()
      << "the items of a task take minutes under the sanitizers; the release tests run this";
#endif
  World& w = world();
  const int s41 = state_of(w, {"v0/corner.e2", "v1/corner.e2"});
  ASSERT_GE(s41, 0);
  const Motion m = motion(w, s41, {Rational(140), Rational(25), Rational(0)}, {-1, -1, 0});
  ASSERT_NE(m.outcome, nullptr);
  const int item = m.item;
  const ObservationItem& start = w.items.items[static_cast<Index>(item)];
  const ItemOutcome& o = *m.outcome;
  EXPECT_TRUE(o.goal);
  for (const ItemReach& r : o.reached)
    EXPECT_LE(r.part.lo[0], start.real.hi[0] + 5) << "item " << r.item << " to the right";
  // Pulled up and away, it may leave the floor.
  const int up = triangle_towards(w.outcomes, {0, 1, 0});
  EXPECT_TRUE(w.outcomes.blocked(item, up) || w.outcomes.of(item, up).dead);
}

}  // namespace
}  // namespace fineplan
