// The propositions of thesis chapter 5 on the computed domains (STATES.md S3,
// S10, S11, S14; A13-A15), on every small fixture given tolerances and the
// three S1 fixtures (tests/data/states/, their own tolerances):
//
// 1. Cor 5.5 (L2676): a primary state of order < 3 has a contiguous state
//    (a G-Nom neighbour) with a strictly larger contact set of higher order.
//    Exceptions, reported and documented: states whose orientation span
//    reaches an end of the task's orientation window (their superset state
//    lies beyond it, A15), and states of a dimension below 3 - Ord, where
//    redundant contacts make a point or a curve of lower order: a straight
//    vertex of the part on a straight vertex of a static object, both edges
//    flush (collinear_edges: six contacts of order 2 at one configuration,
//    whose neighbours all have fewer contacts). The corollary's proof takes
//    a state of order k to be a manifold of dimension 3 - k.
// 2. Prop 5.1 on the nominal task: every G-Nom edge is a possibly
//    contiguous pair (states/contiguity.h) marked nominal, and every listed
//    pair is nested with meeting pieces.
//    Prop 5.4 (L2678) on the realization pieces: for contiguous states with
//    Ord(E_i) > Ord(E_j), every orientation piece of DR_i lies in a piece of
//    DR_j (DR(E) = the pieces' orientations × ∩_{h in CB} CUr_h, so with
//    CB_i ⊋ CB_j the pieces decide the inclusion; A13: closed sets, no
//    interior).
// 3. Deviated worlds (tests/support/deviated_world.h, state_draws.h): a real
//    configuration c of a real contact set CB that a nominal primary state
//    has, in a world drawn within the task's bounds, checked against the
//    envelopes directly (not through StateModel):
//    - Prop 5.2 (L2632): c is in CUr_h for every h in CB, and in DR(E) of a
//      state E with that contact set (a realization piece holds its
//      orientation);
//    - Prop 5.4 pointwise: c in DR(E) ⇒ c in DR(E') for every contiguous E'
//      of lower order;
//    - Prop 5.5 (L2774): an observation of c (robot errors inside eps_pr,
//      eps_phi_r) is in CU_h for every h in CB, and in DC(E)
//      (StateModel::config_observable);
//    - Prop 5.6 (L2791): that observation is in DC(E') for every contiguous
//      E' of lower order;
//    - decision 0025 (release build): c lies in the box (states/piece_boxes.h) of an operator
//      sub-piece of E that holds its orientation.
//    Zero failures; the draws, the real contact configurations and how many
//    deviations fell on their bounds are reported.
// Prop 5.3 is checked in topology_test (AdjacentStatesHaveDifferentOrders),
// Cor 5.3 and Prop 5.1's possible contiguity in deviated_world_test
// (DeviatedTopology).
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "cspace/classify.h"
#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "kernel/task_validate.h"
#include "states/contiguity.h"
#include "states/observation.h"
#include "states/operators.h"
#include "states/piece_boxes.h"
#include "tests/support/deviated_world.h"
#include "tests/support/fixtures.h"
#include "tests/support/names.h"
#include "tests/support/sanitized.h"
#include "tests/support/state_draws.h"

