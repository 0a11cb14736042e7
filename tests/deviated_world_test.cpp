// The model of reality of tests/support/deviated_world.h (STATES.md S3),
// checked against numbers recomputed without it:
// * every drawn deviation respects its bounds, exactly: each vertex offset and
//   the grasp translation by its squared norm against the squared bound, the
//   grasp rotation by tan(θ_g / 2) against a certified lower bound of
//   tan(eps_phi_g / 2) and by its certified angle in degrees; the bounds are
//   the library's compositions (uncertainty/position.h, 3.24-3.30), and a
//   fraction of the draws lie exactly on them (counted and printed);
// * the deviated task is the nominal geometry moved by those numbers (the
//   rotation recomputed from cos and sin), it passes kernel/task_validate.h's
//   refusals and its ContactModel names the same basic contacts in the same
//   order; the same seed draws the same world;
// * thesis Cor 5.3 (STATES.md S5) in deviated worlds: for every G-Nom
//   adjacency of the primary states of a deviated task's topology, one
//   contact set strictly contains the other;
// * Prop 5.1 under uncertainty (STATES.md S6): such an adjacency between two
//   contact sets of nominal primary states is a possible contiguity of the
//   nominal task: some states with those sets have realization pieces
//   (states/reaction.h) whose orientations meet. The pairs that G-Nom does
//   not join are counted as contiguous only under deviation.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cspace/contact_model.h"
#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "kernel/certified.h"
#include "kernel/task.h"
#include "kernel/task_validate.h"
#include "states/contiguity.h"
#include "states/observation.h"
#include "tests/support/deviated_world.h"
#include "tests/support/fixtures.h"
#include "tests/support/names.h"
#include "tests/support/rationals.h"
#include "uncertainty/position.h"
#include "uncertainty/swept_arc.h"

#if defined(__SANITIZE_ADDRESS__)
#define FINEPLAN_DEVIATED_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FINEPLAN_DEVIATED_SANITIZED 1
#endif
#endif

