#include "io/float_json.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "io/json_output.h"

namespace fineplan {
namespace {

std::string decimal17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
// {"t": number | "inf" | "-inf", "deg": "DECIMAL"}
nlohmann::json orientation_json_double(double t, bool infinite, bool minus = false) {
  if (infinite) return {{"t", "inf"}, {"deg", minus ? "-180" : "180"}};
  return {{"t", t}, {"deg", decimal17(2 * std::atan(t) * 180 / std::numbers::pi)}};
}

}  // namespace

nlohmann::json float_topology_json(const ContactModel& model, const FloatTopology& topo) {
  nlohmann::json events = nlohmann::json::array(), cells = nlohmann::json::array(),
                 states = nlohmann::json::array(), adjacency = nlohmann::json::array();
  for (const FloatEvent& e : topo.events) {
    nlohmann::json j = orientation_json_double(e.t, e.infinite);
    nlohmann::json kinds = nlohmann::json::array();
    for (EventKind k : e.kinds) kinds.push_back(to_string(k));
    j["kinds"] = kinds;
    j["slice"] = slice_json<FloatPolicy>(model, e.slice);
    events.push_back(j);
  }
  for (const FloatCell& c : topo.cells)
    cells.push_back({{"interval",
                      {orientation_json_double(c.lo, c.from_minus_infinity, true),
                       orientation_json_double(c.hi, std::isinf(c.hi))}},
                     {"sample", orientation_json_double(c.sample_t, false)},
                     {"slice", slice_json<FloatPolicy>(model, c.slice)}});
  for (const FloatState& s : topo.states)
    states.push_back(
        {{"id", s.id},
         {"contacts", contacts_json(model, s.contacts)},
         {"order", s.order},
         {"dim", s.dim},
         {"orientations",
          {orientation_json_double(s.lo_t, s.lo_infinite, s.lo_infinite && s.lo_t < 0),
           orientation_json_double(s.hi_t, s.hi_infinite)}},
         {"through_180", s.wraps || s.whole_circle},
         {"sample",
          {{"x", s.x}, {"y", s.y}, {"orientation", orientation_json_double(s.t, s.t_infinite)}}}});
  for (auto [a, b] : topo.adjacency) adjacency.push_back({a, b});
  return {{"arithmetic", FloatPolicy::name},
          {"critical_orientations", events},
          {"cells", cells},
          {"states", states},
          {"adjacency", adjacency}};
}

}  // namespace fineplan
