// The position envelopes CU and CUr (uncertainty/envelope.h, thesis chapter 4)
// against a model of reality built from the thesis's chapter 3, independently
// of the envelope code: every static vertex within eps_a of its nominal place,
// every part vertex within eps_v, the part displaced in the gripper by a
// rotation of at most eps_phi_g and a translation of at most eps_pg, the robot
// observed within eps_pr and eps_phi_r of its real pose (exactly, for CUr).
// Deviations are exact rationals (rational rotations, certified against the
// bounds), drawn with explicit seeds, a fraction of them exactly on the bound.
//
// A draw puts the real part in a basic contact (the real vertex on the real
// edge, or the real edge on the real vertex, k along it, the ends included) at
// a real orientation drawn over the contact's nominal orientation spans and, as
// often, near their ends (where the orientation extension 4.30 / 4.43
// decides; there, in a part of the draws, the grasp and observation rotations
// are both at their bounds in the direction that carries the observation
// beyond the end). The real task is classified exactly; when the contact
// really occurs, the observed configuration must lie in the contact's envelope:
// a real contact outside it is a miss, and there must be none. Membership is
// decided first; the real classification is run for every non-member, for one
// member in 50 and for one in 10 of the members observed in an orientation
// extension (to show that the draws are real contacts, and how deep into the
// extensions real contacts reach). Blocks of 16 draws share a contact and a
// world (the real model is the costly part); 10^5 draws per fixture, fewer
// when they take more than 60 s (the count is printed and recorded).
//
// The check can fail: envelopes built with the tolerances halved miss draws of
// the full tolerances. A directed case builds one miss by hand (a span end
// made by an edge next to l_a or l_b). With every tolerance zero, the envelope
// is the C-surface patch itself: nominal contacts are inside, points off the
// C-surface outside. Tightness on the same fixtures: points of every cut's
// boundary are realizable within r + slack, and points 1e-6 mm beyond it are
// not (tests/support/envelope_reference.h).
//
// The model of reality (the deviations, their bounds, the real task and the
// real contact positions) is tests/support/deviated_world.h.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cspace/classify.h"
#include "cspace/contact_model.h"
#include "cspace/policy.h"
#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "kernel/certified.h"
#include "kernel/orientation.h"
#include "kernel/task.h"
#include "tests/support/deviated_world.h"
#include "tests/support/envelope_reference.h"
#include "tests/support/fixtures.h"
#include "tests/support/rationals.h"
#include "uncertainty/envelope.h"
#include "uncertainty/position.h"
#include "uncertainty/swept_arc.h"

#if defined(__SANITIZE_ADDRESS__)
#define FINEPLAN_ENVELOPE_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FINEPLAN_ENVELOPE_SANITIZED 1
#endif
#endif

