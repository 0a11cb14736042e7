// The envelopes of chapter 4 (uncertainty/swept_arc.h, envelope.h,
// partition.h), each exact answer checked by an independent computation:
// * the arc-to-segment predicate against the minimum distance found by dense
//   sampling and golden-section refinement in long double (decisions are
//   compared wherever that minimum is clearly away from r);
// * the thesis's closed forms (4.21-4.26 for type 1; the circles 4.36 and the
//   inner arc 4.39 for type 2) against exact membership at points just inside
//   and just outside them;
// * with every tolerance zero, the cut is the nominal C-surface segment;
// * the partition against the nominal classification, and the motion test
//   against exact membership at points sampled along the path.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "cspace/c_surface.h"
#include "cspace/classify.h"
#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "kernel/task.h"
#include "tests/support/envelope_reference.h"
#include "uncertainty/envelope.h"
#include "uncertainty/partition.h"
#include "uncertainty/swept_arc.h"

namespace fineplan {
namespace {

using testing_support::check_tightness;
using testing_support::min_distance;
using testing_support::seg_dist;
using testing_support::Tightness;
using testing_support::turn_angle;

template <class E>
double D(const E& e) {
  return Rational(e).get_d();
}

// A rational near x (small denominators keep the checks fast).
Rational near(double x, long den = 1 << 20) {
  Rational q(static_cast<long>(std::llround(x * static_cast<double>(den))), den);
  q.canonicalize();
  return q;
}
Rational frac(long p, long q) {
  Rational out(p, q);
  out.canonicalize();
  return out;
}

TEST(SweptArc, SignPlusSqrtAgreesWithLongDouble) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> small(-50, 50), pos(0, 60);
  int checked = 0;
  for (int k = 0; k < 20000; ++k) {
    Rational a = frac(small(rng), 1 + pos(rng)), b = frac(small(rng), 1 + pos(rng)),
             d = frac(pos(rng), 1 + pos(rng));
    long double v = a.get_d() + b.get_d() * std::sqrt(static_cast<long double>(d.get_d()));
    int s = sign_plus_sqrt(a, b, d);
    if (std::abs(v) > 1e-12L) {
      EXPECT_EQ(s, v > 0 ? 1 : -1) << a << " " << b << " " << d;
      ++checked;
    } else {
      // Exact zero only when a^2 = b^2 d with opposite signs (or both zero).
      if (s == 0) {
        EXPECT_EQ(a * a, b * b * d);
      }
    }
  }
  EXPECT_GT(checked, 19000);
}

TEST(SweptArc, ArcWithinAgreesWithDenseMinimum) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(-10, 10), ang(-3.1, 3.1), ext(0, 2.5), rad(0, 4);
  int decided = 0, within = 0;
  for (int k = 0; k < 2500; ++k) {
    Point2 c{near(u(rng)), near(u(rng))}, v{near(u(rng) / 2), near(u(rng) / 2)};
    Point2 s1{near(u(rng)), near(u(rng))}, s2{near(u(rng)), near(u(rng))};
    if (k % 7 == 0) s2 = s1;  // a point
    if (k % 11 == 0) v = Point2{Rational(0), Rational(0)};
    double a0 = ang(rng), e = ext(rng);
    Turn from = Turn::from_t(near(std::tan(a0 / 2))),
         to = Turn::from_t(near(std::tan((a0 + e) / 2)));
    if (a0 + e >= std::numbers::pi)
      to = Turn::from_t(near(std::tan((a0 + e - 2 * std::numbers::pi) / 2)));
    Rational r = near(rad(rng));
    if (k % 13 == 0) r = 0;
    TurnRange range{from, to, k % 17 == 0};
    long double t0 = turn_angle(from), t1 = turn_angle(to);
    if (t1 < t0) t1 += 2 * std::numbers::pi;
    if (range.whole) t0 = 0, t1 = 2 * std::numbers::pi;
    long double m = min_distance(c, v, t0, t1, s1, s2);
    bool got = arc_within(c, v, range, s1, s2, r);
    if (std::abs(m - static_cast<long double>(r.get_d())) > 1e-9L) {
      ++decided;
      EXPECT_EQ(got, m < r.get_d()) << "k=" << k << " min " << static_cast<double>(m) << " r " << r;
      within += got ? 1 : 0;
    }
  }
  EXPECT_GT(decided, 2350);
  EXPECT_GT(within, 300);
  EXPECT_LT(within, decided - 300);
}

