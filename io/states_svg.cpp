#include "io/states_svg.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "cspace/contact_names.h"
#include "cspace/topology.h"
#include "io/svg_canvas.h"
#include "uncertainty/cell_region.h"

namespace fineplan {
namespace {

using P2 = std::pair<double, double>;

const char* kDr = "#1f77b4";      // DR, DGr_n
const char* kDc = "#ff7f0e";      // DC, DGr
const char* kState = "#d62728";   // the state's own elements
const char* kStatic = "#7f7f7f";  // static objects
const char* kCut = "#2ca02c";     // the threshold

std::string fixed(double v, int places) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", places, v);
  return buf;
}

// A short decimal: 3 significant digits, no exponent for ordinary sizes.
std::string short_number(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

double degrees(const Orientation& phi) {
  if (phi.is_infinite()) return 180;
  return 2 * std::atan(phi.t().get_d()) * 180 / std::numbers::pi;
}

double turn_degrees(const Turn& t) {
  return t.radians() * 180 / std::numbers::pi;
}

const char* dimension_name(int dim) {
  return dim == 2 ? "C-face" : dim == 1 ? "C-edge" : "C-vertex";
}

std::string state_file(const char* prefix, int id) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%s_s%03d.svg", prefix, id);
  return buf;
}

std::string state_title(const PrimaryState& s) {
  return "state " + std::to_string(s.id) + " (" + dimension_name(s.dim) + ", order " +
         std::to_string(s.order) + ")";
}

std::string contacts_text(const ContactModel& model, const PrimaryState& s) {
  return "contacts " + contact_names(model, s.contacts, ", ");
}

// Sutherland-Hodgman: the part of a convex polygon where a x + b y + c >= 0
// (within a relative tolerance, so that a pair of opposite half-planes keeps
// their common line).
SvgPoints clip(const SvgPoints& poly, double a, double b, double c) {
  SvgPoints out;
  double size = 0;
  for (auto [x, y] : poly) size = std::max({size, std::fabs(x), std::fabs(y)});
  const double tol = 1e-9 * (std::fabs(a) * size + std::fabs(b) * size + std::fabs(c));
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const P2 p = poly[i], q = poly[(i + 1) % n];
    const double vp = a * p.first + b * p.second + c, vq = a * q.first + b * q.second + c;
    const bool ip = vp >= -tol, iq = vq >= -tol;
    if (ip) out.push_back(p);
    if (ip != iq && std::fabs(vp - vq) > 0) {
      const double t = vp / (vp - vq);
      out.push_back({p.first + t * (q.first - p.first), p.second + t * (q.second - p.second)});
    }
  }
  return out;
}

SvgPoints square(double r) {
  return {{-r, -r}, {r, -r}, {r, r}, {-r, r}};
}

std::array<double, 3> unit(const Vec3& v) {
  std::array<double, 3> d{v[0].get_d(), v[1].get_d(), v[2].get_d()};
  const double m = std::max({std::fabs(d[0]), std::fabs(d[1]), std::fabs(d[2])});
  if (m > 0)
    for (double& x : d) x /= m;
  return d;
}

// A tick step of about a fifth of `range`: 1, 2 or 5 times a power of ten.
double tick_step(double range) {
  const double raw = range / 5, p = std::pow(10, std::floor(std::log10(raw)));
  return raw / p >= 5 ? 5 * p : raw / p >= 2 ? 2 * p : p;
}

