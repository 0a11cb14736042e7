#include "io/topology_output.h"

#include <array>
#include <cstdio>
#include <sstream>

#include "cspace/contact_names.h"
#include "io/json_output.h"

namespace fineplan {
namespace {

template <class FT>
Pt<FT> midpoint(const Pt<FT>& a, const Pt<FT>& b) {
  return {(a.x + b.x) / 2, (a.y + b.y) / 2};
}

template <class FT>
nlohmann::json sample_json(const Pt<FT>& p, nlohmann::json orientation) {
  return {{"x", coordinate_json(p.x)},
          {"y", coordinate_json(p.y)},
          {"x_decimal", coordinate_decimal(p.x)},
          {"y_decimal", coordinate_decimal(p.y)},
          {"orientation", std::move(orientation)}};
}

int dim_count(const Topology& topo, int dim) {
  int n = 0;
  for (const PrimaryState& s : topo.states.states) n += s.dim == dim;
  return n;
}

}  // namespace

nlohmann::json state_json(const ContactModel& model, const Topology& topo, int id) {
  const PrimaryState& s = topo.states.states[id];
  const Sweep& sw = topo.sweep;
  nlohmann::json sample;
  if (s.cell >= 0) {
    const Cell& c = sw.cells[s.cell];
    const auto& sl = c.slice;
    Pt<Rational> p = s.on_edge ? midpoint(sl.edges[s.element].from, sl.edges[s.element].to)
                               : sl.vertices[s.element].at;
    sample = sample_json(p, orientation_json(c.sample));
  } else {
    const EventSlice& e = sw.events[s.event];
    nlohmann::json o = orientation_json(e.event.at);
    if (e.rational) {
      const auto& sl = *e.rational;
      sample = sample_json(s.on_edge ? midpoint(sl.edges[s.element].from, sl.edges[s.element].to)
                                     : sl.vertices[s.element].at,
                           o);
    } else {
      const auto& sl = *e.algebraic;
      sample = sample_json(s.on_edge ? midpoint(sl.edges[s.element].from, sl.edges[s.element].to)
                                     : sl.vertices[s.element].at,
                           o);
    }
  }
  nlohmann::json span = nlohmann::json::array();
  if (s.whole_circle) {
    span = {orientation_json(OrientationValue::at_infinity(), true),
            orientation_json(OrientationValue::at_infinity())};
  } else {
    span = {orientation_json(s.lo, s.lo_from_minus_infinity), orientation_json(s.hi)};
  }
  return {{"id", s.id},           {"contacts", contacts_json(model, s.contacts)},
          {"order", s.order},     {"dim", s.dim},
          {"orientations", span}, {"through_180", s.wraps || s.whole_circle},
          {"sample", sample}};
}

nlohmann::json topology_json(const ContactModel& model, const Topology& topo) {
  const Sweep& sw = topo.sweep;
  nlohmann::json critical = nlohmann::json::array(), cells = nlohmann::json::array(),
                 states = nlohmann::json::array(), adjacency = nlohmann::json::array();
  for (const EventSlice& e : sw.events) {
    nlohmann::json o = orientation_json(e.event.at);
    nlohmann::json kinds = nlohmann::json::array(), causes = nlohmann::json::array();
    for (std::size_t i = 0; i < e.event.kinds.size(); ++i) {
      kinds.push_back(to_string(e.event.kinds[i]));
      causes.push_back(contacts_json(model, e.event.causes[i]));
    }
    o["kinds"] = kinds;
    o["causes"] = causes;
    o["slice"] = e.rational ? slice_json(model, *e.rational) : slice_json(model, *e.algebraic);
    critical.push_back(std::move(o));
  }
  for (const Cell& c : sw.cells)
    cells.push_back(
        {{"interval", {orientation_json(c.lo, c.from_minus_infinity), orientation_json(c.hi)}},
         {"sample", orientation_json(c.sample)},
         {"slice", slice_json(model, c.slice)}});
  for (std::size_t s = 0; s < topo.states.states.size(); ++s)
    states.push_back(state_json(model, topo, static_cast<int>(s)));
  for (auto [a, b] : topo.states.graph.edges()) adjacency.push_back({a, b});
  return {{"arithmetic", "exact"},
          {"critical_orientations", critical},
          {"cells", cells},
          {"states", states},
          {"adjacency", adjacency}};
}

std::string gnom_dot(const ContactModel& model, const Topology& topo) {
  std::ostringstream out;
  out << "// G-Nom of " << model.task().file << " (fineplan cspace): one node per primary state,\n"
      << "// an edge where the closure of one state meets the other (thesis 5.3.1).\n";
  // A spring layout (neato) reads better than ranks by dimension: G-Nom is
  // wide and shallow, three ranks of tens of states each.
  out << "graph GNom {\n  graph [layout=neato, overlap=false, splines=true, sep=\"+6\", "
         "fontname=\"Helvetica\", label=\"G-Nom: "
      << dim_count(topo, 2) << " C-faces (blue boxes), " << dim_count(topo, 1)
      << " C-edges (yellow), " << dim_count(topo, 0) << " C-vertices (orange)\", labelloc=t];\n"
      << "  node [fontname=\"Helvetica\", fontsize=9];\n";
  static const char* style[3] = {
      "shape=ellipse, style=filled, fillcolor=\"#fc8d59\"",
      "shape=ellipse, style=filled, fillcolor=\"#ffffbf\"",
      "shape=box, style=\"rounded,filled\", fillcolor=\"#91bfdb\"",
  };
  for (const PrimaryState& s : topo.states.states)
    out << "  S" << s.id << " [" << style[s.dim] << ", label=\"S" << s.id << " (order " << s.order
        << ")\\n"
        << contact_names(model, s.contacts, "\\n") << "\"];\n";
  for (auto [a, b] : topo.states.graph.edges()) out << "  S" << a << " -- S" << b << ";\n";
  out << "}\n";
  return out.str();
}

std::string topology_table(const ContactModel& model, const Topology& topo) {
  const Sweep& sw = topo.sweep;
  std::ostringstream out;
  const auto& window = model.task().orientation_window;
  out << "contact space of " << model.task().file << " over "
      << (window ? "phi in [" + degrees_display((*window)[0]) + ", " +
                       degrees_display((*window)[1]) + "] deg"
                 : std::string("the whole circle"))
      << "\n\n";
  out << "critical orientations: " << sw.events.size() << "\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %3s  %-14s %-18s %-22s %s\n", "#", "phi (deg)", "t", "t is",
                "kinds");
  out << line;
  for (std::size_t k = 0; k < sw.events.size(); ++k) {
    const OrientationValue& at = sw.events[k].event.at;
    std::string deg = "180", t = "inf", exact = "infinite";
    if (!at.infinite) {
      auto q = at.t.rational_value();
      deg = q ? degrees_display(Orientation::from_t(*q)) : degrees_display(at.t);
      t = to_rounded(*parse_rational(at.t.to_decimal(20)), 12);
      exact = q ? (to_string(*q).size() <= 22 ? to_string(*q) : std::string("rational"))
                : "algebraic, degree " + std::to_string(at.t.defining_polynomial().size() - 1);
    }
    std::string kinds;
    for (EventKind kind : sw.events[k].event.kinds) {
      std::string name = to_string(kind);
      if (kinds.find(name) == std::string::npos) kinds += (kinds.empty() ? "" : ", ") + name;
    }
    std::snprintf(line, sizeof line, "  %3zu  %-14s %-18s %-22s %s\n", k, deg.c_str(), t.c_str(),
                  exact.c_str(), kinds.c_str());
    out << line;
  }
  const EventStats& st = sw.stats;
  out << "  candidates: " << st.parallel_candidates << " edge pairs, " << st.triple_candidates
      << " combinations; pruned " << st.pruned_by_applicability << " (applicability), "
      << st.pruned_by_box << " (boxes), " << st.pruned_by_enclosure << " (enclosures); "
      << st.root_isolations << " root isolations, " << st.real_events << " real events\n\n";
  out << "cells: " << sw.cells.size() << ", event slices: " << sw.events.size() << "\n";
  const int components = topo.states.graph.connected_components();
  out << "primary states: " << topo.states.states.size() << " (C-faces " << dim_count(topo, 2)
      << ", C-edges " << dim_count(topo, 1) << ", C-vertices " << dim_count(topo, 0) << ")\n";
  out << "G-Nom: " << topo.states.graph.num_edges() << " adjacencies, "
      << (components == 1 ? std::string("connected")
                          : std::to_string(components) + " connected components")
      << "\n";
  std::snprintf(line, sizeof line,
                "time: %.2f s (critical orientations and slices %.2f s, states %.2f s)\n",
                topo.sweep_seconds + topo.states_seconds, topo.sweep_seconds, topo.states_seconds);
  out << line;
  return out.str();
}

}  // namespace fineplan
