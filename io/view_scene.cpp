#include "io/view_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "cspace/contact_names.h"
#include "cspace/topology.h"
#include "planner/final_states.h"
#include "uncertainty/cell_region.h"

namespace fineplan {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double round_to(double v, double unit) {
  return std::round(v / unit) * unit;
}

// phi in degrees of an orientation value; `minus_infinity` for a cell's lo at
// t = -inf.
double degrees_of(const OrientationValue& v, bool minus_infinity = false) {
  if (minus_infinity) return -180;
  if (v.infinite) return 180;
  return 2 * std::atan(std::stod(v.to_string(17))) * 180 / std::numbers::pi;
}

// The rational t = tan(phi / 2) nearest in double (exact from the double).
Rational t_at(double phi_deg) {
  return Rational(std::tan(phi_deg * std::numbers::pi / 360));
}

struct XY {
  double x = kNaN, y = kNaN;
  bool valid() const { return !std::isnan(x); }
};

XY on_curve(const CEdgeCurve& c, const Rational& t) {
  const Rational d = qpoly::eval(c.d, t);
  if (sgn(d) == 0) return {};
  return {Rational(qpoly::eval(c.nx, t) / d).get_d(), Rational(qpoly::eval(c.ny, t) / d).get_d()};
}

// The index of the slice vertex at p (exact), or -1.
template <class S, class P>
int vertex_at(const S& slice, const P& p) {
  for (std::size_t i = 0; i < slice.vertices.size(); ++i)
    if (slice.vertices[i].at.x == p.x && slice.vertices[i].at.y == p.y) return static_cast<int>(i);
  return -1;
}

// Per sweep cell: its degrees, and every slice edge's two end vertices.
struct CellFrame {
  double lo = 0, hi = 0;
  std::vector<std::pair<int, int>> edge_ends;  // (-1, -1) when an end is not a vertex
};

class SceneBuilder {
 public:
  SceneBuilder(const ContactModel& model, const Topology& topo, const ViewOptions& options)
      : model_(model), topo_(topo), opt_(options) {
    const Task& task = model_.task();
    rho_ = task.rho.get_d();
    for (const Cell& c : topo_.sweep.cells) {
      CellFrame f;
      f.lo = degrees_of(c.lo, c.from_minus_infinity);
      f.hi = degrees_of(c.hi);
      for (const auto& e : c.slice.edges)
        f.edge_ends.emplace_back(vertex_at(c.slice, e.from), vertex_at(c.slice, e.to));
      frames_.push_back(std::move(f));
    }
    const std::size_t n = topo_.states.states.size();
    mesh_pos_.resize(n);
    mesh_idx_.resize(n);
  }

  nlohmann::json build() {
    nlohmann::json out;
    const Task& task = model_.task();
    out["task"] = task.file;
    out["rho"] = rho_;
    out["step_deg"] = opt_.step_deg;
    out["window_deg"] = window();
    out["states"] = states_json();
    cells();
    out["surfaces"] = surfaces_json();
    out["curves"] = curves_;
    events();
    out["points"] = points_;
    out["event_segments"] = event_segments_;
    out["slices"] = slices_json();
    out["focus"] = focus_json();
    out["plan"] = plan_json_of();
    out["counts"] = {{"states", topo_.states.states.size()},
                     {"surfaces", out["surfaces"].size()},
                     {"triangles", triangles_},
                     {"curves", curves_.size()},
                     {"points", points_.size()},
                     {"slices", out["slices"].size()}};
    return out;
  }

 private:
  double q_of(double phi_deg) const { return rho_ * phi_deg * std::numbers::pi / 180; }

  nlohmann::json window() const {
    const Task& task = model_.task();
    if (!task.orientation_window) return {-180, 180};
    const auto& w = *task.orientation_window;
    return {std::stod(w[0].degrees_decimal(17)), std::stod(w[1].degrees_decimal(17))};
  }