// Axes through the origin (when in view) and ticks with numbers along the
// bottom and left of the view [x0, x1] x [y0, y1].
void axes(SvgCanvas& svg, double x0, double y0, double x1, double y1, const std::string& xname,
          const std::string& yname) {
  const std::string light = "stroke:#cccccc;stroke-width:0.6";
  const double sx = tick_step(x1 - x0), sy = tick_step(y1 - y0);
  auto tick = [](double v, double step) {
    const int places = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
    return fixed(std::fabs(v) < step / 1e6 ? 0 : v, places);
  };
  for (double x = std::ceil(x0 / sx) * sx; x <= x1; x += sx) {
    svg.line(x, y0, x, y1, light);
    if (x - x0 > 0.25 * sx) svg.label(x, y0, -8, -4, tick(x, sx), 10, "fill:#555555");
  }
  for (double y = std::ceil(y0 / sy) * sy; y <= y1; y += sy) {
    svg.line(x0, y, x1, y, light);
    if (y - y0 > 0.25 * sy && y1 - y > 0.1 * sy)
      svg.label(x0, y, 3, -3, tick(y, sy), 10, "fill:#555555");
  }
  const std::string axis = "stroke:#444444;stroke-width:1";
  if (y0 <= 0 && 0 <= y1) svg.line(x0, 0, x1, 0, axis);
  if (x0 <= 0 && 0 <= x1) svg.line(0, y0, 0, y1, axis);
  svg.label(x1, y0, -8 - 7.0 * static_cast<double>(xname.size()), -18, xname, 12,
            "font-style:italic");
  svg.label(x0, y1, 30, 14, yname, 12, "font-style:italic");
}

// The legend: one line per entry, a swatch in `style` (a line style) and text.
struct Legend {
  std::vector<std::pair<std::string, std::string>> entries;
  void add(std::string style, std::string text) {
    entries.push_back({std::move(style), std::move(text)});
  }
  // A line of text without a swatch.
  void note(std::string text) { entries.push_back({"", std::move(text)}); }
  void draw(SvgCanvas& svg) const {
    svg.footer(18.0 * static_cast<double>(entries.size()) + 10, 700);
    double y = 16;
    for (const auto& [style, text] : entries) {
      if (!style.empty()) svg.footer_line(10, y - 4, 34, y - 4, style);
      svg.footer_text(style.empty() ? 10 : 42, y, text, 12);
      y += 18;
    }
  }
};

SvgPath region_path(const CellRegion& region) {
  SvgPath path;
  for (const auto& cycle : region.boundary()) {
    if (cycle.empty()) continue;
    path.move(cycle.front().x1, cycle.front().y1);
    for (const RegionCurve& rc : cycle) {
      if (rc.arc)
        path.arc(rc.radius, rc.ccw, rc.x2, rc.y2);
      else
        path.line(rc.x2, rc.y2);
    }
    path.close();
  }
  return path;
}

// ---------------------------------------------------------------------------
// The piece of a state that its pictures show: a realization piece that is a
// cell (the state's own sample cell when it is one), with its sample
// orientation, its DGr and DG, and the nominal DGr_n of the same cell (or the
// state's first nominal piece).
struct Shown {
  std::size_t piece = 0;  // index in ObservableState::reaction
  int cell = -1;
  Orientation phi;
  const Cone* nominal = nullptr;
  bool nominal_same_cell = false;
};

std::optional<Shown> shown_piece(const StateModel& m, const ObservableState& os,
                                 const PrimaryState& s, const std::vector<ReactionPiece>& nominal) {
  std::optional<Shown> best;
  for (std::size_t k = 0; k < os.reaction.size(); ++k) {
    const int cell = os.reaction[k].piece.cell;
    if (cell < 0) continue;
    if (!best || cell == s.cell) {
      best = Shown{k, cell, m.topology().sweep.cells[static_cast<std::size_t>(cell)].sample};
      if (cell == s.cell) break;
    }
  }
  if (!best) return best;
  for (const ReactionPiece& p : nominal)
    if (p.piece.cell == best->cell) {
      best->nominal = &p.cone;
      best->nominal_same_cell = true;
    }
  if (!best->nominal && !nominal.empty()) best->nominal = &nominal.front().cone;
  return best;
}

std::string range_text(const StateModel& m, const PrimaryState& s, const Shown& sh) {
  const TurnRange& r = m.states()[static_cast<std::size_t>(s.id)].reaction[sh.piece].piece.range;
  std::string out(1, '[');  // (not "[" + string: GCC 12's false -Wrestrict)
  out += fixed(turn_degrees(r.from), 1);
  out += ", ";
  out += fixed(turn_degrees(r.to), 1);
  return out + "] deg";
}

