// The planner on the default task (planner/final_states.h, plan.h, verify.h,
// io/plan_output.h):
//   - the final states are the states whose contact set contains the goal's,
//     found again by brute force over every state; goals that are free, that
//     leave the configuration free (fig. 6.4) or that are missing are refused;
//   - DG-Nom's arcs are possibly contiguous pairs (states/contiguity.h) and
//     their "nominal" flag is G-Nom's adjacency;
//   - the default task has no complete plan with the thesis's operator sets
//     (docs/decisions/0019): every node and every triangle of the sphere is
//     blocked, checked again triangle by triangle from the states' labels, and
//     the reason the search gives for each node is true;
//   - the nodes are the maximal cliques of configuration-confusability
//     (observation_nodes, Bron-Kerbosch), checked against verify's brute
//     force over the subsets of every state's neighbours: each candidate set
//     lies in a node, each node is a clique no state extends, and without any
//     one node some candidate set lies in no other;
//   - verify: the plan file's claims survive the JSON round trip; a node
//     claim (on nodes of one state: with the confusable pairs no node has a
//     usable triangle) is rejected for each kind of false claim (direction
//     outside its triangle, margin too large, an outcome left out, a state
//     that may stick, successors it does not have, wrong goal nodes, the
//     approach's travel or first states), and a plan without every node is
//     rejected for the candidate set it misses.
// Under the sanitizers: depth 1 and no confusable pairs (nodes of one state),
// the same assertions. Each test builds only what it needs (ctest runs every
// test in a process of its own): the plan and verify share one test.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cspace/topology.h"
#include "io/plan_output.h"
#include "io/task_yaml.h"
#include "planner/final_states.h"
#include "planner/plan.h"
#include "planner/verify.h"
#include "states/contiguity.h"
#include "tests/support/sanitized.h"

