// Where a state's part can be, piece by piece (states/piece_boxes.h,
// decision 0025), on the default task:
//  - swept_segment_box against a different construction, the bounding box of
//    the certified circle-segment region (uncertainty/cell_region.h) of every
//    CU and CUr envelope cell: both hold the exact box, so each lies within
//    the other's rounding of the other;
//  - triangle_piece_outcomes agrees with triangle_outcomes (self and free
//    are the OR over the sub-pieces, the transitions the same) on every
//    triangle of depth 1 for every state;
//  - certainly_penetrating against exact classification: every configuration
//    drawn from a box it declares penetrating is in the nominal C-obstacle;
//  - q_bounds holds rho phi at the ends of random ranges.
// The deviated-world check that real contact configurations lie in their
// sub-piece's box is in propositions_test.
#include <gtest/gtest.h>

#include <array>

#include "cspace/classify.h"
#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "kernel/certified.h"
#include "states/observation.h"
#include "states/operators.h"
#include "states/piece_boxes.h"
#include "tests/support/default_world.h"
#include "tests/support/deviated_world.h"
#include "tests/support/sanitized.h"

namespace fineplan {
namespace {

using Index = std::size_t;

using World = testing_support::DefaultWorld;

const World& world() {
  static const World w;
  return w;
}

TEST(PieceBoxes, SweptSegmentBoxAgreesWithTheCellRegionsBox) {
  const World& w = world();
  const Rational ours = Rational(1) / Rational(Integer(1) << 38);  // |v| rounded up, twice
  long cells = 0;
  for (const Envelopes* env : {&w.states.cu(), &w.states.cur()})
    for (const ContactEnvelope& c : env->contacts)
      for (const EnvelopeCell& cell : c.cells) {
#ifdef FINEPLAN_SANITIZED
        if (cells >= 8) break;
#endif
        const SweptSegment seg = contact_sweep(w.model, c, cell.theta);
        const RegionBox a = swept_segment_box(seg);
        const auto b = swept_segment_region(seg, env->requested_slack).bbox();
        ASSERT_TRUE(b);
        const Rational& slack = env->requested_slack;
        // Both hold the exact box B: a within `ours` of it, b within the
        // region's slack.
        EXPECT_GE(a.xmin, b->xmin - ours) << c.name;
        EXPECT_GE(a.ymin, b->ymin - ours) << c.name;
        EXPECT_LE(a.xmax, b->xmax + ours) << c.name;
        EXPECT_LE(a.ymax, b->ymax + ours) << c.name;
        EXPECT_LE(a.xmin, b->xmin + slack) << c.name;
        EXPECT_LE(a.ymin, b->ymin + slack) << c.name;
        EXPECT_GE(a.xmax, b->xmax - slack) << c.name;
        EXPECT_GE(a.ymax, b->ymax - slack) << c.name;
        ++cells;
      }
  EXPECT_GE(cells, 8);
}

TEST(PieceBoxes, PieceLabelsAgreeWithTheTriangleLabels) {
  const World& w = world();
  const auto tris = sphere_triangles(1);
  long pieces = 0, labels = 0;
  for (int id = 0; id < w.ops.size(); ++id) {
#ifdef FINEPLAN_SANITIZED
    if (id % 16 != 0) continue;
#endif
    const StateOperators& so = w.ops.state(id);
    pieces += static_cast<long>(so.pieces.size());
    for (const auto& tri : tris) {
      const Outcomes all = triangle_outcomes(w.ops, id, tri);
      const PieceOutcomes per = triangle_piece_outcomes(w.ops, id, tri);
      ASSERT_EQ(per.self.size(), so.pieces.size());
      bool self = false, free = false;
      for (Index j = 0; j < so.pieces.size(); ++j) {
        self = self || per.self[j] != 0;
        free = free || per.free[j] != 0;
      }
      EXPECT_EQ(self, all.self) << "s" << id;
      EXPECT_EQ(free, all.free) << "s" << id;
      EXPECT_EQ(per.states, all.states) << "s" << id;
      ++labels;
    }
  }
  EXPECT_GT(pieces, 10);
  RecordProperty("labels", static_cast<int>(labels));
}

TEST(PieceBoxes, PenetratingBoxesHoldOnlyObstacleConfigurations) {
  // Random small boxes and ranges around the corner: wherever the test says
  // "certainly penetrating", every drawn configuration of the box is in the
  // nominal C-obstacle's interior (classify, exact); some boxes are declared
  // so and some are not.
  const World& w = world();
  testing_support::Sampler s(0xb0c5ULL);
  long declared = 0, not_declared = 0, sampled = 0;
  for (int k = 0; k < 3000 && declared < 150; ++k) {
    const Rational x0 = Rational(s.below(3001) - 1000, 10), y0 = Rational(s.below(2501) - 800, 10);
    const RegionBox xy{x0, y0, x0 + Rational(s.below(51), 10), y0 + Rational(s.below(51), 10)};
    const Rational t0 = Rational(s.below(1001) - 500, 1000);
    const TurnRange range{Turn::from_t(t0), Turn::from_t(t0 + Rational(s.below(30), 1000)), false};
    if (!certainly_penetrating(w.model, w.states.cur(), xy, range)) {
      ++not_declared;
      continue;
    }
    ++declared;
    for (int j = 0; j < 6; ++j) {
      const Rational x = xy.xmin + (xy.xmax - xy.xmin) * s.unit();
      const Rational y = xy.ymin + (xy.ymax - xy.ymin) * s.unit();
      const Rational t = range.from.u + (range.to.u - range.from.u) * s.unit();
      const Classification c = classify<ExactPolicy>(w.model, x, y, Orientation::from_t(t));
      EXPECT_EQ(c.kind, ConfigClass::Obstacle)
          << to_string(x) << " " << to_string(y) << " t " << to_string(t);
      ++sampled;
    }
  }
  EXPECT_GE(declared, 100);
  EXPECT_GT(not_declared, 100);
  RecordProperty("sampled", static_cast<int>(sampled));
}

TEST(PieceBoxes, QBoundsHoldRhoPhi) {
  const Rational rho(50);
  for (int a = -9; a <= 9; ++a)
    for (int b = a; b <= 9; ++b) {
      const TurnRange r{Turn::from_t(Rational(a, 10)), Turn::from_t(Rational(b, 10)), false};
      const auto q = q_bounds(r, rho);
      const RationalBounds lo = atan2_bounds(Rational(a, 10), Rational(1));
      const RationalBounds hi = atan2_bounds(Rational(b, 10), Rational(1));
      EXPECT_LE(q[0], rho * 2 * lo.lo);
      EXPECT_GE(q[1], rho * 2 * hi.hi);
      EXPECT_GT(q[0], rho * 2 * lo.lo - Rational(1, 1000000));
    }
  const auto whole = q_bounds(TurnRange{Turn{}, Turn{}, true}, rho);
  EXPECT_EQ(whole[0], rho * -4);
}

}  // namespace
}  // namespace fineplan