std::string piece_text(const StateModel& m, const PrimaryState& s, const Shown& sh) {
  const TurnRange& r = m.states()[static_cast<std::size_t>(s.id)].reaction[sh.piece].piece.range;
  return "realization piece: cell " + std::to_string(sh.cell) + ", [" +
         fixed(turn_degrees(r.from), 3) + ", " + fixed(turn_degrees(r.to), 3) +
         "] deg (sample phi = " + fixed(degrees(sh.phi), 3) + " deg)";
}

// ---------------------------------------------------------------------------
// DR and DC in the (x, y) slice.

// The intersection over `contacts` of each contact's region (nullopt-free:
// empty when a contact has none).
template <class F>
CellRegion intersect_all(const std::vector<int>& contacts, F region_of) {
  std::optional<CellRegion> acc;
  for (int h : contacts) {
    CellRegion r = region_of(h);
    acc = acc ? intersection(*acc, r) : std::move(r);
    if (acc->is_empty()) break;
  }
  return acc ? std::move(*acc) : CellRegion();
}

CellRegion piece_region(const ContactModel& model, const Envelopes& env, int h, int cell) {
  const ContactEnvelope& e = env.contacts[static_cast<std::size_t>(h)];
  CellRegion out;
  for (const EnvelopeCell& c : e.cells)
    if (c.topology_cell == cell)
      out = region_union(out, cell_region(model, e, c, env.requested_slack));
  return out;
}

// The slice drawn with DR and DC: the cell's when phi is its sample, else the
// rational event slice at phi (nullptr when there is none).
struct DrawnSlice {
  const Slice<ExactPolicy>* slice = nullptr;
  const std::vector<int>* edge_state = nullptr;
  const std::vector<int>* vertex_state = nullptr;
};

DrawnSlice slice_at(const Topology& topo, int cell, const Orientation& phi) {
  const auto c = static_cast<std::size_t>(cell);
  if (topo.sweep.cells[c].sample == phi)
    return {&topo.sweep.cells[c].slice, &topo.states.cell_edge_state[c],
            &topo.states.cell_vertex_state[c]};
  for (std::size_t e = 0; e < topo.sweep.events.size(); ++e) {
    const auto& r = topo.sweep.events[e].rational;
    if (r && r->orientation == phi)
      return {&*r, &topo.states.event_edge_state[e], &topo.states.event_vertex_state[e]};
  }
  return {};
}

struct DrDc {
  CellRegion dr, dc, dr_piece;
};

// A candidate of the DR and DC picture: a state, one of its realization pieces
// that is a cell and an orientation of its range (the cell's sample or an end).
struct DrDcCandidate {
  int state = -1;
  std::size_t piece = 0;
  int cell = -1;
  Orientation phi;
  double distance = 0;   // degrees from the goal's orientation
  bool nominal = false;  // the state has elements in the slice at phi
  bool sample = false;   // phi is the cell's sample (not an end of its range)
};

