// compute_slice<ExactPolicy> against an independent exact construction of
// the C-obstacle at one orientation (INTERFACE §4 `slice`).
//
// At fixed phi the C-obstacle is {p : int(p + R B) meets int(A)}, the
// interior of A (+) (-R B), united over the static objects. We build it with
// CGAL (Simple_cartesian<Gmpq>, exact) and, because Debian's CGAL 5.5.1 is
// known to lose holes of some Minkowski sums (DESIGN §10), three ways:
//   rc   CGAL::minkowski_sum_2 (reduced convolution, the default),
//   ssab CGAL::minkowski_sum_2 with Small_side_angle_bisector_decomposition_2,
//   tri  our own: ear-clipping triangulations of A and -R B, the convex hull
//        of each pair of triangles, joined with Boolean_set_operations_2.
// The sum (tri) is trusted only when ssab and tri have an empty symmetric
// difference; rc disagreeing is printed as CGAL's bug, not fineplan's.
// Then, exactly:
//   (a) every edge of the trusted boundary (outer and holes) is covered by
//       the slice's edges and vertices (as point sets);
//   (b) every slice edge lies on that boundary, or is a zero-width slit that
//       the regularized sum drops: inside the closed sum, with obstacle on
//       both sides (classified by the oracle a tiny rational offset away);
//   (c) every slice vertex lies in the closed sum (on its boundary or, for a
//       slit, inside), and by (d) is not obstacle: so it is on the true
//       boundary closure(O) \ O;
//   (d) each edge's contact set equals the oracle's at its 1/4, 1/2, 3/4
//       points, each vertex's at its point (classify_oracle_test's oracle);
//   (e) the slice is a planar graph of maximal segments: endpoints are
//       vertices, no vertex inside an edge, no overlaps or crossings, no
//       vertex between two collinear edges with its own contact set;
//   (f) completeness, slits included: at this orientation every
//       configuration where some basic contact occurs exactly (k = m/12, 1/7)
//       and the oracle says contact lies on the slice with the oracle's set.
// CGAL is included by this test file only (compile time, DESIGN §10).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <iostream>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cspace/classify.h"  // ConfigClass only
#include "cspace/contact_model.h"
#include "cspace/slice.h"
#include "io/task_yaml.h"
#include "kernel/polygon.h"
#include "kernel/task.h"
#include "tests/support/answers.h"
#include "tests/support/contact_oracle.h"
#include "tests/support/fixtures.h"
#include "tests/support/rationals.h"
#include "tests/support/slice_oracle.h"

