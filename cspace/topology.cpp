#include "cspace/topology.h"

#include <algorithm>
#include <chrono>
#include <set>
#include <stdexcept>

namespace fineplan {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// v strictly inside the cell's open interval.
bool inside(const Cell& c, const OrientationValue& v) {
  return (c.from_minus_infinity || compare(c.lo, v) < 0) && compare(v, c.hi) < 0;
}

template <class FT>
bool same(const Pt<FT>& a, const Pt<FT>& b) {
  return a.x == b.x && a.y == b.y;
}

// p on the open segment (a, b), a != b: collinear and strictly between.
template <class FT>
bool on_open_segment(const Pt<FT>& p, const Pt<FT>& a, const Pt<FT>& b) {
  const FT dx = b.x - a.x, dy = b.y - a.y, px = p.x - a.x, py = p.y - a.y;
  if (dx * py - dy * px != 0) return false;
  const FT k = dx * px + dy * py;
  return k > 0 && k < dx * dx + dy * dy;
}

std::string where(const ContactModel& model, const Classification& c) {
  std::string names;
  for (int id : c.contacts) names += (names.empty() ? "" : ", ") + model.contacts()[id].name;
  return "{" + names + "}";
}

}  // namespace

Topology topology(const ContactModel& model,
                  const std::function<void(std::size_t, std::size_t)>& progress) {
  Topology out;
  auto start = std::chrono::steady_clock::now();
  out.sweep = sweep(model, progress);
  out.sweep_seconds = seconds_since(start);
  start = std::chrono::steady_clock::now();
  out.states = primary_states(model, out.sweep);
  out.states_seconds = seconds_since(start);
  return out;
}

ConfigurationLocation locate(const ContactModel& model, const Topology& topo, const Rational& x,
                             const Rational& y, const Orientation& phi) {
  ConfigurationLocation loc;
  const Sweep& sw = topo.sweep;
  const OrientationValue v = OrientationValue::of(phi);
  for (std::size_t k = 0; k < sw.events.size() && loc.event < 0; ++k)
    if (compare(v, sw.events[k].event.at) == 0) loc.event = static_cast<int>(k);
  for (std::size_t c = 0; c < sw.cells.size() && loc.event < 0 && loc.cell < 0; ++c)
    if (inside(sw.cells[c], v)) loc.cell = static_cast<int>(c);
  if (loc.event < 0 && loc.cell < 0)
    throw std::out_of_range("the orientation t = " + phi.t_string() +
                            " is outside the task's orientation window");
  loc.classification = classify<ExactPolicy>(model, x, y, phi);
  if (loc.classification.kind != ConfigClass::Contact) return loc;
  const std::vector<int>& contacts = loc.classification.contacts;
  const Pt<Rational> p{x, y};
  int vertex = -1, edge = -1;
  if (loc.event >= 0) {
    // phi is rational (or t = inf), so is the event and its slice.
    const auto& sl = *sw.events[loc.event].rational;
    for (std::size_t j = 0; j < sl.vertices.size() && vertex < 0; ++j)
      if (same(sl.vertices[j].at, p)) vertex = static_cast<int>(j);
    for (std::size_t j = 0; j < sl.edges.size() && vertex < 0 && edge < 0; ++j)
      if (sl.edges[j].contacts == contacts && on_open_segment(p, sl.edges[j].from, sl.edges[j].to))
        edge = static_cast<int>(j);
    if (vertex >= 0 && sl.vertices[vertex].contacts == contacts)
      loc.state = topo.states.event_vertex_state[loc.event][vertex];
    else if (edge >= 0)
      loc.state = topo.states.event_edge_state[loc.event][edge];
  } else {
    // Inside a cell the slice keeps its structure (certified): its vertices
    // are C-edge curves over the cell, evaluated exactly at phi.
    const auto& sl = sw.cells[loc.cell].slice;
    const Rational t = phi.t();
    const auto& curves = topo.states.cell_vertex_curve[loc.cell];
    // Only elements with the configuration's contact set can hold it.
    auto moved = [&](std::size_t j) {
      const CEdgeCurve& cv = curves[j];
      const Rational d = qpoly::eval(cv.d, t);
      if (d == 0) throw std::logic_error("locate: a cell vertex's curve has a pole in its cell");
      return Pt<Rational>{qpoly::eval(cv.nx, t) / d, qpoly::eval(cv.ny, t) / d};
    };
    auto end_vertex = [&](const Pt<Rational>& q) {
      for (std::size_t j = 0; j < sl.vertices.size(); ++j)
        if (same(sl.vertices[j].at, q)) return j;
      throw std::logic_error("locate: an edge end is not a slice vertex");
    };
    for (std::size_t j = 0; j < sl.vertices.size() && vertex < 0; ++j)
      if (sl.vertices[j].contacts == contacts && same(moved(j), p)) vertex = static_cast<int>(j);
    for (std::size_t j = 0; j < sl.edges.size() && vertex < 0 && edge < 0; ++j) {
      if (sl.edges[j].contacts != contacts) continue;
      if (on_open_segment(p, moved(end_vertex(sl.edges[j].from)),
                          moved(end_vertex(sl.edges[j].to))))
        edge = static_cast<int>(j);
    }
    if (vertex >= 0 && sl.vertices[vertex].contacts == contacts)
      loc.state = topo.states.cell_vertex_state[loc.cell][vertex];
    else if (edge >= 0)
      loc.state = topo.states.cell_edge_state[loc.cell][edge];
  }
  if (loc.state < 0)
    throw std::logic_error("locate: the contact configuration (" + to_string(x) + ", " +
                           to_string(y) + ", t = " + phi.t_string() + ") with contacts " +
                           where(model, loc.classification) +
                           " is on no element of its slice with that contact set");
  return loc;
}

std::vector<int> states_meeting(const Topology& topo, const Orientation& lo,
                                const Orientation& hi) {
  const OrientationValue a = OrientationValue::of(lo), b = OrientationValue::of(hi);
  const Sweep& sw = topo.sweep;
  const PrimaryStates& ps = topo.states;
  std::set<int> found;
  for (std::size_t c = 0; c < sw.cells.size(); ++c) {
    const Cell& cell = sw.cells[c];
    if (!((cell.from_minus_infinity || compare(cell.lo, b) < 0) && compare(a, cell.hi) < 0))
      continue;
    found.insert(ps.cell_edge_state[c].begin(), ps.cell_edge_state[c].end());
    found.insert(ps.cell_vertex_state[c].begin(), ps.cell_vertex_state[c].end());
  }
  for (std::size_t k = 0; k < sw.events.size(); ++k) {
    const OrientationValue& at = sw.events[k].event.at;
    if (compare(a, at) > 0 || compare(at, b) > 0) continue;
    found.insert(ps.event_edge_state[k].begin(), ps.event_edge_state[k].end());
    found.insert(ps.event_vertex_state[k].begin(), ps.event_vertex_state[k].end());
  }
  return {found.begin(), found.end()};
}

}  // namespace fineplan