std::string dr_dc_picture(const StateModel& m, const PrimaryState& s, const DrDcCandidate& at,
                          const DrDc& r) {
  const ContactModel& model = m.model();
  const Task& task = model.task();
  const Topology& topo = m.topology();
  const DrawnSlice ds = slice_at(topo, at.cell, at.phi);
  // The view: DC, DR and DR over the piece; where that is a long thin band, a
  // window of a tenth of its length at the centre of DR. At least 40% as tall
  // as wide (and wide as tall), padded.
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const CellRegion* g : {&r.dc, &r.dr, &r.dr_piece})
    if (auto b = g->bbox()) {
      x0 = std::min(x0, b->xmin.get_d()), x1 = std::max(x1, b->xmax.get_d());
      y0 = std::min(y0, b->ymin.get_d()), y1 = std::max(y1, b->ymax.get_d());
    }
  std::string zoom;
  if (auto b = r.dr.bbox()) {
    const double w = b->xmax.get_d() - b->xmin.get_d(), h = b->ymax.get_d() - b->ymin.get_d();
    const double big = std::max(w, h);
    if (std::min(w, h) < 0.1 * big) {
      const double cx = (b->xmin.get_d() + b->xmax.get_d()) / 2,
                   cy = (b->ymin.get_d() + b->ymax.get_d()) / 2, half = 0.05 * big;
      x0 = cx - half, x1 = cx + half, y0 = cy - half, y1 = cy + half;
      zoom = "; zoomed: " + short_number(2 * half) + " mm at the centre of DR";
    }
  }
  const double big = std::max({x1 - x0, y1 - y0, 1e-3});
  const double gx = std::max(0.0, 0.4 * big - (x1 - x0)) / 2,
               gy = std::max(0.0, 0.4 * big - (y1 - y0)) / 2;
  x0 -= gx + 0.08 * big, x1 += gx + 0.08 * big, y0 -= gy + 0.08 * big, y1 += gy + 0.08 * big;
  SvgCanvas svg(x0, y0, x1, y1, 640, 10);
  axes(svg, x0, y0, x1, y1, "x (mm)", "y (mm)");
  for (const StaticObject& o : task.statics) {
    SvgPoints pts;
    for (const Point2& v : o.vertices) pts.push_back({v.x.get_d(), v.y.get_d()});
    svg.polygon(pts, std::string("fill:") + kStatic + ";fill-opacity:0.25;stroke:" + kStatic,
                o.name);
  }
  svg.path(region_path(r.dc),
           std::string("fill:") + kDc + ";fill-opacity:0.3;stroke:" + kDc + ";stroke-width:1");
  svg.path(region_path(r.dr),
           std::string("fill:#9ecae1;fill-opacity:0.9;stroke:") + kDr + ";stroke-width:1");
  svg.path(region_path(r.dr_piece),
           std::string("fill:none;stroke:") + kDr + ";stroke-width:1.2;stroke-dasharray:5,3");
  if (ds.slice) {
    for (std::size_t j = 0; j < ds.slice->edges.size(); ++j) {
      const auto& e = ds.slice->edges[j];
      const bool own = (*ds.edge_state)[j] == s.id;
      svg.line(e.from.x.get_d(), e.from.y.get_d(), e.to.x.get_d(), e.to.y.get_d(),
               own ? std::string("stroke:") + kState + ";stroke-width:2"
                   : "stroke:black;stroke-width:0.8");
    }
  }
  if (ds.slice) {
    for (std::size_t j = 0; j < ds.slice->vertices.size(); ++j) {
      const auto& v = ds.slice->vertices[j];
      const bool own = (*ds.vertex_state)[j] == s.id;
      svg.dot(v.at.x.get_d(), v.at.y.get_d(), own ? 4 : 1.5, own ? kState : "black",
              own ? kState : "black");
    }
  }
  const auto dr_parts = r.dr.components().size(), dc_parts = r.dc.components().size();
  const TurnRange& range =
      m.states()[static_cast<std::size_t>(s.id)].reaction[at.piece].piece.range;
  svg.subtitle(contacts_text(model, s) + zoom);
  Legend legend;
  legend.note("realization piece: cell " + std::to_string(at.cell) + ", [" +
              fixed(turn_degrees(range.from), 3) + ", " + fixed(turn_degrees(range.to), 3) +
              "] deg; regions within " + short_number(m.cur().requested_slack.get_d()) +
              " mm (outer)");
  legend.add("stroke:#9ecae1;stroke-width:8",
             "DR at phi: the intersection of the contacts' CUr cuts (" + std::to_string(dr_parts) +
                 " component" + (dr_parts == 1 ? "" : "s") + ")");
  legend.add(
      std::string("stroke:") + kDr + ";stroke-width:1.5;stroke-dasharray:5,3",
      "DR over the piece: the intersection of the CUr regions of cell " + std::to_string(at.cell));
  legend.add(std::string("stroke:") + kDc + ";stroke-width:8;stroke-opacity:0.4",
             "DC at phi: the intersection of the contacts' CU cuts (" + std::to_string(dc_parts) +
                 " component" + (dc_parts == 1 ? "" : "s") + (r.dc.is_empty() ? ", empty" : "") +
                 ")");
  legend.add(std::string("stroke:") + kState + ";stroke-width:3",
             ds.slice ? "the state's elements in the slice at phi (its nominal realization)"
                      : "(no slice at this orientation: the nominal boundary is not drawn)");
  legend.add("stroke:black;stroke-width:1", "the rest of the slice's C-obstacle boundary");
  legend.add(std::string("stroke:") + kStatic + ";stroke-width:8;stroke-opacity:0.4",
             "static objects (world frame)");
  legend.draw(svg);
  return svg.str(task.file + ": DR and DC of " + state_title(s) +
                 " at phi = " + fixed(degrees(at.phi), 3) + " deg (thesis figs. 7.19-7.23)");
}

