// A vertex on a vertex (thesis fig. 2.10): the four basic contacts of a vertex
// pair have rank 2 together, so a state that holds them all can be adjacent to
// one of its own order (Proposition 5.3) or be a point of order 2.
#pragma once

#include <algorithm>
#include <vector>

#include "cspace/contact_model.h"
#include "kernel/task.h"

namespace fineplan::testing_support {

// All four basic contacts of some vertex pair (moving vertex i on static
// vertex j: vi on the two edges at j, the two edges at i on vj) are in the set.
inline bool holds_vertex_pair(const ContactModel& m, const std::vector<int>& set) {
  const int nb = static_cast<int>(m.task().moving.vertices.size());
  auto has = [&](ContactType type, int moving, int object, int fixed) {
    return std::any_of(set.begin(), set.end(), [&](int id) {
      const BasicContact& c = m.contacts()[id];
      return c.type == type && c.moving == moving && c.object == object && c.fixed == fixed;
    });
  };
  for (int id : set) {
    const BasicContact& c = m.contacts()[id];
    if (c.type != ContactType::VertexOnEdge) continue;
    const int na = static_cast<int>(m.task().statics[c.object].vertices.size());
    for (int j : {c.fixed, (c.fixed + 1) % na}) {  // the static vertex: either end of the edge
      const int i = c.moving;
      if (has(ContactType::VertexOnEdge, i, c.object, j) &&
          has(ContactType::VertexOnEdge, i, c.object, (j + na - 1) % na) &&
          has(ContactType::EdgeOnVertex, i, c.object, j) &&
          has(ContactType::EdgeOnVertex, (i + nb - 1) % nb, c.object, j))
        return true;
    }
  }
  return false;
}

}  // namespace fineplan::testing_support
