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

namespace {

nlohmann::json piece_json(const StatePiece& piece) {
  nlohmann::json p;
  if (piece.cell >= 0) p["cell"] = piece.cell;
  if (piece.event >= 0) p["event"] = piece.event;
  p["orientations"] = {orientation_json(piece.range.from), orientation_json(piece.range.to)};
  return p;
}

// The widest cone of the pieces (by dimension, then generators).
const Cone* widest(const std::vector<ReactionPiece>& pieces) {
  const Cone* w = nullptr;
  for (const ReactionPiece& rp : pieces)
    if (!w || rp.cone.dimension() > w->dimension() ||
        (rp.cone.dimension() == w->dimension() &&
         rp.cone.generators().size() > w->generators().size()))
      w = &rp.cone;
  return w;
}

}  // namespace

nlohmann::json complementary_state_json(const ContactModel& model, const ComplementaryState& s) {
  nlohmann::json sample = nullptr;
  if (s.witness)
    sample = {{"x", coordinate_json(s.witness->x)},
              {"y", coordinate_json(s.witness->y)},
              {"x_decimal", coordinate_decimal(s.witness->x)},
              {"y_decimal", coordinate_decimal(s.witness->y)},
              {"orientation", orientation_json(s.witness->phi)},
              {"cell", s.witness->cell}};
  nlohmann::json pieces = nlohmann::json::array();
  for (std::size_t i = 0; i < s.pieces.size(); ++i) {
    nlohmann::json p = piece_json(s.pieces[i]);
    p["touching"] = s.touching[i];
    pieces.push_back(std::move(p));
  }
  nlohmann::json span = nlohmann::json::array();
  if (!s.pieces.empty())
    span = {orientation_json(s.pieces.front().range.from),
            orientation_json(s.pieces.back().range.to)};
  return {{"id", s.id},
          {"contacts", contacts_json(model, s.contacts)},
          {"order", s.order},
          {"dim", s.dim},
          {"orientations", std::move(span)},
          {"sample", std::move(sample)},
          {"kind", "complementary"},
          {"pieces", std::move(pieces)},
          {"realization_pieces", nlohmann::json::array()}};
}

nlohmann::json states_json(const ContactModel& model, const Topology& topo,
                           const std::vector<std::vector<ReactionPiece>>& reactions,
                           const StateModel& observable, const ComplementaryStates* complementary) {
  const Task& task = model.task();
  nlohmann::json states = nlohmann::json::array();
  for (const PrimaryState& s : topo.states.states) {
    nlohmann::json j = state_json(model, topo, s.id);
    j["kind"] = "primary";
    nlohmann::json pieces = nlohmann::json::array();
    for (const ReactionPiece& rp : reactions[static_cast<std::size_t>(s.id)]) {
      nlohmann::json p = piece_json(rp.piece);
      p["reaction_nominal"] = cone_json(rp.cone);
      pieces.push_back(std::move(p));
    }
    j["pieces"] = std::move(pieces);
    const ObservableState& o = observable.states()[static_cast<std::size_t>(s.id)];
    nlohmann::json realization = nlohmann::json::array();
    for (std::size_t i = 0; i < o.reaction.size(); ++i) {
      nlohmann::json p = piece_json(o.reaction[i].piece);
      p["reaction"] = cone_json(o.reaction[i].cone);
      nlohmann::json dg = nlohmann::json::array();
      for (const ForceDomain::HalfSpace& h : o.force[i].halfspaces)
        dg.push_back(
            {{"normal", vectors_json({h.normal}).front()}, {"offset", to_string(h.offset)}});
      p["force_domain"] = std::move(dg);
      realization.push_back(std::move(p));
    }
    j["realization_pieces"] = std::move(realization);
    states.push_back(std::move(j));
  }
  if (complementary)
    for (const ComplementaryState& s : complementary->states)
      states.push_back(complementary_state_json(model, s));
  return {{"frame", "gripper"},
          {"friction", to_string(task.friction)},
          {"rho", to_string(task.rho)},
          {"force_box_inside_threshold", box_inside_threshold(task)},
          {"states", std::move(states)}};
}