// The DR and DC picture of one state of each dimension: among the states of
// that dimension and the orientations of their cell pieces (the sample and
// the rational ends of the range), the nearest the goal's orientation (0
// without a goal) where DR is not empty (a few tries).
void dr_dc_pictures(const StateModel& m, std::vector<std::pair<std::string, std::string>>& out) {
  const Topology& topo = m.topology();
  const Task& task = m.model().task();
  double goal = 0;
  int goal_state = -1;  // the state holding the goal configuration: drawn first
  if (task.goal && task.goal->configuration) {
    const Configuration& g = *task.goal->configuration;
    goal = degrees(g.phi);
    try {
      goal_state = locate(m.model(), topo, g.x, g.y, g.phi).state;
    } catch (const std::out_of_range&) {
      goal_state = -1;  // outside the orientation window
    }
  }
  for (int dim = 2; dim >= 0; --dim) {
    std::vector<DrDcCandidate> candidates;
    for (const ObservableState& os : m.states()) {
      const PrimaryState& s = topo.states.states[static_cast<std::size_t>(os.state)];
      if (s.dim != dim) continue;
      for (std::size_t k = 0; k < os.reaction.size(); ++k) {
        const StatePiece& p = os.reaction[k].piece;
        if (p.cell < 0) continue;
        std::vector<Orientation> phis{topo.sweep.cells[static_cast<std::size_t>(p.cell)].sample};
        for (const Turn& t : {p.range.from, p.range.to})
          if (!p.range.whole && sgn(t.w) != 0) phis.push_back(Orientation::from_t(t.u / t.w));
        for (const Orientation& phi : phis) {
          const DrawnSlice ds = slice_at(topo, p.cell, phi);
          bool own = false;
          if (ds.slice)
            for (const std::vector<int>* states : {ds.edge_state, ds.vertex_state})
              own = own || std::find(states->begin(), states->end(), s.id) != states->end();
          candidates.push_back(
              {s.id, k, p.cell, phi, std::fabs(degrees(phi) - goal), own, &phi == &phis.front()});
        }
      }
    }
    std::stable_sort(
        candidates.begin(), candidates.end(), [&](const DrDcCandidate& a, const DrDcCandidate& b) {
          const auto na = topo.states.states[static_cast<std::size_t>(a.state)].contacts.size(),
                     nb = topo.states.states[static_cast<std::size_t>(b.state)].contacts.size();
          if ((a.state == goal_state) != (b.state == goal_state)) return a.state == goal_state;
          if (a.nominal != b.nominal) return a.nominal;
          if (a.sample != b.sample) return a.sample;  // a generic slice first
          if (std::fabs(a.distance - b.distance) > 1e-9) return a.distance < b.distance;
          return na < nb;
        });
    const ContactModel& model = m.model();
    for (std::size_t i = 0; i < candidates.size() && i < 8; ++i) {
      const DrDcCandidate& c = candidates[i];
      const PrimaryState& s = topo.states.states[static_cast<std::size_t>(c.state)];
      const Turn phi = Turn::of(c.phi);
      DrDc r;
      r.dr = contacts_cut(model, m.cur(), s.contacts, phi);
      if (r.dr.is_empty()) continue;
      r.dc = contacts_cut(model, m.cu(), s.contacts, phi);
      r.dr_piece =
          intersect_all(s.contacts, [&](int h) { return piece_region(model, m.cur(), h, c.cell); });
      out.push_back({state_file("dr_dc", s.id), dr_dc_picture(m, s, c, r)});
      break;
    }
  }
}

// ---------------------------------------------------------------------------
// DGr in the dual plane.

