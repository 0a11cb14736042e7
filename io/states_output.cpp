#include "io/states_output.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "io/exact_json.h"
#include "io/json_output.h"
#include "io/topology_output.h"

namespace fineplan {
namespace {

nlohmann::json vectors_json(const std::vector<Vec3>& vs) {
  nlohmann::json out = nlohmann::json::array();
  for (const Vec3& v : vs) out.push_back({to_string(v[0]), to_string(v[1]), to_string(v[2])});
  return out;
}

std::string shape(const Cone& c) {
  if (c.is_zero()) return "zero";
  if (c.is_whole_space()) return "all of F3";
  if (!c.pointed()) return "not pointed, dim " + std::to_string(c.dimension());
  switch (c.dimension()) {
    case 1:
      return "ray";
    case 2:
      return "sector";
    default:
      return "pointed";
  }
}

}  // namespace

nlohmann::json cone_json(const Cone& cone) {
  return {{"generators", vectors_json(cone.generators())},
          {"normals", vectors_json(cone.normals())},
          {"dimension", cone.dimension()},
          {"pointed", cone.pointed()}};
}

nlohmann::json states_json(const ContactModel& model, const Topology& topo,
                           const std::vector<std::vector<ReactionPiece>>& reactions) {
  const Task& task = model.task();
  nlohmann::json states = nlohmann::json::array();
  for (const PrimaryState& s : topo.states.states) {
    nlohmann::json j = state_json(model, topo, s.id);
    j["kind"] = "primary";
    nlohmann::json pieces = nlohmann::json::array();
    for (const ReactionPiece& rp : reactions[static_cast<std::size_t>(s.id)]) {
      nlohmann::json p;
      if (rp.piece.cell >= 0) p["cell"] = rp.piece.cell;
      if (rp.piece.event >= 0) p["event"] = rp.piece.event;
      p["orientations"] = {orientation_json(rp.piece.range.from),
                           orientation_json(rp.piece.range.to)};
      p["reaction_nominal"] = cone_json(rp.cone);
      pieces.push_back(std::move(p));
    }
    j["pieces"] = std::move(pieces);
    states.push_back(std::move(j));
  }
  return {{"frame", "gripper"},
          {"friction", to_string(task.friction)},
          {"rho", to_string(task.rho)},
          {"states", std::move(states)}};
}

std::string states_table(const ContactModel& model, const Topology& topo,
                         const std::vector<std::vector<ReactionPiece>>& reactions) {
  std::ostringstream out;
  const Task& task = model.task();
  out << "states of " << task.file << ": " << topo.states.states.size()
      << " primary; forces in the gripper frame, (f_x, f_y, tau / rho), mu = "
      << to_string(task.friction) << ", rho = " << to_string(task.rho) << " mm\n";
  char line[512];
  std::snprintf(line, sizeof line, "  %4s  %-9s %5s %3s %6s  %-22s %4s  %s\n", "id", "kind",
                "order", "dim", "pieces", "DGr_n (nominal)", "gens", "contacts");
  out << line;
  for (const PrimaryState& s : topo.states.states) {
    const auto& pieces = reactions[static_cast<std::size_t>(s.id)];
    // The widest cone over the pieces (by dimension, then generators).
    const Cone* widest = nullptr;
    for (const ReactionPiece& rp : pieces)
      if (!widest || rp.cone.dimension() > widest->dimension() ||
          (rp.cone.dimension() == widest->dimension() &&
           rp.cone.generators().size() > widest->generators().size()))
        widest = &rp.cone;
    std::string contacts;
    for (int id : s.contacts)
      contacts +=
          (contacts.empty() ? "" : " ") + model.contacts()[static_cast<std::size_t>(id)].name;
    std::snprintf(line, sizeof line, "  %4d  %-9s %5d %3d %6zu  %-22s %4zu  %s\n", s.id, "primary",
                  s.order, s.dim, pieces.size(), widest ? shape(*widest).c_str() : "-",
                  widest ? widest->generators().size() : std::size_t{0}, contacts.c_str());
    out << line;
  }
  return out.str();
}

}  // namespace fineplan
