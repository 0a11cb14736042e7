// The sources of uncertainty and their compositions (uncertainty/*.h, thesis
// chapter 3 and 4.1.4-4.3). Every formula is checked against an independent
// computation: the compositions against sums recomputed from the task text, the
// certified bounds against MPFR at 2000 bits (safe side, within the slack), and
// the discs and angle bounds by brute force — deviations drawn inside their
// bounds (explicit seeds), the displaced parts built exactly with rational
// rotations, and every displaced point or edge checked exactly against the
// composed bound (zero misses).
#include <gtest/gtest.h>
#include <mpfr.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "io/task_yaml.h"
#include "kernel/certified.h"
#include "kernel/task.h"
#include "tests/support/fixtures.h"
#include "tests/support/mpfr_helpers.h"
#include "tests/support/rationals.h"
#include "uncertainty/force.h"
#include "uncertainty/normals.h"
#include "uncertainty/position.h"
#include "uncertainty/velocity.h"

namespace fineplan {
namespace {

using namespace testing_support;

constexpr mpfr_prec_t kCheck = 2000;
using Big = BigFloat<kCheck>;

// ---------------------------------------------------------------------------
// Independent checks of certified bounds.

// lo <= deg * pi / 180 <= hi, checked with pi and the product rounded outward
// at 2000 bits, and hi - lo <= slack.
void expect_radians(const Angle& a, const Rational& slack) {
  EXPECT_LE(a.radians.width(), slack);
  if (a.degrees == 0) {
    EXPECT_EQ(a.radians.lo, 0);
    EXPECT_EQ(a.radians.hi, 0);
    return;
  }
  ASSERT_GT(a.degrees, 0);
  const Rational q = a.degrees / 180;
  Big up, down;
  mpfr_const_pi(up.v, MPFR_RNDU);
  mpfr_mul_q(up.v, up.v, q.get_mpq_t(), MPFR_RNDU);
  mpfr_const_pi(down.v, MPFR_RNDD);
  mpfr_mul_q(down.v, down.v, q.get_mpq_t(), MPFR_RNDD);
  EXPECT_LE(mpfr_cmp_q(up.v, a.radians.hi.get_mpq_t()), 0) << to_string(a.degrees);
  EXPECT_GE(mpfr_cmp_q(down.v, a.radians.lo.get_mpq_t()), 0) << to_string(a.degrees);
}

// sign(sin(x)^2 - target) for x in [0, pi/2], sin(x)^2 rounded down (down =
// true) or up at 2000 bits: the check is itself on the safe side.
int cmp_sin2(const Rational& x, const Rational& target, bool down) {
  const mpfr_rnd_t r = down ? MPFR_RNDD : MPFR_RNDU;
  Big a;
  mpfr_set_q(a.v, x.get_mpq_t(), r);
  mpfr_sin(a.v, a.v, r);
  mpfr_sqr(a.v, a.v, r);
  return mpfr_cmp_q(a.v, target.get_mpq_t());
}

// [lo, hi] encloses arcsin(sqrt(sin2)): sin(lo)^2 <= sin2 <= sin(hi)^2, width
// within slack.
void expect_arcsin(const RationalBounds& b, const Rational& sin2, const Rational& slack) {
  EXPECT_LE(b.lo, b.hi);
  EXPECT_LE(b.width(), slack);
  EXPECT_GE(b.lo, 0);
  // sin is increasing on [0, pi/2]: the checks below need hi there.
  Big half_pi;
  mpfr_const_pi(half_pi.v, MPFR_RNDD);
  mpfr_div_ui(half_pi.v, half_pi.v, 2, MPFR_RNDD);
  ASSERT_GE(mpfr_cmp_q(half_pi.v, b.hi.get_mpq_t()), 0);
  EXPECT_GE(cmp_sin2(b.hi, sin2, true), 0) << "outer bound below the true arcsine";
  EXPECT_LE(cmp_sin2(b.lo, sin2, false), 0) << "inner bound above the true arcsine";
}

// ---------------------------------------------------------------------------
// Exact rational geometry for the brute-force checks.

struct Rot {  // a rotation with rational cos, sin (t = tan(angle / 2))
  Rational c{1}, s{0};
};

Rot rot_from_t(const Rational& t) {
  const Rational d = 1 + t * t;
  return {(1 - t * t) / d, 2 * t / d};
}
Rot compose(const Rot& a, const Rot& b) {
  return {a.c * b.c - a.s * b.s, a.s * b.c + a.c * b.s};
}
Rot inverse(const Rot& a) {
  return {a.c, -a.s};
}
Point2 apply(const Rot& r, const Point2& p) {
  return {r.c * p.x - r.s * p.y, r.s * p.x + r.c * p.y};
}
Point2 add(const Point2& a, const Point2& b) {
  return {a.x + b.x, a.y + b.y};
}
Point2 sub(const Point2& a, const Point2& b) {
  return {a.x - b.x, a.y - b.y};
}
Rational norm2(const Point2& p) {
  return p.x * p.x + p.y * p.y;
}

class Sampler {
 public:
  explicit Sampler(unsigned long seed) : rng_(seed) {}
  // A rational in [0, 1]; 0 and 1 each with probability ~1/8 (the bounds).
  Rational unit() {
    const auto k = static_cast<long>(rng_() % 1200);
    if (k < 150) return 0;
    if (k < 300) return 1;
    return frac(k - 300, 900);
  }
  // A rational in [-1, 1], the ends included.
  Rational signed_unit() { return rng_() % 2 == 0 ? unit() : Rational(-unit()); }
  // A rational point of the closed disc of radius r about the origin, its
  // boundary included: radius r * unit(), direction (cos, sin) of a rational t.
  Point2 in_disc(const Rational& r) {
    const Rational t = frac(static_cast<long>(rng_() % 4001) - 2000, 997);
    const Rot d = rot_from_t(t);
    const Rational m = r * unit();
    return {m * d.c, m * d.s};
  }
  // A rotation by an angle of magnitude <= eps_deg degrees: t = tan(angle / 2)
  // with |t| <= a certified lower bound of tan(eps / 2).
  Rot within_degrees(const Rational& eps_deg) {
    if (eps_deg == 0) return {};
    auto it = t_max_.find(eps_deg);
    if (it == t_max_.end()) {
      // A short rational just below the certified lower bound (keeps the
      // exact arithmetic small; the largest draws are within 1e-9 of the bound).
      const Rational lo = tan_half_degrees_bounds(eps_deg).lo;
      it = t_max_.emplace(eps_deg, simplest_rational(lo * (1 - pow10_inv(9)), lo)).first;
    }
    return rot_from_t(it->second * signed_unit());
  }
  std::mt19937_64& rng() { return rng_; }