namespace fineplan {
namespace {

using namespace testing_support::point_ops;
using testing_support::contact_position;
using testing_support::deviated_task;
using testing_support::Deviation;
using testing_support::deviation_bounds;
using testing_support::DeviationBounds;
using testing_support::draw_deviation;
using testing_support::Fixture;
using testing_support::frac;
using testing_support::ParamName;
using testing_support::polygon_string;
using testing_support::q;
using testing_support::really_occurs;
using testing_support::Sampler;
using testing_support::scaled_tolerances;
using testing_support::tan_half_below;
using testing_support::with_tolerances;
using testing_support::zero_tolerances;

#ifdef FINEPLAN_ENVELOPE_SANITIZED
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

// Draws per fixture, over all its contacts, and the time they may take (s;
// fewer draws when they do not fit, the number is reported; no limit under
// the sanitizers).
constexpr long kDraws = kSanitized ? 2000 : 100000;
constexpr double kSeconds = kSanitized ? 0 : 60;

// ---------------------------------------------------------------------------
// Orientations (the deviations, the real task and the real contacts are in
// tests/support/deviated_world.h).

Orientation orientation_of(const Turn& t) {
  if (sign(t.w) == 0) return Orientation::infinity();
  return Orientation::from_t(t.u / t.w);
}

// A short rational within `eps` of x.
Rational near(double x, double eps) {
  return simplest_rational(Rational(x - eps), Rational(x + eps));
}

// A rational orientation near the angle a (radians), any a.
Orientation orientation_near(double a) {
  a = std::remainder(a, 2 * std::numbers::pi);
  const double c = std::cos(a / 2), s = std::sin(a / 2);
  if (std::abs(c) < 1e-12) return Orientation::infinity();
  Turn t{near(s, 1e-11), near(c, 1e-11)};
  if (sign(t.w) == 0) return Orientation::infinity();
  return orientation_of(t);
}

// Counter-clockwise extent from `from` to `to` in [0, 2 pi).
double extent(const Turn& from, const Turn& to) {
  double e = to.radians() - from.radians();
  while (e < 0) e += 2 * std::numbers::pi;
  while (e >= 2 * std::numbers::pi) e -= 2 * std::numbers::pi;
  return e;
}

bool in_window(const Task& task, const Orientation& phi) {
  if (!task.orientation_window) return true;
  const auto& w = *task.orientation_window;
  return w[0] <= phi && phi <= w[1];
}

// ---------------------------------------------------------------------------
// Orientation draws.

// A real orientation for a draw on the contact's envelope: half uniformly over
// the spans (widened by twice their extensions), half near an end of a span
// (from twice its extension inside to 1.5 times beyond; one in four exactly at
// the end). `end_sign` is +1 near a hi end, -1 near a lo end, 0 otherwise.
Orientation draw_orientation(const Task& task, const ContactEnvelope& env, Sampler& s,
                             int& end_sign) {
  end_sign = 0;
  if (env.spans.empty()) {
    if (task.orientation_window) {
      const double lo = Turn::of((*task.orientation_window)[0]).radians();
      const double hi = Turn::of((*task.orientation_window)[1]).radians();
      return orientation_near(s.uniform(lo, hi));
    }
    return orientation_near(s.uniform(-std::numbers::pi, std::numbers::pi));
  }
  const EnvelopeSpan& span =
      env.spans[static_cast<std::size_t>(s.below(static_cast<long>(env.spans.size())))];
  if (span.whole) return orientation_near(s.uniform(-std::numbers::pi, std::numbers::pi));
  const double x_lo = span.lo.extension.hi.get_d(), x_hi = span.hi.extension.hi.get_d();
  const double lo = span.lo.nominal.radians();
  if (s.chance(2)) {
    const double width = extent(span.lo.nominal, span.hi.nominal);
    return orientation_near(lo - 2 * x_lo + s.uniform(0, width + 2 * x_lo + 2 * x_hi));
  }
  const bool hi_end = s.chance(2);
  end_sign = hi_end ? 1 : -1;
  const SpanEnd& end = hi_end ? span.hi : span.lo;
  if (s.chance(4)) return orientation_of(end.nominal);
  const double x = end.extension.hi.get_d();
  return orientation_near(end.nominal.radians() + end_sign * s.uniform(-2 * x, 1.5 * x));
}

// How far (radians, double) phi lies outside the contact's extended spans: 0
// when inside one.
double orientation_excess(const ContactEnvelope& env, const Turn& phi) {
  if (orientation_in_envelope(env, phi)) return 0;
  double best = 2 * std::numbers::pi;
  for (const EnvelopeSpan& s : env.spans) {
    best = std::min(best, extent(phi, s.extended.from));
    best = std::min(best, extent(s.extended.to, phi));
  }
  return best;
}

// How deep phi lies in the orientation extension (double): 0 inside a nominal
// span, else the least (angle beyond an end) / (that end's extension).
double extension_depth(const ContactEnvelope& env, const Turn& phi) {
  double best = -1;
  for (const EnvelopeSpan& s : env.spans) {
    if (s.whole || extent(s.lo.nominal, phi) <= extent(s.lo.nominal, s.hi.nominal)) return 0;
    const double lo = s.lo.extension.hi.get_d(), hi = s.hi.extension.hi.get_d();
    const double below = lo > 0 ? extent(phi, s.lo.nominal) / lo : 1e9;
    const double above = hi > 0 ? extent(s.hi.nominal, phi) / hi : 1e9;
    const double d = std::min(below, above);
    if (best < 0 || d < best) best = d;
  }
  return std::max(best, 0.0);
}

// For a miss report: arcsin(2 eps / l) (radians, double) of the edges at the
// contact: the static edges at both ends of l_a (type 1) or at a (type 2),
// the moving edges at b (type 1) or at both ends of l_b (type 2).
std::string normal_bounds_line(const Task& task, const DeviationBounds& b, const BasicContact& c) {
  const std::size_t o = static_cast<std::size_t>(c.object);
  const Polygon& A = task.statics[o].vertices;
  const Polygon& B = task.moving.vertices;
  auto bound = [](const Polygon& poly, int e, const Rational& eps) {
    const double l = std::sqrt(norm2(sub(at(poly, e + 1), at(poly, e))).get_d());
    const double x = 2 * eps.get_d() / l;
    return x < 1 ? std::asin(x) : std::numbers::pi;
  };
  const auto na = static_cast<int>(A.size()), nb = static_cast<int>(B.size());
  auto mod = [](int i, int n) { return ((i % n) + n) % n; };
  std::ostringstream m;
  m << "  normal bounds arcsin(2 eps / l) (rad) of the edges at the contact: static";
  const bool t1 = c.type == ContactType::VertexOnEdge;
  for (int e : t1 ? std::vector<int>{c.fixed - 1, c.fixed, c.fixed + 1}
                  : std::vector<int>{c.fixed - 1, c.fixed})
    m << " e" << mod(e, na) << " " << bound(A, e, b.eps_a[o]);
  m << "; moving";
  for (int e : t1 ? std::vector<int>{c.moving - 1, c.moving}
                  : std::vector<int>{c.moving - 1, c.moving, c.moving + 1})
    m << " e" << mod(e, nb) << " " << bound(B, e, b.eps_v);
  m << "\n";
  return m.str();
}

// ---------------------------------------------------------------------------
// One fixture.

struct Prepared {
  Task task;  // nominal, with tolerances
  std::unique_ptr<ContactModel> model;
  Topology topo;
  Envelopes cu, cur;
  double topology_seconds = 0, envelope_seconds = 0;
};

Prepared prepare(const Task& nominal) {
  Prepared s;
  s.task = nominal;
  s.model = std::make_unique<ContactModel>(nominal);
  const auto t0 = std::chrono::steady_clock::now();
  s.topo = topology(*s.model);
  const auto t1 = std::chrono::steady_clock::now();
  const Rational slack = default_envelope_slack(nominal);
  s.cu = envelopes(*s.model, s.topo, Variant::CU, slack);
  s.cur = envelopes(*s.model, s.topo, Variant::CUr, slack);
  const auto t2 = std::chrono::steady_clock::now();
  s.topology_seconds = std::chrono::duration<double>(t1 - t0).count();
  s.envelope_seconds = std::chrono::duration<double>(t2 - t1).count();
  return s;
}

struct Counts {
  long draws = 0;             // configurations checked (inside the window)
  long outside_window = 0;    // real orientations outside the window (skipped)
  long members = 0;           // observed configuration in the envelope
  long nonmember_checks = 0;  // non-members classified on the real task
  long misses = 0;            // ... that are real contacts
  long member_checks = 0;     // sampled members classified on the real task
  long member_real = 0;       // ... that are real contacts
  // Members observed beyond the nominal spans (in the orientation extension),
  // one in 10 classified: how many are real contacts, and how deep into the
  // extension a real one reaches (beyond / extension, at most 1).
  long extension_members = 0, extension_checks = 0, extension_real = 0;
  double deepest = 0;
  std::vector<std::string> reports;  // the first misses, reproducible
};

// Draws against the envelopes `cu` / `cur` (built from `env_model`): reality
// from `task`'s tolerances (the full ones), contacts of `task`'s geometry.
// Round robin over the contacts, at most `total` draws and, when `seconds` >
// 0, as many as fit in that time (the count is reported).
Counts run_draws(const Task& task, const ContactModel& env_model, const Envelopes& cu,
                 const Envelopes& cur, long total, double seconds, unsigned long seed,
                 int member_check_every) {
  Counts n;
  Sampler s(seed);
  const DeviationBounds b = deviation_bounds(task);
  const auto& contacts = env_model.contacts();
  const auto n_contacts = static_cast<long>(contacts.size());
  const auto start = std::chrono::steady_clock::now();
  // Blocks of kBlock draws share one contact and one world (the real model,
  // built when first needed, is the costly part of a classification).
  constexpr long kBlock = 16;
  Deviation w;
  Task real_task;
  std::optional<ContactModel> real_model;
  for (long d = 0; d < total; ++d) {
    if (seconds > 0 && d % 64 == 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > seconds)
      break;
    const auto ci = static_cast<std::size_t>((d / kBlock) % n_contacts);
    const BasicContact& c = contacts[ci];
    const int contact = static_cast<int>(ci);
    if (d % kBlock == 0) {
      // Half the worlds turn the part in the gripper by the bound, either way.
      real_model.reset();
      w = draw_deviation(task, b, s, s.chance(2) ? 0 : (s.chance(2) ? 1 : -1));
      real_task = deviated_task(task, w);
    }
    auto real_contact = [&](const Point2& p, const Orientation& phi) {
      if (!real_model) real_model.emplace(real_task);
      return really_occurs(*real_model, c, contact, p, phi);
    };
    const bool exact_observation = d % 3 == 2;  // CUr: the observation is exact
    const ContactEnvelope& env = (exact_observation ? cur : cu).contacts[ci];
    int end_sign = 0;
    const Orientation phi_r = draw_orientation(task, env, s, end_sign);
    // Near an end, when the world turns the part at the bound the way that
    // carries the observation beyond it (-end_sign), the observation error
    // is at the bound too (+end_sign).
    const int coherent = end_sign != 0 && w.grasp_turn == -end_sign ? end_sign : 0;
    if (!in_window(task, phi_r)) {
      ++n.outside_window;
      continue;
    }
    ++n.draws;
    const Turn r = Turn::of(phi_r);
    const Rational k = s.unit();
    const Point2 p_r = contact_position(c, real_task, r, k);
    Point2 p_o = p_r;
    Orientation phi_o = phi_r;
    Rational t_r(0);
    if (!exact_observation) {
      p_o = add(p_r, s.in_disc(b.eps_pr));
      t_r = coherent != 0 ? Rational(coherent * s.t_max(b.eps_phi_r_deg))
                          : s.within_degrees(b.eps_phi_r_deg);
      phi_o = orientation_of(r.turned(t_r));
    }
    const bool member = envelope_contains(env_model, env, p_o.x, p_o.y, phi_o);
    if (member) {
      ++n.members;
      // Members are classified as samples: one in member_check_every, and
      // one in 10 of those observed in an orientation extension.
      const double depth = extension_depth(env, Turn::of(phi_o));
      if (depth > 0 ? ++n.extension_members % 10 != 0 : n.members % member_check_every != 0)
        continue;
      const bool real = real_contact(p_r, phi_r);
      ++n.member_checks;
      if (real) ++n.member_real;
      if (depth > 0) {
        ++n.extension_checks;
        if (real) ++n.extension_real;
        if (real) n.deepest = std::max(n.deepest, depth);
      }
      continue;
    }
    const bool real = real_contact(p_r, phi_r);
    ++n.nonmember_checks;
    if (!real) continue;
    ++n.misses;
    if (n.reports.size() < 5) {
      const Turn o = Turn::of(phi_o);
      const bool orient = orientation_in_envelope(env, o);
      std::ostringstream m;
      m << "MISS " << c.name << " (" << (exact_observation ? "CUr" : "CU") << ", seed " << seed
        << ")\n  real:     x = " << to_string(p_r.x) << ", y = " << to_string(p_r.y)
        << ", t = " << phi_r.t_string() << " (" << phi_r.degrees_decimal(12)
        << " deg), k = " << to_string(k) << "\n  observed: x = " << to_string(p_o.x)
        << ", y = " << to_string(p_o.y) << ", t = " << phi_o.t_string() << " ("
        << phi_o.degrees_decimal(12)
        << " deg)\n  observed orientation in the extended spans: " << (orient ? "yes" : "no")
        << "; outside them by " << orientation_excess(env, o) << " rad; position in CUl(phi_o): "
        << (cut_contains(env_model, env, p_o, arc_at(env, o)) ? "yes" : "no") << "\n";
      for (const EnvelopeSpan& sp : env.spans)
        m << "  span (state " << sp.state << "): nominal [" << sp.lo.nominal.radians() << ", "
          << sp.hi.nominal.radians() << "] rad, extensions " << sp.lo.extension.hi.get_d() << " / "
          << sp.hi.extension.hi.get_d() << " rad, extended [" << sp.extended.from.radians() << ", "
          << sp.extended.to.radians() << "]; lo terms: " << sp.lo.terms[1] << ", " << sp.lo.terms[2]
          << "; hi terms: " << sp.hi.terms[1] << ", " << sp.hi.terms[2] << "\n";
      for (std::size_t o = 0; o < real_task.statics.size(); ++o)
        m << "  real static " << task.statics[o].name << ": "
          << polygon_string(real_task.statics[o].vertices) << "\n";
      m << "  real part (gripper frame): " << polygon_string(real_task.moving.vertices) << "\n"
        << normal_bounds_line(task, b, c);
      n.reports.push_back(m.str());
    }
  }
  return n;
}

// ---------------------------------------------------------------------------
// With every tolerance zero the envelope is the closed C-surface patch.

struct ZeroCounts {
  long contacts = 0, inside = 0, off = 0, off_outside = 0;
  std::vector<std::string> failures;
};

ZeroCounts zero_tolerance_check(const Task& nominal, const Topology& topo, long wanted,
                                unsigned long seed) {
  ZeroCounts n;
  const Task zero = zero_tolerances(nominal);
  const ContactModel model(zero);
  const Envelopes env = envelopes(model, topo, Variant::CU, default_envelope_slack(zero));
  std::vector<int> with_spans;
  for (const ContactEnvelope& e : env.contacts)
    if (!e.spans.empty()) with_spans.push_back(e.contact);
  if (with_spans.empty()) return n;
  Sampler s(seed);
  const Polygon& B = zero.moving.vertices;
  for (long attempt = 0; attempt < 50 * wanted && n.contacts < wanted; ++attempt) {
    const int ci =
        with_spans[static_cast<std::size_t>(s.below(static_cast<long>(with_spans.size())))];
    const BasicContact& c = model.contacts()[static_cast<std::size_t>(ci)];
    const ContactEnvelope& e = env.contacts[static_cast<std::size_t>(ci)];
    const EnvelopeSpan& span =
        e.spans[static_cast<std::size_t>(s.below(static_cast<long>(e.spans.size())))];
    Orientation phi;
    if (span.whole) {
      phi = orientation_near(s.uniform(-std::numbers::pi, std::numbers::pi));
    } else if (s.chance(4)) {
      phi = orientation_of(s.chance(2) ? span.lo.nominal : span.hi.nominal);
    } else {
      phi = orientation_near(span.lo.nominal.radians() +
                             s.uniform(0, extent(span.lo.nominal, span.hi.nominal)));
    }
    if (!in_window(zero, phi)) continue;
    const Turn r = Turn::of(phi);
    const Rational k = s.unit();
    const Point2 p = contact_position(c, zero, r, k);
    const Classification cl = classify<ExactPolicy>(model, p.x, p.y, phi);
    if (cl.kind != ConfigClass::Contact ||
        std::find(cl.contacts.begin(), cl.contacts.end(), ci) == cl.contacts.end())
      continue;
    ++n.contacts;
    const bool in = envelope_contains(model, e, p.x, p.y, phi);
    if (in) ++n.inside;
    if (!in && n.failures.size() < 5)
      n.failures.push_back("nominal contact outside its zero-tolerance envelope: " + c.name +
                           " at x = " + to_string(p.x) + ", y = " + to_string(p.y) +
                           ", t = " + phi.t_string());
    // A point off the contact's C-surface at the same orientation: moved along
    // the normal of the contact line (the static edge for type 1, the turned
    // moving edge for type 2) by a nonzero rational.
    const Polygon& A = zero.statics[static_cast<std::size_t>(c.object)].vertices;
    Point2 dir = c.type == ContactType::VertexOnEdge
                     ? sub(at(A, c.fixed + 1), at(A, c.fixed))
                     : r.apply(sub(at(B, c.moving + 1), at(B, c.moving)));
    Rational m = frac(s.below(2000) + 1, 1000) / 100;
    if (s.chance(2)) m = -m;
    const Point2 off = add(p, scale(m, Point2{-dir.y, dir.x}));
    // F != 0, checked directly: the vertex off the edge's line, or the static
    // vertex off the turned edge's line.
    const Rational f = c.type == ContactType::VertexOnEdge
                           ? cross(dir, sub(add(off, r.apply(at(B, c.moving))), at(A, c.fixed)))
                           : cross(dir, sub(at(A, c.fixed), add(off, r.apply(at(B, c.moving)))));
    if (sign(f) == 0) continue;
    ++n.off;
    const bool off_in = envelope_contains(model, e, off.x, off.y, phi);
    if (!off_in) ++n.off_outside;
    if (off_in && n.failures.size() < 5)
      n.failures.push_back("point off the C-surface inside the zero-tolerance envelope: " + c.name +
                           " at x = " + to_string(off.x) + ", y = " + to_string(off.y) +
                           ", t = " + phi.t_string());
  }
  return n;
}

// ---------------------------------------------------------------------------
// The tests.

std::vector<Fixture> containment_fixtures() {
  std::vector<Fixture> out = testing_support::fixtures();
  if (kSanitized) {
    // Ten to thirty times slower under the sanitizers: the three smallest.
    std::erase_if(out, [](const Fixture& f) {
      return f.name != "flush_rational" && f.name != "vertex_on_vertex" && f.name != "phi_180";
    });
  }
  return out;
}

// An explicit seed per fixture, from its name.
unsigned long seed_of(const std::string& name) {
  unsigned long h = 20260301;
  for (char ch : name) h = h * 31 + static_cast<unsigned char>(ch);
  return h;
}

class Containment : public ::testing::TestWithParam<Fixture> {};

// One case per fixture (one topology): the draws of reality against CU and
// CUr, then the zero-tolerance check on the same topology.
TEST_P(Containment, RealContactsLieInTheirEnvelopes) {
  const Fixture& f = GetParam();
  const Task nominal = with_tolerances(load_task(f.task.string()));
  const Prepared setup = prepare(nominal);
  ASSERT_EQ(setup.cu.contacts.size(), setup.model->contacts().size());

  const auto t0 = std::chrono::steady_clock::now();
  const Counts n =
      run_draws(nominal, *setup.model, setup.cu, setup.cur, kDraws, kSeconds, seed_of(f.name), 50);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const std::string& r : n.reports) ADD_FAILURE() << r;
  EXPECT_EQ(n.misses, 0) << f.name << ": real contacts outside their envelopes";
  EXPECT_GT(n.draws, 0);
  EXPECT_GT(n.member_real, 0) << "no sampled member is a real contact";

