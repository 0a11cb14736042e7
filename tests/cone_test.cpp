// Polyhedral cones of R^3 (states/cone.h) against CGAL's exact linear
// programming solver (Gmpz): membership x in cone(G) <=> the LP
// "G lambda = x, lambda >= 0" is feasible; a nonzero intersection of two cones
// <=> "G1 l1 = G2 l2, sum l1 = 1, l >= 0" is feasible. Random generator sets
// (explicit seeds) with the degenerate cases chapter 5 meets on purpose:
// opposite pairs (lines, planes, half-spaces), coplanar and collinear sets,
// repeated directions, the whole space and {0}. Both representations are
// checked against each other (V -> H -> V is the same cone) and against a
// brute-force rank.
#include <CGAL/Gmpz.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "states/cone.h"
#include "tests/support/rationals.h"

namespace fineplan {
namespace {

using Program = CGAL::Quadratic_program<CGAL::Gmpz>;

CGAL::Gmpz gmpz(const Rational& q) {
  EXPECT_EQ(q.get_den(), 1);
  return CGAL::Gmpz(q.get_num_mpz_t());
}

// x in cone(G), by the LP.
bool lp_contains(const std::vector<Vec3>& gens, const Vec3& x) {
  Program lp(CGAL::EQUAL, true, 0, false, 0);
  for (std::size_t j = 0; j < gens.size(); ++j) {
    const Vec3 g = primitive(gens[j]);
    for (int i = 0; i < 3; ++i)
      lp.set_a(static_cast<int>(j), i, gmpz(g[static_cast<std::size_t>(i)]));
  }
  const Vec3 px = primitive(x);
  for (int i = 0; i < 3; ++i) lp.set_b(i, gmpz(px[static_cast<std::size_t>(i)]));
  return !CGAL::solve_linear_program(lp, CGAL::Gmpz()).is_infeasible();
}

// cone(G1) and cone(G2) share a nonzero vector, by the LP.
bool lp_meet(const std::vector<Vec3>& g1, const std::vector<Vec3>& g2) {
  if (g1.empty() || g2.empty()) return false;
  Program lp(CGAL::EQUAL, true, 0, false, 0);
  const int n1 = static_cast<int>(g1.size());
  for (int j = 0; j < n1; ++j) {
    const Vec3 g = primitive(g1[static_cast<std::size_t>(j)]);
    for (int i = 0; i < 3; ++i) lp.set_a(j, i, gmpz(g[static_cast<std::size_t>(i)]));
    lp.set_a(j, 3, 1);
  }
  for (std::size_t j = 0; j < g2.size(); ++j) {
    const Vec3 g = primitive(g2[j]);
    for (int i = 0; i < 3; ++i)
      lp.set_a(n1 + static_cast<int>(j), i, -gmpz(g[static_cast<std::size_t>(i)]));
  }
  lp.set_b(3, 1);
  // sum l1 = 1 and G1 l1 = G2 l2: a nonzero common vector, unless G1 l1 = 0
  // (a cone with lineality); that case is excluded by the callers (pointed g1).
  return !CGAL::solve_linear_program(lp, CGAL::Gmpz()).is_infeasible();
}

Vec3 vec(long a, long b, long c) {
  return {Rational(a), Rational(b), Rational(c)};
}

Vec3 random_vec(std::mt19937_64& rng, long r) {
  std::uniform_int_distribution<long> d(-r, r);
  return vec(d(rng), d(rng), d(rng));
}

// A random generator set of one of several shapes.
std::vector<Vec3> random_generators(std::mt19937_64& rng, int shape) {
  std::uniform_int_distribution<int> count(1, 6);
  std::vector<Vec3> g;
  const int n = count(rng);
  switch (shape % 5) {
    case 0:  // generic
      for (int i = 0; i < n; ++i) g.push_back(random_vec(rng, 5));
      break;
    case 1: {  // coplanar: combinations of two vectors
      const Vec3 u = random_vec(rng, 3), v = random_vec(rng, 3);
      std::uniform_int_distribution<long> k(-3, 3);
      for (int i = 0; i < n + 1; ++i) {
        const long a = k(rng), b = k(rng);
        g.push_back({a * u[0] + b * v[0], a * u[1] + b * v[1], a * u[2] + b * v[2]});
      }
      break;
    }
    case 2: {  // with an opposite pair
      for (int i = 0; i < n; ++i) g.push_back(random_vec(rng, 4));
      g.push_back(negate3(g.front()));
      break;
    }
    case 3: {  // collinear
      const Vec3 u = random_vec(rng, 4);
      std::uniform_int_distribution<long> k(-2, 2);
      for (int i = 0; i < n; ++i) {
        const long a = k(rng);
        g.push_back({a * u[0], a * u[1], a * u[2]});
      }
      break;
    }
    default:  // a pointed cone around an axis, with repeats
      for (int i = 0; i < n; ++i) {
        Vec3 v = random_vec(rng, 2);
        v[2] = 6;
        g.push_back(v);
        if (i % 2 == 0) g.push_back({2 * v[0], 2 * v[1], 2 * v[2]});
      }
  }
  return g;
}

TEST(Cone, MembershipAgreesWithTheLinearProgram) {
  std::mt19937_64 rng(20261221);
  long members = 0, non_members = 0, boundary = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const std::vector<Vec3> gens = random_generators(rng, trial);
    const Cone cone = Cone::from_generators(gens);
    ASSERT_EQ(cone.dimension(), rank3(gens));
    // Its own generators, and the canonical ones are in the LP's cone.
    for (const Vec3& g : gens) EXPECT_TRUE(cone.contains(g));
    for (const Vec3& g : cone.generators()) EXPECT_TRUE(lp_contains(gens, g));
    // V -> H -> V is the same cone.
    EXPECT_TRUE(Cone::from_normals(cone.normals()) == cone);
    EXPECT_TRUE(Cone::from_generators(cone.generators()) == cone);
    for (int k = 0; k < 30; ++k) {
      Vec3 x = random_vec(rng, 6);
      if (k % 3 == 0 &&
          !gens.empty()) {  // near or on the boundary: a sum of two generators, nudged
        const Vec3& a = gens[static_cast<std::size_t>(k) % gens.size()];
        const Vec3& b = gens[static_cast<std::size_t>(k / 3) % gens.size()];
        std::uniform_int_distribution<long> nudge(-1, 1);
        x = {a[0] + b[0] + nudge(rng), a[1] + b[1] + nudge(rng), a[2] + b[2] + nudge(rng)};
      }
      if (sgn(x[0]) == 0 && sgn(x[1]) == 0 && sgn(x[2]) == 0) continue;
      const bool in = cone.contains(x);
      ASSERT_EQ(in, lp_contains(gens, x)) << "x = " << to_string(x) << ", trial " << trial;
      (in ? members : non_members) += 1;
      if (in && !cone.contains_in_relative_interior(x)) ++boundary;
    }
  }
  std::cout << "[ cone     ] " << members << " members (" << boundary << " on the boundary), "
            << non_members << " non-members, each checked by the LP\n";
  EXPECT_GT(members, 500);
  EXPECT_GT(non_members, 500);
  EXPECT_GT(boundary, 50);
}

TEST(Cone, LargeGeneratorSetsAgreeWithTheLinearProgram) {
  // Above 12 generators: the hull of the central projection (pointed cones)
  // or the incremental enumeration (the others), against the LP.
  std::mt19937_64 rng(1812);
  std::uniform_int_distribution<int> count(13, 120);
  long members = 0, non_members = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<Vec3> gens;
    const int n = count(rng);
    for (int i = 0; i < n; ++i) {
      Vec3 v = random_vec(rng, 9);
      if (trial % 3 == 0) v[2] = 10;                          // pointed, about the z axis
      if (trial % 3 == 1) v = {v[0], v[1], v[0] + v[1] + 1};  // near a plane, wider
      gens.push_back(v);
    }
    if (trial % 6 == 1) gens.push_back(negate3(gens.front()));  // a line
    const Cone cone = Cone::from_generators(gens);
    for (const Vec3& g : gens) ASSERT_TRUE(cone.contains(g)) << "trial " << trial;
    for (const Vec3& g : cone.generators()) EXPECT_TRUE(lp_contains(gens, g));
    EXPECT_TRUE(Cone::from_normals(cone.normals()) == cone) << "trial " << trial;
    for (int k = 0; k < 25; ++k) {
      Vec3 x = random_vec(rng, 12);
      if (trial % 3 == 0) x[2] = 10;
      if (sgn(x[0]) == 0 && sgn(x[1]) == 0 && sgn(x[2]) == 0) continue;
      const bool in = cone.contains(x);
      ASSERT_EQ(in, lp_contains(gens, x)) << "x = " << to_string(x) << ", trial " << trial;
      (in ? members : non_members) += 1;
    }
  }
  std::cout << "[ cone     ] large sets: " << members << " members, " << non_members
            << " non-members, each checked by the LP\n";
  EXPECT_GT(members, 200);
  EXPECT_GT(non_members, 200);
}