namespace fineplan {
namespace {

using namespace testing_support::point_ops;
using testing_support::deviated_task;
using testing_support::Deviation;
using testing_support::deviation_bounds;
using testing_support::deviation_string;
using testing_support::DeviationBounds;
using testing_support::draw_deviation;
using testing_support::Fixture;
using testing_support::nominal_deviation;
using testing_support::ParamName;
using testing_support::pow10_inv;
using testing_support::Sampler;
using testing_support::with_tolerances;

#ifdef FINEPLAN_DEVIATED_SANITIZED
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

// An explicit seed per fixture and check, from their names.
unsigned long seed_of(const std::string& name, unsigned long salt) {
  unsigned long h = 20260401 + salt;
  for (char ch : name) h = h * 31 + static_cast<unsigned char>(ch);
  return h;
}

// Half the worlds turn the part in the gripper by the bound, either way (as
// tests/envelope_containment_test.cpp draws them).
Deviation draw(const Task& task, const DeviationBounds& b, Sampler& s) {
  return draw_deviation(task, b, s, s.chance(2) ? 0 : (s.chance(2) ? 1 : -1));
}

// The small fixtures (no "Long/" ones), each with tolerances.
std::vector<Fixture> small_fixtures() {
  return testing_support::split_long(testing_support::fixtures(), false);
}

// ---------------------------------------------------------------------------
// Bounds.

struct BoundCounts {
  long worlds = 0;
  long static_offsets = 0, static_on_bound = 0;
  long moving_offsets = 0, moving_on_bound = 0;
  long translations = 0, translations_on_bound = 0;
  long rotations = 0, rotations_at_bound = 0;  // within 1e-9 of it (the bound is irrational)
  long rotations_zero = 0;
};

class Deviations : public ::testing::TestWithParam<Fixture> {};

TEST_P(Deviations, RespectTheirBounds) {
  const Fixture& f = GetParam();
  const Task task = with_tolerances(load_task(f.task.string()));
  const DeviationBounds b = deviation_bounds(task);

  // The bounds against the library's compositions (3.24 / 3.25, 3.8, 3.29,
  // 3.30, 3.10, 3.11).
  const PositionUncertainty pu = position_uncertainty(task, Variant::CU);
  ASSERT_EQ(b.eps_a.size(), pu.statics.size());
  for (std::size_t o = 0; o < pu.statics.size(); ++o)
    EXPECT_EQ(b.eps_a[o], pu.statics[o].eps_a) << task.statics[o].name;
  EXPECT_EQ(b.eps_v, pu.moving.eps_v);
  EXPECT_EQ(b.eps_pg, pu.moving.eps_pg);
  EXPECT_EQ(b.eps_pr, pu.moving.eps_pr);
  EXPECT_EQ(b.eps_phi_g_deg, pu.moving.eps_phi_g.degrees);
  EXPECT_EQ(b.eps_phi_r_deg, pu.moving.eps_phi_r.degrees);
  ASSERT_GT(b.eps_phi_g_deg, 0);

  // A certified lower bound of tan(eps_phi_g / 2): |t| <= it proves the
  // rotation is at most eps_phi_g.
  const Rational tan_lo = tan_half_degrees_bounds(b.eps_phi_g_deg).lo;
  const Rational near_bound = tan_lo * (1 - pow10_inv(9));
  const Rational deg_slack = pow10_inv(20);

  const long n_worlds = kSanitized ? 100 : 1000;
  Sampler s(seed_of(f.name, 1));
  BoundCounts n;
  for (long k = 0; k < n_worlds; ++k) {
    const Deviation d = draw(task, b, s);
    ++n.worlds;
    ASSERT_EQ(d.static_offsets.size(), task.statics.size());
    for (std::size_t o = 0; o < task.statics.size(); ++o) {
      ASSERT_EQ(d.static_offsets[o].size(), task.statics[o].vertices.size());
      const Rational bound2 = pu.statics[o].eps_a * pu.statics[o].eps_a;
      for (const Point2& v : d.static_offsets[o]) {
        ++n.static_offsets;
        const Rational l2 = norm2(v);
        EXPECT_LE(l2, bound2) << f.name << ": static offset of " << task.statics[o].name;
        if (l2 == bound2) ++n.static_on_bound;
      }
    }
    ASSERT_EQ(d.moving_offsets.size(), task.moving.vertices.size());
    const Rational v2 = pu.moving.eps_v * pu.moving.eps_v;
    for (const Point2& v : d.moving_offsets) {
      ++n.moving_offsets;
      const Rational l2 = norm2(v);
      EXPECT_LE(l2, v2) << f.name << ": moving offset";
      if (l2 == v2) ++n.moving_on_bound;
    }
    ++n.translations;
    const Rational pg2 = pu.moving.eps_pg * pu.moving.eps_pg;
    EXPECT_LE(norm2(d.grasp_translation), pg2) << f.name << ": grasp translation";
    if (norm2(d.grasp_translation) == pg2) ++n.translations_on_bound;

    ++n.rotations;
    ASSERT_NE(sign(d.grasp.w), 0);
    const Rational t = d.grasp.u / d.grasp.w;
    const Rational abs_t = sign(t) < 0 ? Rational(-t) : t;
    EXPECT_LE(abs_t, tan_lo) << f.name << ": grasp rotation t = " << to_string(t);
    const RationalBounds deg = degrees_bounds(d.grasp, deg_slack);
    EXPECT_LE(deg.hi, b.eps_phi_g_deg) << f.name << ": grasp rotation t = " << to_string(t);
    EXPECT_GE(deg.lo, -b.eps_phi_g_deg) << f.name << ": grasp rotation t = " << to_string(t);
    if (abs_t >= near_bound) ++n.rotations_at_bound;
    if (sign(t) == 0) ++n.rotations_zero;
    if (d.grasp_turn != 0) {
      EXPECT_GE(abs_t, near_bound) << f.name << ": grasp_turn " << d.grasp_turn;
      EXPECT_EQ(sign(t), d.grasp_turn);
    }
  }
  // Some draws exactly on each bound, and some inside it.
  EXPECT_GT(n.static_on_bound, 0);
  EXPECT_LT(n.static_on_bound, n.static_offsets);
  EXPECT_GT(n.moving_on_bound, 0);
  EXPECT_LT(n.moving_on_bound, n.moving_offsets);
  EXPECT_GT(n.translations_on_bound, 0);
  EXPECT_LT(n.translations_on_bound, n.translations);
  EXPECT_GT(n.rotations_at_bound, 0);
  EXPECT_LT(n.rotations_at_bound, n.rotations);
  EXPECT_GT(n.rotations_zero, 0);
  RecordProperty("static_on_bound", static_cast<int>(n.static_on_bound));
  RecordProperty("moving_on_bound", static_cast<int>(n.moving_on_bound));
  RecordProperty("translations_on_bound", static_cast<int>(n.translations_on_bound));
  RecordProperty("rotations_at_bound", static_cast<int>(n.rotations_at_bound));
  std::cout << "[ bounds   ] " << f.name << ": " << n.worlds << " worlds; on the bound: static "
            << n.static_on_bound << " / " << n.static_offsets << ", moving " << n.moving_on_bound
            << " / " << n.moving_offsets << ", grasp translation " << n.translations_on_bound
            << " / " << n.translations << ", grasp rotation (within 1e-9) " << n.rotations_at_bound
            << " / " << n.rotations << " (zero " << n.rotations_zero << ")\n";
}

// ---------------------------------------------------------------------------
// The deviated task.

// The real part vertex R(θ)(b + δ_v) + δ_pg with cos and sin from (u : w)
// (not Turn::apply).
Point2 turned(const Turn& g, const Point2& v) {
  const Rational n2 = g.u * g.u + g.w * g.w;
  const Rational c = (g.w * g.w - g.u * g.u) / n2, s = 2 * g.u * g.w / n2;
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

// Do two static objects of the task touch (closed edges that meet)?
bool statics_touch(const Task& task) {
  for (std::size_t i = 0; i < task.statics.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const Polygon& p = task.statics[i].vertices;
      const Polygon& q = task.statics[j].vertices;
      for (int a = 0; a < static_cast<int>(p.size()); ++a)
        for (int c = 0; c < static_cast<int>(q.size()); ++c)
          if (segments_meet(at(p, a), at(p, a + 1), at(q, c), at(q, c + 1))) return true;
    }
  return false;
}

TEST_P(Deviations, MakeAValidTaskWithTheSameContacts) {
  const Fixture& f = GetParam();
  const Task task = with_tolerances(load_task(f.task.string()));
  const DeviationBounds b = deviation_bounds(task);
  const ContactModel nominal(task);
  std::vector<std::string> names;
  for (const BasicContact& c : nominal.contacts()) names.push_back(c.name);

  // No deviation: the nominal task.
  {
    const Task same = deviated_task(task, nominal_deviation(task));
    for (std::size_t o = 0; o < task.statics.size(); ++o)
      EXPECT_EQ(same.statics[o].vertices, task.statics[o].vertices);
    EXPECT_EQ(same.moving.vertices, task.moving.vertices);
  }

  const bool touching = statics_touch(task);
  const long n_worlds = kSanitized ? 10 : 50;
  Sampler s(seed_of(f.name, 2));
  long valid = 0, overlapping = 0, refused = 0, moved = 0;
  for (long k = 0; k < n_worlds; ++k) {
    const Deviation d = draw(task, b, s);
    const Task real = deviated_task(task, d);
    // The geometry, recomputed.
    ASSERT_EQ(real.statics.size(), task.statics.size());
    bool differs = false;
    for (std::size_t o = 0; o < task.statics.size(); ++o) {
      ASSERT_EQ(real.statics[o].vertices.size(), task.statics[o].vertices.size());
      EXPECT_EQ(real.statics[o].name, task.statics[o].name);
      for (std::size_t i = 0; i < task.statics[o].vertices.size(); ++i) {
        const Point2& a = task.statics[o].vertices[i];
        EXPECT_EQ(real.statics[o].vertices[i], add(a, d.static_offsets[o][i]));
        differs = differs || !(real.statics[o].vertices[i] == a);
      }
    }
    ASSERT_EQ(real.moving.vertices.size(), task.moving.vertices.size());
    for (std::size_t i = 0; i < task.moving.vertices.size(); ++i) {
      const Point2 want = add(turned(d.grasp, add(task.moving.vertices[i], d.moving_offsets[i])),
                              d.grasp_translation);
      EXPECT_EQ(real.moving.vertices[i], want);
      differs = differs || !(real.moving.vertices[i] == task.moving.vertices[i]);
    }
    if (differs) ++moved;
    EXPECT_EQ(real.orientation_window.has_value(), task.orientation_window.has_value());
    EXPECT_EQ(real.friction, task.friction);
    EXPECT_EQ(real.rho, task.rho);

    // kernel/task_validate.h: polygons simple and counter-clockwise, names,
    // tolerances against the (deviated) edges, static objects apart. The
    // model moves each static vertex on its own (3.24), so static objects
    // that touch nominally overlap in some deviated worlds: a world that
    // cannot exist, counted, not a failure, and its contact model is still
    // checked (the containment test draws such worlds too).
    try {
      validate(real, SourceMap{});
      ++valid;
    } catch (const TaskError& e) {
      const bool overlap = e.problem().find("overlaps static object") != std::string::npos;
      if (overlap && touching) {
        ++overlapping;
      } else {
        ++refused;
        ADD_FAILURE() << f.name << ": the deviated task is refused: " << e.what() << "\n"
                      << deviation_string(task, d);
        continue;
      }
    }
    const ContactModel model(real);
    ASSERT_EQ(model.contacts().size(), names.size());
    for (std::size_t c = 0; c < names.size(); ++c)
      EXPECT_EQ(model.contacts()[c].name, names[c]) << f.name;
  }
  EXPECT_GT(moved, n_worlds / 2);

  // The same seed draws the same worlds; another seed others.
  Sampler s1(seed_of(f.name, 3)), s2(seed_of(f.name, 3)), s3(seed_of(f.name, 4));
  int same = 0, other = 0;
  for (int k = 0; k < 5; ++k) {
    const Task t1 = deviated_task(task, draw(task, b, s1));
    const Task t2 = deviated_task(task, draw(task, b, s2));
    const Task t3 = deviated_task(task, draw(task, b, s3));
    bool eq12 = t1.moving.vertices == t2.moving.vertices,
         eq13 = t1.moving.vertices == t3.moving.vertices;
    for (std::size_t o = 0; o < task.statics.size(); ++o) {
      eq12 = eq12 && t1.statics[o].vertices == t2.statics[o].vertices;
      eq13 = eq13 && t1.statics[o].vertices == t3.statics[o].vertices;
    }
    if (eq12) ++same;
    if (!eq13) ++other;
  }
  EXPECT_EQ(same, 5);
  EXPECT_GT(other, 0);
  EXPECT_EQ(refused, 0);
  RecordProperty("valid", static_cast<int>(valid));
  RecordProperty("overlapping_statics", static_cast<int>(overlapping));
  std::cout << "[ task     ] " << f.name << ": " << n_worlds << " worlds, " << moved << " moved, "
            << valid << " valid, " << overlapping << " with overlapping static objects"
            << (touching ? " (they touch nominally)" : "") << ", " << refused
            << " refused otherwise; every model names the same " << names.size() << " contacts\n";
}

INSTANTIATE_TEST_SUITE_P(Corpus, Deviations, ::testing::ValuesIn(small_fixtures()), ParamName());

// ---------------------------------------------------------------------------
// Cor 5.3 (STATES.md S5) in deviated worlds.

// Three small fixtures given tolerances and the one with its own uncertainty
// block (the default task), under the sanitizers the two smallest.
std::vector<Fixture> cor53_fixtures() {
  std::vector<Fixture> out;
  const std::vector<std::string> names =
      kSanitized ? std::vector<std::string>{"flush_rational", "phi_180"}
                 : std::vector<std::string>{"flush_rational", "phi_180", "vertex_on_vertex",
                                            "block_corner"};
  for (const std::string& n : names) out.push_back({n, testing_support::fixture_path(n)});
  return out;
}

class DeviatedTopology : public ::testing::TestWithParam<Fixture> {};

TEST_P(DeviatedTopology, AdjacentStatesHaveNestedContactSets) {
  const Fixture& f = GetParam();
  const Task task = with_tolerances(load_task(f.task.string()));
  const DeviationBounds b = deviation_bounds(task);
  std::set<std::vector<int>> nominal_sets;
  // Prop 5.1: the nominal states by sorted contact set, their realization
  // pieces, and the pairs of sets G-Nom joins.
  std::map<std::vector<int>, std::vector<int>> nominal_states;
  std::vector<std::vector<StatePiece>> pieces;
  std::set<std::pair<std::vector<int>, std::vector<int>>> nominal_edges;
  std::set<std::pair<std::vector<int>, std::vector<int>>> listed;  // possible_contiguity
  {
    const ContactModel model(task);
    const Topology topo = topology(model);
    const StateModel sm(model, topo);
    for (const PrimaryState& st : topo.states.states) {
      std::vector<int> c = st.contacts;
      std::sort(c.begin(), c.end());
      nominal_sets.insert(c);
      nominal_states[c].push_back(st.id);
      pieces.push_back(realization_pieces(topo, sm.cur(), st.id));
    }
    for (const Contiguity& pc : possible_contiguity(sm)) {
      std::vector<int> a = topo.states.states[static_cast<std::size_t>(pc.lower)].contacts;
      std::vector<int> c = topo.states.states[static_cast<std::size_t>(pc.upper)].contacts;
      std::sort(a.begin(), a.end());
      std::sort(c.begin(), c.end());
      listed.insert({a, c});
    }
    for (auto [ia, ib] : topo.states.graph.edges()) {
      std::vector<int> a = topo.states.states[static_cast<std::size_t>(ia)].contacts;
      std::vector<int> c = topo.states.states[static_cast<std::size_t>(ib)].contacts;
      std::sort(a.begin(), a.end());
      std::sort(c.begin(), c.end());
      if (a.size() > c.size()) std::swap(a, c);
      nominal_edges.insert({a, c});
    }
  }
  auto possibly_contiguous = [&](const std::vector<int>& a, const std::vector<int>& c) {
    for (int i : nominal_states.at(a))
      for (int j : nominal_states.at(c))
        for (const StatePiece& p : pieces[static_cast<std::size_t>(i)])
          for (const StatePiece& q : pieces[static_cast<std::size_t>(j)])
            if (ranges_overlap(p.range, q.range)) return true;
    return false;
  };
  long contiguity_checked = 0, contiguity_deviation_only = 0;

  // World 0 is the nominal one. A deviated world's topology takes 1-2.5 s
  // (release) where the nominal one takes 0.02-0.2 s: its critical
  // orientations are three to four times as many, most of them irrational
  // (the coordinates' size does not matter: the same worlds rounded to 1e-9
  // take as long).
  const int n_worlds = kSanitized ? 2 : 3;
  Sampler s(seed_of(f.name, 5));
  long states = 0, edges = 0, nested = 0, deviation_only = 0;
  std::ostringstream world_seconds, world_events;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < n_worlds; ++k) {
    const Deviation d = k == 0 ? nominal_deviation(task) : draw(task, b, s);
    const Task real = deviated_task(task, d);
    const auto w0 = std::chrono::steady_clock::now();
    const ContactModel model(real);
    const Topology topo = topology(model);
    world_seconds << (k > 0 ? ", " : "")
                  << std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    const PrimaryStates& ps = topo.states;
    world_events << (k > 0 ? ", " : "") << topo.sweep.events.size();
    states += static_cast<long>(ps.states.size());
    for (const PrimaryState& st : ps.states) {
      std::vector<int> c = st.contacts;
      std::sort(c.begin(), c.end());
      if (!nominal_sets.count(c)) ++deviation_only;
    }
    EXPECT_GT(ps.graph.num_edges(), 0u) << f.name << " world " << k;
    for (auto [ia, ib] : ps.graph.edges()) {
      ++edges;
      std::vector<int> a = ps.states[static_cast<std::size_t>(ia)].contacts;
      std::vector<int> c = ps.states[static_cast<std::size_t>(ib)].contacts;
      std::sort(a.begin(), a.end());
      std::sort(c.begin(), c.end());
      if (a.size() > c.size()) std::swap(a, c);  // c: the larger set
      const bool ok = a.size() < c.size() && std::includes(c.begin(), c.end(), a.begin(), a.end());
      if (ok) {
        ++nested;
        if (nominal_sets.count(a) && nominal_sets.count(c)) {
          ++contiguity_checked;
          if (!nominal_edges.count({a, c})) ++contiguity_deviation_only;
          EXPECT_TRUE(possibly_contiguous(a, c))
              << f.name << " world " << k << ": adjacent "
              << testing::PrintToString(testing_support::contact_names(model, a)) << " ~ "
              << testing::PrintToString(testing_support::contact_names(model, c))
              << " but no realization pieces of those sets meet (Prop 5.1, S6)\n"
              << deviation_string(task, d);
          EXPECT_TRUE(listed.count({a, c}))
              << f.name << " world " << k << ": adjacent "
              << testing::PrintToString(testing_support::contact_names(model, a)) << " ~ "
              << testing::PrintToString(testing_support::contact_names(model, c))
              << " is not listed by possible_contiguity\n"
              << deviation_string(task, d);
        }
        continue;
      }
      const auto& sa = ps.states[static_cast<std::size_t>(ia)];
      const auto& sb = ps.states[static_cast<std::size_t>(ib)];
      ADD_FAILURE() << f.name << " world " << k << ": G-Nom edge " << ia << " ~ " << ib
                    << " without strictly nested contact sets: "
                    << testing::PrintToString(testing_support::contact_names(model, sa.contacts))
                    << " (dim " << sa.dim << ") ~ "
                    << testing::PrintToString(testing_support::contact_names(model, sb.contacts))
                    << " (dim " << sb.dim << ")\n"
                    << deviation_string(task, d);
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(nested, edges);
  EXPECT_GT(edges, 0);
  RecordProperty("worlds", n_worlds);
  RecordProperty("gnom_edges", static_cast<int>(edges));
  RecordProperty("nested", static_cast<int>(nested));
  RecordProperty("contiguity_checked", static_cast<int>(contiguity_checked));
  RecordProperty("contiguity_deviation_only", static_cast<int>(contiguity_deviation_only));
  std::cout << "[ cor 5.3  ] " << f.name << ": " << n_worlds << " worlds (the nominal one first; "
            << world_events.str() << " critical orientations), " << states << " primary states ("
            << deviation_only << " with a contact set no nominal state has), " << edges
            << " G-Nom edges, " << nested << " strictly nested; " << contiguity_checked
            << " between nominal contact sets possibly contiguous (" << contiguity_deviation_only
            << " not joined by the nominal G-Nom: contiguous only under deviation); " << seconds
            << " s (topologies " << world_seconds.str() << " s)\n";
}

INSTANTIATE_TEST_SUITE_P(Corpus, DeviatedTopology, ::testing::ValuesIn(cor53_fixtures()),
                         ParamName());

}  // namespace
}  // namespace fineplan