TEST(SweptArc, TouchingExactlyIsWithin) {
  // A point turning onto a segment at its last rotation, and a circle tangent
  // to a segment at distance exactly r: closed sets, exact answers.
  Point2 c{Rational(0), Rational(0)}, v{Rational(5), Rational(0)};
  Turn from = Turn::from_t(Rational(0)), to = Turn::from_t(Rational(1, 2));  // 0 .. 53.13 deg
  Point2 end = to.apply(v);                                                  // (3, 4)
  EXPECT_TRUE(arc_within(c, v, {from, to}, end, Point2{Rational(10), Rational(4)}, Rational(0)));
  EXPECT_FALSE(arc_within(c, v, {from, to}, Point2{Rational(3) + Rational(1, 1000000), Rational(4)},
                          Point2{Rational(10), Rational(4)}, Rational(0)));
  // The circle of radius 5 and the line y = 7: distance 2 at 90 deg.
  Turn full_to = Turn::from_t(Rational(2));  // 126.87 deg
  EXPECT_TRUE(arc_within(c, v, {from, full_to}, Point2{Rational(-9), Rational(7)},
                         Point2{Rational(9), Rational(7)}, Rational(2)));
  EXPECT_FALSE(arc_within(c, v, {from, full_to}, Point2{Rational(-9), Rational(7)},
                          Point2{Rational(9), Rational(7)}, Rational(2) - Rational(1, 1000000000)));
  // ... but not when 90 deg is outside the arc (0 .. 53.13 deg): distance 3 at (3, 4).
  EXPECT_FALSE(arc_within(c, v, {from, to}, Point2{Rational(-9), Rational(7)},
                          Point2{Rational(9), Rational(7)}, Rational(2)));
  EXPECT_TRUE(arc_within(c, v, {from, to}, Point2{Rational(-9), Rational(7)},
                         Point2{Rational(9), Rational(7)}, Rational(3)));
}