// The cone's section at f_tau = sign (+1 or -1), clipped to |f| <= rho * D and
// mapped to the dual plane: d = J(f_x, f_y) / (rho f_tau).
SvgPoints dual_section(const Cone& cone, double sign, double rho, double D) {
  SvgPoints poly = square(1.5 * rho * D);  // beyond the view: its edges are not drawn
  for (const Vec3& a : cone.normals()) {
    const auto u = unit(a);
    poly = clip(poly, u[0], u[1], u[2] * sign);
    if (poly.empty()) break;
  }
  if (cone.is_zero()) poly.clear();
  for (auto& [x, y] : poly) {
    const double dx = -y / (rho * sign), dy = x / (rho * sign);
    x = dx, y = dy;
  }
  return poly;
}

double extent(const SvgPoints& pts) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (auto [x, y] : pts)
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  return pts.empty() ? 0 : std::max(x1 - x0, y1 - y0);
}

P2 centroid(const SvgPoints& pts) {
  double x = 0, y = 0;
  for (auto [a, b] : pts) x += a, y += b;
  return {x / static_cast<double>(pts.size()), y / static_cast<double>(pts.size())};
}

void draw_dual(SvgCanvas& svg, const Cone& cone, double rho, double D, const char* colour,
               double opacity, double width, const std::string& name) {
  for (double sign : {1.0, -1.0}) {
    const SvgPoints pts = dual_section(cone, sign, rho, D);
    if (pts.empty()) continue;
    const std::string dash = sign > 0 ? "" : ";stroke-dasharray:6,3";
    if (extent(pts) < D * 1e-6) {
      svg.dot(pts.front().first, pts.front().second, 4, colour, colour);
    } else {
      svg.polygon(pts,
                  std::string("fill:") + colour + ";fill-opacity:" +
                      fixed(sign > 0 ? opacity : opacity / 2, 2) + ";stroke:" + colour +
                      ";stroke-width:" + fixed(width, 1) + ";stroke-linejoin:round" + dash,
                  name + (sign > 0 ? " (f_tau > 0)" : " (f_tau < 0)"));
    }
    SvgPoints seen = pts;  // the label at the centre of the part in view
    for (const auto& [a, b, cc] :
         {std::array<double, 3>{1, 0, D}, {-1, 0, D}, {0, 1, D}, {0, -1, D}})
      seen = clip(seen, a, b, cc);
    if (seen.empty()) continue;
    const P2 c = centroid(seen);
    svg.label(c.first, c.second, -4, 5, sign > 0 ? "+" : "\xe2\x88\x92", 16,
              std::string("font-weight:bold;fill:") + colour);
  }
}