namespace fineplan {
namespace {

using testing_support::Fixture;
using testing_support::ParamName;
using testing_support::Sampler;

#ifdef FINEPLAN_SANITIZED
constexpr int kWorlds = 3, kDrawsPerWorld = 40;
#else
constexpr int kWorlds = 10, kDrawsPerWorld = 120;
#endif

std::string names(const ContactModel& model, const std::vector<int>& ids) {
  return testing::PrintToString(testing_support::contact_names(model, ids));
}

// a ⊊ b for contact sets ordered alike (by name).
bool strictly_inside(const ContactModel& model, const std::vector<int>& a,
                     const std::vector<int>& b) {
  return a.size() < b.size() &&
         std::includes(b.begin(), b.end(), a.begin(), a.end(), [&](int x, int y) {
           return model.contacts()[static_cast<std::size_t>(x)].name <
                  model.contacts()[static_cast<std::size_t>(y)].name;
         });
}

bool range_inside(const TurnRange& inner, const TurnRange& outer) {
  if (outer.whole) return true;
  if (inner.whole) return false;
  return turn_in(outer, inner.from) && turn_in(outer, inner.to);
}

bool piece_holds(const std::vector<StatePiece>& pieces, const Turn& t) {
  return std::any_of(pieces.begin(), pieces.end(),
                     [&](const StatePiece& p) { return turn_in(p.range, t); });
}

struct Built {
  Task task;
  std::unique_ptr<ContactModel> model;
  std::unique_ptr<Topology> topo;
  std::unique_ptr<StateModel> states;
  std::vector<std::vector<StatePiece>> pieces;  // realization pieces by state id
};

Built build(const Fixture& f) {
  Built b;
  b.task = testing_support::with_tolerances(load_task(f.task.string()));
  b.model = std::make_unique<ContactModel>(b.task);
  b.topo = std::make_unique<Topology>(topology(*b.model));
  b.states = std::make_unique<StateModel>(*b.model, *b.topo);
  for (const PrimaryState& s : b.topo->states.states)
    b.pieces.push_back(realization_pieces(*b.topo, b.states->cur(), s.id));
  return b;
}

// The contiguous states of lower order (G-Nom neighbours with a strictly
// smaller contact set) of state `id`.
std::vector<int> lower_neighbours(const Built& b, int id) {
  const PrimaryStates& ps = b.topo->states;
  std::vector<int> out;
  for (int n : ps.graph.neighbours(id))
    if (strictly_inside(*b.model, ps.states[static_cast<std::size_t>(n)].contacts,
                        ps.states[static_cast<std::size_t>(id)].contacts))
      out.push_back(n);
  return out;
}

class Propositions : public ::testing::TestWithParam<Fixture> {};

// Cor 5.5 and Prop 5.4 on the realization pieces.
TEST_P(Propositions, Corollary55AndProposition54OnThePieces) {
  const Built b = build(GetParam());
  const PrimaryStates& ps = b.topo->states;
  ASSERT_FALSE(ps.states.empty());
  const auto& window = b.task.orientation_window;
  int lower = 0, at_window = 0, degenerate = 0, pairs = 0;
  for (const PrimaryState& s : ps.states) {
    if (s.order >= 3) continue;
    ++lower;
    bool has_upper = false;
    for (int n : ps.graph.neighbours(s.id)) {
      const PrimaryState& t = ps.states[static_cast<std::size_t>(n)];
      has_upper =
          has_upper || (strictly_inside(*b.model, s.contacts, t.contacts) && t.order > s.order);
    }
    if (has_upper) continue;
    const bool reaches_end =
        window &&
        ((!s.lo_from_minus_infinity && compare(s.lo, OrientationValue::of((*window)[0])) == 0) ||
         compare(s.hi, OrientationValue::of((*window)[1])) == 0);
    if (reaches_end) {
      ++at_window;
      continue;
    }
    if (s.dim < 3 - s.order) {  // lower-dimensional than its order: redundant contacts
      ++degenerate;
      continue;
    }
    ADD_FAILURE() << GetParam().name << ": state " << s.id << " " << names(*b.model, s.contacts)
                  << " of order " << s.order
                  << " has no contiguous state of higher order with a larger contact set";
  }
  for (auto [ia, ib] : ps.graph.edges()) {
    const PrimaryState* hi = &ps.states[static_cast<std::size_t>(ia)];
    const PrimaryState* lo = &ps.states[static_cast<std::size_t>(ib)];
    if (hi->order < lo->order) std::swap(hi, lo);
    if (hi->order == lo->order) continue;  // vertex on vertex (topology_test)
    ++pairs;
    const auto& pieces_lo = b.pieces[static_cast<std::size_t>(lo->id)];
    for (const StatePiece& p : b.pieces[static_cast<std::size_t>(hi->id)]) {
      const bool inside = std::any_of(pieces_lo.begin(), pieces_lo.end(), [&](const StatePiece& q) {
        return range_inside(p.range, q.range);
      });
      EXPECT_TRUE(inside) << GetParam().name << ": a piece (cell " << p.cell << ", event "
                          << p.event << ") of DR " << names(*b.model, hi->contacts)
                          << " is in no piece of DR " << names(*b.model, lo->contacts);
    }
  }
  // Prop 5.1 on the nominal task (states/contiguity.h): every G-Nom edge is a
  // possibly contiguous pair marked nominal, and every listed pair is nested
  // with realization pieces that meet (checked here again, by range).
  std::set<std::pair<int, int>> listed, listed_nominal;
  for (const Contiguity& c : possible_contiguity(*b.states)) {
    listed.insert({c.lower, c.upper});
    if (c.nominal) listed_nominal.insert({c.lower, c.upper});
    const PrimaryState& lo = ps.states[static_cast<std::size_t>(c.lower)];
    const PrimaryState& up = ps.states[static_cast<std::size_t>(c.upper)];
    EXPECT_TRUE(strictly_inside(*b.model, lo.contacts, up.contacts));
    bool meet = false;
    for (const StatePiece& p : b.pieces[static_cast<std::size_t>(c.lower)])
      for (const StatePiece& q : b.pieces[static_cast<std::size_t>(c.upper)])
        meet = meet || turn_in(q.range, p.range.from) || turn_in(p.range, q.range.from);
    EXPECT_TRUE(meet) << c.lower << "-" << c.upper;
  }
  long gnom = 0;
  for (auto [ia, ib] : ps.graph.edges()) {
    const PrimaryState& x = ps.states[static_cast<std::size_t>(ia)];
    const PrimaryState& y = ps.states[static_cast<std::size_t>(ib)];
    const std::pair<int, int> key = strictly_inside(*b.model, x.contacts, y.contacts)
                                        ? std::pair<int, int>{x.id, y.id}
                                        : std::pair<int, int>{y.id, x.id};
    ++gnom;
    EXPECT_TRUE(listed_nominal.count(key))
        << GetParam().name << ": G-Nom edge " << key.first << "-" << key.second
        << " is not a nominal possibly contiguous pair";
  }
  EXPECT_EQ(static_cast<long>(listed_nominal.size()), gnom);
  RecordProperty("contiguous_only_under_deviation",
                 static_cast<int>(listed.size() - listed_nominal.size()));
  RecordProperty("states_below_order_3", lower);
  RecordProperty("at_window_end", at_window);
  RecordProperty("lower_dimensional", degenerate);
  RecordProperty("contiguous_pairs", pairs);
  std::cout << "[ props    ] " << GetParam().name << ": " << lower << " states of order < 3, "
            << at_window
            << " without a superset state because their span reaches the window's end (Cor 5.5's "
               "exception), "
            << degenerate << " of a dimension below 3 - order (the other exception), " << pairs
            << " contiguous pairs of different order checked for DR_i ⊆ DR_j\n";
  EXPECT_GT(pairs, 0);
}

struct Counts {
  long draws = 0, real_contacts = 0, checked = 0, complementary = 0, lower = 0, observed = 0;
  long grasp_at_bound = 0, offsets = 0, offsets_on_bound = 0;  // of the valid worlds
  long boxed = 0;  // held by an operator sub-piece's box (decision 0025)
};

// Props 5.2, 5.4, 5.5 and 5.6 at real configurations of deviated worlds.
TEST_P(Propositions, DeviatedWorldsSatisfyPropositions52To56) {
  const Built b = build(GetParam());
  const Task& task = b.task;
  const ContactModel& model = *b.model;
  const PrimaryStates& ps = b.topo->states;
  const StateModel& states = *b.states;
#ifndef FINEPLAN_SANITIZED  // the box check runs in the release build only (minutes under ASan)
  const OperatorModel ops(model, *b.topo, states.cur());
  const std::vector<std::vector<std::optional<ConfigBox>>> boxes =
      piece_boxes(model, states.cur(), ops);
#endif
  std::map<std::vector<int>, std::vector<int>> by_set;  // contact set -> states
  for (const PrimaryState& s : ps.states) by_set[s.contacts].push_back(s.id);
  const auto bounds = testing_support::deviation_bounds(task);
  const Rational reach =
      testing_support::tan_half_below(bounds.eps_phi_g_deg + bounds.eps_phi_r_deg + 1);
  Sampler s(std::hash<std::string>{}(GetParam().name) ^ 0x5e52ULL);
  Counts n;
  int valid_worlds = 0;
  // Until kWorlds valid worlds (touching_statics draws few: its objects touch).
  for (int attempt = 0; valid_worlds < kWorlds && attempt < 30 * kWorlds; ++attempt) {
    const auto dev = draw_deviation(task, bounds, s, s.chance(2) ? 0 : (s.chance(2) ? 1 : -1));
    const Task real_task = deviated_task(task, dev);
    try {  // deviated static objects that overlap are not a valid world
      validate(real_task, SourceMap{});
    } catch (const TaskError&) {
      continue;
    }
    ++valid_worlds;
    n.grasp_at_bound += dev.grasp_turn != 0 ? 1 : 0;
    for (std::size_t o = 0; o < dev.static_offsets.size(); ++o)
      for (const Point2& v : dev.static_offsets[o]) {
        ++n.offsets;
        n.offsets_on_bound += v.x * v.x + v.y * v.y == bounds.eps_a[o] * bounds.eps_a[o] ? 1 : 0;
      }
    const ContactModel real(real_task);
    for (int k = 0; k < kDrawsPerWorld; ++k) {
      const auto d = testing_support::draw_real(*b.topo, task, real, real_task, s, reach);
      if (!d) continue;
      ++n.draws;
      if (d->real.kind != ConfigClass::Contact) continue;
      ++n.real_contacts;
      const std::vector<int>& cb = d->real.contacts;
      const auto found = by_set.find(cb);
      if (found == by_set.end()) {
        ++n.complementary;
        continue;
      }
      ++n.checked;
      const Turn r = Turn::of(d->phi);
      auto where = [&] {
        return GetParam().name + ": real contacts " + names(model, cb) + " at (" + to_string(d->x) +
               ", " + to_string(d->y) + ", t=" + d->phi.t_string() + ")\n" +
               testing_support::deviation_string(task, dev);
      };
      // Prop 5.2: DR ⊆ ∩ CUr.
      for (int h : cb)
        EXPECT_TRUE(envelope_contains(model, states.cur().contacts[static_cast<std::size_t>(h)],
                                      d->x, d->y, d->phi))
            << "Prop 5.2: not in CUr of " << model.contacts()[static_cast<std::size_t>(h)].name
            << "; " << where();
      std::vector<int> holding;  // the states with that contact set whose pieces hold phi
      for (int id : found->second)
        if (piece_holds(b.pieces[static_cast<std::size_t>(id)], r)) holding.push_back(id);
      EXPECT_FALSE(holding.empty()) << "Prop 5.2: in no realization piece; " << where();
#ifndef FINEPLAN_SANITIZED
      // Decision 0025: an operator sub-piece of such a state holds phi, and
      // its box holds (x, y, rho phi).
      {
        const RationalBounds half = atan2_bounds(r.u, r.w, Rational(1, 1000000000));
        const Rational q_lo = model.task().rho * half.lo * 2, q_hi = model.task().rho * half.hi * 2;
        bool boxed = false;
        for (int id : found->second) {
          const std::vector<OperatorPiece>& sub = ops.state(id).pieces;
          for (std::size_t j = 0; j < sub.size() && !boxed; ++j) {
            const std::optional<ConfigBox>& bx = boxes[static_cast<std::size_t>(id)][j];
            boxed = bx && turn_in(sub[j].range, r) && bx->lo[0] <= d->x && d->x <= bx->hi[0] &&
                    bx->lo[1] <= d->y && d->y <= bx->hi[1] && bx->lo[2] <= q_hi &&
                    q_lo <= bx->hi[2];
          }
        }
        n.boxed += boxed ? 1 : 0;
        EXPECT_TRUE(boxed) << "decision 0025: in no operator sub-piece's box; " << where();
      }
#endif
      // Prop 5.4: in DR of every contiguous state of lower order.
      for (int id : holding)
        for (int lo : lower_neighbours(b, id)) {
          ++n.lower;
          const auto& lo_state = ps.states[static_cast<std::size_t>(lo)];
          EXPECT_TRUE(piece_holds(b.pieces[static_cast<std::size_t>(lo)], r))
              << "Prop 5.4: in DR of " << id << " but in no piece of DR of " << lo << " "
              << names(model, lo_state.contacts) << "; " << where();
          for (int h : lo_state.contacts)
            EXPECT_TRUE(envelope_contains(model, states.cur().contacts[static_cast<std::size_t>(h)],
                                          d->x, d->y, d->phi))
                << "Prop 5.4: not in CUr of " << model.contacts()[static_cast<std::size_t>(h)].name
                << "; " << where();
        }
      // An observation of c: the robot's errors inside eps_pr and eps_phi_r.
      const Point2 dp = s.in_disc(bounds.eps_pr);
      const Orientation phi_o =
          testing_support::orientation_of(r.turned(s.within_degrees(bounds.eps_phi_r_deg)));
      if (!testing_support::in_window(task, phi_o)) continue;
      ++n.observed;
      const Rational xo = d->x + dp.x, yo = d->y + dp.y;
      // Prop 5.5: DC ⊆ ∩ CU, and the observation is in DC.
      for (int h : cb)
        EXPECT_TRUE(envelope_contains(model, states.cu().contacts[static_cast<std::size_t>(h)], xo,
                                      yo, phi_o))
            << "Prop 5.5: observation not in CU of "
            << model.contacts()[static_cast<std::size_t>(h)].name << "; " << where();
      bool in_dc = false;
      for (int id : found->second) in_dc = in_dc || states.config_observable(id, xo, yo, phi_o);
      EXPECT_TRUE(in_dc) << "Prop 5.5: observation in no DC; " << where();
      // Prop 5.6: in DC of every contiguous state of lower order.
      for (int id : found->second)
        for (int lo : lower_neighbours(b, id))
          EXPECT_TRUE(states.config_observable(lo, xo, yo, phi_o))
              << "Prop 5.6: observation not in DC of " << lo << " "
              << names(model, ps.states[static_cast<std::size_t>(lo)].contacts) << "; " << where();
    }
  }
  RecordProperty("worlds", valid_worlds);
  RecordProperty("draws", static_cast<int>(n.draws));
  RecordProperty("real_contacts", static_cast<int>(n.real_contacts));
  RecordProperty("checked", static_cast<int>(n.checked));
  RecordProperty("complementary", static_cast<int>(n.complementary));
  std::cout << "[ props    ] " << GetParam().name << ": " << valid_worlds << " valid worlds, "
            << n.draws << " draws, " << n.real_contacts << " real contacts, " << n.checked
            << " of a primary contact set checked (" << n.boxed << " in a sub-piece's box, "
            << n.lower << " contiguous lower states, " << n.observed << " observations), "
            << n.complementary
            << " of a contact set no primary state has; on the bounds: " << n.grasp_at_bound
            << " grasp rotations, " << n.offsets_on_bound << " of " << n.offsets
            << " static vertex offsets\n";
  EXPECT_GT(n.checked, 0);
}

std::vector<Fixture> proposition_fixtures() {
  std::vector<Fixture> all = testing_support::split_long(testing_support::fixtures(), false);
  for (const Fixture& f : testing_support::s1_fixtures()) all.push_back(f);
#ifdef FINEPLAN_SANITIZED
  std::erase_if(all, [](const Fixture& f) { return f.name != "block_corner"; });
#endif
  return all;
}
INSTANTIATE_TEST_SUITE_P(Corpus, Propositions, ::testing::ValuesIn(proposition_fixtures()),
                         ParamName());

}  // namespace
}  // namespace fineplan