 private:
  std::mt19937_64 rng_;
  std::map<Rational, Rational> t_max_;  // eps (deg) -> the lower bound of tan(eps / 2)
};

// The angle of rotation r is at most `bound` radians (|angle| <= bound.lo <=
// the true bound) when cos(angle) >= cos_max, an upper bound of cos(bound.lo).
// Exact.
Rational cos_max_of(const RationalBounds& bound) {
  return bound.lo == 0 ? Rational(1) : cos_bounds(bound.lo, pow10_inv(80)).hi;
}
bool angle_within(const Rot& r, const Rational& cos_max) {
  return r.c >= cos_max;
}

// ---------------------------------------------------------------------------
// Tasks.

Task task(const std::string& text) {
  return parse_task(text, "test.yaml");
}

const char* const kTwoObjects = R"(
format: 1
static:
  - name: floor
    vertices: [[-100, -20], [100, -20], [100, 0], [-100, 0]]
  - name: peg
    vertices: [[10, 0], [20, 0], [15, 9]]
    uncertainty: {static_shape: 0.01, static_placement: 1/40}
  - name: gauge
    vertices: [[-60, 0], [-40, 0], [-40, 10], [-60, 10]]
    uncertainty: {static_measurement: 0.07}
moving:
  name: key
  vertices: [[-10, 20], [10, 20], [10, 30], [-10, 30]]
uncertainty:
  moving_shape: 0.03
  moving_feeder: 1/8
  grasp_slip: 0.04
  grasp_slip_angle: 0.25
  robot_position: 0.02
  robot_orientation: 1/30
  static_shape: 0.05
  static_placement: 0.15
  force: [0.5, 0.25, 3]
  velocity: [0.1, 0.1, 0.2]
rho: 40
)";

// A rational from the task text: the value of `uncertainty.KEY` read by
// yaml-cpp and parse_rational, independently of the task parser.
Rational text_value(const YAML::Node& root, const char* key) {
  const YAML::Node n = root["uncertainty"][key];
  if (!n) return 0;
  return *parse_rational(n.Scalar());
}

// ---------------------------------------------------------------------------
// Compositions (3.24, 3.25, 3.29, 3.30, 3.41, 3.42).

TEST(UncertaintySources, ZeroTolerancesGiveZero) {
  const Task t = task(R"(
format: 1
static: [{name: box, vertices: [[0, 0], [10, 0], [10, 10], [0, 10]]}]
moving: {name: pin, vertices: [[-1, 20], [1, 20], [0, 22]]}
)");
  for (Variant v : {Variant::CU, Variant::CUr}) {
    const PositionUncertainty p = position_uncertainty(t, v);
    const MovingUncertainty& m = p.moving;
    for (const Rational* x : {&m.eps_v, &m.eps_pp, &m.eps_pd, &m.eps_pr, &m.eps_pg, &m.eps_prpgv})
      EXPECT_EQ(*x, 0);
    for (const Angle* a : {&m.eps_phi_d, &m.eps_phi_r, &m.eps_phi_g, &m.eps_phirphig}) {
      EXPECT_EQ(a->degrees, 0);
      EXPECT_EQ(a->radians.lo, 0);
      EXPECT_EQ(a->radians.hi, 0);
    }
    ASSERT_TRUE(m.eps_phi_p.has_value());
    EXPECT_EQ(m.eps_phi_p->hi, 0);
    ASSERT_EQ(p.statics.size(), 1U);
    EXPECT_EQ(p.statics[0].eps_a, 0);
    EXPECT_EQ(p.statics[0].eps_phi_p->hi, 0);
  }
  for (const NormalBound& b : moving_normal_bounds(t)) {
    EXPECT_EQ(b.sin2, 0);
    ASSERT_TRUE(b.exists());
    EXPECT_EQ(b.angle->lo, 0);
    EXPECT_EQ(b.angle->hi, 0);
  }
  const StaticNormalBounds s = static_normal_bounds(t.statics[0]);
  EXPECT_TRUE(s.measurement.empty());
  for (const NormalBound& b : s.composed) EXPECT_EQ(b.angle->hi, 0);
  const ForceUncertainty f = force_uncertainty(t);
  const ForceBox box = force_cube(f, 1, 2, 3);
  EXPECT_EQ(box.lo(), box.hi());
  EXPECT_TRUE(box.contains({1, 2, 3}));
  EXPECT_FALSE(box.contains({1, 2, Rational(3) + pow10_inv(40)}));
}

// Every corpus task (no uncertainty block) and the default task: the
// compositions are the thesis's sums of the entries the task file holds.
class FixtureSources : public ::testing::TestWithParam<Fixture> {};

TEST_P(FixtureSources, CompositionsAreTheThesisSums) {
  const Task t = load_task(GetParam().task.string());
  const Uncertainty& u = t.uncertainty;
  const PositionUncertainty cu = position_uncertainty(t, Variant::CU);
  const PositionUncertainty cur = position_uncertainty(t, Variant::CUr);
  const Rational eps_pg = u.robot_position + u.moving_feeder + u.grasp_slip;  // (3.29)
  EXPECT_EQ(cu.moving.eps_pg, eps_pg);
  EXPECT_EQ(cur.moving.eps_pg, eps_pg);  // the grasp-time robot error stays in CUr
  EXPECT_EQ(cu.moving.eps_prpgv, u.robot_position + eps_pg + u.moving_shape);  // (3.41)
  EXPECT_EQ(cur.moving.eps_prpgv, eps_pg + u.moving_shape);
  const Rational phi_g = u.robot_orientation + u.grasp_slip_angle;  // (3.30)
  EXPECT_EQ(cu.moving.eps_phi_g.degrees, phi_g);
  EXPECT_EQ(cu.moving.eps_phirphig.degrees, u.robot_orientation + phi_g);  // (3.42)
  EXPECT_EQ(cur.moving.eps_phirphig.degrees, phi_g);
  for (const PositionUncertainty* p : {&cu, &cur}) {
    for (const Angle* a : {&p->moving.eps_phi_d, &p->moving.eps_phi_r, &p->moving.eps_phi_g,
                           &p->moving.eps_phirphig})
      expect_radians(*a, default_slack());
  }
  ASSERT_EQ(cu.statics.size(), t.statics.size());
  for (std::size_t i = 0; i < t.statics.size(); ++i) {
    const StaticUncertainty& s = t.statics[i].uncertainty;
    EXPECT_EQ(cu.statics[i].eps_a, s.measurement ? *s.measurement : s.shape + s.placement);
  }
  // Every edge's normal bound, certified (3.9, 4.27-4.29).
  for (const NormalBound& b : moving_normal_bounds(t)) {
    EXPECT_EQ(b.sin2 * b.length2, 4 * u.moving_shape * u.moving_shape);
    ASSERT_TRUE(b.exists());  // the task file refuses 2 eps_v >= l
    expect_arcsin(*b.angle, b.sin2, default_slack());
  }
  for (const StaticObject& object : t.statics) {
    const StaticNormalBounds s = static_normal_bounds(object);
    for (const std::vector<NormalBound>* list : {&s.shape, &s.measurement, &s.composed})
      for (const NormalBound& b : *list)
        if (b.exists()) expect_arcsin(*b.angle, b.sin2, default_slack());
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, FixtureSources, ::testing::ValuesIn(fixtures()), ParamName());

TEST(UncertaintySources, DefaultTaskHandValues) {
  // examples/block_corner.yaml: eps_v 0.05, eps_pp 0.2, eps_pd 0.05, eps_phi_d
  // 0.1 deg, eps_pr 0.05, eps_phi_r 0.05 deg, static 0.05 + 0.1; worked by hand.
  const Task t = parse_task(default_task_text(), "default");
  const YAML::Node root = YAML::Load(default_task_text());
  const PositionUncertainty cu = position_uncertainty(t);
  EXPECT_EQ(cu.moving.eps_pg, q("0.3"));
  EXPECT_EQ(cu.moving.eps_prpgv, q("0.4"));
  EXPECT_EQ(cu.moving.eps_phi_g.degrees, q("0.15"));
  EXPECT_EQ(cu.moving.eps_phirphig.degrees, q("0.2"));
  EXPECT_EQ(cu.statics[0].eps_a, q("0.15"));
  const PositionUncertainty cur = position_uncertainty(t, Variant::CUr);
  EXPECT_EQ(cur.moving.eps_pr, 0);
  EXPECT_EQ(cur.moving.eps_phi_r.degrees, 0);
  EXPECT_EQ(cur.moving.eps_prpgv, q("0.35"));
  EXPECT_EQ(cur.moving.eps_phirphig.degrees, q("0.15"));
  // The same from the text, read without the task parser.
  EXPECT_EQ(cu.moving.eps_prpgv,
            2 * text_value(root, "robot_position") + text_value(root, "moving_feeder") +
                text_value(root, "grasp_slip") + text_value(root, "moving_shape"));
  EXPECT_EQ(cu.statics[0].eps_a,
            text_value(root, "static_shape") + text_value(root, "static_placement"));
  // (3.15): d_M is the block's diagonal, 100^2 + 50^2.
  EXPECT_EQ(cu.moving.d_max2, 12500);
  ASSERT_TRUE(cu.moving.eps_phi_p);
  expect_arcsin(*cu.moving.eps_phi_p, Rational(4) * q("0.04") / 12500, default_slack());
  // A coarser slack is honoured too.
  const PositionUncertainty coarse = position_uncertainty(t, Variant::CU, pow10_inv(12));
  expect_radians(coarse.moving.eps_phirphig, pow10_inv(12));
  EXPECT_GT(coarse.moving.eps_phirphig.radians.width(), 0);
}

TEST(UncertaintySources, PerObjectOverridesAndMeasurement) {
  const Task t = task(kTwoObjects);
  const PositionUncertainty p = position_uncertainty(t);
  ASSERT_EQ(p.statics.size(), 3U);
  // floor: the global static_* entries (3.24).
  EXPECT_EQ(p.statics[0].eps_v, q("0.05"));
  EXPECT_EQ(p.statics[0].eps_pp, q("0.15"));
  EXPECT_EQ(p.statics[0].eps_a, q("0.2"));
  EXPECT_FALSE(p.statics[0].eps_m);
  // peg: its own shape and placement (3.24).
  EXPECT_EQ(p.statics[1].eps_a, q("0.01") + q("1/40"));
  ASSERT_TRUE(p.statics[1].eps_phi_p);
  EXPECT_EQ(p.statics[1].d_max2, 106);  // (10,0)-(15,9) and (20,0)-(15,9): 25 + 81
  expect_arcsin(*p.statics[1].eps_phi_p, 4 * q("1/40") * q("1/40") / 106, default_slack());
  // gauge: measured (3.25); shape and placement do not enter eps_a.
  ASSERT_TRUE(p.statics[2].eps_m);
  EXPECT_EQ(p.statics[2].eps_a, q("0.07"));
  EXPECT_FALSE(p.statics[2].eps_phi_p);
  const StaticNormalBounds g = static_normal_bounds(t.statics[2]);
  ASSERT_EQ(g.measurement.size(), 4U);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(g.measurement[k].eps, q("0.07"));  // (3.13)
    EXPECT_EQ(g.composed[k].sin2, g.measurement[k].sin2);
    EXPECT_EQ(g.shape[k].eps, q("0.05"));  // (3.9) with the object's eps_v
  }
  // The moving part.
  const MovingUncertainty& m = p.moving;
  EXPECT_EQ(m.eps_pg, q("0.02") + q("1/8") + q("0.04"));
  EXPECT_EQ(m.eps_prpgv, q("0.02") * 2 + q("1/8") + q("0.04") + q("0.03"));
  EXPECT_EQ(m.eps_phirphig.degrees, q("1/30") * 2 + q("0.25"));
  expect_radians(m.eps_phirphig, default_slack());
}

// ---------------------------------------------------------------------------
// Certified arcsines.

TEST(UncertaintySources, ArcsinOverLengthIsCertified) {
  Sampler s(20260101);
  EXPECT_FALSE(arcsin_over_length(1, 1));  // c = l: arcsin(1) is not a bound here
  EXPECT_FALSE(arcsin_over_length(3, 4));  // c > l
  EXPECT_TRUE(arcsin_over_length(q("1.999"), 4));
  for (int i = 0; i < 60; ++i) {
    const Rational length2 = frac(static_cast<long>(s.rng()() % 100000) + 1, 7);
    // c with c^2 < l^2, up to very close to l.
    Rational c =
        frac(static_cast<long>(s.rng()() % 1000), 1000) * sqrt_bounds(length2, pow10_inv(40)).lo;
    if (i % 10 == 0) c = sqrt_bounds(length2, pow10_inv(40)).lo - pow10_inv(6);
    if (c < 0) continue;
    for (const Rational& slack : {default_slack(), pow10_inv(12)}) {
      const auto b = arcsin_over_length(c, length2, slack);
      ASSERT_TRUE(b);
      expect_arcsin(*b, c * c / length2, slack);
    }
  }
}

// ---------------------------------------------------------------------------
// Brute force: normal directions (3.9 / 3.13 / 4.27-4.29 / 4.40-4.42).

// Moves both end points of every edge within eps, exactly, and checks that the
// real edge's direction (hence its normal's) turned by at most arcsin(2 eps / l):
// dot > 0 and cross^2 <= sin2 |d0|^2 |d|^2. Returns the misses.
int edge_misses(const Polygon& poly, const std::vector<NormalBound>& bounds, Sampler& s,
                int draws) {
  int misses = 0;
  const auto n = static_cast<int>(poly.size());
  for (int k = 0; k < n; ++k) {
    const NormalBound& b = bounds[static_cast<std::size_t>(k)];
    if (!b.exists()) continue;
    const Point2& a0 = poly[static_cast<std::size_t>(k)];
    const Point2& a1 = poly[static_cast<std::size_t>((k + 1) % n)];
    const Point2 d0 = sub(a1, a0);
    for (int i = 0; i < draws; ++i) {
      const Point2 d = sub(add(a1, s.in_disc(b.eps)), add(a0, s.in_disc(b.eps)));
      const Rational dot = d0.x * d.x + d0.y * d.y;
      const Rational cross = d0.x * d.y - d0.y * d.x;
      if (!(dot > 0 && cross * cross <= b.sin2 * norm2(d0) * norm2(d))) ++misses;
    }
  }
  return misses;
}

TEST(UncertaintySources, NormalBoundsHoldForDisplacedEdges) {
  Sampler s(4242);
  const Task t = task(kTwoObjects);
  const std::vector<NormalBound> moving = moving_normal_bounds(t);
  EXPECT_EQ(edge_misses(t.moving.vertices, moving, s, 400), 0);
  for (const StaticObject& object : t.statics) {
    const StaticNormalBounds b = static_normal_bounds(object);
    EXPECT_EQ(edge_misses(object.vertices, b.shape, s, 300), 0) << object.name;
    EXPECT_EQ(edge_misses(object.vertices, b.composed, s, 300), 0) << object.name;
    for (const NormalBound& nb : b.composed) expect_arcsin(*nb.angle, nb.sin2, default_slack());
  }
  // The bound is not loose: for the moving part's bottom edge (along x, l = 20)
  // the end points moved by -eps and +eps across it turn it by atan(2 eps / l),
  // whose sin^2 = (2 eps)^2 / (l^2 + (2 eps)^2) is within a factor 1 + sin2.
  const NormalBound& bottom = moving[0];
  const Rational eps = bottom.eps;
  const Point2 d{20, 2 * eps};
  const Rational cross = 20 * d.y;
  const Rational ratio = cross * cross / (400 * norm2(d));
  EXPECT_LE(ratio, bottom.sin2);
  EXPECT_GE(ratio * (1 + bottom.sin2), bottom.sin2);
}

TEST(UncertaintySources, ComposedStaticToleranceWithoutNormalBound) {
  // Each tolerance alone is below half the 1 mm edge, but their sum eps_a = 0.6
  // (3.24) is not, and 4.27 has no bound: the task file refuses it...
  EXPECT_THROW(parse_task(R"(
format: 1
static: [{name: step, vertices: [[0, 0], [1, 0], [1, 5], [0, 5]]}]
moving: {name: pin, vertices: [[-1, 20], [1, 20], [0, 22]]}
uncertainty: {static_shape: 0.3, static_placement: 0.3}
)",
                          "composed.yaml"),
               TaskError);
  // ...and the library reports it for an object built without the parser.
  StaticObject object;
  object.name = "step";
  object.vertices = {{0, 0}, {1, 0}, {1, 5}, {0, 5}};
  object.uncertainty.shape = q("0.3");
  object.uncertainty.placement = q("0.3");
  const StaticNormalBounds b = static_normal_bounds(object);
  EXPECT_TRUE(b.shape[0].exists());
  EXPECT_FALSE(b.composed[0].exists());
  EXPECT_GE(b.composed[0].sin2, 1);
  EXPECT_TRUE(b.composed[1].exists());  // the 5 mm edge keeps its bound
}