  // A point of the state's sample element (a cell's edge midpoint or vertex
  // at the cell's sample, or the event slice's element), in (x, y, q).
  nlohmann::json sample_point(const PrimaryState& s) const {
    if (s.cell >= 0) {
      const Cell& c = topo_.sweep.cells[static_cast<std::size_t>(s.cell)];
      const double q = q_of(std::stod(c.sample.degrees_decimal(17)));
      const auto e = static_cast<std::size_t>(s.element);
      if (s.on_edge) {
        const auto& ed = c.slice.edges[e];
        return {(ed.from.x.get_d() + ed.to.x.get_d()) / 2,
                (ed.from.y.get_d() + ed.to.y.get_d()) / 2, q};
      }
      return {c.slice.vertices[e].at.x.get_d(), c.slice.vertices[e].at.y.get_d(), q};
    }
    if (s.event >= 0) {
      const EventSlice& ev = topo_.sweep.events[static_cast<std::size_t>(s.event)];
      const double q = q_of(degrees_of(ev.event.at));
      const auto e = static_cast<std::size_t>(s.element);
      if (ev.rational) return element_point<ExactPolicy>(*ev.rational, s.on_edge, e, q);
      if (ev.algebraic) return element_point<RootPolicy>(*ev.algebraic, s.on_edge, e, q);
    }
    return nullptr;
  }

  template <class P>
  static nlohmann::json element_point(const Slice<P>& sl, bool on_edge, std::size_t e, double q) {
    if (on_edge) {
      const auto& ed = sl.edges[e];
      return {(P::to_double(ed.from.x) + P::to_double(ed.to.x)) / 2,
              (P::to_double(ed.from.y) + P::to_double(ed.to.y)) / 2, q};
    }
    return {P::to_double(sl.vertices[e].at.x), P::to_double(sl.vertices[e].at.y), q};
  }

  nlohmann::json states_json() const {
    nlohmann::json out = nlohmann::json::array();
    for (const PrimaryState& s : topo_.states.states) {
      nlohmann::json contacts = nlohmann::json::array();
      for (int h : s.contacts) contacts.push_back(contact_names(model_, {h}));
      double lo = degrees_of(s.lo, s.lo_from_minus_infinity), hi = degrees_of(s.hi);
      if (s.whole_circle) lo = -180, hi = 180;
      out.push_back({{"id", s.id},
                     {"dim", s.dim},
                     {"contact_ids", s.contacts},
                     {"contacts", contacts},
                     {"span_deg", {lo, hi}},
                     {"wraps", s.wraps},
                     {"at", sample_point(s)}});
    }
    return out;
  }

  // The orientations of the meshes in the cell: the ends (inset) and every
  // step between.
  std::vector<double> cell_samples(const CellFrame& f) const {
    const double width = f.hi - f.lo;
    const double inset = std::min(1e-6, width * 1e-4);
    const int n = std::max(1, static_cast<int>(std::ceil(width / opt_.step_deg)));
    std::vector<double> out;
    for (int k = 0; k <= n; ++k) out.push_back(f.lo + inset + (width - 2 * inset) * k / n);
    return out;
  }

  // Every slice vertex of cell c at orientation t, on its C-edge curve.
  std::vector<XY> vertices_at(std::size_t c, const Rational& t) const {
    std::vector<XY> out;
    for (const CEdgeCurve& curve : topo_.states.cell_vertex_curve[c])
      out.push_back(on_curve(curve, t));
    return out;
  }

  void cells() {
    for (std::size_t c = 0; c < frames_.size(); ++c) {
      const CellFrame& f = frames_[c];
      const std::vector<double> phis = cell_samples(f);
      // Every vertex at every sample orientation: at[k][j].
      std::vector<std::vector<XY>> at;
      for (double phi : phis) at.push_back(vertices_at(c, t_at(phi)));
      // C-edges: each vertex's curve.
      for (std::size_t j = 0; j < topo_.states.cell_vertex_curve[c].size(); ++j) {
        nlohmann::json pts = nlohmann::json::array();
        for (std::size_t k = 0; k < phis.size(); ++k)
          if (at[k][j].valid()) pts.push_back(triple(at[k][j], q_of(phis[k])));
        if (pts.size() >= 2)
          curves_.push_back({{"state", topo_.states.cell_vertex_state[c][j]}, {"points", pts}});
      }
      // C-faces: each edge between its ends' curves.
      for (std::size_t j = 0; j < f.edge_ends.size(); ++j) {
        const auto [a, b] = f.edge_ends[j];
        if (a < 0 || b < 0) continue;
        const auto s = static_cast<std::size_t>(topo_.states.cell_edge_state[c][j]);
        for (std::size_t k = 0; k + 1 < phis.size(); ++k) {
          const XY& a0 = at[k][static_cast<std::size_t>(a)];
          const XY& b0 = at[k][static_cast<std::size_t>(b)];
          const XY& a1 = at[k + 1][static_cast<std::size_t>(a)];
          const XY& b1 = at[k + 1][static_cast<std::size_t>(b)];
          if (!a0.valid() || !b0.valid() || !a1.valid() || !b1.valid()) continue;
          quad(s, {a0, b0, b1, a1},
               {q_of(phis[k]), q_of(phis[k]), q_of(phis[k + 1]), q_of(phis[k + 1])});
        }
      }
    }
  }