TEST(Cone, IntersectionAgreesWithTheLinearProgram) {
  std::mt19937_64 rng(1221);
  long meet = 0, apart = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::vector<Vec3> g1 = random_generators(rng, 4);  // pointed
    const std::vector<Vec3> g2 = random_generators(rng, trial);
    const Cone a = Cone::from_generators(g1), b = Cone::from_generators(g2);
    const Cone c = intersection(a, b);
    const bool nonzero = !c.is_zero();
    ASSERT_EQ(nonzero, lp_meet(g1, g2)) << "trial " << trial;
    (nonzero ? meet : apart) += 1;
    for (const Vec3& g : c.generators()) {
      EXPECT_TRUE(a.contains(g));
      EXPECT_TRUE(b.contains(g));
    }
    for (int k = 0; k < 20; ++k) {
      const Vec3 x = random_vec(rng, 6);
      EXPECT_EQ(c.contains(x), a.contains(x) && b.contains(x));
    }
    const Cone h = positive_hull(a, b);
    for (const Vec3& g : g1) EXPECT_TRUE(h.contains(g));
    for (const Vec3& g : g2) EXPECT_TRUE(h.contains(g));
  }
  std::cout << "[ cone     ] " << meet << " pairs meet, " << apart << " are apart\n";
  EXPECT_GT(meet, 30);
  EXPECT_GT(apart, 30);
}

