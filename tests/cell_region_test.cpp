// The cell regions (uncertainty/cell_region.h), CGAL circle-segment polygon
// sets, against the exact predicate of the cut (uncertainty/swept_arc.h),
// which decides membership by another route (the candidates of the least
// distance over the arc, no boundary curves):
// * superset: every point the predicate accepts (random points, and points
//   found by exact bisection onto the predicate's boundary) is in the region;
// * tightness: every point of the region (random points, and points found by
//   bisection onto the region's boundary) is accepted by the predicate with r
//   grown by the region's reported slack, and that slack is at most the
//   requested one; regions built with the wrong radius fail both checks;
// on random translated and turning segments (arcs up to the whole turn, radii
// 0, small and larger than the arc's radius, zero-width ranges) with CGAL's
// validation of every primitive, and on the cells of every fixture.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "kernel/task.h"
#include "tests/support/fixtures.h"
#include "uncertainty/cell_region.h"
#include "uncertainty/envelope.h"
#include "uncertainty/swept_arc.h"

namespace fineplan {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

Rational frac(long p, long q) {
  Rational out(p, q);
  out.canonicalize();
  return out;
}

const Point2 kOrigin{Rational(0), Rational(0)};

// The predicate: is p in the swept set with radius r?
bool member(const SweptSegment& s, const Point2& p, const Rational& r) {
  if (s.v1 == s.v2) {
    // p in [c1, c2] + R(theta) v ⊕ disc(r): p - R(theta) v within r of [c1, c2].
    return arc_within(p, Point2{-s.v1.x, -s.v1.y}, s.theta, s.c1, s.c2, r);
  }
  // p in c + R(theta) [v1, v2] ⊕ disc(r): R(-theta)(p - c) within r of [v1, v2].
  TurnRange back{s.theta.to.inverse(), s.theta.from.inverse(), s.theta.whole};
  return arc_within(kOrigin, Point2{p.x - s.c1.x, p.y - s.c1.y}, back, s.v1, s.v2, r);
}

// The exact predicate of a set: is p in it, with the radius r?
using Predicate = std::function<bool(const Point2& p, const Rational& r)>;

// The swept segment's predicate.
Predicate of(const SweptSegment& s) {
  return [s](const Point2& p, const Rational& r) { return member(s, p, r); };
}

struct Counts {
  int superset_checks = 0, superset_misses = 0;
  int tight_checks = 0, tight_misses = 0;
  std::vector<std::string> reports;
};

std::string str(const Point2& p) {
  std::string out = "(";
  out += p.x.get_str();
  out += ", ";
  out += p.y.get_str();
  out += ")";
  return out;
}

// Points of the set and of the region, both ways, around `inside` (a point
// of the set) within `reach`; the set's radius is r.
void check(const Predicate& member, const Rational& r, const CellRegion& region,
           const Point2& inside, double reach, int random_points, int rays, unsigned seed,
           Counts& n) {
  const Rational grown = r + region.stats().slack;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coord(-reach, reach);
  const long den = 1 << 16;
  auto near = [&](double x) { return frac(std::lround(x * den), den); };
  auto probe = [&](const Point2& p) {
    const bool in_set = member(p, r);
    const bool in_region = region.contains(p);
    if (in_set) {
      ++n.superset_checks;
      if (!in_region) {
        ++n.superset_misses;
        if (n.reports.size() < 5) n.reports.push_back("in the set, not in the region: " + str(p));
      }
    }
    if (in_region) {
      ++n.tight_checks;
      if (!member(p, grown)) {
        ++n.tight_misses;
        if (n.reports.size() < 5)
          n.reports.push_back("in the region, not within slack of the set: " + str(p));
      }
    }
  };
  for (int k = 0; k < random_points; ++k)
    probe({inside.x + near(coord(rng)), inside.y + near(coord(rng))});
  // Bisection along rays from `inside` onto each boundary; the inner end of
  // each bracket is probed.
  std::uniform_real_distribution<double> angle(0, 2 * 3.14159265358979);
  for (int k = 0; k < rays; ++k) {
    const double a = angle(rng);
    const Point2 dir{near(std::cos(a) * reach), near(std::sin(a) * reach)};
    for (int pass = 0; pass < 2; ++pass) {
      auto in = [&](const Rational& t) {
        const Point2 p{inside.x + t * dir.x, inside.y + t * dir.y};
        return pass == 0 ? member(p, r) : region.contains(p);
      };
      Rational lo(0), hi(1);
      if (!in(lo) || in(hi)) continue;
      for (int it = 0; it < 34; ++it) {
        Rational mid = (lo + hi) / 2;
        (in(mid) ? lo : hi) = mid;
      }
      probe({inside.x + lo * dir.x, inside.y + lo * dir.y});
    }
  }
}

Turn random_turn(std::mt19937_64& rng) {
  const long q = std::uniform_int_distribution<long>(1, 9)(rng);
  const long p = std::uniform_int_distribution<long>(-3 * q, 3 * q)(rng);
  return Turn::from_t(frac(p, q));
}

Point2 random_point(std::mt19937_64& rng, long range) {
  std::uniform_int_distribution<long> c(-range * 8, range * 8);
  return {frac(c(rng), 8), frac(c(rng), 8)};
}

TurnRange random_range(std::mt19937_64& rng) {
  // tan of half the counter-clockwise extent: 0 (one rotation), a few
  // degrees, up to about 250 degrees (negative tau), or the whole turn.
  static const long taus[][2] = {{0, 1}, {1, 60}, {1, 7}, {1, 2}, {1, 1}, {3, 1}, {-3, 1}, {-1, 1}};
  const int k = std::uniform_int_distribution<int>(0, 8)(rng);
  if (k == 8) return {Turn{}, Turn{}, true};
  const Turn from = random_turn(rng);
  return {from, from.turned(frac(taus[k][0], taus[k][1])), false};
}

Rational random_radius(std::mt19937_64& rng) {
  static const long rs[][2] = {{0, 1}, {1, 20}, {1, 2}, {3, 1}, {40, 1}};
  const int k = std::uniform_int_distribution<int>(0, 4)(rng);
  return frac(rs[k][0], rs[k][1]);
}

class RandomSweeps : public ::testing::TestWithParam<bool> {};

TEST_P(RandomSweeps, RegionContainsTheSetAndLiesWithinItsSlack) {
  const bool translation = GetParam();
  std::mt19937_64 rng(translation ? 20261217 : 20261218);
  const int cases = kSanitized ? 6 : 48;
  const Rational requested = frac(1, 1000);
  Counts n;
  int tangent = 0, holes = 0, whole = 0, pies = 0;
  for (int k = 0; k < cases; ++k) {
    SweptSegment s;
    if (translation) {
      s.c1 = random_point(rng, 20);
      do s.c2 = random_point(rng, 20);
      while (s.c2 == s.c1);
      s.v1 = s.v2 = random_point(rng, 12);
    } else {
      s.c1 = s.c2 = random_point(rng, 20);
      s.v1 = random_point(rng, 15);
      do s.v2 = random_point(rng, 15);
      while (s.v2 == s.v1);
      // Now and then the segment's line through the centre (inner radius 0).
      if (k % 7 == 3) s.v2 = {s.v1.x * 3, s.v1.y * 3};
    }
    s.theta = random_range(rng);
    s.r = random_radius(rng);
    // The first two cases cover the whole turn and a radius beyond the arc's.
    if (k == 0) s.theta = {Turn{}, Turn{}, true};
    if (k == 1) s.r = Rational(40);
    const CellRegion region = swept_segment_region(s, requested, /*validate=*/true);
    const RegionStats& st = region.stats();
    EXPECT_LE(st.slack, requested);
    EXPECT_GE(st.polygons, 1);
    tangent += st.tangent_pieces;
    holes += st.holes;
    whole += s.theta.whole ? 1 : 0;
    pies += s.r * s.r > s.v1.x * s.v1.x + s.v1.y * s.v1.y ? 1 : 0;
    const Point2 inside = s.theta.whole ? Point2{s.c1.x + s.v1.x, s.c1.y + s.v1.y}
                                        : Point2{s.c1.x + s.theta.from.apply(s.v1).x,
                                                 s.c1.y + s.theta.from.apply(s.v1).y};
    const double reach = 60 + 2 * s.r.get_d();
    const int before = n.superset_misses + n.tight_misses;
    check(of(s), s.r, region, inside, reach, kSanitized ? 40 : 300, kSanitized ? 8 : 40, 1000 + k,
          n);
    if (n.superset_misses + n.tight_misses > before || st.polygons == 0)
      ADD_FAILURE() << "case " << k << ": c1 " << str(s.c1) << " v1 " << str(s.v1) << " c2 "
                    << str(s.c2) << " v2 " << str(s.v2) << " theta "
                    << (s.theta.whole
                            ? std::string("whole")
                            : s.theta.from.u.get_str() + ":" + s.theta.from.w.get_str() + " to " +
                                  s.theta.to.u.get_str() + ":" + s.theta.to.w.get_str())
                    << " r " << s.r.get_str() << " misses " << n.superset_misses << "/"
                    << n.tight_misses << " polygons " << st.polygons << " primitives "
                    << st.primitives;
  }
  for (const std::string& r : n.reports) ADD_FAILURE() << r;
  EXPECT_EQ(n.superset_misses, 0);
  EXPECT_EQ(n.tight_misses, 0);
  EXPECT_GT(n.superset_checks, cases * 10);
  EXPECT_GT(n.tight_checks, cases * 10);
  if (translation) {
    EXPECT_GT(tangent, 0) << "no case went through a tangent direction";
  }
  EXPECT_GT(whole, 0);
  EXPECT_GT(pies, 0);
  RecordProperty("superset_checks", n.superset_checks);
  RecordProperty("tight_checks", n.tight_checks);
  RecordProperty("tangent_pieces", tangent);
  RecordProperty("holes", holes);
}

// The checks can fail: a region built with r halved misses points of the set,
// one built with r doubled has points beyond its slack.
TEST(CellRegion, ChecksCatchWrongRadii) {
  std::mt19937_64 rng(20261219);
  Counts small, large;
  for (int k = 0; k < 8; ++k) {
    SweptSegment s;
    s.c1 = random_point(rng, 20);
    s.c2 = k % 2 == 0 ? random_point(rng, 20) : s.c1;
    s.v1 = random_point(rng, 12);
    s.v2 = k % 2 == 0 ? s.v1 : random_point(rng, 12);
    if (s.c1 == s.c2 && s.v1 == s.v2) s.v2 = {s.v1.x + 1, s.v1.y};  // a turning segment
    s.theta = {Turn::from_t(frac(k - 4, 5)), Turn::from_t(frac(k - 4, 5)).turned(frac(1, 4)),
               false};
    s.r = Rational(2);
    const Point2 inside{s.c1.x + s.theta.from.apply(s.v1).x, s.c1.y + s.theta.from.apply(s.v1).y};
    SweptSegment half = s, twice = s;
    half.r = Rational(1);
    twice.r = Rational(4);
    // Checked against s (r = 2): the predicate is s's, the region the wrong one's.
    const CellRegion r_half = swept_segment_region(half, frac(1, 1000));
    const CellRegion r_twice = swept_segment_region(twice, frac(1, 1000));
    check(of(s), s.r, r_half, inside, 40, 200, 20, 500 + k, small);
    check(of(s), s.r, r_twice, inside, 40, 200, 20, 600 + k, large);
  }
  EXPECT_GT(small.superset_misses, 0);
  EXPECT_GT(large.tight_misses, 0);
}

INSTANTIATE_TEST_SUITE_P(Both, RandomSweeps, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "Translated" : "Turning"; });