  static nlohmann::json triple(const XY& p, double q) {
    return {round_to(p.x, 1e-6), round_to(p.y, 1e-6), round_to(q, 1e-6)};
  }

  void quad(std::size_t s, const std::array<XY, 4>& p, const std::array<double, 4>& q) {
    auto& pos = mesh_pos_[s];
    auto& idx = mesh_idx_[s];
    const auto base = static_cast<int>(pos.size() / 3);
    for (std::size_t i = 0; i < 4; ++i) {
      pos.push_back(round_to(p[i].x, 1e-6));
      pos.push_back(round_to(p[i].y, 1e-6));
      pos.push_back(round_to(q[i], 1e-6));
    }
    for (int i : {0, 1, 2, 0, 2, 3}) idx.push_back(base + i);
    triangles_ += 2;
  }

  nlohmann::json surfaces_json() const {
    nlohmann::json out = nlohmann::json::array();
    for (std::size_t s = 0; s < mesh_pos_.size(); ++s)
      if (!mesh_idx_[s].empty())
        out.push_back({{"state", s}, {"positions", mesh_pos_[s]}, {"indices", mesh_idx_[s]}});
    return out;
  }

  // The event slices: C-vertices as points, and edges whose state has no
  // cell (a flush set at its parallel orientation) as segments.
  void events() {
    for (std::size_t e = 0; e < topo_.sweep.events.size(); ++e) {
      const EventSlice& ev = topo_.sweep.events[e];
      const double q = q_of(degrees_of(ev.event.at));
      if (ev.rational) event_elements<ExactPolicy>(*ev.rational, e, q);
      if (ev.algebraic) event_elements<RootPolicy>(*ev.algebraic, e, q);
    }
  }

  template <class P>
  void event_elements(const Slice<P>& sl, std::size_t e, double q) {
    const auto& states = topo_.states.states;
    for (std::size_t j = 0; j < sl.vertices.size(); ++j) {
      const int s = topo_.states.event_vertex_state[e][j];
      if (states[static_cast<std::size_t>(s)].dim != 0) continue;
      const XY p{P::to_double(sl.vertices[j].at.x), P::to_double(sl.vertices[j].at.y)};
      points_.push_back({{"state", s}, {"at", triple(p, q)}});
    }
    for (std::size_t j = 0; j < sl.edges.size(); ++j) {
      const int s = topo_.states.event_edge_state[e][j];
      if (states[static_cast<std::size_t>(s)].cell >= 0) continue;
      const XY a{P::to_double(sl.edges[j].from.x), P::to_double(sl.edges[j].from.y)};
      const XY b{P::to_double(sl.edges[j].to.x), P::to_double(sl.edges[j].to.y)};
      event_segments_.push_back({{"state", s}, {"points", {triple(a, q), triple(b, q)}}});
    }
  }

  // The cell whose open interval holds phi (in double), or -1.
  int cell_of(double phi) const {
    for (std::size_t c = 0; c < frames_.size(); ++c)
      if (frames_[c].lo < phi && phi < frames_[c].hi) return static_cast<int>(c);
    return -1;
  }

  // Every multiple of `step` in the window.
  std::vector<double> grid_orientations(double step) const {
    const nlohmann::json w = window();
    const double lo = w[0].get<double>(), hi = w[1].get<double>();
    std::vector<double> out;
    for (auto k = static_cast<long>(std::ceil(lo / step - 1e-9));
         static_cast<double>(k) * step <= hi + 1e-9; ++k)
      out.push_back(static_cast<double>(k) * step);
    return out;
  }