std::string states_table(const ContactModel& model, const Topology& topo,
                         const std::vector<std::vector<ReactionPiece>>& reactions,
                         const StateModel& observable, const ComplementaryStates* complementary) {
  std::ostringstream out;
  const Task& task = model.task();
  out << "states of " << task.file << ": " << topo.states.states.size()
      << " primary; forces in the gripper frame, (f_x, f_y, tau / rho), mu = "
      << to_string(task.friction) << ", rho = " << to_string(task.rho) << " mm\n";
  if (!box_inside_threshold(task))
    out << "warning: the force box Ug(0) is not inside the threshold cylinder: a zero force can "
           "read as significant (raise force_threshold above force)\n";
  char line[512];
  std::snprintf(line, sizeof line, "  %4s  %-7s %5s %3s %6s  %-22s %-22s  %s\n", "id", "kind",
                "order", "dim", "pieces", "DGr_n (nominal)", "DGr (deviations)", "contacts");
  out << line;
  auto shape_of = [](const std::vector<ReactionPiece>& pieces) {
    const Cone* w = widest(pieces);
    return w ? shape(*w) + " (" + std::to_string(w->generators().size()) + ")" : std::string("-");
  };
  for (const PrimaryState& s : topo.states.states) {
    const auto& pieces = reactions[static_cast<std::size_t>(s.id)];
    const auto& dgr = observable.states()[static_cast<std::size_t>(s.id)].reaction;
    std::string contacts;
    for (int id : s.contacts)
      contacts +=
          (contacts.empty() ? "" : " ") + model.contacts()[static_cast<std::size_t>(id)].name;
    std::snprintf(line, sizeof line, "  %4d  %-7s %5d %3d %3zu/%-2zu  %-22s %-22s  %s\n", s.id,
                  "primary", s.order, s.dim, pieces.size(), dgr.size(), shape_of(pieces).c_str(),
                  shape_of(dgr).c_str(), contacts.c_str());
    out << line;
  }
  out << "pieces: nominal / under deviation (cells and events of the sweep); a cone's shape with "
         "its number of extreme rays\n";
  if (complementary) {
    const ComplementaryStats& st = complementary->stats;
    long witnessed = 0;
    for (const ComplementaryState& s : complementary->states) witnessed += s.witness ? 1 : 0;
    out << "complementary states (S2, outer: contact sets not primary, D(CB) = ∩ CUr nonempty): "
        << complementary->states.size() << ", " << witnessed << " with a certified witness; "
        << st.edges << " co-occurrence edges, " << st.vertex_groups << " vertex-on-vertex groups; "
        << st.regions << " CUr cell regions\n";
    for (const ComplementaryState& s : complementary->states) {
      std::string contacts;
      for (int id : s.contacts)
        contacts +=
            (contacts.empty() ? "" : " ") + model.contacts()[static_cast<std::size_t>(id)].name;
      std::snprintf(line, sizeof line, "  %4d  %-7s %5d %3d %6zu  %-45s  %s\n", s.id, "compl.",
                    s.order, s.dim, s.pieces.size(), s.witness ? "witnessed" : "no witness (outer)",
                    contacts.c_str());
      out << line;
    }
  }
  return out.str();
}

namespace {

nlohmann::json config_witness_json(const std::optional<ConfigWitness>& w) {
  if (!w) return nullptr;
  return {{"x", coordinate_json(w->x)},
          {"y", coordinate_json(w->y)},
          {"orientation", orientation_json(w->phi)},
          {"cell", w->cell}};
}

nlohmann::json force_witness_json(const std::optional<ForceWitness>& w) {
  if (!w) return nullptr;
  return vectors_json({w->g}).front();
}

}  // namespace

nlohmann::json confusable_json(const Confusable& confusable) {
  nlohmann::json out = nlohmann::json::array();
  for (const ConfusablePair& p : confusable.pairs) {
    nlohmann::json joint = nullptr;
    if (p.joint_config && p.joint_force)
      joint = {{"configuration", config_witness_json(p.joint_config)},
               {"force", force_witness_json(p.joint_force)}};
    out.push_back({{"states", {p.i, p.j}},
                   {"config", p.config},
                   {"force", p.force},
                   {"joint", p.joint},
                   {"config_witness", config_witness_json(p.config_witness)},
                   {"force_witness", force_witness_json(p.force_witness)},
                   {"joint_witness", std::move(joint)}});
  }
  return out;
}