std::string dgr_picture(const StateModel& m, const PrimaryState& s, const Shown& sh) {
  const ContactModel& model = m.model();
  const Task& task = model.task();
  const double rho = task.rho.get_d();
  double R = 0;
  for (const Point2& b : task.moving.vertices)
    R = std::max(R, std::hypot(b.x.get_d(), b.y.get_d()));
  if (R <= 0) R = 1;
  const double D = 2.5 / R;  // the dual lines of the vertices are at 1/|b| <= ... of O
  SvgCanvas svg(-D, -D, D, D, 560, 10);
  axes(svg, -D, -D, D, D, "d_x (1/mm)", "d_y (1/mm)");
  // The dual lines of the moving part's vertices: {d : b . d = -1}.
  for (std::size_t i = 0; i < task.moving.vertices.size(); ++i) {
    const double bx = task.moving.vertices[i].x.get_d(), by = task.moving.vertices[i].y.get_d();
    const double n2 = bx * bx + by * by;
    if (n2 <= 0) continue;
    const double px = -bx / n2, py = -by / n2, l = std::sqrt(n2);
    const double ux = -by / l * 4 * D, uy = bx / l * 4 * D;
    svg.line(px - ux, py - uy, px + ux, py + uy,
             "stroke:#999999;stroke-width:1;stroke-dasharray:2,3");
    std::string name = std::to_string(i);
    name.insert(0, 1, 'b');
    name += '*';
    // Labelled near the view's edge, where no other line crosses it.
    double t = 0;
    while (t < 1 && std::max(std::fabs(px + t * ux), std::fabs(py + t * uy)) < 0.85 * D) t += 0.005;
    svg.label(px + t * ux, py + t * uy, 4, -4, name, 12, "fill:#555555");
  }
  const ObservableState& os = m.states()[static_cast<std::size_t>(s.id)];
  const Cone& dgr = os.reaction[sh.piece].cone;
  draw_dual(svg, dgr, rho, D, kDc, 0.18, 1.5, "DGr");
  if (sh.nominal) draw_dual(svg, *sh.nominal, rho, D, kDr, 0.4, 2.5, "DGr_n");
  svg.subtitle(contacts_text(model, s));
  Legend legend;
  legend.note(piece_text(m, s, sh));
  legend.note("gripper frame, rho = " + short_number(rho) + " mm; view |d| <= " + short_number(D) +
              " 1/mm (lines of action at >= " + short_number(1 / D) + " mm from P_r)");
  legend.add(
      std::string("stroke:") + kDr + ";stroke-width:8;stroke-opacity:0.6",
      std::string("DGr_n, nominal (5.3.2) ") +
          (sh.nominal_same_cell ? "on the same cell" : "on the state's first nominal piece") +
          ": cone " +
          (sh.nominal ? "of dimension " + std::to_string(sh.nominal->dimension())
                      : std::string("none")));
  legend.add(std::string("stroke:") + kDc + ";stroke-width:8;stroke-opacity:0.4",
             "DGr, under deviation (5.4.2): cone of dimension " + std::to_string(dgr.dimension()) +
                 (dgr.pointed() ? ", pointed" : ", not pointed"));
  legend.add("stroke:#444444;stroke-width:1.5",
             "d = J(f_x, f_y) / (rho f_tau) (F8); line of action {x : d . x = -1}; "
             "+ / \xe2\x88\x92: sign of f_tau (solid / dashed)");
  legend.add("stroke:#999999;stroke-width:1;stroke-dasharray:2,3",
             "b_i*: the forces through moving vertex b_i (F9); O: through P_r, at infinity");
  legend.draw(svg);
  return svg.str(task.file + ": DGr of " + state_title(s) + ", phi in " + range_text(m, s, sh) +
                 " (thesis fig. 7.22)");
}

// ---------------------------------------------------------------------------
// DG: the force domain's sections.

SvgPoints domain_section(const ForceDomain& fd, double ftau, double F) {
  SvgPoints poly = square(1.5 * F);  // beyond the view
  for (const ForceDomain::HalfSpace& h : fd.halfspaces) {
    const double a0 = h.normal[0].get_d(), a1 = h.normal[1].get_d(), a2 = h.normal[2].get_d();
    const double m = std::max({std::fabs(a0), std::fabs(a1), std::fabs(a2)});
    poly = clip(poly, -a0 / m, -a1 / m, (h.offset.get_d() - a2 * ftau) / m);
    if (poly.empty()) break;
  }
  return poly;
}