  // The slider's slices: at every multiple of the step in the window (nudged
  // off an event), each slice edge as a segment with its state.
  nlohmann::json slices_json() const {
    nlohmann::json out = nlohmann::json::array();
    for (const double phi : grid_orientations(opt_.step_deg)) {
      double at = phi;
      int c = cell_of(at);
      for (double nudge : {1e-7, -1e-7, 1e-4, -1e-4})
        if (c < 0) c = cell_of(at = phi + nudge);
      if (c < 0) continue;
      const auto cc = static_cast<std::size_t>(c);
      const std::vector<XY> v = vertices_at(cc, t_at(at));
      nlohmann::json segs = nlohmann::json::array();
      for (std::size_t j = 0; j < frames_[cc].edge_ends.size(); ++j) {
        const auto [a, b] = frames_[cc].edge_ends[j];
        if (a < 0 || b < 0) continue;
        const XY& pa = v[static_cast<std::size_t>(a)];
        const XY& pb = v[static_cast<std::size_t>(b)];
        if (!pa.valid() || !pb.valid()) continue;
        segs.push_back({round_to(pa.x, 1e-6), round_to(pa.y, 1e-6), round_to(pb.x, 1e-6),
                        round_to(pb.y, 1e-6), topo_.states.cell_edge_state[cc][j]});
      }
      // at_deg: where the slice is (phi_deg nudged off an event into a cell).
      out.push_back(
          {{"phi_deg", round_to(phi, 1e-9)}, {"at_deg", at}, {"q", q_of(at)}, {"segments", segs}});
    }
    return out;
  }