std::string confusable_table(const ContactModel& model, const Topology& topo,
                             const Confusable& confusable) {
  // (conf? / jnt?: the flag without a certified witness, an outer answer.)
  std::ostringstream out;
  const ConfusableStats& st = confusable.stats;
  long config = 0, force = 0, joint = 0;
  for (const ConfusablePair& p : confusable.pairs) {
    config += p.config ? 1 : 0;
    force += p.force ? 1 : 0;
    joint += p.joint ? 1 : 0;
  }
  out << "confusable pairs (5.5.3, S16) of " << st.pairs << ": " << config << " config, " << force
      << " force, " << joint << " joint; unwitnessed (outer answers): " << st.config_unwitnessed
      << " config, " << st.joint_unwitnessed << " joint\n";
  out << "  force tests " << st.piece_pairs << " (box " << st.force_paths[0] << ", unbounded "
      << st.force_paths[1] << ", float vertex " << st.force_paths[2] << ", duality bounds "
      << st.force_paths[3] << ", enumeration " << st.force_paths[4] << "); cells " << st.cells
      << ", boxes meet " << st.cells_after_bbox << ", nonempty " << st.cells_nonempty << "; "
      << st.regions << " cell regions\n";
  auto names = [&](int id) {
    std::string s;
    for (int h : topo.states.states[static_cast<std::size_t>(id)].contacts)
      s += (s.empty() ? "" : " ") + model.contacts()[static_cast<std::size_t>(h)].name;
    return s;
  };
  // One line per pair that is config-confusable (the force-only pairs, whose
  // configurations never meet, are only counted above).
  char line[512];
  for (const ConfusablePair& p : confusable.pairs) {
    if (!p.config) continue;
    std::snprintf(line, sizeof line, "  %4d %4d  %-6s %-5s %-5s  %s | %s\n", p.i, p.j,
                  p.config ? (p.config_witness ? "config" : "conf?") : "-", p.force ? "force" : "-",
                  p.joint ? (p.joint_config ? "joint" : "jnt?") : "-", names(p.i).c_str(),
                  names(p.j).c_str());
    out << line;
  }
  return out.str();
}

nlohmann::json contiguity_json(const std::vector<Contiguity>& pairs) {
  nlohmann::json out = nlohmann::json::array();
  for (const Contiguity& c : pairs)
    out.push_back({{"states", {c.lower, c.upper}}, {"nominal", c.nominal}});
  return out;
}

std::string contiguity_table(const std::vector<Contiguity>& pairs) {
  std::ostringstream out;
  std::vector<const Contiguity*> deviation;
  for (const Contiguity& c : pairs)
    if (!c.nominal) deviation.push_back(&c);
  out << "possibly contiguous pairs (Prop 5.1, S6): " << pairs.size() << ", "
      << pairs.size() - deviation.size() << " joined in G-Nom, " << deviation.size()
      << " only under deviation";
  for (std::size_t k = 0; k < deviation.size() && k < 20; ++k)
    out << (k == 0 ? ": " : ", ") << deviation[k]->lower << "-" << deviation[k]->upper;
  if (deviation.size() > 20) out << ", ...";
  out << "\n";
  return out.str();
}

nlohmann::json estimate_json(const ContactModel& model, const StateModel& states,
                             const StateModel::Estimate& e, const Orientation& phi) {
  nlohmann::json candidates = nlohmann::json::array();
  for (int id : e.candidates) {
    const ObservableState& s = states.state(id);
    candidates.push_back({{"state", id},
                          {"contacts", contacts_json(model, s.contacts)},
                          {"kind", s.complementary ? "complementary" : "primary"}});
  }
  return {{"significant", e.significant},
          {"candidates", std::move(candidates)},
          {"free_possible", e.free_possible},
          {"orientation", orientation_json(phi)}};
}

}  // namespace fineplan