namespace fineplan {
namespace {

namespace fs = std::filesystem;

using namespace testing_support;

// The oracle of tests/support/contact_oracle.h (as in
// classify_oracle_test.cpp: plane geometry only, no cspace code).

// t = 0, t = inf, every rational orientation at which a moving edge is
// parallel to a static edge, and three random rationals (fixed seed per
// fixture).
std::vector<Orientation> orientations(const Fixture& f, const Task& task) {
  std::vector<Orientation> out{Orientation(), Orientation::infinity()};
  auto add = [&](const Orientation& o) {
    if (std::find(out.begin(), out.end(), o) == out.end()) out.push_back(o);
  };
  for (const Orientation& o : flush_orientations(task)) add(o);
  std::mt19937_64 rng(seed_of(f.name));
  for (int k = 0; k < 3; ++k) {
    const int q = std::uniform_int_distribution<int>(2, 9)(rng);
    const int p = std::uniform_int_distribution<int>(-3 * q, 3 * q)(rng);
    add(Orientation::from_t(frac(p, q)));
  }
  return out;
}

class SliceOracleTest : public ::testing::TestWithParam<Fixture> {};

TEST_P(SliceOracleTest, SlicesMatchTheMinkowskiSum) {
  const Fixture& f = GetParam();
  const Task task = load_task(f.task.string());
  const ContactModel model(task);
  int total_failures = 0;
  for (const Orientation& phi : orientations(f, task)) {
    const CObstacle cob = c_obstacle(task, phi);
    SliceCheck ck(model);
    if (!CObstacle::available && phi == Orientation())
      std::cout << "[ slice    ] sanitizer build: CGAL checks (a)-(c) skipped, (d)-(f) run\n";
    for (const std::string& note : cob.notes)
      std::cout << "[ cgal     ] " << f.name << " t=" << phi.t_string() << ": " << note << "\n";
    ASSERT_TRUE(cob.trusted) << f.name << " t=" << phi.t_string()
                             << ": no two Minkowski-sum strategies agree";

    const Slice<ExactPolicy> slice = compute_slice<ExactPolicy>(model, phi);
    int slits = 0;
    check_slice(task, phi, cob, slice, ck, slits);

    std::cout << "[ slice    ] " << f.name << " t=" << phi.t_string() << ": "
              << slice.vertices.size() << " vertices, " << slice.edges.size() << " edges (" << slits
              << " on slits), Minkowski boundary " << cob.boundary.size() << " segments, "
              << cob.holes << " holes; " << ck.failures << " failures\n";
    if (ck.failures > 0)
      ADD_FAILURE() << f.name << " slice at t=" << phi.t_string() << ": " << ck.failures
                    << " failures\n"
                    << ck.log.str();
    total_failures += ck.failures;
  }
  RecordProperty("failures", total_failures);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, SliceOracleTest, ::testing::ValuesIn(fixtures()), ParamName());

// The construction itself on known sums: a unit square plus a unit square is
// the 2 x 2 square; the pocket at phi = 0 has one hole, [2,4] x [2,4].
TEST(SliceOracle, ConstructionSanity) {
#ifdef FINEPLAN_SANITIZED
  GTEST_SKIP() << "CGAL's arrangements cannot run under UBSan (see FINEPLAN_SANITIZED)";
#else
  const Task square = parse_task(
      "format: 1\nstatic:\n  - name: s\n    vertices: [[0,0],[1,0],[1,1],[0,1]]\n"
      "moving:\n  name: m\n  vertices: [[0,0],[1,0],[1,1],[0,1]]\n",
      "inline.yaml");
  const CObstacle c = c_obstacle(square, Orientation());
  ASSERT_TRUE(c.trusted);
  EXPECT_EQ(c.holes, 0);
  CSet want(cpolygon({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}));
  EXPECT_TRUE(same_set(c.set, want));

  const Task pocket = load_task((fs::path(FINEPLAN_TEST_DATA) / "corpus" / "pocket.yaml").string());
  const CObstacle p = c_obstacle(pocket, Orientation());
  ASSERT_TRUE(p.trusted);
  EXPECT_EQ(p.holes, 1);
  EXPECT_EQ(p.set.oriented_side(cpoint({3, 3})), CGAL::ON_NEGATIVE_SIDE);
  EXPECT_EQ(p.set.oriented_side(cpoint({2, 2})), CGAL::ON_ORIENTED_BOUNDARY);
#endif
}

// The checks themselves catch defects: each deliberate damage to the correct
// slice of two_static_objects at phi = 0 (which has slits) is reported.
TEST(SliceOracle, ChecksCatchDamagedSlices) {
  const Task task =
      load_task((fs::path(FINEPLAN_TEST_DATA) / "corpus" / "two_static_objects.yaml").string());
  const ContactModel model(task);
  const Orientation phi;
  const CObstacle cob = c_obstacle(task, phi);
  const Slice<ExactPolicy> good = compute_slice<ExactPolicy>(model, phi);
  auto failures = [&](const Slice<ExactPolicy>& s) {
    SliceCheck ck(model);
    int slits = 0;
    check_slice(task, phi, cob, s, ck, slits);
    return ck.failures;
  };
  auto find_edge = [&](const Slice<ExactPolicy>& s, int fx, int tx) {
    for (std::size_t i = 0; i < s.edges.size(); ++i)
      if (s.edges[i].from.x == fx && s.edges[i].from.y == 0 && s.edges[i].to.x == tx &&
          s.edges[i].to.y == 0)
        return i;
    ADD_FAILURE() << "no edge (" << fx << ", 0)-(" << tx << ", 0)";
    return std::size_t(0);
  };
  ASSERT_EQ(failures(good), 0);
  {  // (a): a boundary edge missing
    Slice<ExactPolicy> s = good;
    s.edges.erase(s.edges.begin() + find_edge(s, 1, 3));
    EXPECT_GT(failures(s), 0);
  }
  {  // (f): a slit edge missing (CGAL's regularized boundary cannot see it)
    Slice<ExactPolicy> s = good;
    s.edges.erase(s.edges.begin() + find_edge(s, 3, 5));
    EXPECT_GT(failures(s), 0);
  }
  {  // (b): an edge off the boundary
    Slice<ExactPolicy> s = good;
    s.edges[find_edge(s, 1, 3)].from.y = Rational(1, 10);
    EXPECT_GT(failures(s), 0);
  }
  {  // (d): a vertex with a wrong contact set
    Slice<ExactPolicy> s = good;
    s.vertices.front().contacts.pop_back();
    EXPECT_GT(failures(s), 0);
  }
  {  // (e): an edge split at a vertex with its own contact set (not maximal)
    Slice<ExactPolicy> s = good;
    const std::size_t i = find_edge(s, 1, 3);
    auto half = s.edges[i];
    half.from = {Rational(2), Rational(0)};
    s.edges[i].to = {Rational(2), Rational(0)};
    s.edges.push_back(half);
    s.vertices.push_back({{Rational(2), Rational(0)}, half.contacts});
    EXPECT_GT(failures(s), 0);
  }
}

}  // namespace
}  // namespace fineplan
