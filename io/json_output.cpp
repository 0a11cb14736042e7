#include "io/json_output.h"

namespace fineplan {

namespace {
template <class FT>
nlohmann::json pair_json(const Pt<FT>& p) {
  return nlohmann::json::array({coordinate_json(p.x), coordinate_json(p.y)});
}
template <class FT>
nlohmann::json pair_decimal(const Pt<FT>& p) {
  return nlohmann::json::array({coordinate_decimal(p.x), coordinate_decimal(p.y)});
}
}  // namespace

nlohmann::json contacts_json(const ContactModel& model, const std::vector<int>& ids) {
  nlohmann::json out = nlohmann::json::array();
  for (int id : ids) out.push_back(model.contacts()[id].name);
  return out;
}

nlohmann::json outcomes_json(const ContactModel& model, const Topology& topo, const Outcomes& o) {
  nlohmann::json list = nlohmann::json::array();
  if (o.self) list.push_back("self");
  if (o.free) list.push_back("free");
  for (int id : o.states)
    list.push_back(
        {{"state", id},
         {"contacts",
          contacts_json(model, topo.states.states[static_cast<std::size_t>(id)].contacts)}});
  return list;
}

nlohmann::json classification_json(const ContactModel& model, const Classification& c,
                                   const Orientation& phi) {
  return {{"class", to_string(c.kind)},
          {"contacts", contacts_json(model, c.contacts)},
          {"order", c.order},
          {"orientation", orientation_json(phi)}};
}

template <class P>
nlohmann::json slice_json(const ContactModel& model, const Slice<P>& slice) {
  nlohmann::json vertices = nlohmann::json::array(), edges = nlohmann::json::array();
  for (const auto& v : slice.vertices)
    vertices.push_back({{"at", pair_json(v.at)},
                        {"at_decimal", pair_decimal(v.at)},
                        {"contacts", contacts_json(model, v.contacts)}});
  for (const auto& e : slice.edges)
    edges.push_back({{"from", pair_json(e.from)},
                     {"to", pair_json(e.to)},
                     {"from_decimal", pair_decimal(e.from)},
                     {"to_decimal", pair_decimal(e.to)},
                     {"contacts", contacts_json(model, e.contacts)}});
  return {{"orientation",
           slice.root ? orientation_json(*slice.root) : orientation_json(slice.orientation)},
          {"arithmetic", P::name},
          {"vertices", vertices},
          {"edges", edges}};
}

template nlohmann::json slice_json<ExactPolicy>(const ContactModel&, const Slice<ExactPolicy>&);
template nlohmann::json slice_json<FloatPolicy>(const ContactModel&, const Slice<FloatPolicy>&);
template nlohmann::json slice_json<RootPolicy>(const ContactModel&, const Slice<RootPolicy>&);

}  // namespace fineplan