TEST(Cone, DegenerateShapes) {
  EXPECT_TRUE(Cone().is_zero());
  EXPECT_TRUE(Cone::from_generators({}).is_zero());
  EXPECT_TRUE(Cone::whole_space().is_whole_space());
  // A line, a plane, a half-space, a wedge, the whole space.
  const Cone line = Cone::from_generators({vec(1, 2, 0), vec(-2, -4, 0)});
  EXPECT_EQ(line.dimension(), 1);
  EXPECT_EQ(line.lineality(), 1);
  EXPECT_TRUE(line.contains(vec(-1, -2, 0)));
  EXPECT_FALSE(line.contains(vec(1, 2, 1)));
  const Cone plane =
      Cone::from_generators({vec(1, 0, 0), vec(-1, 0, 0), vec(0, 1, 1), vec(0, -1, -1)});
  EXPECT_EQ(plane.dimension(), 2);
  EXPECT_EQ(plane.lineality(), 2);
  const Cone half = Cone::from_normals({vec(0, 0, 1)});
  EXPECT_EQ(half.dimension(), 3);
  EXPECT_EQ(half.lineality(), 2);
  EXPECT_TRUE(half.contains(vec(5, -7, 0)));
  EXPECT_FALSE(half.contains(vec(0, 0, -1)));
  const Cone all =
      Cone::from_generators({vec(1, 0, 0), vec(0, 1, 0), vec(0, 0, 1), vec(-1, -1, -1)});
  EXPECT_TRUE(all.is_whole_space());
  EXPECT_TRUE(all.normals().empty());
  // A sector in a plane: pointed, dimension 2, two extreme rays.
  const Cone sector = Cone::from_generators({vec(1, 0, 1), vec(0, 1, 1), vec(1, 1, 2)});
  EXPECT_EQ(sector.dimension(), 2);
  EXPECT_TRUE(sector.pointed());
  EXPECT_EQ(sector.generators().size(), 2u);
  EXPECT_TRUE(sector.contains_in_relative_interior(vec(1, 1, 2)));
  EXPECT_FALSE(sector.contains_in_relative_interior(vec(1, 0, 1)));
  // Disjoint half-spaces meet only at 0... along their common plane.
  EXPECT_TRUE(intersection(half, Cone::from_normals({vec(0, 0, -1)})).dimension() == 2);
  EXPECT_TRUE(intersection(sector, Cone::from_generators({vec(-1, 0, 0)})).is_zero());
  EXPECT_EQ(primitive({testing_support::frac(2, 3), testing_support::frac(-4, 9), Rational(0)}),
            vec(3, -2, 0));
}

}  // namespace
}  // namespace fineplan