TEST(SweptArc, TurningSegmentAgreesWithEndpointMinimum) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-6, 6), ang(-3, 3), ext(0, 1.5), rad(0, 2);
  int decided = 0;
  for (int k = 0; k < 400; ++k) {
    Point2 a1{near(u(rng)), near(u(rng))}, a2{near(u(rng)), near(u(rng))};
    Point2 b1{near(u(rng)), near(u(rng))}, b2{near(u(rng)), near(u(rng))};
    double a0 = ang(rng), e = ext(rng);
    TurnRange range{Turn::from_t(near(std::tan(a0 / 2))),
                    Turn::from_t(near(std::tan((a0 + e) / 2)))};
    Rational r = near(rad(rng));
    long double t0 = turn_angle(range.from), t1 = turn_angle(range.to);
    if (t1 < t0) t1 += 2 * std::numbers::pi;
    // Dense minimum of the distance between R(theta)[a1, a2] and [b1, b2].
    long double best = 1e30L;
    for (int j = 0; j <= 3000; ++j) {
      long double th = t0 + (t1 - t0) * j / 3000, cs = std::cos(th), sn = std::sin(th);
      long double p1x = cs * a1.x.get_d() - sn * a1.y.get_d(),
                  p1y = sn * a1.x.get_d() + cs * a1.y.get_d();
      long double p2x = cs * a2.x.get_d() - sn * a2.y.get_d(),
                  p2y = sn * a2.x.get_d() + cs * a2.y.get_d();
      long double bx1 = b1.x.get_d(), by1 = b1.y.get_d(), bx2 = b2.x.get_d(), by2 = b2.y.get_d();
      long double d = std::min(
          {seg_dist(p1x, p1y, bx1, by1, bx2, by2), seg_dist(p2x, p2y, bx1, by1, bx2, by2),
           seg_dist(bx1, by1, p1x, p1y, p2x, p2y), seg_dist(bx2, by2, p1x, p1y, p2x, p2y)});
      // A proper crossing (orientation signs in long double).
      auto orient = [](long double ax, long double ay, long double bx, long double by,
                       long double cx,
                       long double cy) { return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax); };
      if (orient(p1x, p1y, p2x, p2y, bx1, by1) * orient(p1x, p1y, p2x, p2y, bx2, by2) < 0 &&
          orient(bx1, by1, bx2, by2, p1x, p1y) * orient(bx1, by1, bx2, by2, p2x, p2y) < 0)
        d = 0;
      best = std::min(best, d);
    }
    // Sampling overestimates the minimum by at most the motion between samples.
    long double step = (t1 - t0) / 3000 * 10;
    bool got = turning_segment_within(a1, a2, range, b1, b2, r);
    if (best < r.get_d() - 1e-9) {
      EXPECT_TRUE(got) << k;
      ++decided;
    } else if (best > r.get_d() + step) {
      EXPECT_FALSE(got) << k;
      ++decided;
    }
  }
  EXPECT_GT(decided, 320);
}

// ---------------------------------------------------------------------------
// Envelopes of the default task (block in corner, nonzero tolerances).

struct DefaultTask {
  ContactModel model{parse_task(default_task_text(), "default")};
  Topology topo = topology(model);
  Envelopes cu = envelopes(model, topo, Variant::CU, default_envelope_slack(model.task()));
  Envelopes cur = envelopes(model, topo, Variant::CUr, default_envelope_slack(model.task()));
};
const DefaultTask& default_task() {
  static const DefaultTask* t = new DefaultTask();
  return *t;
}

TEST(Envelope, RadiiAndSlackOfTheDefaultTask) {
  const DefaultTask& d = default_task();
  ASSERT_EQ(d.cu.contacts.size(), d.model.contacts().size());
  const Uncertainty& u = d.model.task().uncertainty;
  // r = eps_prpgv + eps_a, recomputed from the task's own numbers (3.24, 3.29, 3.41).
  Rational eps_pg = u.robot_position + u.moving_feeder + u.grasp_slip;
  Rational r_cu = u.robot_position + eps_pg + u.moving_shape + u.static_shape + u.static_placement;
  Rational r_cur = eps_pg + u.moving_shape + u.static_shape + u.static_placement;
  for (std::size_t k = 0; k < d.cu.contacts.size(); ++k) {
    EXPECT_EQ(d.cu.contacts[k].r, r_cu);
    EXPECT_EQ(d.cur.contacts[k].r, r_cur);
    EXPECT_LE(d.cu.contacts[k].slack, d.cu.requested_slack);
    // tau >= tan(E / 2) in long double (E = 2 eps_phi_r + eps_phi_d, degrees).
    long double E = D(2 * u.robot_orientation + u.grasp_slip_angle) * std::numbers::pi / 180;
    EXPECT_GE(d.cu.contacts[k].tau.get_d(), static_cast<double>(std::tan(E / 2)) * (1 - 1e-12));
    // ... and the arc it makes is wider than 2 E by at most what the slack allows
    // at the vertex's distance from P_r.
    long double excess = 2 * std::atan(static_cast<long double>(d.cu.contacts[k].tau.get_d())) - E;
    long double h = std::sqrt(static_cast<long double>(d.cu.contacts[k].h2_max.get_d()));
    EXPECT_LE(excess * h, d.cu.requested_slack.get_d());
    EXPECT_LE(excess * h, d.cu.contacts[k].slack.get_d() * (1 + 1e-6) + 1e-15);
  }
}

