#include "io/plan_output.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "cspace/contact_names.h"
#include "io/json_output.h"

namespace fineplan {
namespace {

using Index = std::size_t;
Index at(int i) {
  return static_cast<Index>(i);
}

nlohmann::json vec_json(const Vec3& v) {
  return {to_string(v[0]), to_string(v[1]), to_string(v[2])};
}

// The margin in degrees, rounded down to 1e-3 (asin of the square root in
// double, less 1e-9 for its rounding).
std::string margin_deg(const Rational& sin2) {
  const double deg = std::asin(std::sqrt(sin2.get_d())) * 180.0 / 3.14159265358979323846 - 1e-9;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", std::floor(std::max(deg, 0.0) * 1000.0) / 1000.0);
  return buf;
}

// "s0 s11 s12" (or "n0 n3" with prefix 'n'), "-" when empty.
std::string ids_text(const std::vector<int>& ids, char prefix) {
  std::string s;
  for (int id : ids) {
    if (!s.empty()) s += ' ';
    s += prefix;
    s += std::to_string(id);
  }
  return s.empty() ? "-" : s;
}

std::string states_text(const std::vector<int>& ids) {
  return ids_text(ids, 's');
}

// "n3 {s0 s11 s12}": a node and its states.
std::string node_text(int id, const std::vector<int>& states) {
  std::string s = "n";
  s += std::to_string(id);
  s += " {";
  s += states_text(states);
  s += '}';
  return s;
}

std::string outcome_text(const Outcomes& o) {
  std::string s;
  if (o.self) s += "self ";
  if (o.free) s += "free ";
  s += states_text(o.states);
  return s;
}

std::string direction_text(const Vec3& t) {
  std::string s = "(";
  for (Index i = 0; i < 3; ++i) {
    if (i > 0) s += ", ";
    s += to_string(t[i]);
  }
  return s + ")";
}

// ---- reading ----------------------------------------------------------------

[[noreturn]] void bad(const std::string& key, const std::string& what) {
  throw std::runtime_error("plan file: " + key + ": " + what);
}

const nlohmann::json& field(const nlohmann::json& j, const std::string& key,
                            const std::string& where) {
  if (!j.is_object() || !j.contains(key)) bad(where + key, "missing");
  return j.at(key);
}

int int_of(const nlohmann::json& j, const std::string& key) {
  if (!j.is_number_integer()) bad(key, "not an integer");
  return j.get<int>();
}

std::vector<int> ints_of(const nlohmann::json& j, const std::string& key) {
  if (!j.is_array()) bad(key, "not a list");
  std::vector<int> out;
  for (Index i = 0; i < j.size(); ++i)
    out.push_back(int_of(j[i], key + "[" + std::to_string(i) + "]"));
  return out;
}

Rational rational_of(const nlohmann::json& j, const std::string& key) {
  if (!j.is_string()) bad(key, "not an exact rational string such as \"3/4\"");
  const std::optional<Rational> q = parse_rational(j.get<std::string>());
  if (!q) bad(key, "\"" + j.get<std::string>() + "\" is not an exact rational");
  return *q;
}

Vec3 vec_of(const nlohmann::json& j, const std::string& key) {
  if (!j.is_array() || j.size() != 3) bad(key, "not a list of three exact rationals");
  return {rational_of(j[0], key + "[0]"), rational_of(j[1], key + "[1]"),
          rational_of(j[2], key + "[2]")};
}

Outcomes outcomes_of(const nlohmann::json& j, const std::string& key) {
  if (!j.is_array()) bad(key, "not a list");
  Outcomes o;
  for (Index i = 0; i < j.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    if (j[i] == "self") {
      o.self = true;
    } else if (j[i] == "free") {
      o.free = true;
    } else {
      o.states.push_back(int_of(field(j[i], "state", k + "."), k + ".state"));
    }
  }
  return o;
}

}  // namespace

nlohmann::json plan_json(const ContactModel& model, const Topology& topo, const TaskPlan& plan) {
  const Task& task = model.task();
  nlohmann::json out;
  out["format"] = "fineplan-plan 1";
  out["task"] = task.file;
  out["complete"] = plan.complete();
  if (plan.float_labels) out["arithmetic"] = "float";  // the labels of fineplan-float
  out["depth"] = plan.depth;
  out["max_repeats"] = plan.max_repeats;
  out["frame"] = "world";
  out["coordinates"] = "(x, y, q = rho phi)";
  nlohmann::json start = nullptr;
  if (task.start)
    start = {coordinate_json(task.start->x), coordinate_json(task.start->y),
             orientation_json(task.start->phi)};
  if (plan.approach) {
    const Approach& a = *plan.approach;
    nlohmann::json swept = nlohmann::json::array();
    for (const Point2& p : a.swept) swept.push_back({coordinate_json(p.x), coordinate_json(p.y)});
    out["approach"] = {
        {"start", start},
        {"direction", vec_json(a.direction)},
        {"travel", to_string(a.travel)},
        {"speed_bound", to_string(a.speed_bound)},
        {"swept", swept},
        {"contacts", contacts_json(model, a.contacts)},
        {"first_states", a.states},
        {"claim",
         "c(s) = c0 + s V for c0 in the start box (start +- robot_position, +- "
         "robot_orientation) and V in the velocity ellipsoid (4.50): the start box is in ClI, "
         "the end box at s = travel is in CiI, and only the listed contacts' CU meet the swept "
         "prism (the hull of the two boxes over the orientations reached), so the first contact "
         "set lies in them and the first state is one of first_states (planner/approach.h)"}};
  } else {
    out["approach"] = {
        {"start", start},
        {"direction", nullptr},
        {"first_states", nullptr},
        {"note", plan.approach_note + ": every non-final state is an initial state (a universal "
                                      "plan)"}};
  }
  out["goal"] = {{"state", plan.finals.goal_state < 0 ? nlohmann::json(nullptr)
                                                      : nlohmann::json(plan.finals.goal_state)},
                 {"contacts", contacts_json(model, plan.finals.goal_contacts)}};
  out["goal_nodes"] = plan.finals.states;
  nlohmann::json nodes = nlohmann::json::array(), cert = nlohmann::json::array();
  for (const PlanNode& n : plan.nodes) {
    nodes.push_back(
        {{"id", n.id},
         {"candidates", n.candidates},
         {"direction", vec_json(n.direction)},
         {"outcomes", outcomes_json(model, topo, n.outcomes)},
         {"margin", {{"sin2", to_string(n.margin_sin2)}, {"deg", margin_deg(n.margin_sin2)}}},
         {"next", n.next},
         {"distance", n.distance}});
    nlohmann::json labels = nlohmann::json::array();
    for (Index i = 0; i < n.candidates.size(); ++i)
      labels.push_back(
          {{"state", n.candidates[i]}, {"outcomes", outcomes_json(model, topo, n.labels[i])}});
    cert.push_back(
        {{"node", n.id},
         {"triangle", {vec_json(n.vertices[0]), vec_json(n.vertices[1]), vec_json(n.vertices[2])}},
         {"labels", labels},
         {"excluded",
          "on the whole triangle, per candidate: self by an inward facet normal a of its "
          "reaction cone with <a, v> - |v| |P a| > 0 at the three vertices on every sub-piece; "
          "free by a contact whose normal generators e all have <v, e> + |v| |P e| <= 0 at the "
          "three vertices on every sub-piece; each state not listed by the same test on every "
          "generator of its transition (states/operators.h, outcome_sphere)"}});
  }
  out["nodes"] = nodes;
  nlohmann::json circuits = nlohmann::json::array();
  for (const PlanCircuit& c : plan.circuits)
    circuits.push_back({{"nodes", c.nodes}, {"max_repeats", plan.max_repeats}});
  out["circuits"] = circuits;
  out["certificate"] = cert;
  nlohmann::json uncovered = nlohmann::json::array();
  for (const NodeBlock& b : plan.blocks)
    uncovered.push_back(
        {{"node", b.node},
         {"candidates", plan.node_states[at(b.node)]},
         {"direction", b.triangle < 0 ? nlohmann::json(nullptr) : vec_json(b.direction)},
         {"sticks", b.sticks},
         {"frees", b.frees},
         {"outside", b.outside}});
  out["uncovered"] = uncovered;
  nlohmann::json dg = nlohmann::json::array();
  for (Index s = 0; s < plan.dgnom.size(); ++s) {
    const std::vector<int>& adj = topo.states.graph.neighbours(static_cast<int>(s));
    nlohmann::json to = nlohmann::json::array();
    for (int t : plan.dgnom[s].states)
      to.push_back({{"state", t}, {"nominal", std::binary_search(adj.begin(), adj.end(), t)}});
    dg.push_back(
        {{"state", s}, {"self", plan.dgnom[s].self}, {"free", plan.dgnom[s].free}, {"to", to}});
  }
  out["dgnom"] = dg;
  return out;
}

PlanClaims plan_claims(const nlohmann::json& j) {
  PlanClaims c;
  if (!j.is_object()) bad("(top)", "not a JSON object");
  if (field(j, "format", "") != "fineplan-plan 1") bad("format", "not \"fineplan-plan 1\"");
  c.depth = int_of(field(j, "depth", ""), "depth");
  c.max_repeats = int_of(field(j, "max_repeats", ""), "max_repeats");
  c.goal_nodes = ints_of(field(j, "goal_nodes", ""), "goal_nodes");
  const nlohmann::json& approach = field(j, "approach", "");
  if (!approach.is_object()) bad("approach", "not an object");
  if (approach.contains("direction") && !approach["direction"].is_null()) {
    PlanClaims::ApproachClaim a;
    a.direction = vec_of(approach["direction"], "approach.direction");
    a.travel = rational_of(field(approach, "travel", "approach."), "approach.travel");
    const nlohmann::json& names = field(approach, "contacts", "approach.");
    if (!names.is_array()) bad("approach.contacts", "not a list");
    for (const nlohmann::json& name : names) {
      if (!name.is_string()) bad("approach.contacts", "not a list of contact names");
      a.contacts.push_back(name.get<std::string>());
    }
    a.first_states = ints_of(field(approach, "first_states", "approach."), "approach.first_states");
    c.approach = std::move(a);
  }
  const nlohmann::json& nodes = field(j, "nodes", "");
  const nlohmann::json& cert = field(j, "certificate", "");
  if (!nodes.is_array() || !cert.is_array() || nodes.size() != cert.size())
    bad("certificate", "not one entry per node");
  for (Index i = 0; i < nodes.size(); ++i) {
    const std::string k = "nodes[" + std::to_string(i) + "].";
    const nlohmann::json& n = nodes[i];
    PlanClaims::Node node;
    node.id = int_of(field(n, "id", k), k + "id");
    node.candidates = ints_of(field(n, "candidates", k), k + "candidates");
    node.direction = vec_of(field(n, "direction", k), k + "direction");
    node.outcomes = outcomes_of(field(n, "outcomes", k), k + "outcomes");
    node.margin_sin2 =
        rational_of(field(field(n, "margin", k), "sin2", k + "margin."), k + "margin.sin2");
    node.next = ints_of(field(n, "next", k), k + "next");
    const std::string ck = "certificate[" + std::to_string(i) + "].";
    if (int_of(field(cert[i], "node", ck), ck + "node") != node.id)
      bad(ck + "node",
          "not the node " + std::to_string(node.id) + " of nodes[" + std::to_string(i) + "]");
    const nlohmann::json& tri = field(cert[i], "triangle", ck);
    if (!tri.is_array() || tri.size() != 3) bad(ck + "triangle", "not three directions");
    for (Index v = 0; v < 3; ++v)
      node.vertices[v] = vec_of(tri[v], ck + "triangle[" + std::to_string(v) + "]");
    c.nodes.push_back(std::move(node));
  }
  const nlohmann::json& circuits = field(j, "circuits", "");
  if (!circuits.is_array()) bad("circuits", "not a list");
  for (Index i = 0; i < circuits.size(); ++i) {
    const std::string k = "circuits[" + std::to_string(i) + "].";
    c.circuits.push_back(ints_of(field(circuits[i], "nodes", k), k + "nodes"));
  }
  return c;
}

std::string plan_table(const ContactModel& model, const TaskPlan& plan) {
  std::ostringstream out;
  if (plan.float_labels)
    out << "float build: the directions' outcome labels were decided in double and are not "
           "certified; fineplan verify re-checks them exactly\n";
  out << "goal: " << contact_names(model, plan.finals.goal_contacts) << "; final states "
      << states_text(plan.finals.states) << "\n";
  if (plan.approach) {
    const Approach& a = *plan.approach;
    out << "approach: from the start along (" << to_string(a.direction[0]) << ", "
        << to_string(a.direction[1]) << ", " << to_string(a.direction[2])
        << "), first contact certified within s = " << to_string(a.travel)
        << " (|t| mm): " << contact_names(model, a.contacts) << "; first states "
        << states_text(a.states) << "\n";
  } else {
    out << "approach: none (" << plan.approach_note << "); every non-final state is initial\n";
  }
  out << (plan.complete() ? "a complete plan" : "no complete plan") << ": " << plan.nodes.size()
      << " nodes with a direction, " << plan.uncovered.size() << " without (depth " << plan.depth
      << ", " << plan.sphere.size() << " triangles a state)\n";
  if (!plan.nodes.empty()) {
    out << "  node  dist  margin  direction (t_x, t_y, t_q)            outcomes ; candidates\n";
    for (const PlanNode& n : plan.nodes) {
      char head[32];
      std::snprintf(head, sizeof head, "  n%-4d %4d  %6s  ", n.id, n.distance,
                    margin_deg(n.margin_sin2).c_str());
      out << head << direction_text(n.direction) << "  " << outcome_text(n.outcomes) << " ; "
          << states_text(n.candidates) << "\n";
    }
  }
  for (const PlanCircuit& c : plan.circuits)
    out << "  soft circuit " << ids_text(c.nodes, 'n') << " (at most " << plan.max_repeats
        << " repetitions)\n";
  std::size_t shown = 0;
  for (const NodeBlock& b : plan.blocks) {
    if (shown++ == 12) {
      out << "  ... and " << plan.blocks.size() - 12 << " more (the JSON's \"uncovered\")\n";
      break;
    }
    out << "  " << node_text(b.node, plan.node_states[at(b.node)]) << ": no direction";
    if (b.triangle >= 0) {
      out << "; the least blocked " << direction_text(b.direction) << ":";
      if (!b.sticks.empty()) out << " may stick in " << states_text(b.sticks) << ";";
      if (!b.frees.empty()) out << " may lose contact from " << states_text(b.frees) << ";";
      if (!b.outside.empty())
        out << " may reach " << states_text(b.outside) << " (not every node of theirs has a plan);";
    }
    out << "\n";
  }
  return out.str();
}

std::string plan_dot(const TaskPlan& plan) {
  std::ostringstream out;
  out << "digraph plan {\n  rankdir=LR;\n  node [shape=box, fontname=\"Helvetica\"];\n";
  out << "  goal [shape=doubleoctagon, label=\"goal\\n"
      << states_text(plan.finals.states) << "\"];\n";
  std::vector<char> final(plan.dgnom.size());
  for (int f : plan.finals.states) final[at(f)] = 1;
  auto reaches_goal = [&](const Outcomes& o) {
    return std::any_of(o.states.begin(), o.states.end(), [&](int t) { return final[at(t)] != 0; });
  };
  // The approach from the start (fig. 6.3) to the nodes of its first states.
  std::vector<char> first(plan.node_states.size());
  if (plan.approach) {
    out << "  start [shape=circle, label=\"start\"];\n";
    for (std::size_t c = 0; c < plan.node_states.size(); ++c)
      for (int s : plan.approach->states)
        if (std::binary_search(plan.node_states[c].begin(), plan.node_states[c].end(), s)) {
          first[c] = 1;
          out << "  start -> n" << c
              << " [style=bold, label=\"approach t = " << direction_text(plan.approach->direction)
              << "\"];\n";
          break;
        }
  }
  for (const PlanNode& n : plan.nodes) {
    out << "  n" << n.id << " [label=\"" << node_text(n.id, n.candidates)
        << "\\nt = " << direction_text(n.direction) << "\"];\n";
    for (int d : n.next) out << "  n" << n.id << " -> n" << d << ";\n";
    if (reaches_goal(n.outcomes)) out << "  n" << n.id << " -> goal;\n";
  }
  if (plan.complete()) {
    out << "}\n";
    return out.str();
  }
  // Without a complete plan: the blocked nodes that may reach a final state
  // (the last step to the goal) and those of the first states, with what
  // blocks their least blocked direction: the states it may reach that have
  // a node without a plan (dashed), and the states that may stick or lose
  // contact (in the label).
  std::vector<char> target(plan.dgnom.size());
  std::size_t drawn = 0;
  for (const NodeBlock& b : plan.blocks) {
    const std::vector<int>& members = plan.node_states[at(b.node)];
    const bool near_goal = std::any_of(members.begin(), members.end(),
                                       [&](int s) { return reaches_goal(plan.dgnom[at(s)]); });
    if (!near_goal && first[at(b.node)] == 0) continue;
    ++drawn;
    out << "  n" << b.node << " [style=dashed, color=red, label=\"" << node_text(b.node, members)
        << ": no direction";
    if (b.triangle >= 0) out << "\\nbest t = " << direction_text(b.direction);
    if (!b.sticks.empty()) out << "\\nmay stick: " << states_text(b.sticks);
    if (!b.frees.empty()) out << "\\nmay lose contact: " << states_text(b.frees);
    out << "\"];\n";
    if (near_goal) out << "  n" << b.node << " -> goal [color=gray];\n";
    for (int t : b.outside) {
      out << "  n" << b.node << " -> s" << t << " [style=dashed, color=red];\n";
      target[at(t)] = 1;
    }
  }
  for (std::size_t t = 0; t < target.size(); ++t)
    if (target[t] != 0)
      out << "  s" << t << " [shape=ellipse, style=dashed, label=\"s" << t << "\"];\n";
  out << "  label=\"no complete plan: " << plan.uncovered.size()
      << " nodes without a direction; boxed: the " << drawn
      << " that may reach the goal or hold a first state, with what blocks them (red: states "
         "with a node without a plan)\";\n";
  out << "  labelloc=t;\n}\n";
  return out.str();
}

}  // namespace fineplan