// ---------------------------------------------------------------------------
// Brute force: a static object's vertices and edge points (3.24, 3.26-3.28,
// 3.15).

TEST(UncertaintySources, StaticDeviationsStayInEpsA) {
  Sampler s(777);
  const Task t = task(kTwoObjects);
  int accepted = 0, misses = 0, angle_misses = 0;
  for (const StaticObject& object : t.statics) {
    const StaticSources src = static_sources(object);
    if (src.eps_m) continue;  // measured: 3.25 is the measurement disc itself
    const Polygon& poly = object.vertices;
    const auto n = poly.size();
    for (int i = 0; i < 600; ++i) {
      // A placement (rotation about the first vertex, then a translation) that
      // moves every vertex by at most eps_pp; draws that move one more are
      // rejected (3.14).
      const Rational d_max = sqrt_bounds(src.d_max2).hi;
      const Rot r = rot_from_t(s.signed_unit() * src.eps_pp / (4 * d_max));
      const Point2 shift = s.in_disc(src.eps_pp / 2);
      auto place = [&](const Point2& p) {
        return add(add(apply(r, sub(p, poly[0])), poly[0]), shift);
      };
      bool ok = true;
      for (const Point2& v : poly) ok = ok && norm2(sub(place(v), v)) <= src.eps_pp * src.eps_pp;
      if (!ok) continue;
      ++accepted;
      // (3.15): sin^2 of the placement's rotation <= (2 eps_pp / d_M)^2.
      if (r.s * r.s > 4 * src.eps_pp * src.eps_pp / src.d_max2) ++angle_misses;
      // (3.26): each real vertex = placed nominal + shape deviation (3.8).
      std::vector<Point2> real(n);
      for (std::size_t k = 0; k < n; ++k) real[k] = add(place(poly[k]), s.in_disc(src.eps_v));
      for (std::size_t k = 0; k < n; ++k) {
        if (norm2(sub(real[k], poly[k])) > src.eps_a * src.eps_a) ++misses;
        // (3.27), (3.28): a point of the edge at the same k stays within eps_a.
        const Rational kk = s.unit();
        const std::size_t j = (k + 1) % n;
        const Point2 nominal =
            add(poly[k], {kk * (poly[j].x - poly[k].x), kk * (poly[j].y - poly[k].y)});
        const Point2 actual =
            add(real[k], {kk * (real[j].x - real[k].x), kk * (real[j].y - real[k].y)});
        if (norm2(sub(actual, nominal)) > src.eps_a * src.eps_a) ++misses;
      }
    }
  }
  EXPECT_GT(accepted, 300);
  EXPECT_EQ(misses, 0);
  EXPECT_EQ(angle_misses, 0);
}

