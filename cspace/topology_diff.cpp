// The topology in doubles and the comparison of the two builds
// (cspace/topology_diff.h).
#include "cspace/topology_diff.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace fineplan {
namespace {

constexpr double kMatchTol = 1e-6;  // compare_topologies
constexpr double kInf = HUGE_VAL;

std::string decimal17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
template <class A>
double approx(const BasicOrientationValue<A>& v) {
  return v.infinite ? kInf : A::to_double(v.t);
}

double to_d(const Rational& v) {
  return v.get_d();
}
double to_d(const RootNumber& v) {
  return v.approx();
}
Slice<FloatPolicy> to_float_slice(const Slice<FloatPolicy>& s, double /*t*/) {
  return s;
}
// An exact slice in doubles (a Q(t*) one at the double of t*).
template <class P>
Slice<FloatPolicy> to_float_slice(const Slice<P>& s, double t) {
  Slice<FloatPolicy> out;
  out.orientation = s.root ? Orientation::from_t(Rational(t)) : s.orientation;
  for (const auto& v : s.vertices)
    out.vertices.push_back({{to_d(v.at.x), to_d(v.at.y)}, v.contacts});
  for (const auto& e : s.edges)
    out.edges.push_back(
        {{to_d(e.from.x), to_d(e.from.y)}, {to_d(e.to.x), to_d(e.to.y)}, e.contacts});
  return out;
}

// Either build's sweep and states in the float form.
template <class A>
FloatTopology float_form(const BasicSweep<A>& sweep, const BasicPrimaryStates<A>& ps) {
  FloatTopology f;
  f.stats = sweep.stats;
  for (const BasicEventSlice<A>& e : sweep.events) {
    FloatEvent fe;
    fe.infinite = e.event.at.infinite;
    fe.t = fe.infinite ? 0.0 : approx(e.event.at);
    fe.kinds = e.event.kinds;
    std::sort(fe.kinds.begin(), fe.kinds.end());
    fe.kinds.erase(std::unique(fe.kinds.begin(), fe.kinds.end()), fe.kinds.end());
    fe.slice = e.rational ? to_float_slice(*e.rational, fe.t) : to_float_slice(*e.algebraic, fe.t);
    f.events.push_back(std::move(fe));
  }
  for (const BasicCell<A>& c : sweep.cells) {
    FloatCell fc;
    fc.from_minus_infinity = c.from_minus_infinity;
    fc.lo = c.from_minus_infinity ? -kInf : approx(c.lo);
    fc.hi = approx(c.hi);
    fc.sample_t = c.sample.t().get_d();
    fc.slice = to_float_slice(c.slice, fc.sample_t);
    f.cells.push_back(std::move(fc));
  }
  for (const BasicPrimaryState<A>& s : ps.states) {
    FloatState fs;
    fs.id = s.id;
    fs.contacts = s.contacts;
    fs.order = s.order;
    fs.dim = s.dim;
    fs.wraps = s.wraps;
    fs.whole_circle = s.whole_circle;
    fs.lo_infinite = s.lo_from_minus_infinity || s.lo.infinite;
    fs.lo_t = s.lo_from_minus_infinity ? -kInf : approx(s.lo);
    fs.hi_infinite = s.hi.infinite;
    fs.hi_t = approx(s.hi);
    const Slice<FloatPolicy>& sl = s.cell >= 0 ? f.cells[s.cell].slice : f.events[s.event].slice;
    if (s.on_edge) {
      const auto& e = sl.edges[s.element];
      fs.x = (e.from.x + e.to.x) / 2;
      fs.y = (e.from.y + e.to.y) / 2;
    } else {
      fs.x = sl.vertices[s.element].at.x;
      fs.y = sl.vertices[s.element].at.y;
    }
    if (s.cell >= 0) {
      fs.t = f.cells[s.cell].sample_t;
    } else {
      fs.t_infinite = f.events[s.event].infinite;
      fs.t = fs.t_infinite ? kInf : f.events[s.event].t;
    }
    f.states.push_back(std::move(fs));
  }
  for (auto [a, b] : ps.graph.edges()) f.adjacency.emplace_back(a, b);
  return f;
}

void note(TopologyDiff& d, std::string line) {
  if (d.details.size() < 40) d.details.push_back(std::move(line));
}
std::string span_text(const FloatState& s) {
  if (s.whole_circle) return "the whole circle";
  return std::string(s.wraps ? "through 180 deg " : "") + "t in [" + decimal17(s.lo_t) + ", " +
         decimal17(s.hi_t) + "]";
}
std::string describe(const ContactModel& model, const FloatState& s) {
  std::string c;
  for (int id : s.contacts) c += (c.empty() ? "" : ",") + model.contacts()[id].name;
  return "{" + c + "} dim " + std::to_string(s.dim) + " " + span_text(s) + " at (" +
         decimal17(s.x) + ", " + decimal17(s.y) + ", " + decimal17(s.t) + ")";
}

bool t_close(double a, double b) {
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::abs(a - b) <= kMatchTol * std::max(1.0, std::abs(b));
}

}  // namespace