// Zero-width range: the region is the segment itself, thickened.
TEST(CellRegion, OneRotationAndZeroRadiusIsTheSegment) {
  SweptSegment s{{Rational(0), Rational(0)}, {Rational(0), Rational(0)}, {Rational(4), Rational(0)},
                 {Rational(0), Rational(0)}, {Turn{}, Turn{}, false},    Rational(0)};
  // A segment is not a polygon: it is thickened by an eighth of the slack.
  const CellRegion region = swept_segment_region(s, frac(1, 1000));
  EXPECT_TRUE(region.contains({Rational(1), frac(1, 10000)}));
  EXPECT_FALSE(region.contains({Rational(1), frac(2, 10000)}));
  EXPECT_GE(region.stats().slack, frac(1, 8000));
  EXPECT_LE(region.stats().slack, frac(1, 1000));
  s.r = frac(1, 10);
  const CellRegion thick = swept_segment_region(s, frac(1, 1000));
  EXPECT_TRUE(thick.contains({Rational(2), frac(1, 10)}));
  EXPECT_TRUE(thick.contains({Rational(-1, 10), Rational(0)}));
  EXPECT_FALSE(thick.contains({Rational(2), frac(102, 1000)}));
  EXPECT_LE(thick.stats().slack, frac(1, 1000));
}