// ---------------------------------------------------------------------------
// Brute force: the grasped part (3.29-3.42). The physical chain, built exactly:
// the part (shape deviation δ_v per vertex) lies at its feeder placement
// (translation δ_pp, 3.14); the robot grasps at the nominal grasp pose with
// error (δ_pr1, δ_φr1); the part slips (δ_pd, rotation δ_φd about the grasp
// point); the robot is observed at (p_ro, φ_o) with error (δ_pr2, δ_φr2).
// Each real vertex b must lie in the disc of radius eps_prpgv about
// p_ro + R(φ_o + δ) v_o for a δ with |δ| <= eps_phirphig (3.40).

struct ChainResult {
  int misses = 0, angle_misses = 0, tight = 0;
};

ChainResult grasp_chain(const Task& t, const MovingUncertainty& m, bool robot_errors_now,
                        unsigned long seed, int draws) {
  Sampler s(seed);
  const Uncertainty& u = t.uncertainty;
  const Polygon& part = t.moving.vertices;
  const Point2 p_ro{q("120.5"), q("-7/3")};
  const Rot phi_o = rot_from_t(q("0.3"));
  // The check's bound on the angle, at a much finer slack than the default.
  const Angle bound = make_angle(m.eps_phirphig.degrees, pow10_inv(80));
  const Rational cos_max = cos_max_of(bound.radians);
  ChainResult out;
  for (int i = 0; i < draws; ++i) {
    // Every 50th draw: each deviation at its bound, all aligned in the world
    // (δ_pr1 enters the chain with a minus sign, δ_pr2 unrotated by φ_o), the
    // rotations zero: the disc's boundary is reached exactly.
    const bool extreme = i % 50 == 0;
    const Rot ur = rot_from_t(q("1/3"));
    const Point2 unit{ur.c, ur.s};
    auto along = [&](const Rational& eps) { return Point2{eps * unit.x, eps * unit.y}; };
    const Point2 d_pp = extreme ? along(u.moving_feeder) : s.in_disc(u.moving_feeder);
    const Point2 d_pr1 = extreme ? along(-u.robot_position) : s.in_disc(u.robot_position);
    const Point2 d_pd = extreme ? along(u.grasp_slip) : s.in_disc(u.grasp_slip);
    Point2 d_pr2{0, 0};
    if (robot_errors_now)
      d_pr2 = extreme ? apply(phi_o, along(u.robot_position)) : s.in_disc(u.robot_position);
    const Rot r1 = extreme ? Rot{} : s.within_degrees(u.robot_orientation);
    const Rot rd = extreme ? Rot{} : s.within_degrees(u.grasp_slip_angle);
    const Rot r2 = robot_errors_now && !extreme ? s.within_degrees(u.robot_orientation) : Rot{};
    const Rot total = compose(r2, compose(rd, inverse(r1)));  // δ_φr2 + δ_φd - δ_φr1
    if (!angle_within(total, cos_max)) ++out.angle_misses;
    const Rot world = compose(phi_o, total);
    for (const Point2& v : part) {
      const Point2 real_v = add(v, extreme ? along(u.moving_shape) : s.in_disc(u.moving_shape));
      // Before the grasp, in the nominal grasp frame: the part placed by the feeder.
      const Point2 pre = add(real_v, d_pp);
      // In the gripper frame of the real grasp pose (R1 x + δ_pr1 = pre).
      const Point2 held = apply(inverse(r1), sub(pre, d_pr1));
      // The slip about the grasp point.
      const Point2 slipped = add(apply(rd, held), d_pd);
      // Now: the real robot pose.
      const Point2 b = add(add(p_ro, d_pr2), apply(compose(phi_o, r2), slipped));
      const Point2 centre = add(p_ro, apply(world, v));
      const Rational dist2 = norm2(sub(b, centre));
      if (dist2 > m.eps_prpgv * m.eps_prpgv) ++out.misses;
      if (dist2 == m.eps_prpgv * m.eps_prpgv) ++out.tight;
    }
  }
  return out;
}

