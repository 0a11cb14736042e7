#include "io/float_json.h"

#include <cmath>

#include "io/json_output.h"

namespace fineplan {
nlohmann::json float_topology_json(const ContactModel& model, const FloatTopology& topo) {
  nlohmann::json events = nlohmann::json::array(), cells = nlohmann::json::array(),
                 states = nlohmann::json::array(), adjacency = nlohmann::json::array();
  for (const FloatEvent& e : topo.events) {
    nlohmann::json j = orientation_json(e.t, e.infinite);
    nlohmann::json kinds = nlohmann::json::array();
    for (EventKind k : e.kinds) kinds.push_back(to_string(k));
    j["kinds"] = kinds;
    j["slice"] = slice_json<FloatPolicy>(model, e.slice);
    events.push_back(j);
  }
  for (const FloatCell& c : topo.cells)
    cells.push_back({{"interval",
                      {orientation_json(c.lo, c.from_minus_infinity, true),
                       orientation_json(c.hi, std::isinf(c.hi))}},
                     {"sample", orientation_json(c.sample_t, false)},
                     {"slice", slice_json<FloatPolicy>(model, c.slice)}});
  for (const FloatState& s : topo.states)
    states.push_back(
        {{"id", s.id},
         {"contacts", contacts_json(model, s.contacts)},
         {"order", s.order},
         {"dim", s.dim},
         {"orientations",
          {orientation_json(s.lo_t, s.lo_infinite, s.lo_infinite && s.lo_t < 0),
           orientation_json(s.hi_t, s.hi_infinite)}},
         {"through_180", s.wraps || s.whole_circle},
         {"sample",
          {{"x", s.x}, {"y", s.y}, {"orientation", orientation_json(s.t, s.t_infinite)}}}});
  for (auto [a, b] : topo.adjacency) adjacency.push_back({a, b});
  return {{"arithmetic", FloatPolicy::name},
          {"critical_orientations", events},
          {"cells", cells},
          {"states", states},
          {"adjacency", adjacency}};
}

}  // namespace fineplan