// The cells of real envelopes: every contact's cells against cut_contains.
class Cells : public ::testing::TestWithParam<testing_support::Fixture> {};

TEST_P(Cells, RegionsContainTheirCutsAndLieWithinTheirSlack) {
  const auto& f = GetParam();
  ContactModel model{load_task(f.task.string())};
  Topology topo = topology(model);
  const Rational slack = default_envelope_slack(model.task());
  Envelopes cu = envelopes(model, topo, Variant::CU, slack);
  Counts n;
  int regions = 0, tangent = 0;
  Rational worst(0);
  // At most 50 contacts (spread over the task), 7 times fewer under the sanitizers.
  const std::size_t stride =
      (kSanitized ? 7 : 1) * std::max<std::size_t>(1, (cu.contacts.size() + 49) / 50);
  for (std::size_t c = 0; c < cu.contacts.size(); c += stride) {
    const ContactEnvelope& env = cu.contacts[c];
    // The first, a middle and the last cell of each contact.
    std::vector<std::size_t> picks{0, env.cells.size() / 2, env.cells.size() - 1};
    picks.erase(std::unique(picks.begin(), picks.end()), picks.end());
    for (std::size_t k : picks) {
      if (env.cells.empty()) break;
      const EnvelopeCell& cell = env.cells[k];
      // cell_region(model, env, cell, slack), with CGAL's validation of every
      // primitive.
      const CellRegion region =
          swept_segment_region(contact_sweep(model, env, cell.theta), slack, /*validate=*/true);
      ++regions;
      tangent += region.stats().tangent_pieces;
      worst = std::max(worst, region.stats().slack);
      EXPECT_LE(region.stats().slack, slack);
      const SweptSegment s = contact_sweep(model, env, cell.theta);
      // The sweep is the cut: spot-check the two predicates agree.
      const Point2 inside = s.theta.whole ? Point2{s.c1.x + s.v1.x, s.c1.y + s.v1.y}
                                          : Point2{s.c1.x + s.theta.from.apply(s.v1).x,
                                                   s.c1.y + s.theta.from.apply(s.v1).y};
      EXPECT_TRUE(cut_contains(model, env, inside, cell.theta));
      // Checked against the envelope's own predicate (cut_contains, with r
      // changed as needed), not against the sweep the region was built from.
      ContactEnvelope with_r = env;
      const Predicate cut = [&](const Point2& p, const Rational& r) {
        with_r.r = r;
        return cut_contains(model, with_r, p, cell.theta);
      };
      check(cut, env.r, region, inside, 4 + 4 * env.r.get_d(), kSanitized ? 10 : 40,
            kSanitized ? 4 : 12, static_cast<unsigned>(97 * c + k), n);
    }
  }
  for (const std::string& r : n.reports) ADD_FAILURE() << f.name << ": " << r;
  EXPECT_EQ(n.superset_misses, 0);
  EXPECT_EQ(n.tight_misses, 0);
  EXPECT_GT(regions, 0);
  RecordProperty("regions", regions);
  RecordProperty("tangent_pieces", tangent);
  RecordProperty("superset_checks", n.superset_checks);
  RecordProperty("tight_checks", n.tight_checks);
  std::cout << f.name << ": " << regions << " cell regions, " << tangent << " tangent pieces, "
            << n.superset_checks << " set points inside, " << n.tight_checks
            << " region points within slack (largest slack " << worst.get_d() << " mm)\n";
}

// Every fixture (block_corner only under the sanitizers).
std::vector<testing_support::Fixture> cell_fixtures() {
  std::vector<testing_support::Fixture> out = testing_support::fixtures();
  if (kSanitized)
    std::erase_if(out, [](const testing_support::Fixture& f) { return f.name != "block_corner"; });
  return out;
}

INSTANTIATE_TEST_SUITE_P(Fixtures, Cells,
                         ::testing::ValuesIn(testing_support::split_long(cell_fixtures(), false)),
                         testing_support::ParamName{});
INSTANTIATE_TEST_SUITE_P(Long, Cells,
                         ::testing::ValuesIn(testing_support::split_long(cell_fixtures(), true)),
                         testing_support::ParamName{});

}  // namespace
}  // namespace fineplan