TEST(UncertaintySources, GraspedPartStaysInComposedDiscAndArc) {
  for (const Task& t : {task(kTwoObjects), parse_task(default_task_text(), "default")}) {
    const MovingUncertainty cu = moving_uncertainty(t, Variant::CU);
    const ChainResult r = grasp_chain(t, cu, true, 99, 1500);
    EXPECT_EQ(r.misses, 0);
    EXPECT_EQ(r.angle_misses, 0);
    EXPECT_GT(r.tight, 0);  // aligned extremes reach the disc's boundary: eps_prpgv is tight
    // CUr: without the current robot error the smaller composition holds ...
    const MovingUncertainty cur = moving_uncertainty(t, Variant::CUr);
    const ChainResult rr = grasp_chain(t, cur, false, 100, 1500);
    EXPECT_EQ(rr.misses, 0);
    EXPECT_EQ(rr.angle_misses, 0);
    EXPECT_GT(rr.tight, 0);
    // ... and does not hold for the parts that have it (the check can fail).
    const ChainResult mixed = grasp_chain(t, cur, true, 101, 300);
    EXPECT_GT(mixed.misses, 0);
  }
}

// ---------------------------------------------------------------------------
// Force (3.48-3.53, 4.46-4.48).

TEST(UncertaintySources, ForceCubeInF3) {
  const Task t = task(kTwoObjects);  // force [0.5, 0.25, 3], rho 40
  const ForceUncertainty f = force_uncertainty(t);
  EXPECT_EQ(f.eps_fx, q("0.5"));
  EXPECT_EQ(f.eps_fy, q("0.25"));
  EXPECT_EQ(f.eps_tau, 3);
  EXPECT_EQ(f.eps_ftau, q("3/40"));  // (4.48)
  const ForceBox box = force_cube(f, q("1.5"), -2, 30);
  EXPECT_EQ(box.center[2], q("0.75"));  // (4.46): tau / rho
  EXPECT_EQ(box.lo(), (std::array<Rational, 3>{1, q("-2.25"), q("27/40")}));
  EXPECT_EQ(box.hi(), (std::array<Rational, 3>{2, q("-1.75"), q("33/40")}));
  // Brute force: real forces within (3.51)-(3.53) of the measurement, mapped to
  // C3 by tau / rho, lie in Ug; a step beyond any one bound leaves it.
  Sampler s(5);
  int misses = 0;
  for (int i = 0; i < 2000; ++i) {
    const Rational fx = q("1.5") + f.eps_fx * s.signed_unit();
    const Rational fy = Rational(-2) + f.eps_fy * s.signed_unit();
    const Rational tau = Rational(30) + f.eps_tau * s.signed_unit();
    if (!box.contains({fx, fy, tau / t.rho})) ++misses;
  }
  EXPECT_EQ(misses, 0);
  const Rational tiny = pow10_inv(30);
  EXPECT_FALSE(box.contains({q("1.5") + f.eps_fx + tiny, -2, q("0.75")}));
  EXPECT_FALSE(box.contains({q("1.5"), Rational(-2) - f.eps_fy - tiny, q("0.75")}));
  EXPECT_FALSE(box.contains({q("1.5"), -2, (30 + f.eps_tau + tiny) / t.rho}));
  EXPECT_TRUE(
      box.contains({q("1.5") - f.eps_fx, Rational(-2) + f.eps_fy, (30 - f.eps_tau) / t.rho}));
  EXPECT_EQ(force_cube_generalized(f, box.center).hi(), box.hi());
}

