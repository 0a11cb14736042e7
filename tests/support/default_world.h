// The default task's models, built once per test binary, for the suites that
// look at its states, operator sets and observation items; and a point drawn
// in a box of C3.
#pragma once

#include <cstddef>
#include <vector>

#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "planner/final_states.h"
#include "planner/observation_items.h"
#include "states/observation.h"
#include "states/operators.h"
#include "states/piece_boxes.h"
#include "tests/support/deviated_world.h"

namespace fineplan::testing_support {

struct DefaultWorld {
  ContactModel model{parse_task(default_task_text(), "default")};
  Topology topo = topology(model);
  StateModel states{model, topo};
  OperatorModel ops{model, topo, states.cur()};
};

// With its observation items (25 mm slabs, 2 parts an item) and, per state
// id, 1 for a final state.
struct ItemWorld : DefaultWorld {
  ObservationItems items = observation_items(model, states.cur(), ops, Rational(25), 2);
  std::vector<char> final_marks = [this] {
    std::vector<char> m(static_cast<std::size_t>(ops.size()), 0);
    for (int f : final_states(model, topo).states) m[static_cast<std::size_t>(f)] = 1;
    return m;
  }();
};

// A point of the box, each coordinate at a Sampler::unit() of its range.
inline Vec3 draw_in(const ConfigBox& b, Sampler& s) {
  Vec3 c;
  for (std::size_t i = 0; i < 3; ++i) c[i] = b.lo[i] + (b.hi[i] - b.lo[i]) * s.unit();
  return c;
}

}  // namespace fineplan::testing_support
