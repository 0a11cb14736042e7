// The nominal reaction directions DGr_n (states/reaction.h, thesis 5.3.2,
// STATES.md S9) against the physics at exact points of the nominal
// realization: on every corpus task and the default task, at rational
// orientations inside every cell and at every rational event, every vertex of
// the slice and the midpoint of every edge (exact points of the C-obstacle
// boundary, their positions moved along their C-edge curves as `locate` does)
// is located in its primary state by `locate`, independently of the pieces;
// the gripper-frame friction cone edges of each of its contacts, computed from
// the polygons (contact_frame), must lie in the state's DGr_n on that cell or
// event. Zero misses. The turning sector's generators are checked the same
// way at random rotations inside random ranges, the whole circle and ranges
// beyond 180 degrees included.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "cspace/classify.h"
#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "kernel/polynomial.h"
#include "states/reaction.h"
#include "tests/support/fixtures.h"
#include "tests/support/rationals.h"

namespace fineplan {
namespace {

using testing_support::Fixture;
using testing_support::frac;
using testing_support::ParamName;

// Rationals strictly inside a cell, in increasing order.
std::vector<Rational> inside(const Cell& cell) {
  const Rational width(1, 1000000);
  Rational lo = cell.from_minus_infinity ? Rational(-1000) : cell.lo.t.bounds(width).second;
  Rational hi = cell.hi.infinite ? Rational(1000) : cell.hi.t.bounds(width).first;
  if (cell.from_minus_infinity) lo = hi - 1000;
  if (cell.hi.infinite) hi = lo + 1000;
  std::vector<Rational> out;
  for (int k = 1; k <= 3; ++k) out.push_back(lo + (hi - lo) * Rational(k, 4));
  out.push_back(cell.sample.t());
  return out;
}

struct Counts {
  long points = 0, edges_checked = 0, misses = 0;
};

void check_point(const ContactModel& model, const Topology& topo,
                 const std::vector<std::vector<ReactionPiece>>& dgr, const Pt<Rational>& p,
                 const Orientation& phi, Counts& n) {
  const ConfigurationLocation loc = locate(model, topo, p.x, p.y, phi);
  ASSERT_EQ(loc.classification.kind, ConfigClass::Contact);
  ASSERT_GE(loc.state, 0);
  ++n.points;
  const ReactionPiece* piece = nullptr;
  for (const ReactionPiece& rp : dgr[static_cast<std::size_t>(loc.state)])
    if ((loc.cell >= 0 && rp.piece.cell == loc.cell) ||
        (loc.event >= 0 && rp.piece.event == loc.event))
      piece = &rp;
  ASSERT_NE(piece, nullptr) << "state " << loc.state << " has no piece at cell " << loc.cell
                            << " / event " << loc.event;
  const Task& task = model.task();
  for (int id : loc.classification.contacts) {
    const BasicContact& c = model.contacts()[static_cast<std::size_t>(id)];
    for (const Vec3& e : gripper_friction_edges(model, c, p.x, p.y, phi, task.friction, task.rho)) {
      ++n.edges_checked;
      if (!piece->cone.contains(e)) {
        ++n.misses;
        ADD_FAILURE() << c.name << " at (" << to_string(p.x) << ", " << to_string(p.y)
                      << ", t=" << phi.t_string() << "): edge " << to_string(e)
                      << " is not in DGr_n of state " << loc.state;
      }
    }
  }
}

class NominalReaction : public ::testing::TestWithParam<Fixture> {};

TEST_P(NominalReaction, HoldsThePhysicalFrictionConesOfTheNominalRealization) {
  const ContactModel model(load_task(GetParam().task.string()));
  const Topology topo = topology(model);
  const auto dgr = nominal_reactions(model, topo);
  ASSERT_EQ(dgr.size(), topo.states.states.size());
  Counts n;
  for (std::size_t c = 0; c < topo.sweep.cells.size(); ++c) {
    const auto& sl = topo.sweep.cells[c].slice;
    const auto& curves = topo.states.cell_vertex_curve[c];
    for (const Rational& t : inside(topo.sweep.cells[c])) {
      const Orientation phi = Orientation::from_t(t);
      std::vector<Pt<Rational>> moved;
      for (const CEdgeCurve& cv : curves) {
        const Rational d = qpoly::eval(cv.d, t);
        ASSERT_NE(sgn(d), 0);
        moved.push_back({qpoly::eval(cv.nx, t) / d, qpoly::eval(cv.ny, t) / d});
      }
      auto index_of = [&](const Pt<Rational>& q) {
        for (std::size_t j = 0; j < sl.vertices.size(); ++j)
          if (sl.vertices[j].at.x == q.x && sl.vertices[j].at.y == q.y) return j;
        return sl.vertices.size();
      };
      for (const Pt<Rational>& v : moved) check_point(model, topo, dgr, v, phi, n);
      for (const auto& e : sl.edges) {
        const std::size_t a = index_of(e.from), b = index_of(e.to);
        ASSERT_LT(a, moved.size());
        ASSERT_LT(b, moved.size());
        check_point(model, topo, dgr,
                    {(moved[a].x + moved[b].x) / 2, (moved[a].y + moved[b].y) / 2}, phi, n);
      }
    }
  }
  for (const EventSlice& ev : topo.sweep.events) {
    if (!ev.rational || ev.event.at.infinite) continue;
    const auto& sl = *ev.rational;
    for (const auto& v : sl.vertices) check_point(model, topo, dgr, v.at, sl.orientation, n);
    for (const auto& e : sl.edges)
      check_point(model, topo, dgr, {(e.from.x + e.to.x) / 2, (e.from.y + e.to.y) / 2},
                  sl.orientation, n);
  }
  std::cout << "[ reaction ] " << GetParam().name << ": " << n.points << " points of Rn, "
            << n.edges_checked << " friction-cone edges, " << n.misses << " misses\n";
  EXPECT_EQ(n.misses, 0);
  EXPECT_GT(n.points, 0);
}

std::vector<Fixture> reaction_fixtures() {
  return testing_support::split_long(testing_support::fixtures(), false);
}
INSTANTIATE_TEST_SUITE_P(Corpus, NominalReaction, ::testing::ValuesIn(reaction_fixtures()),
                         ParamName());

TEST(NominalReaction, TurningSectorHoldsEveryRotationOfItsRange) {
  std::mt19937_64 rng(5321);
  std::uniform_int_distribution<long> d(-9, 9);
  long checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Point2 b{Rational(d(rng)), Rational(d(rng))};
    Point2 n{Rational(d(rng)), Rational(d(rng))};
    if (sgn(n.x) == 0 && sgn(n.y) == 0) n.x = 1;
    const Rational mu = frac(trial % 7, 4);  // up to 1.5: sectors up to 113 degrees
    const Point2 jn = perp(n);
    const Point2 em{n.x - mu * jn.x, n.y - mu * jn.y}, ep{n.x + mu * jn.x, n.y + mu * jn.y};
    // A range from t1 over an extent given by tan of its quarter (up to ~360 deg).
    const Rational t1 = frac(d(rng), 3);
    const Rational quarter = frac(std::abs(d(rng)) + 1, 7);  // tan(extent / 4) in (0, 1.43]
    const bool whole = trial % 10 == 0;
    const Turn from = Turn::from_t(t1);
    const Turn to = from.turned(quarter).turned(quarter);
    const TurnRange range{from, to, whole};
    const Rational rho = frac(trial % 5 + 1, 2);
    const Cone cone = Cone::from_generators(turning_sector_generators(b, em, ep, range, rho));
    for (int k = 0; k <= 8; ++k) {
      // Rotations inside the range: from turned by 2 atan(s), s in [0, tan(extent/2)].
      if (!whole && sgn(1 - quarter * quarter) <= 0) break;  // extent >= 180: checked below
      const Rational s = whole ? frac(d(rng), 1) : quarter * 2 / (1 - quarter * quarter) * k / 8;
      const Turn theta = from.turned(s);
      for (int j = 0; j <= 4; ++j) {
        const Rational w = frac(j, 4);
        const Point2 f{em.x * (1 - w) + ep.x * w, em.y * (1 - w) + ep.y * w};
        const Vec3 g = wrench(b, theta.inverse().apply(f), rho);
        ASSERT_TRUE(cone.contains(g)) << "trial " << trial << ", k " << k;
        ++checked;
      }
    }
    if (!whole && sgn(1 - quarter * quarter) <= 0) {
      // Extent of 180 degrees or more: the two halves.
      for (const Turn& theta : {from.turned(quarter), to}) {
        ASSERT_TRUE(cone.contains(wrench(b, theta.inverse().apply(em), rho)));
        ASSERT_TRUE(cone.contains(wrench(b, theta.inverse().apply(ep), rho)));
        checked += 2;
      }
    }
  }
  std::cout << "[ reaction ] " << checked << " rotated friction directions in their sectors\n";
  EXPECT_GT(checked, 5000);
}

}  // namespace
}  // namespace fineplan