// ---------------------------------------------------------------------------
// Velocity (4.49-4.55).

// A rational point of the closed ellipsoid of 4.50 about V_o (rejection from the
// bounding box; the ends of each axis included).
std::optional<Vector3> in_ellipsoid(Sampler& s, const Vector3& vo, const Vector3& eps2,
                                    const Vector3& eps_box) {
  Vector3 v;
  Rational sum = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const Rational d = eps_box[i] * s.signed_unit();
    v[i] = vo[i] + d;
    if (eps2[i] > 0)
      sum += d * d / eps2[i];
    else if (d != 0)
      return std::nullopt;
  }
  if (sum > 1) return std::nullopt;
  return v;
}

TEST(UncertaintySources, VelocityConeHoldsEveryRealizedDirection) {
  Sampler s(31337);
  // eps_i = p_i |V_o|: take |V_o| rational (3, 4, 12 -> 13) so that the box is rational.
  const Vector3 vo{3, -4, 12};
  for (const VelocityUncertainty& u :
       {VelocityUncertainty{q("0.1"), q("0.2"), q("0.05")},
        VelocityUncertainty{q("0.1"), q("0.1"), q("0.3")},
        VelocityUncertainty{q("0.2"), q("0.2"), q("0")}, VelocityUncertainty{0, 0, 0}}) {
    const VelocityCone cone = velocity_cone(u, vo);
    EXPECT_EQ(cone.norm2, 169);
    EXPECT_FALSE(cone.everything);
    const Vector3 box{u.p_x * 13, u.p_y * 13, u.p_q * 13};
    int draws = 0, misses = 0;
    for (int i = 0; i < 3000 && draws < 800; ++i) {
      const auto v = in_ellipsoid(s, vo, cone.eps2, box);
      if (!v) continue;
      ++draws;
      const Rational k = frac(static_cast<long>(s.rng()() % 50) + 1, 7);  // any positive multiple
      if (!cone.contains(*v) || !cone.contains({k * (*v)[0], k * (*v)[1], k * (*v)[2]})) ++misses;
    }
    EXPECT_GT(draws, 200);
    EXPECT_EQ(misses, 0);
    EXPECT_TRUE(cone.contains(vo));
    EXPECT_FALSE(cone.contains({-3, 4, -12}));  // the other nappe of 4.54's double cone
    EXPECT_FALSE(cone.contains({4, 3, 0}));     // orthogonal to V_o
    // Directions for which some multiple k / 200 (k = 1..400) lies in the
    // ellipsoid (an independent, sufficient condition) are inside.
    for (int i = 0; i < 200; ++i) {
      const Vector3 d{Rational(3) + s.signed_unit() * 2, Rational(-4) + s.signed_unit() * 2,
                      Rational(12) + s.signed_unit() * 2};
      bool scan_inside = false;
      for (int k = 1; k <= 400 && !scan_inside; ++k) {
        const Rational m = frac(k, 200);
        Rational sum = 0;
        bool exact_ok = true;
        for (std::size_t j = 0; j < 3; ++j) {
          const Rational r = m * d[j] - vo[j];
          if (cone.eps2[j] > 0)
            sum += r * r / cone.eps2[j];
          else
            exact_ok = exact_ok && r == 0;
        }
        scan_inside = exact_ok && sum <= 1;
      }
      if (scan_inside) {
        EXPECT_TRUE(cone.contains(d));
      }
    }
  }
  EXPECT_THROW(velocity_cone({q("0.1"), q("0.1"), q("0.1")}, {0, 0, 0}), std::invalid_argument);
  // p >= 1 can put the origin into the ellipsoid: every direction.
  EXPECT_TRUE(velocity_cone({2, 2, 2}, vo).everything);
}

