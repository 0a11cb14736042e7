// The complete contingent plan of a task (thesis 6.2, STATES.md P1-P6, P9;
// DESIGN §8), first version: a universal plan over the primary states.
//
// Task model (DG-Nom, P2): for every primary state the sphere of commanded
// directions cut into the spherical triangles of outcome_sphere (depth D),
// each labelled with its phase-2 possible outcomes (self, free, contiguous
// states; certified on the whole triangle). An arc E -> E' exists when some
// triangle of E may lead to E'; it is nominal when G-Nom joins the states.
//
// Nodes (P6, P7): what the executor can tell apart. A node is a maximal
// clique of the configuration-confusability graph (states/confusable.h) over
// the non-final states: every candidate set `estimate` can return, final
// states left out, lies in one (its states share the observed
// configuration), so the executor always has a node holding its candidates,
// and the true state. It stops as soon as a final state is a candidate
// (planner/final_states.h). A direction serves the node when it serves every
// state of it: on the node's triangle no state may stick (self: static
// equilibrium away from the goal, a hard circuit of one state) or lose
// contact (free). An outcome state t leads to every node that holds t (which
// one the executor takes depends on what it observes), a final one to the
// goal; all of them must be in the plan. The node's outcomes are the union
// of its states' labels.
//
// Search: planner/strong_cyclic.h over those nodes; each node's direction is
// the centre (the sum of the primitive vertices) of a triangle that leads one
// step closer to the goal, with the fewest outcomes, then the largest margin:
// the certified angular distance from the direction to the triangle's sides,
// a lower bound on its distance to the boundary of its outcome region (held
// exactly as sin^2 of the angle).
//
// Initial states (P3, planner/approach.h): the first states of the certified
// straight approach from the task's start, when the task has a start and an
// approach is found; otherwise every primary state that is not final (a
// universal plan). The plan must give a direction to every initial node; its
// nodes are the covered nodes reachable from them, and the uncovered ones
// reported are those reachable from them through any direction (DG-Nom).
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "planner/approach.h"
#include "planner/final_states.h"
#include "planner/strong_cyclic.h"
#include "states/confusable.h"
#include "states/operators.h"

namespace fineplan {

struct PlanOptions {
  int depth = 3;           // each octant of the sphere cut into 4^depth triangles
  int max_repeats = 3;     // the supervisor's bound on each soft circuit
  bool universal = false;  // every non-final state initial, even with an approach
  // The triangle labels of the float build (OperatorModel::
  // triangle_outcomes_float; `fineplan-float plan`): not certified; the
  // margins, the approach and the search stay exact.
  bool float_labels = false;
};

struct PlanNode {
  int id = -1;                  // index into TaskPlan::node_states
  std::vector<int> candidates;  // its states (ascending), final states left out
  int triangle = -1;            // index into the sphere's triangles
  std::array<Vec3, 3> vertices;
  Vec3 direction;        // (t_x, t_y, t_q), world frame, q = rho phi
  Rational margin_sin2;  // sin^2 of the certified angular margin
  // Per candidate, its triangle label (the certificate); `outcomes` their
  // union (self and free false in a plan).
  std::vector<Outcomes> labels;
  Outcomes outcomes;
  std::vector<int> next;  // the nodes it may lead to: every node holding a non-final outcome
  int distance = -1;      // steps to the goal on the shortest path
};

// Why a node has no direction: its best triangle and what blocks it.
struct NodeBlock {
  int node = -1;  // index into TaskPlan::node_states
  int triangle = -1;
  Vec3 direction;
  std::vector<int> sticks;   // candidates that may stay (self)
  std::vector<int> frees;    // candidates that may lose contact
  std::vector<int> outside;  // outcome states some of whose nodes have no direction
};

struct PlanCircuit {
  std::vector<int> nodes;
  bool closed = false;  // a hard circuit (never in a plan the search returns)
};

struct TaskPlan {
  FinalStates finals;
  int depth = 0, max_repeats = 0;
  bool float_labels = false;  // PlanOptions::float_labels: the labels are not certified
  std::vector<std::array<Vec3, 3>> sphere;    // the triangles (shared by every state)
  std::optional<Approach> approach;           // the certified approach, if any
  std::string approach_note;                  // why there is none (a universal plan then)
  std::vector<int> initial;                   // the states the plan must cover
  std::vector<std::vector<int>> node_states;  // every node's states (observation_nodes)
  std::vector<PlanNode> nodes;                // the covered nodes reachable from them, by id
  std::vector<int> uncovered;                 // reachable nodes without a direction
  std::vector<NodeBlock> blocks;              // one per uncovered node
  std::vector<PlanCircuit> circuits;          // soft circuits of the plan
  // DG-Nom: per state, its possible outcomes over the whole sphere (the
  // union of its triangle labels).
  std::vector<Outcomes> dgnom;
  bool covers_initial = false;
  bool complete() const { return covers_initial; }
};

// Progress: called with (done, total) while the states' spheres are labelled.
TaskPlan plan_task(const StateModel& states, const OperatorModel& ops, const Confusable& confusable,
                   const PlanOptions& options,
                   const std::function<void(int, int)>& progress = nullptr);

// The configuration-confusability graph over the non-final primary states:
// adj[i][j] = 1 when the pair (i, j) is configuration-confusable (states/
// confusable.h), both states non-final and i != j; n x n.
std::vector<std::vector<char>> confusability_graph(int n, const Confusable& confusable,
                                                   const FinalStates& finals);

// The plan's nodes: the maximal cliques of the configuration-confusability
// graph over the non-final primary states (Bron-Kerbosch with a pivot), each
// ascending, in lexicographic order. Every candidate set `estimate` can
// return (final states left out) is a clique of that graph: its states share
// the observed configuration. So it lies in some maximal clique, and in one
// that holds the true state.
std::vector<std::vector<int>> observation_nodes(const StateModel& states,
                                                const Confusable& confusable,
                                                const FinalStates& finals);

// The direction a plan gives for a triangle: the sum of its (primitive)
// vertices, scaled to a primitive vector.
Vec3 triangle_centre(const std::array<Vec3, 3>& tri);

// sin^2 of the angular distance from t (inside the triangle) to the nearest of
// the triangle's three great circles.
Rational margin_sin2(const Vec3& t, const std::array<Vec3, 3>& tri);

// Is t in the closed spherical triangle (counter-clockwise from outside)?
bool in_triangle(const Vec3& t, const std::array<Vec3, 3>& tri);

}  // namespace fineplan