std::string dg_picture(const StateModel& m, const PrimaryState& s, const Shown& sh) {
  const ContactModel& model = m.model();
  const Task& task = model.task();
  const ForceUncertainty& u = m.force_uncertainty();
  const double ex = u.eps_fx.get_d(), ey = u.eps_fy.get_d(), et = u.eps_ftau.get_d();
  const double hf = task.uncertainty.force_threshold[0].get_d();
  const double ht = task.uncertainty.force_threshold[1].get_d() / task.rho.get_d();
  const double F = std::max({3 * hf, 6 * std::max(ex, ey), 1.0});
  const double c = ht > 0 ? 2 * ht : std::max(4 * et, 1.0);
  SvgCanvas svg(-F, -F, F, F, 560, 10);
  axes(svg, -F, -F, F, F, "f_x (N)", "f_y (N)");
  const ObservableState& os = m.states()[static_cast<std::size_t>(s.id)];
  const ForceDomain& fd = os.force[sh.piece];
  const Cone& dgr = os.reaction[sh.piece].cone;
  const char* colours[] = {"#9467bd", kDr, "#8c564b"};
  const double cuts[] = {-c, 0, c};
  for (int k = 0; k < 3; ++k) {
    const SvgPoints pts = domain_section(fd, cuts[k], F);
    if (pts.empty()) continue;
    svg.polygon(pts, (k == 1 ? std::string("fill:") + colours[k] + ";fill-opacity:0.2"
                             : std::string("fill:none")) +
                         ";stroke:" + colours[k] + ";stroke-width:" + (k == 1 ? "2" : "1.5") +
                         (k == 1 ? "" : ";stroke-dasharray:6,3"));
  }
  // DGr itself at f_tau = 0 (the cone's section there, before Ug(0)).
  SvgPoints cone0 = square(1.5 * F);
  for (const Vec3& a : dgr.normals()) {
    const auto v = unit(a);
    cone0 = clip(cone0, v[0], v[1], 0);
  }
  if (!cone0.empty() && extent(cone0) > F * 1e-6)
    svg.polygon(cone0, std::string("fill:none;stroke:") + kDc + ";stroke-width:1.5");
  // Ug(0) and the threshold circle.
  svg.polygon({{-ex, -ey}, {ex, -ey}, {ex, ey}, {-ex, ey}},
              "fill:#000000;fill-opacity:0.25;stroke:black;stroke-width:1");
  SvgPath circle;
  circle.move(hf, 0);
  circle.arc(hf, true, -hf, 0);
  circle.arc(hf, true, hf, 0);
  circle.close();
  svg.path(circle, std::string("fill:none;stroke:") + kCut + ";stroke-width:2");
  svg.subtitle(contacts_text(model, s));
  Legend legend;
  legend.note(piece_text(m, s, sh));
  legend.note(
      "sections f_tau = const of DGr \xe2\x8a\x95 Ug(0) (" + std::to_string(fd.halfspaces.size()) +
      " half-spaces); gripper frame, f_tau = tau / rho, rho = " + short_number(task.rho.get_d()) +
      " mm");
  for (int k = 0; k < 3; ++k)
    legend.add(std::string("stroke:") + colours[k] + ";stroke-width:" + (k == 1 ? "3" : "2") +
                   (k == 1 ? "" : ";stroke-dasharray:6,3"),
               "DGr \xe2\x8a\x95 Ug(0) at f_tau = " + short_number(cuts[k]) + " N" +
                   (k == 1 ? " (inside the cylinder's height: DG is what lies outside H_f)"
                           : " (|f_tau| > H_tau / rho = " + short_number(ht) +
                                 ": every point is significant)"));
  legend.add(std::string("stroke:") + kDc + ";stroke-width:2",
             "DGr at f_tau = 0 (the reaction cone's section, before Ug(0))");
  legend.add("stroke:black;stroke-width:8;stroke-opacity:0.3",
             "Ug(0): half-widths eps_fx = " + short_number(ex) + ", eps_fy = " + short_number(ey) +
                 " N (eps_tau / rho = " + short_number(et) + " N)");
  legend.add(std::string("stroke:") + kCut + ";stroke-width:2",
             "threshold circle f_x^2 + f_y^2 = H_f^2, H_f = " + short_number(hf) + " N (5.1)");
  legend.draw(svg);
  return svg.str(task.file + ": DG of " + state_title(s) + ", phi in " + range_text(m, s, sh) +
                 " (thesis figs. 7.24-7.26)");
}

}  // namespace

std::vector<std::pair<std::string, std::string>> states_pictures(
    const StateModel& observable, const std::vector<std::vector<ReactionPiece>>& nominal) {
  std::vector<std::pair<std::string, std::string>> out;
  const Topology& topo = observable.topology();
  dr_dc_pictures(observable, out);
  for (const ObservableState& os : observable.states()) {
    const PrimaryState& s = topo.states.states[static_cast<std::size_t>(os.state)];
    const std::optional<Shown> sh =
        shown_piece(observable, os, s, nominal[static_cast<std::size_t>(os.state)]);
    if (!sh) continue;
    out.push_back({state_file("dgr", s.id), dgr_picture(observable, s, *sh)});
    out.push_back({state_file("dg", s.id), dg_picture(observable, s, *sh)});
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace fineplan