namespace fineplan {
namespace {

using Index = std::size_t;

#ifdef FINEPLAN_SANITIZED
constexpr int kDepth = 1;
#else
constexpr int kDepth = 2;
#endif

// What each test needs, built once per test process (ctest runs each test in
// a process of its own): the contact space only, the states and operator
// sets, the confusable pairs, the plan.
struct Space {
  ContactModel model{parse_task(default_task_text(), "default")};
  Topology topo = topology(model);
  FinalStates finals = final_states(model, topo);
};

struct World : Space {
  StateModel states{model, topo};
  OperatorModel ops{model, topo, states.cur()};
  std::vector<std::array<Vec3, 3>> sphere = sphere_triangles(kDepth);
#ifdef FINEPLAN_SANITIZED
  Confusable confusable;  // none: every node one state
#else
  Confusable confusable = confusable_states(states);
#endif
};

const Space& space() {
  static const Space s;
  return s;
}

const World& world() {
  static const World w;
  return w;
}

const TaskPlan& default_plan() {
  static const TaskPlan plan =
      plan_task(world().states, world().ops, world().confusable, PlanOptions{kDepth, 3});
  return plan;
}

TEST(FinalStates, TheGoalStateAndEveryStateHoldingItsContacts) {
  const Space& w = space();
  const FinalStates& f = w.finals;
  const int located =
      locate(w.model, w.topo, Rational(50), Rational(25), Orientation::from_t(0)).state;
  EXPECT_EQ(f.goal_state, located);
  std::vector<int> brute;
  for (const auto& s : w.topo.states.states) {
    bool all = true;
    for (int c : f.goal_contacts)
      all = all && std::find(s.contacts.begin(), s.contacts.end(), c) != s.contacts.end();
    if (all) brute.push_back(s.id);
  }
  EXPECT_EQ(f.states, brute);
  ASSERT_FALSE(f.states.empty());
  for (int s : f.states) EXPECT_EQ(w.topo.states.states[static_cast<Index>(s)].dim, 0);
}

std::string with_goal(const std::string& goal) {
  std::string text = default_task_text();
  const std::size_t at = text.find("goal:");
  return text.substr(0, at) + goal + "\n";
}

std::string refusal(const std::string& goal) {
  const ContactModel model(parse_task(with_goal(goal), "variant"));
  const Topology topo = topology(model);
  try {
    (void)final_states(model, topo);
  } catch (const GoalRefused& e) {
    return e.what();
  }
  return "";
}

TEST(FinalStates, GoalsThatDoNotDetermineTheConfigurationAreRefused) {
  EXPECT_NE(refusal("goal: {configuration: [100, 100, 0]}").find("free"), std::string::npos);
  // The block flat on the floor: a C-face state, x and phi... x free.
  const std::string flat = refusal("goal: {contacts: [v0/corner.e2, v1/corner.e2]}");
  EXPECT_NE(flat.find("does not determine the configuration"), std::string::npos) << flat;
  EXPECT_NE(flat.find("dimension 1"), std::string::npos) << flat;
  // The goal state's own contacts: accepted, the same final states.
  const ContactModel model(parse_task(
      with_goal("goal: {contacts: [e0/corner.v3, e3/corner.v3, v0/corner.e2, v0/corner.e3, "
                "v1/corner.e2, v3/corner.e3]}"),
      "variant"));
  const Topology topo = topology(model);
  EXPECT_EQ(final_states(model, topo).states, space().finals.states);
  std::string text = default_task_text();
  text = text.substr(0, text.find("goal:"));
  const ContactModel none(parse_task(text, "variant"));
  EXPECT_THROW((void)final_states(none, topology(none)), GoalRefused);
}

// A node claim (node 0) of state `s` alone on the sphere's first triangle
// whose label for s has neither self nor free (with its true label).
std::optional<PlanClaims::Node> honest_node(const World& w, int s) {
  for (const auto& tri : w.sphere) {
    PlanClaims::Node node;
    node.id = 0;
    node.candidates = {s};
    node.vertices = tri;
    node.direction = triangle_centre(tri);
    node.margin_sin2 = margin_sin2(node.direction, tri);
    bool ok = true;
    std::set<int> out;
    for (int m : node.candidates) {
      const Outcomes o = triangle_outcomes(w.ops, m, tri);
      ok = ok && !o.self && !o.free;
      out.insert(o.states.begin(), o.states.end());
    }
    if (!ok) continue;
    node.outcomes.states.assign(out.begin(), out.end());
    if (out.count(s) != 0) node.next.push_back(0);  // the only node, and it holds s
    return node;
  }
  return std::nullopt;
}

// The nodes are the maximal cliques of configuration-confusability, checked
// against verify's brute force over the subsets of each state's neighbours:
// every candidate set lies in a node, each node is a clique no state extends,
// and without any one node some candidate set lies in no other (called by
// the test below).
void nodes_are_the_maximal_cliques() {
  const World& w = world();
  const int n = w.ops.size();
  std::vector<char> final(static_cast<Index>(n));
  for (int f : w.finals.states) final[static_cast<Index>(f)] = 1;
  const std::vector<std::vector<char>> adj = confusability_graph(n, w.confusable, w.finals);
  const std::vector<std::vector<int>> nodes = observation_nodes(w.states, w.confusable, w.finals);
  ASSERT_FALSE(nodes.empty());
  std::cout << nodes.size() << " nodes (maximal cliques) over "
            << n - static_cast<int>(w.finals.states.size()) << " non-final states\n";
  for (int t = 0; t < n; ++t)
    if (final[static_cast<Index>(t)] == 0) {
      const auto unheld = unheld_candidate_set(adj, t, nodes);
      EXPECT_FALSE(unheld) << "s" << t << ": a candidate set in no node";
    }
  for (Index c = 0; c < nodes.size(); ++c) {
    const std::vector<int>& node = nodes[c];
    for (int a : node)
      for (int b : node) EXPECT_TRUE(a == b || adj[static_cast<Index>(a)][static_cast<Index>(b)]);
    for (int u = 0; u < n; ++u) {
      if (final[static_cast<Index>(u)] != 0 || std::binary_search(node.begin(), node.end(), u))
        continue;
      EXPECT_FALSE(std::all_of(
          node.begin(), node.end(),
          [&](int a) { return adj[static_cast<Index>(a)][static_cast<Index>(u)] != 0; }))
          << "n" << c << " is not maximal: s" << u << " extends it";
    }
    std::vector<std::vector<int>> others = nodes;
    others.erase(others.begin() + static_cast<std::ptrdiff_t>(c));
    const auto unheld = unheld_candidate_set(adj, node.front(), others);
    ASSERT_TRUE(unheld) << "n" << c << " is held by another node";
    EXPECT_TRUE(std::includes(node.begin(), node.end(), unheld->begin(), unheld->end()));
  }
}

// verify names each false claim (called by the test below, which has built
// the states and operator sets already).
void verify_names_each_false_claim() {
  const World& w = world();
  // With the confusable pairs no node of the default task has a usable
  // triangle (the test above); the checks are exercised on nodes of one state
  // (no confusable pairs, verify told the same): the first state with a
  // triangle where it neither sticks nor loses contact.
  const Confusable none;
  int s = -1;
  std::optional<PlanClaims::Node> node;
  for (int candidate = 0; candidate < w.ops.size(); ++candidate) {
    if (std::binary_search(w.finals.states.begin(), w.finals.states.end(), candidate)) continue;
    node = honest_node(w, candidate);
    if (node) {
      s = candidate;
      break;
    }
  }
  ASSERT_TRUE(node) << "no state has a usable triangle";
  std::cout << "honest node: s" << s << ", " << node->candidates.size() << " candidates\n";
  PlanClaims claims;
  claims.depth = kDepth;
  claims.max_repeats = 3;
  claims.goal_nodes = w.finals.states;
  claims.nodes = {*node};
  auto verdict = [&](const PlanClaims& c) {
    return verify_plan(w.states, w.ops, none, c).first_false;
  };
  // The honest node passes its own checks; the plan then fails on coverage.
  const std::string honest = verdict(claims);
  EXPECT_TRUE(honest.find("lies in no node") != std::string::npos) << honest;
  auto with = [&](auto edit) {
    PlanClaims c = claims;
    edit(c.nodes[0]);
    return verdict(c);
  };
  EXPECT_NE(with([](PlanClaims::Node& n) {
              n.direction = negate3(n.direction);
            }).find("is not in its triangle"),
            std::string::npos);
  EXPECT_NE(with([](PlanClaims::Node& n) { n.margin_sin2 = Rational(1); }).find("margin"),
            std::string::npos);
  EXPECT_NE(with([](PlanClaims::Node& n) { n.outcomes.self = true; }).find("self"),
            std::string::npos);
  if (!node->outcomes.states.empty()) {
    const std::string dropped =
        with([](PlanClaims::Node& n) { n.outcomes.states.erase(n.outcomes.states.begin()); });
    EXPECT_NE(dropped.find("do not list"), std::string::npos) << dropped;
  }
  // A node id no plan has (it would size the check's graph).
  EXPECT_NE(with([](PlanClaims::Node& n) { n.id = 2147483647; }).find("not a node id"),
            std::string::npos);
  // Wrong successors: a node the plan does not have.
  EXPECT_NE(with([](PlanClaims::Node& n) { n.next.push_back(7); }).find("successors"),
            std::string::npos);
  // A triangle on which the state may stick.
  for (const auto& tri : w.sphere)
    if (triangle_outcomes(w.ops, s, tri).self) {
      const std::string stuck = with([&](PlanClaims::Node& n) {
        n.vertices = tri;
        n.direction = tri[0];
        n.margin_sin2 = Rational(0);
      });
      EXPECT_NE(stuck.find("static equilibrium"), std::string::npos) << stuck;
      break;
    }
  PlanClaims wrong_goal = claims;
  wrong_goal.goal_nodes = {s};
  EXPECT_NE(verdict(wrong_goal).find("goal_nodes"), std::string::npos);
  // The approach's claims (planner/approach.h; tests/approach_test.cpp checks
  // them in deviated worlds): a shorter travel or a first state left out is
  // named.
  const PlanClaims planned = claims_of(default_plan());
  EXPECT_TRUE(planned.approach) << "the default task has a start: the plan has an approach";
  if (planned.approach) {
    PlanClaims short_travel = planned;
    short_travel.approach->travel /= 4;
    EXPECT_NE(verdict(short_travel).find("approach"), std::string::npos);
    PlanClaims no_first = planned;
    no_first.approach->first_states.clear();
    EXPECT_NE(verdict(no_first).find("approach"), std::string::npos);
  }
}

TEST(Plan, TheDefaultTaskHasNoPlanEveryReasonHoldsAndVerifyNamesFalseClaims) {
  const World& w = world();
  const TaskPlan& plan = default_plan();
  EXPECT_FALSE(plan.complete());
  const int n = w.ops.size();
  std::vector<char> final(static_cast<Index>(n));
  for (int f : plan.finals.states) final[static_cast<Index>(f)] = 1;
  const std::vector<std::vector<int>>& members = plan.node_states;
  std::set<int> covered;
  for (const PlanNode& node : plan.nodes) covered.insert(node.id);
  // A state whose nodes (the maximal cliques that hold it) all have a plan.
  auto planned = [&](int t) {
    for (Index c = 0; c < members.size(); ++c)
      if (std::binary_search(members[c].begin(), members[c].end(), t) &&
          covered.count(static_cast<int>(c)) == 0)
        return false;
    return true;
  };
  // Independently of the search: with the covered set the search reports, no
  // triangle of an uncovered node has only final or planned outcomes and no
  // candidate that may stick or lose contact.
  for (int c : plan.uncovered) {
    for (const auto& tri : plan.sphere) {
      bool dead = false, outside = false;
      for (int m : members[static_cast<Index>(c)]) {
        const Outcomes o = triangle_outcomes(w.ops, m, tri);
        dead = dead || o.self || o.free;
        for (int t : o.states)
          outside = outside || (final[static_cast<Index>(t)] == 0 && !planned(t));
      }
      EXPECT_TRUE(dead || outside) << "n" << c << " has a usable triangle";
    }
  }
  // The reason given for each node is true on its triangle.
  ASSERT_EQ(plan.blocks.size(), plan.uncovered.size());
  for (const NodeBlock& b : plan.blocks) {
    ASSERT_GE(b.triangle, 0);
    const auto& tri = plan.sphere[static_cast<Index>(b.triangle)];
    EXPECT_TRUE(in_triangle(b.direction, tri));
    EXPECT_FALSE(b.sticks.empty() && b.frees.empty() && b.outside.empty());
    for (int m : b.sticks) EXPECT_TRUE(triangle_outcomes(w.ops, m, tri).self);
    for (int m : b.frees) EXPECT_TRUE(triangle_outcomes(w.ops, m, tri).free);
    for (int t : b.outside) {
      EXPECT_EQ(final[static_cast<Index>(t)], 0);
      EXPECT_FALSE(planned(t));
    }
  }
  // DG-Nom: its arcs are possibly contiguous pairs.
  std::set<std::pair<int, int>> pairs;
  for (const Contiguity& c : possible_contiguity(w.states)) {
    pairs.insert({c.lower, c.upper});
    pairs.insert({c.upper, c.lower});
  }
  long arcs = 0;
  for (Index s = 0; s < plan.dgnom.size(); ++s)
    for (int t : plan.dgnom[s].states) {
      EXPECT_TRUE(pairs.count({static_cast<int>(s), t})) << "s" << s << " -> s" << t;
      ++arcs;
    }
  EXPECT_GT(arcs, 0);
  // The plan file: its claims survive the JSON round trip.
  const nlohmann::json j = plan_json(w.model, w.topo, plan);
  for (const char* key : {"approach", "nodes", "goal_nodes", "circuits", "certificate"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["uncovered"].size(), plan.uncovered.size());
  const PlanClaims back = plan_claims(nlohmann::json::parse(j.dump()));
  const PlanClaims mine = claims_of(plan);
  EXPECT_EQ(back.goal_nodes, mine.goal_nodes);
  EXPECT_EQ(back.nodes.size(), mine.nodes.size());
  EXPECT_EQ(back.depth, kDepth);
  // A malformed file names its key.
  nlohmann::json bad = j;
  bad["depth"] = "two";
  try {
    (void)plan_claims(bad);
    ADD_FAILURE() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("depth"), std::string::npos);
  }
  // One process for the plan and verify: the states and operator sets are
  // built once (minutes under the sanitizers).
  nodes_are_the_maximal_cliques();
  verify_names_each_false_claim();
}

}  // namespace
}  // namespace fineplan