// Type 1 (4.21-4.26): points at the middle of l_a, at signed distance d_e -+
// delta and d_i +- delta from it, are in / not in the cut.
TEST(Envelope, Type1TangentLinesAgreeWithMembership) {
  const DefaultTask& d = default_task();
  std::mt19937_64 rng(5);
  int checked = 0, exceptions = 0;
  for (const ContactEnvelope& e : d.cu.contacts) {
    const BasicContact& c = d.model.contacts()[static_cast<std::size_t>(e.contact)];
    if (c.type != ContactType::VertexOnEdge) continue;
    const Polygon& A = d.model.task().statics[static_cast<std::size_t>(c.object)].vertices;
    const Point2& a1 = A[static_cast<std::size_t>(c.fixed)];
    const Point2& a2 = A[static_cast<std::size_t>((c.fixed + 1) % static_cast<int>(A.size()))];
    const Point2& b = d.model.task().moving.vertices[static_cast<std::size_t>(c.moving)];
    const double L = std::hypot(D(a2.x - a1.x), D(a2.y - a1.y));
    const double nx = D(a2.y - a1.y) / L, ny = -D(a2.x - a1.x) / L;
    std::uniform_real_distribution<double> phis(-std::numbers::pi, std::numbers::pi);
    for (int k = 0; k < 40; ++k) {
      double phi = phis(rng);
      if (k < 4) {  // near the exceptions (4.25), (4.26): x = psi - phi - gamma near 0 or pi
        double psi = std::atan2(ny, nx), gamma = std::atan2(b.y.get_d(), b.x.get_d());
        phi = psi - gamma - (k < 2 ? 0.0 : std::numbers::pi) + (k % 2 ? 1e-3 : -1e-3);
      }
      Rational t = near(std::tan(phi / 2), 1L << 40);
      Turn turn = Turn::from_t(t);
      double phi_t = 2 * std::atan(t.get_d());
      TangentLines tl = type1_tangent_lines(d.model, e, phi_t);
      exceptions += (tl.exception_e || tl.exception_i) ? 1 : 0;
      // The middle of the patch: a_mid - R(phi) b; its distance from l_a is tl.nominal.
      Point2 rb = turn.apply(b);
      double mx = D((a1.x + a2.x) / 2 - rb.x), my = D((a1.y + a2.y) / 2 - rb.y);
      // The envelope exceeds the closed form by at most its slack.
      const double delta = 2 * e.slack.get_d() + 1e-7;
      for (auto [dist, inside] :
           {std::pair{tl.d_e - delta, true}, std::pair{tl.d_e + delta, false},
            std::pair{tl.d_i + delta, true}, std::pair{tl.d_i - delta, false}}) {
        double off = dist - tl.nominal;
        Point2 q{Rational(mx + off * nx), Rational(my + off * ny)};
        EXPECT_EQ(cut_contains(d.model, e, q, arc_at(e, turn)), inside)
            << e.name << " phi " << phi_t << " dist " << dist << " d_e " << tl.d_e << " d_i "
            << tl.d_i;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 3000);
  EXPECT_GT(exceptions, 10);
}

// Type 2: the farthest point of the cut from the vertex a lies on CCr_M
// (4.36, radius |b_far| + r) and, in case B, the nearest on the inner circle
// of radius d_n - r (4.39).
TEST(Envelope, Type2CirclesAgreeWithMembership) {
  const DefaultTask& d = default_task();
  int checked = 0, case_b = 0;
  for (const ContactEnvelope& e : d.cu.contacts) {
    const BasicContact& c = d.model.contacts()[static_cast<std::size_t>(e.contact)];
    if (c.type != ContactType::EdgeOnVertex) continue;
    const Polygon& B = d.model.task().moving.vertices;
    const Point2& a = d.model.task()
                          .statics[static_cast<std::size_t>(c.object)]
                          .vertices[static_cast<std::size_t>(c.fixed)];
    const Point2& b1 = B[static_cast<std::size_t>(c.moving)];
    const Point2& b2 = B[static_cast<std::size_t>((c.moving + 1) % static_cast<int>(B.size()))];
    for (Rational t : {Rational(0), Rational(1, 7), Rational(-2, 9)}) {
      Turn turn = Turn::from_t(t);
      const double r = e.r.get_d(), delta = 2 * e.slack.get_d() + 1e-7;
      // Farthest: along -R(phi) b_far, at |b_far| + r.
      const Point2& far = (b1.x * b1.x + b1.y * b1.y >= b2.x * b2.x + b2.y * b2.y) ? b1 : b2;
      Point2 rf = turn.apply(far);
      double h = std::hypot(far.x.get_d(), far.y.get_d());
      for (auto [s, inside] : {std::pair{h + r - delta, true}, std::pair{h + r + delta, false}}) {
        Point2 q{Rational(a.x.get_d() - rf.x.get_d() / h * s),
                 Rational(a.y.get_d() - rf.y.get_d() / h * s)};
        EXPECT_EQ(cut_contains(d.model, e, q, arc_at(e, turn)), inside) << e.name << " far " << s;
        ++checked;
      }
      // Nearest: the foot f of the perpendicular from P_r to l_b (case B when
      // it lies inside the edge), at d_n - r from a.
      double gx = D(b2.x - b1.x), gy = D(b2.y - b1.y);
      double lam = -(b1.x.get_d() * gx + b1.y.get_d() * gy) / (gx * gx + gy * gy);
      if (lam <= 0.01 || lam >= 0.99) continue;
      ++case_b;
      double fx = b1.x.get_d() + lam * gx, fy = b1.y.get_d() + lam * gy, dn = std::hypot(fx, fy);
      if (dn - r <= 10 * delta) continue;
      double cs = t == 0 ? 1 : turn.cos().get_d(), sn = turn.sin().get_d();
      double ux = (cs * fx - sn * fy) / dn, uy = (sn * fx + cs * fy) / dn;
      for (auto [s, inside] : {std::pair{dn - r + delta, true}, std::pair{dn - r - delta, false}}) {
        Point2 q{Rational(a.x.get_d() - ux * s), Rational(a.y.get_d() - uy * s)};
        EXPECT_EQ(cut_contains(d.model, e, q, arc_at(e, turn)), inside) << e.name << " near " << s;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(case_b, 10);
}

// With every tolerance zero the cut is the nominal C-surface segment: a point
// is in it iff it is a - R b for some point a of l_a (type 1) or a - R b for
// some b of l_b (type 2), checked with the C-surface function F = 0 and the
// position along the edge.
TEST(Envelope, ZeroToleranceCutIsTheNominalPatch) {
  Task task = parse_task(default_task_text(), "default");
  task.uncertainty = Uncertainty{};
  for (StaticObject& o : task.statics) o.uncertainty = StaticUncertainty{};
  ContactModel model(task);
  Topology topo = topology(model);
  Envelopes env = envelopes(model, topo, Variant::CU, Rational(1, 1000000));
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> kd(0, 64);
  int on = 0, off = 0;
  for (const ContactEnvelope& e : env.contacts) {
    EXPECT_EQ(e.r, 0);
    EXPECT_EQ(e.tau, 0);
    const BasicContact& c = model.contacts()[static_cast<std::size_t>(e.contact)];
    const Polygon& A = model.task().statics[static_cast<std::size_t>(c.object)].vertices;
    const Polygon& B = model.task().moving.vertices;
    for (Rational t : {Rational(0), Rational(1, 5), Rational(-3, 11)}) {
      Turn turn = Turn::from_t(t);
      Rational k = frac(kd(rng), 64);
      Point2 p;
      if (c.type == ContactType::VertexOnEdge) {
        const Point2& a1 = A[static_cast<std::size_t>(c.fixed)];
        const Point2& a2 = A[static_cast<std::size_t>((c.fixed + 1) % static_cast<int>(A.size()))];
        Point2 rb = turn.apply(B[static_cast<std::size_t>(c.moving)]);
        p = {a1.x + k * (a2.x - a1.x) - rb.x, a1.y + k * (a2.y - a1.y) - rb.y};
      } else {
        const Point2& a = A[static_cast<std::size_t>(c.fixed)];
        const Point2& b1 = B[static_cast<std::size_t>(c.moving)];
        const Point2& b2 = B[static_cast<std::size_t>((c.moving + 1) % static_cast<int>(B.size()))];
        Point2 rb = turn.apply({b1.x + k * (b2.x - b1.x), b1.y + k * (b2.y - b1.y)});
        p = {a.x - rb.x, a.y - rb.y};
      }
      EXPECT_TRUE(cut_contains(model, e, p, arc_at(e, turn))) << e.name;
      ++on;
      // Off the patch: moved by a tiny amount along x and y (never both on it).
      Point2 q{p.x + Rational(1, 1000000), p.y + Rational(1, 1000000)};
      Rational F = evaluate(c.surface.exact, q.x, q.y, turn.cos(), turn.sin());
      EXPECT_EQ(cut_contains(model, e, q, arc_at(e, turn)), sign(F) == 0) << e.name;
      ++off;
    }
  }
  EXPECT_EQ(on, static_cast<int>(3 * env.contacts.size()));
  EXPECT_EQ(off, on);
}

// The extended orientation spans contain the nominal ones (4.30, 4.43): every
// nominal span end lies inside its extended span.
TEST(Envelope, ExtendedSpansContainTheNominalOnes) {
  const DefaultTask& d = default_task();
  int spans = 0;
  for (const ContactEnvelope& e : d.cu.contacts) {
    for (const EnvelopeSpan& s : e.spans) {
      EXPECT_TRUE(orientation_in_envelope(e, s.lo.nominal)) << e.name;
      EXPECT_TRUE(orientation_in_envelope(e, s.hi.nominal)) << e.name;
      EXPECT_GT(s.lo.extension.lo, 0);
      ++spans;
    }
    // CUr is a subset of CU: the same spans, smaller radius and arc.
    const ContactEnvelope& er = d.cur.contacts[static_cast<std::size_t>(e.contact)];
    EXPECT_LE(er.r, e.r);
    EXPECT_LE(er.tau, e.tau);
  }
  EXPECT_GT(spans, 60);
}

// Tightness (tests/support/envelope_reference.h): boundary points of every
// cut are realizable within r + slack, points 1e-6 mm further out are not.
// On every fixture in tests/envelope_containment_test.cpp; here the default
// task's, 6 points per contact.
TEST(Envelope, BoundaryPointsAreRealizable) {
  const DefaultTask& d = default_task();
  Tightness t = check_tightness(d.model, d.cu, 400, 23);
  EXPECT_EQ(t.checked, static_cast<int>(6 * d.cu.contacts.size()));
  EXPECT_EQ(t.inside_too_far, 0);
  EXPECT_EQ(t.outside_witness, 0);
}

TEST(Partition, AgreesWithMembershipAndNominalClass) {
  const DefaultTask& d = default_task();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> xs(-20, 220), ys(-20, 180), ph(-60, 60), small(-1, 1);
  int counts[3] = {0, 0, 0};
  for (int k = 0; k < 600; ++k) {
    Rational x = near(xs(rng), 64), y = near(ys(rng), 64);
    if (k % 3 == 0) x = 50 + near(small(rng), 1024), y = 25 + near(small(rng), 1024);
    Orientation phi = Orientation::from_t(near(std::tan(ph(rng) * std::numbers::pi / 360), 4096));
    if (k % 3 == 0) phi = Orientation::from_t(near(small(rng) / 200, 1 << 20));
    PartitionResult p = partition(d.model, d.cu, x, y, phi);
    ++counts[static_cast<int>(p.part)];
    Classification cl = classify<ExactPolicy>(d.model, x, y, phi);
    std::vector<int> members;
    for (const ContactEnvelope& e : d.cu.contacts)
      if (envelope_contains(d.model, e, x, y, phi)) members.push_back(e.contact);
    d.model.sort_by_name(members);
    EXPECT_EQ(p.contacts, members);
    if (cl.kind == ConfigClass::Contact) {
      EXPECT_EQ(p.part, Part::CcI);
    }
    if (p.part == Part::ClI) {
      EXPECT_EQ(cl.kind, ConfigClass::Free);
    }
    if (p.part == Part::CiI) {
      EXPECT_EQ(cl.kind, ConfigClass::Obstacle);
    }
    // Every contact occurring nominally is among the CU members.
    for (int c : cl.contacts)
      EXPECT_NE(std::find(members.begin(), members.end(), c), members.end());
  }
  EXPECT_GT(counts[0], 50);
  EXPECT_GT(counts[1], 50);
  EXPECT_GT(counts[2], 50);
}

TEST(Motion, AgreesWithMembershipAlongThePath) {
  const DefaultTask& d = default_task();
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> xs(5, 195), ys(5, 145), ph(-40, 40), dd(-8, 8);
  int fine = 0, gross = 0;
  std::uniform_real_distribution<double> close(-4, 4);
  for (int k = 0; k < 40; ++k) {
    Rational x1 = near(xs(rng), 16), y1 = near(ys(rng), 16);
    if (k % 4 < 2) x1 = near(50 + close(rng), 16), y1 = near(25 + close(rng), 16);
    Rational x2 = x1 + near(dd(rng), 16), y2 = y1 + near(dd(rng), 16);
    double p1 = ph(rng), p2 = (k % 2 == 0) ? p1 : p1 + dd(rng);
    Orientation o1 = Orientation::from_degrees(near(p1, 8)),
                o2 = Orientation::from_degrees(near(p2, 8));
    if (k % 2 == 0) o2 = o1;
    MotionResult m = motion(d.model, d.cu, x1, y1, o1, x2, y2, o2);
    // Points along the path (exact positions; orientations rounded to rational t).
    bool sampled_in = false;
    double a1 = 2 * std::atan(Rational(o1.u(), o1.w()).get_d()),
           a2 = 2 * std::atan(Rational(o2.u(), o2.w()).get_d());
    for (int j = 0; j <= 100 && !sampled_in; ++j) {
      Rational s = frac(j, 100);
      Orientation o =
          o1 == o2 ? o1 : Orientation::from_t(Rational(std::tan((a1 + (a2 - a1) * j / 100) / 2)));
      for (const ContactEnvelope& e : d.cu.contacts)
        sampled_in =
            sampled_in || envelope_contains(d.model, e, x1 + s * (x2 - x1), y1 + s * (y2 - y1), o);
    }
    if (sampled_in) {
      EXPECT_TRUE(m.fine) << k;
    }
    if (!m.fine) {
      EXPECT_FALSE(sampled_in) << k;
    }
    (m.fine ? fine : gross) += 1;
    EXPECT_TRUE(m.certified) << k;
  }
  EXPECT_GT(fine, 5);
  EXPECT_GT(gross, 5);
  // Known paths: the goal approached from above along the wall is fine; a
  // path in the open is gross.
  Orientation zero;
  EXPECT_TRUE(
      motion(d.model, d.cu, Rational(50), Rational(40), zero, Rational(50), Rational(25), zero)
          .fine);
  EXPECT_FALSE(
      motion(d.model, d.cu, Rational(120), Rational(100), zero, Rational(130), Rational(90), zero)
          .fine);
}

}  // namespace
}  // namespace fineplan