  // Tightness (tests/support/envelope_reference.h): boundary points of every
  // cut realizable within r + slack, points 1e-6 mm further out not.
  double reach = 10;
  for (const StaticObject& o : nominal.statics)
    for (const Point2& v : o.vertices)
      reach = std::max(reach, std::hypot(v.x.get_d(), v.y.get_d()));
  for (const Point2& v : nominal.moving.vertices)
    reach = std::max(reach, std::hypot(v.x.get_d(), v.y.get_d()));
  const testing_support::Tightness tight = testing_support::check_tightness(
      *setup.model, setup.cu, 8 * reach, seed_of(f.name) + 1, kSanitized ? 1 : 3);
  EXPECT_GT(tight.checked, static_cast<int>(setup.cu.contacts.size()));
  EXPECT_EQ(tight.inside_too_far, 0) << f.name << ": boundary points without a witness";
  EXPECT_EQ(tight.outside_witness, 0) << f.name << ": points beyond the boundary with a witness";
  RecordProperty("tightness_points", tight.checked);

  const ZeroCounts z = zero_tolerance_check(nominal, setup.topo, kSanitized ? 200 : 2000, 20260302);
  for (const std::string& r : z.failures) ADD_FAILURE() << r;
  EXPECT_GT(z.contacts, 0);
  EXPECT_EQ(z.inside, z.contacts);
  EXPECT_EQ(z.off_outside, z.off);