FloatTopology float_topology(const ContactModel& model,
                             const std::function<void(std::size_t, std::size_t)>& progress) {
  const BasicSweep<FloatArithmetic> sweep = basic_sweep<FloatArithmetic>(model, progress);
  return float_form(sweep, basic_primary_states<FloatArithmetic>(model, sweep));
}

FloatTopology float_topology_from_exact(const ContactModel& /*model*/, const Sweep& sweep,
                                        const PrimaryStates& ps) {
  return float_form(sweep, ps);
}

TopologyDiff compare_topologies(const ContactModel& model, const Sweep& exact_sweep,
                                const PrimaryStates& exact_states, const FloatTopology& f) {
  const FloatTopology e = float_topology_from_exact(model, exact_sweep, exact_states);
  TopologyDiff d;
  d.exact_events = e.events.size();
  d.float_events = f.events.size();
  d.exact_states = e.states.size();
  d.float_states = f.states.size();
  d.exact_adjacency = e.adjacency.size();
  d.float_adjacency = f.adjacency.size();
  // Events: both sorted in the order of phi; a merge walk.
  auto key = [](const FloatEvent& x) { return x.infinite ? kInf : x.t; };
  std::size_t i = 0, j = 0;
  while (i < e.events.size() || j < f.events.size()) {
    if (i < e.events.size() && j < f.events.size() && t_close(key(f.events[j]), key(e.events[i]))) {
      ++i, ++j;
      continue;
    }
    const bool missing =
        j == f.events.size() || (i < e.events.size() && key(e.events[i]) < key(f.events[j]));
    if (missing) {
      note(d, "event missing: t = " + decimal17(key(e.events[i])));
      ++d.events_missing, ++i;
    } else {
      note(d, "event extra: t = " + decimal17(key(f.events[j])));
      ++d.events_extra, ++j;
    }
  }
  // States: one to one on (contacts, dim) with matching spans.
  std::map<std::pair<std::vector<int>, int>, std::vector<int>> float_by_key;
  for (std::size_t s = 0; s < f.states.size(); ++s)
    float_by_key[{f.states[s].contacts, f.states[s].dim}].push_back(static_cast<int>(s));
  std::vector<bool> used(f.states.size(), false);
  for (const FloatState& s : e.states) {
    bool found = false;
    auto it = float_by_key.find({s.contacts, s.dim});
    if (it != float_by_key.end())
      for (int k : it->second) {
        const FloatState& g = f.states[k];
        if (used[k] || g.wraps != s.wraps || g.whole_circle != s.whole_circle ||
            !t_close(g.lo_t, s.lo_t) || !t_close(g.hi_t, s.hi_t))
          continue;
        used[k] = true;
        found = true;
        break;
      }
    if (!found && s.dim >= 0 && s.dim <= 2) {
      note(d, "state missing: " + describe(model, s));
      ++d.states_missing;
      ++d.missing_by_dim[s.dim];
    }
  }
  for (std::size_t k = 0; k < f.states.size(); ++k)
    if (!used[k] && f.states[k].dim >= 0 && f.states[k].dim <= 2) {
      note(d, "state extra: " + describe(model, f.states[k]));
      ++d.states_extra;
      ++d.extra_by_dim[f.states[k].dim];
    }
  // C-vertices: on their contact set, nearest first.
  std::vector<bool> vused(f.states.size(), false);
  for (const FloatState& s : e.states) {
    if (s.dim != 0) continue;
    int best = -1;
    double best_dist = kInf;
    for (std::size_t k = 0; k < f.states.size(); ++k) {
      const FloatState& g = f.states[k];
      if (g.dim != 0 || vused[k] || g.contacts != s.contacts) continue;
      const double dt = (std::isinf(g.t) || std::isinf(s.t))
                            ? (g.t == s.t ? 0.0 : kInf)
                            : std::abs(g.t - s.t) / std::max(1.0, std::abs(s.t));
      const double dist = std::max({std::abs(g.x - s.x), std::abs(g.y - s.y), dt});
      if (dist < best_dist) {
        best_dist = dist;
        best = static_cast<int>(k);
      }
    }
    if (best < 0) {
      ++d.c_vertices_missing;
      continue;
    }
    vused[best] = true;
    if (best_dist > kMatchTol) ++d.c_vertices_moved;
  }
  for (std::size_t k = 0; k < f.states.size(); ++k)
    if (f.states[k].dim == 0 && !vused[k]) ++d.c_vertices_extra;
  return d;
}

}  // namespace fineplan