  // A region's boundary cycles as flat [x0, y0, x1, y1, ...] loops, arcs cut
  // into pieces of at most 3 degrees.
  static nlohmann::json loops_of(const CellRegion& r) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& cycle : r.boundary()) {
      std::vector<double> pts;
      for (const RegionCurve& rc : cycle) {
        pts.push_back(rc.x1);
        pts.push_back(rc.y1);
        if (!rc.arc) continue;
        double a1 = std::atan2(rc.y1 - rc.cy, rc.x1 - rc.cx);
        double a2 = std::atan2(rc.y2 - rc.cy, rc.x2 - rc.cx);
        double sweep = rc.ccw ? a2 - a1 : a1 - a2;
        while (sweep <= 0) sweep += 2 * std::numbers::pi;
        const int n =
            std::max(1, static_cast<int>(std::ceil(sweep / (3 * std::numbers::pi / 180))));
        for (int k = 1; k < n; ++k) {
          const double a = a1 + (rc.ccw ? 1 : -1) * sweep * k / n;
          pts.push_back(rc.cx + rc.radius * std::cos(a));
          pts.push_back(rc.cy + rc.radius * std::sin(a));
        }
      }
      for (double& p : pts) p = round_to(p, 1e-6);
      if (pts.size() >= 6) out.push_back(pts);
    }
    return out;
  }

  // DR and DC of the focus state at up to focus_slices orientations: those of
  // a grid ten times finer than the slider's at which every contact's CUr
  // envelope holds (the real orientations of the state, which reach past its
  // nominal span), evenly thinned.
  nlohmann::json focus_json() const {
    const int s = opt_.focus_state;
    if (s < 0 || opt_.cu == nullptr || opt_.cur == nullptr) return nullptr;
    const PrimaryState& st = topo_.states.states[static_cast<std::size_t>(s)];
    std::vector<double> phis;
    for (const double phi : grid_orientations(opt_.step_deg / 10)) {
      const Turn turn = Turn::from_t(t_at(phi));
      bool all = true;
      for (int h : st.contacts)
        all = all && orientation_in_envelope(opt_.cur->contacts[static_cast<std::size_t>(h)], turn);
      if (all) phis.push_back(phi);
    }
    const auto keep = static_cast<std::size_t>(std::max(1, opt_.focus_slices));
    std::vector<double> chosen;
    if (phis.size() <= keep) {
      chosen = phis;
    } else if (keep == 1) {
      chosen.push_back(phis[phis.size() / 2]);
    } else {
      for (std::size_t i = 0; i < keep; ++i)
        chosen.push_back(phis[i * (phis.size() - 1) / (keep - 1)]);
    }
    nlohmann::json dr = nlohmann::json::array(), dc = nlohmann::json::array();
    for (double phi : chosen) {
      const Turn turn = Turn::from_t(t_at(phi));
      const double q = q_of(phi);
      const CellRegion r = contacts_cut(model_, *opt_.cur, st.contacts, turn);
      if (!r.is_empty()) dr.push_back({{"phi_deg", phi}, {"q", q}, {"loops", loops_of(r)}});
      const CellRegion c = contacts_cut(model_, *opt_.cu, st.contacts, turn);
      if (!c.is_empty()) dc.push_back({{"phi_deg", phi}, {"q", q}, {"loops", loops_of(c)}});
    }
    return {{"state", s}, {"dr", dr}, {"dc", dc}};
  }

  // A plan file's exact number (a string, INTERFACE §3) in double.
  static double number_of(const nlohmann::json& j) {
    const auto r = j.is_string() ? parse_rational(j.get<std::string>()) : std::nullopt;
    return r ? r->get_d() : kNaN;
  }

  static nlohmann::json vec_of(const nlohmann::json& j) {
    if (!j.is_array() || j.size() != 3) return nullptr;
    return {number_of(j[0]), number_of(j[1]), number_of(j[2])};
  }

  // The plan's approach, nodes, blocked nodes and goal states (the plan file
  // has been checked by plan_claims).
  nlohmann::json plan_json_of() const {
    if (opt_.plan == nullptr) return nullptr;
    const nlohmann::json& p = *opt_.plan;
    nlohmann::json out;
    out["complete"] = p.value("complete", false);
    out["goal_states"] = p.value("goal_nodes", nlohmann::json::array());
    const Task& task = model_.task();
    if (task.start)
      out["start"] = {task.start->x.get_d(), task.start->y.get_d(),
                      q_of(std::stod(task.start->phi.degrees_decimal(17)))};
    if (p.contains("approach") && p["approach"].is_object() &&
        !p["approach"]["direction"].is_null())
      out["approach"] = {
          {"direction", vec_of(p["approach"]["direction"])},
          {"first_states", p["approach"].value("first_states", nlohmann::json::array())}};
    nlohmann::json nodes = nlohmann::json::array();
    for (const auto& n : p.value("nodes", nlohmann::json::array()))
      nodes.push_back({{"id", n.value("id", -1)},
                       {"candidates", n.value("candidates", nlohmann::json::array())},
                       {"direction", vec_of(n.value("direction", nlohmann::json()))},
                       {"next", n.value("next", nlohmann::json::array())},
                       {"blocked", false}});
    for (const auto& b : p.value("uncovered", nlohmann::json::array()))
      nodes.push_back({{"id", b.value("node", -1)},
                       {"candidates", b.value("candidates", nlohmann::json::array())},
                       {"direction", vec_of(b.value("direction", nlohmann::json()))},
                       {"next", nlohmann::json::array()},
                       {"blocked", true},
                       {"sticks", b.value("sticks", nlohmann::json::array())},
                       {"frees", b.value("frees", nlohmann::json::array())},
                       {"outside", b.value("outside", nlohmann::json::array())}});
    out["nodes"] = nodes;
    return out;
  }

  const ContactModel& model_;
  const Topology& topo_;
  const ViewOptions& opt_;
  double rho_ = 1;
  std::vector<CellFrame> frames_;
  std::vector<std::vector<double>> mesh_pos_;
  std::vector<std::vector<int>> mesh_idx_;
  long triangles_ = 0;
  nlohmann::json curves_ = nlohmann::json::array();
  nlohmann::json points_ = nlohmann::json::array();
  nlohmann::json event_segments_ = nlohmann::json::array();
};

}  // namespace

nlohmann::json view_scene(const ContactModel& model, const Topology& topo,
                          const ViewOptions& options) {
  return SceneBuilder(model, topo, options).build();
}

int goal_state_or_none(const ContactModel& model, const Topology& topo) {
  if (!model.task().goal) return -1;
  try {
    const FinalStates f = final_states(model, topo);
    if (f.goal_state >= 0) return f.goal_state;
    return f.states.empty() ? -1 : f.states.front();
  } catch (const GoalRefused&) {
    return -1;  // a refused goal: nothing to focus on
  }
}

}  // namespace fineplan