  RecordProperty("contacts", static_cast<int>(setup.model->contacts().size()));
  RecordProperty("draws", static_cast<int>(n.draws));
  RecordProperty("members", static_cast<int>(n.members));
  RecordProperty("nonmember_checks", static_cast<int>(n.nonmember_checks));
  RecordProperty("misses", static_cast<int>(n.misses));
  RecordProperty("member_checks", static_cast<int>(n.member_checks));
  RecordProperty("member_real_contacts", static_cast<int>(n.member_real));
  RecordProperty("extension_members", static_cast<int>(n.extension_members));
  RecordProperty("extension_checks", static_cast<int>(n.extension_checks));
  RecordProperty("extension_real_contacts", static_cast<int>(n.extension_real));
  RecordProperty("deepest_in_extension", std::to_string(n.deepest));
  RecordProperty("zero_tolerance_contacts", static_cast<int>(z.contacts));
  RecordProperty("seconds", std::to_string(seconds));
  std::cout << f.name << ": " << setup.model->contacts().size() << " contacts, " << n.draws
            << " draws (" << n.outside_window << " outside the window skipped), " << n.members
            << " members, " << n.nonmember_checks << " non-members classified, " << n.misses
            << " misses; " << n.member_checks << " sampled members classified, " << n.member_real
            << " real contacts; " << n.extension_members
            << " members in the orientation extensions, " << n.extension_checks
            << " of them classified, " << n.extension_real << " real contacts (deepest "
            << n.deepest << " of the extension); draws " << seconds << " s (topology "
            << setup.topology_seconds << " s, envelopes " << setup.envelope_seconds
            << " s); zero tolerance: " << z.contacts << " contacts inside " << z.inside << ", "
            << z.off << " off-surface points outside " << z.off_outside
            << "; tightness: " << tight.checked << " boundary points\n";
}

INSTANTIATE_TEST_SUITE_P(Corpus, Containment,
                         ::testing::ValuesIn(testing_support::split_long(containment_fixtures(),
                                                                         false)),
                         ParamName());
INSTANTIATE_TEST_SUITE_P(Long, Containment,
                         ::testing::ValuesIn(testing_support::split_long(containment_fixtures(),
                                                                         true)),
                         ParamName());

// The check can fail: envelopes built with every tolerance halved miss real
// contacts of the full tolerances (default task).
TEST(Containment, HalvedTolerancesMiss) {
  const Task full = parse_task(default_task_text(), "default");
  const Task half = scaled_tolerances(full, Rational(1, 2), Rational(1, 2));
  const ContactModel model(half);
  const Topology topo = topology(model);
  const Rational slack = default_envelope_slack(half);
  const Envelopes cu = envelopes(model, topo, Variant::CU, slack);
  const Envelopes cur = envelopes(model, topo, Variant::CUr, slack);
  const Counts n = run_draws(full, model, cu, cur, kSanitized ? 500 : 5000, 0, 20260303, 50);
  EXPECT_GT(n.misses, 0);
  RecordProperty("draws", static_cast<int>(n.draws));
  RecordProperty("misses", static_cast<int>(n.misses));
  std::cout << "halved tolerances: " << n.draws << " draws, " << n.members << " members, "
            << n.nonmember_checks << " non-members classified, " << n.misses << " misses\n";
}

// A directed case of the orientation extension at a span end that an edge
// next to l_a (type 1) or l_b (type 2) makes, on the default task. The
// block's vertex b3 sits on the floor's end a2 = (200, 0) with its left face
// e3 (50 mm) against the short face e1 (50 mm): contact v3/corner.e2 at k = 0
// (l_a = e2, 200 mm) and e2/corner.v2 at k = 1 (l_b = e2 of the block,
// 100 mm). Their spans end at phi = 0, where e3 is flush with e1; past it the
// block turns into e1. Reality, every deviation within its bound: e1 leans by
// moving a1 by -eps_a and a2 by +eps_a in x (arcsin(0.3 / 50) = 0.006 rad), the
// block's face e3 leans by moving b3 by -eps_v and b0 by +eps_v (0.002 rad),
// the part is turned in the gripper by +eps_phi_g and the robot's orientation
// is observed -eps_phi_r off: the block really touches a2 at a real orientation
// of -0.0105 rad, observed at -0.0114 rad. The lo ends' extensions are
// eps_phi_r + eps_phi_g + a static term + a moving term; with only l_a's and
// l_b's own bounds they were 0.0095 rad for v3/corner.e2 (static: 4.32 for
// e0/corner.v1, 0.004, not e1's 0.006) and 0.0105 rad for e2/corner.v2
// (moving: l_b's 0.001, not e3's 0.002), and this case missed; the
// neighbouring edges' bounds are in the terms now (decision 0010).
TEST(Containment, SpanEndAtAnAdjacentShortEdge) {
  const Task t = parse_task(default_task_text(), "default");
  const ContactModel model(t);
  const Topology topo = topology(model);
  const Envelopes cu = envelopes(model, topo, Variant::CU, default_envelope_slack(t));
  const DeviationBounds bounds = deviation_bounds(t);
  ASSERT_EQ(bounds.eps_a[0], q("0.15"));
  ASSERT_EQ(bounds.eps_v, q("0.05"));
  Deviation w = testing_support::nominal_deviation(t);
  w.static_offsets[0][1] = {-bounds.eps_a[0], q("0")};  // a1 = (199.85, -50)
  w.static_offsets[0][2] = {bounds.eps_a[0], q("0")};   // a2 = (200.15, 0)
  w.moving_offsets[3] = {-bounds.eps_v, q("0")};        // b3 = (-50.05, 25)
  w.moving_offsets[0] = {bounds.eps_v, q("0")};         // b0 = (-49.95, -25)
  w.grasp = Turn::from_t(tan_half_below(bounds.eps_phi_g_deg));
  const Task real_task = deviated_task(t, w);
  ASSERT_EQ(real_task.statics[0].vertices[1], (Point2{q("199.85"), q("-50")}));
  ASSERT_EQ(real_task.statics[0].vertices[2], (Point2{q("200.15"), q("0")}));
  const ContactModel real(real_task);
  const Orientation phi_r = Orientation::from_t(frac(-7457, 1417948));
  const Turn r = Turn::of(phi_r);
  const Orientation phi_o = orientation_of(r.turned(-tan_half_below(bounds.eps_phi_r_deg)));
  for (const auto& [name, k] : {std::pair<const char*, int>{"v3/corner.e2", 0},
                                std::pair<const char*, int>{"e2/corner.v2", 1}}) {
    const std::optional<int> c = model.find(name);
    ASSERT_TRUE(c.has_value()) << name;
    const BasicContact& contact = model.contacts()[static_cast<std::size_t>(*c)];
    const Point2 p = contact_position(contact, real_task, r, k);
    ASSERT_TRUE(really_occurs(real, contact, *c, p, phi_r)) << name;
    const ContactEnvelope& env = cu.contacts[static_cast<std::size_t>(*c)];
    EXPECT_TRUE(envelope_contains(model, env, p.x, p.y, phi_o))
        << "real contact " << name << " at x = " << to_string(p.x) << ", y = " << to_string(p.y)
        << ", t = " << phi_r.t_string() << " (" << r.radians()
        << " rad), observed at t = " << phi_o.t_string() << " (" << Turn::of(phi_o).radians()
        << " rad), outside CU: the observed orientation is outside the extended spans by "
        << orientation_excess(env, Turn::of(phi_o)) << " rad\n"
        << normal_bounds_line(t, bounds, contact);
  }
}

}  // namespace
}  // namespace fineplan