TEST(UncertaintySources, CircularReductionAgreesWithEllipticCone) {
  Sampler s(8080);
  const Vector3 vo{q("1.5"), 2, -1};
  for (const VelocityUncertainty& u : {VelocityUncertainty{q("0.1"), q("0.1"), q("0.1")},
                                       VelocityUncertainty{q("0.1"), q("0.1"), q("0.4")},
                                       VelocityUncertainty{q("0.3"), q("0.3"), q("0.05")}}) {
    const VelocityCone ell = velocity_cone(u, vo);
    const auto circ = circular_cone(u, vo);
    ASSERT_TRUE(circ);
    EXPECT_EQ(circ->scale, u.p_x / u.p_q);  // (4.55)
    ASSERT_TRUE(circ->half_angle);
    expect_arcsin(*circ->half_angle, circ->sin2, default_slack());
    if (u.p_x == u.p_q) {
      // sin alpha = p for the sphere (no scaling).
      EXPECT_EQ(circ->sin2, u.p_x * u.p_x);
    }
    int agree = 0, inside = 0;
    for (int i = 0; i < 3000; ++i) {
      const Vector3 d{vo[0] + s.signed_unit(), vo[1] + s.signed_unit(), vo[2] + s.signed_unit()};
      const bool a = ell.contains(d);
      const bool b = circ->contains(d);
      agree += a == b;
      inside += a;
    }
    EXPECT_EQ(agree, 3000);
    EXPECT_GT(inside, 0);
    EXPECT_LT(inside, 3000);
  }
  EXPECT_FALSE(circular_cone({q("0.1"), q("0.2"), q("0.1")}, vo));  // p_x != p_y
  EXPECT_FALSE(circular_cone({0, 0, q("0.1")}, vo));                // the scale would be 0
  const auto exact = circular_cone({0, 0, 0}, vo);
  ASSERT_TRUE(exact);
  EXPECT_EQ(exact->half_angle->hi, 0);
  EXPECT_TRUE(exact->contains({3, 4, -2}));
  EXPECT_FALSE(exact->contains({3, 4, -1}));
}

}  // namespace
}  // namespace fineplan
