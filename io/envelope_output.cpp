#include "io/envelope_output.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "cspace/slice.h"
#include "io/json_output.h"
#include "io/svg_canvas.h"
#include "kernel/certified.h"
#include "uncertainty/partition.h"

namespace fineplan {
namespace {

std::string decimal(const Rational& q, int digits = 12) {
  return to_decimal(q, digits);
}

double turn_degrees(const Turn& t) {
  return t.radians() * 180 / std::numbers::pi;
}

std::string degrees_text(const Rational& radians_hi) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", radians_hi.get_d() * 180 / std::numbers::pi);
  return buf;
}

nlohmann::json range_json(const TurnRange& r) {
  if (r.whole) return "whole circle";
  return nlohmann::json::array({orientation_json(r.from), orientation_json(r.to)});
}

nlohmann::json end_json(const SpanEnd& e) {
  return {{"nominal", orientation_json(e.nominal)},
          {"extension_radians", bounds_json(e.extension)},
          {"terms", e.terms},
          {"unbounded", e.unbounded}};
}

// A membership dot: filled when the point is in the set.
void dot(SvgCanvas& svg, double x, double y, bool filled, const std::string& colour) {
  svg.dot(x, y, 1.6, filled ? colour : "none", colour);
}

std::string file_name(const std::string& contact) {
  std::string out;
  for (char c : contact) out += (c == '/') ? '_' : c;
  return out;
}

struct P2d {
  double x, y;
};
P2d rot(double th, P2d v) {
  return {std::cos(th) * v.x - std::sin(th) * v.y, std::sin(th) * v.x + std::cos(th) * v.y};
}
P2d pt(const Point2& p) {
  return {p.x.get_d(), p.y.get_d()};
}

std::vector<double> samples(double phi, double e, int n = 24) {
  std::vector<double> out;
  for (int k = 0; k <= n; ++k) out.push_back(phi - e + 2 * e * k / n);
  return out;
}

// The two moving ends of the capsules whose union over theta is CUl(phi).
std::pair<P2d, P2d> cut_ends(const ContactModel& model, const BasicContact& c, double th) {
  const Task& task = model.task();
  const Polygon& B = task.moving.vertices;
  const Polygon& A = task.statics[static_cast<std::size_t>(c.object)].vertices;
  auto at = [](const Polygon& p, int i) {
    return pt(p[static_cast<std::size_t>(i % static_cast<int>(p.size()))]);
  };
  if (c.type == ContactType::VertexOnEdge) {
    P2d b = rot(th, at(B, c.moving)), a1 = at(A, c.fixed), a2 = at(A, c.fixed + 1);
    return {{a1.x - b.x, a1.y - b.y}, {a2.x - b.x, a2.y - b.y}};
  }
  P2d a = at(A, c.fixed), b1 = rot(th, at(B, c.moving)), b2 = rot(th, at(B, c.moving + 1));
  return {{a.x - b1.x, a.y - b1.y}, {a.x - b2.x, a.y - b2.y}};
}

void draw_cut(SvgCanvas& svg, const ContactModel& model, const ContactEnvelope& e, double phi,
              const std::string& colour, double opacity) {
  const BasicContact& c = model.contacts()[static_cast<std::size_t>(e.contact)];
  const double E = e.whole_turn ? std::numbers::pi : e.e_phi.hi.get_d();
  std::vector<double> th = samples(phi, E);
  for (std::size_t k = 0; k < th.size(); ++k) {
    auto [p, q] = cut_ends(model, c, th[k]);
    svg.capsule(p.x, p.y, q.x, q.y, e.r.get_d(), colour, opacity);
    if (k + 1 < th.size()) {
      auto [p2, q2] = cut_ends(model, c, th[k + 1]);
      svg.polygon({{p.x, p.y}, {q.x, q.y}, {q2.x, q2.y}, {p2.x, p2.y}},
                  "fill:" + colour + ";fill-opacity:" + std::to_string(opacity) + ";stroke:none");
    }
  }
}

using Pictures = std::vector<std::pair<std::string, std::string>>;

// The figures of envelope_pictures, one member function per kind, over what
// they all draw from: the task, the envelopes and the configuration, with the
// doubles the pictures are drawn in.
struct Figures {
  const ContactModel& model;
  const Envelopes& env;
  const PictureOptions& at;
  const Task& task;
  const MovingUncertainty& m;
  double phi, px, py;
  double E, eps;  // eps_phirphig (radians, upper bound) and eps_prpgv
  std::string variant;
  Pictures out;

  void parts();              // the parts and their tolerance zones (chapter 3)
  void vertices();           // Uv and Ul of every moving vertex and edge (4.1, 4.6-4.8)
  void regions();            // the CGAL region of each contact's cell at phi
  void cuts_and_sections();  // CUl cut at phi (4.2-4.4), the section across l_a (4.5)
  void partitions();         // the partition at phi (4.56-4.58)
};

void Figures::parts() {
  // The parts with their tolerance zones (chapter 3): each static edge within
  // eps_a of its nominal place (3.24 / 3.25), each moving edge within eps_v
  // (3.8) of the part drawn at the configuration, and where each moving vertex
  // can really be when that configuration is observed: Uv (4.7). The whole
  // scene, and around the moving vertex nearest to a static edge.
  double x0 = px, y0 = py, x1 = px, y1 = py;
  auto grow = [&](double x, double y, double d) {
    x0 = std::min(x0, x - d), x1 = std::max(x1, x + d);
    y0 = std::min(y0, y - d), y1 = std::max(y1, y + d);
  };
  for (std::size_t k = 0; k < task.statics.size(); ++k)
    for (const Point2& v : task.statics[k].vertices)
      grow(v.x.get_d(), v.y.get_d(), env.sources.statics[k].eps_a.get_d());
  double nearest = 1e300;
  P2d focus{px, py};
  std::vector<P2d> moving;
  for (const Point2& v : task.moving.vertices) {
    const P2d w = rot(phi, pt(v));
    moving.push_back({px + w.x, py + w.y});
    grow(px + w.x, py + w.y, eps + std::hypot(w.x, w.y) * E);
    for (const StaticObject& o : task.statics)
      for (std::size_t j = 0; j < o.vertices.size(); ++j) {
        const P2d a = pt(o.vertices[j]), b = pt(o.vertices[(j + 1) % o.vertices.size()]);
        const double gx = b.x - a.x, gy = b.y - a.y, dx = px + w.x - a.x, dy = py + w.y - a.y;
        const double l = std::clamp((dx * gx + dy * gy) / (gx * gx + gy * gy), 0.0, 1.0);
        const double d = std::hypot(dx - l * gx, dy - l * gy);
        if (d < nearest) nearest = d, focus = {px + w.x, py + w.y};
      }
  }
  auto draw = [&](SvgCanvas& svg) {
    for (std::size_t k = 0; k < task.statics.size(); ++k) {
      const Polygon& A = task.statics[k].vertices;
      std::vector<std::pair<double, double>> pts;
      for (const Point2& v : A) pts.push_back({v.x.get_d(), v.y.get_d()});
      svg.polygon(pts, "fill:#dddddd;stroke:none");
      for (std::size_t j = 0; j < A.size(); ++j) {
        const Point2 &a = A[j], &b = A[(j + 1) % A.size()];
        svg.capsule(a.x.get_d(), a.y.get_d(), b.x.get_d(), b.y.get_d(),
                    env.sources.statics[k].eps_a.get_d(), "#ff7f0e", 0.45);
      }
      svg.polygon(pts, "fill:none;stroke:black;stroke-width:1");
    }
    std::vector<std::pair<double, double>> part;
    for (std::size_t i = 0; i < moving.size(); ++i) {
      const P2d w = moving[i], w2 = moving[(i + 1) % moving.size()];
      part.push_back({w.x, w.y});
      svg.capsule(w.x, w.y, w2.x, w2.y, m.eps_v.get_d(), "#1f77b4", 0.45);
      for (double th : samples(0, E, 16)) {
        const P2d z = rot(th, {w.x - px, w.y - py});
        svg.capsule(px + z.x, py + z.y, px + z.x, py + z.y, eps, "#2ca02c", 0.08);
      }
    }
    svg.polygon(part, "fill:none;stroke:black;stroke-width:1");
    svg.text(8, -8,
             "mm: orange, static edges +- eps_a " +
                 to_rounded(
                     env.sources.statics.empty() ? Rational(0) : env.sources.statics[0].eps_a, 4) +
                 "; blue, part edges +- eps_v " + to_rounded(m.eps_v, 4) +
                 "; green, Uv of each vertex (eps_prpgv " + to_rounded(m.eps_prpgv, 4) + ", E " +
                 degrees_text(m.eps_phirphig.radians.hi) + " deg)",
             10);
  };
  const std::string where = " at (" + to_rounded(at.x, 3) + ", " + to_rounded(at.y, 3) + ", " +
                            degrees_display(at.phi) + " deg) (chapter 3)";
  const double pad = 0.05 * std::max(x1 - x0, y1 - y0) + 1;
  SvgCanvas whole(x0 - pad, y0 - pad, x1 + pad, y1 + pad);
  draw(whole);
  out.push_back({"parts.svg", whole.str(task.file + ": " + variant +
                                        " parts and tolerance zones (to scale)" + where)});
  const double half =
      4 * (eps + m.eps_v.get_d() + E * std::hypot(focus.x - px, focus.y - py)) + 0.2;
  SvgCanvas zoom(focus.x - half, focus.y - half, focus.x + half, focus.y + half);
  draw(zoom);
  out.push_back({"parts_zoom.svg", zoom.str(task.file + ": " + variant +
                                            " tolerance zones near a moving vertex" + where)});
}

void Figures::vertices() {
  const Polygon& B = task.moving.vertices;
  const auto nb = static_cast<int>(B.size());
  // Uv (fig. 4.1) of every vertex and Ul (figs. 4.7, 4.8) of every edge, in
  // the world at the given configuration.
  for (int i = 0; i < nb; ++i) {
    P2d b = pt(B[static_cast<std::size_t>(i)]);
    P2d b2 = pt(B[static_cast<std::size_t>((i + 1) % nb)]);
    P2d w = rot(phi, b), w2 = rot(phi, b2);
    const double h = std::hypot(b.x, b.y);
    const double half = 2.5 * (eps + h * E) + 1e-3;
    {
      SvgCanvas svg(px + w.x - half, py + w.y - half, px + w.x + half, py + w.y + half);
      std::vector<std::pair<double, double>> arc;
      for (double th : samples(phi, E, 48)) {
        P2d z = rot(th - phi, w);
        arc.push_back({px + z.x, py + z.y});
      }
      for (std::size_t k = 0; k + 1 < arc.size(); ++k)
        svg.capsule(arc[k].first, arc[k].second, arc[k + 1].first, arc[k + 1].second, eps,
                    "#1f77b4", 1.0);
      svg.polyline(arc, "stroke:black;stroke-width:1");
      svg.dot(px + w.x, py + w.y, 1.6, "black", "black");
      svg.subtitle("Uv: arc of radius |b| = " + std::to_string(h).substr(0, 7) + " over +-" +
                   degrees_text(m.eps_phirphig.radians.hi) +
                   " deg, thickened by eps_prpgv = " + to_rounded(m.eps_prpgv, 4) + " mm");
      char name[64];
      std::snprintf(name, sizeof name, "uv_b%d.svg", i);
      out.push_back({name, svg.str(task.file + ": " + variant + " Uv of moving vertex " +
                                   std::to_string(i) + " (thesis fig. 4.1)")});
    }
    {
      const double L = std::hypot(w2.x - w.x, w2.y - w.y);
      const double cx = px + (w.x + w2.x) / 2, cy = py + (w.y + w2.y) / 2;
      const double half2 = std::max(L / 2, half) * 1.1;
      SvgCanvas svg(cx - half2, cy - half2, cx + half2, cy + half2);
      std::vector<double> th = samples(phi, E, 32);
      for (std::size_t k = 0; k < th.size(); ++k) {
        P2d z1 = rot(th[k], b), z2 = rot(th[k], b2);
        svg.capsule(px + z1.x, py + z1.y, px + z2.x, py + z2.y, eps, "#2ca02c", 0.5);
      }
      svg.line(px + w.x, py + w.y, px + w2.x, py + w2.y, "stroke:black;stroke-width:1");
      svg.dot(px, py, 1.6, "black", "black");
      svg.subtitle("Ul of moving edge " + std::to_string(i) +
                   " (black: nominal; dot: P_r when in view)");
      char name[64];
      std::snprintf(name, sizeof name, "ul_e%d.svg", i);
      out.push_back({name, svg.str(task.file + ": " + variant + " Ul of moving edge " +
                                   std::to_string(i) + " (thesis figs. 4.6-4.8)")});
    }
  }
}

void Figures::regions() {
  // The CGAL region of the cell at phi (the union of the cuts over the cell),
  // with the exact membership of that union as dots.
  for (int id : model.by_name()) {
    const ContactEnvelope& e = env.contacts[static_cast<std::size_t>(id)];
    const Turn tp = Turn::of(at.phi);
    const EnvelopeCell* cell = nullptr;
    for (const EnvelopeCell& c : e.cells)
      if (!cell && direction_in_arc(c.lo.direction(), c.hi.direction(), tp.direction())) cell = &c;
    if (!cell) continue;
    const CellRegion region = cell_region(model, e, *cell, env.requested_slack);
    const auto cycles = region.boundary();
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const auto& cycle : cycles)
      for (const RegionCurve& c : cycle)
        for (int k = 0; k <= 8; ++k) {
          double x = c.x1 + (c.x2 - c.x1) * k / 8, y = c.y1 + (c.y2 - c.y1) * k / 8;
          if (c.arc) {  // the arc's point at the same fraction of its angle
            const double a1 = std::atan2(c.y1 - c.cy, c.x1 - c.cx),
                         a2 = std::atan2(c.y2 - c.cy, c.x2 - c.cx);
            double d = a2 - a1;
            if (c.ccw && d < 0) d += 2 * std::numbers::pi;
            if (!c.ccw && d > 0) d -= 2 * std::numbers::pi;
            x = c.cx + c.radius * std::cos(a1 + d * k / 8);
            y = c.cy + c.radius * std::sin(a1 + d * k / 8);
          }
          x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
    if (x0 > x1) continue;
    // A view at least half as tall as wide, and about as wide as tall (room
    // for the header).
    const double big = std::max(x1 - x0, y1 - y0);
    const double grow_x = std::max(0.0, big - (x1 - x0)) / 2,
                 grow_y = std::max(0.0, big / 2 - (y1 - y0)) / 2;
    x0 -= grow_x, x1 += grow_x, y0 -= grow_y, y1 += grow_y;
    const double pad = 0.06 * big + 1e-3;
    SvgCanvas svg(x0 - pad, y0 - pad, x1 + pad, y1 + pad);
    SvgPath boundary;
    for (const auto& cycle : cycles) {
      if (cycle.empty()) continue;
      boundary.move(cycle.front().x1, cycle.front().y1);
      for (const RegionCurve& rc : cycle) {
        if (rc.arc)
          boundary.arc(rc.radius, rc.ccw, rc.x2, rc.y2);
        else
          boundary.line(rc.x2, rc.y2);
      }
      boundary.close();
    }
    svg.path(boundary, "fill:#1f77b4;fill-opacity:0.18;stroke:#1f77b4;stroke-width:1");
    draw_cut(svg, model, e, phi, "#ff7f0e", 0.35);
    const double w = x1 - x0 + 2 * pad, hgt = y1 - y0 + 2 * pad;
    const int nx = w >= hgt ? 31 : std::max(3, static_cast<int>(31 * w / hgt));
    const int ny = hgt >= w ? 31 : std::max(3, static_cast<int>(31 * hgt / w));
    int inside = 0, outside_region = 0;
    for (int ix = 0; ix < nx; ++ix) {
      for (int iy = 0; iy < ny; ++iy) {
        const Point2 q{Rational(x0 - pad + w * (ix + 0.5) / nx),
                       Rational(y0 - pad + hgt * (iy + 0.5) / ny)};
        const bool in = cut_contains(model, e, q, cell->theta);
        inside += in ? 1 : 0;
        outside_region += in && !region.contains(q) ? 1 : 0;
        dot(svg, q.x.get_d(), q.y.get_d(), in, in ? "#000000" : "#888888");
      }
    }
    const RegionStats& st = region.stats();
    char slack_text[32];
    std::snprintf(slack_text, sizeof slack_text, "%.1e", st.slack.get_d());
    svg.text(8, -8,
             "blue: region, " + std::to_string(st.arcs) + " arcs, " + std::to_string(st.segments) +
                 " segments, slack " + slack_text + " mm; orange: CUl at phi; exact union: " +
                 std::to_string(inside) + " dots, " + std::to_string(outside_region) + " outside",
             10);
    out.push_back({"region_" + file_name(e.name) + ".svg",
                   svg.str(task.file + ": " + variant + " region of " + e.name + " over cell " +
                           std::to_string(cell->topology_cell) + " [" +
                           to_rounded(Rational(turn_degrees(cell->lo)), 3) + ", " +
                           to_rounded(Rational(turn_degrees(cell->hi)), 3) + "] deg")});
  }
}

void Figures::cuts_and_sections() {
  // CUl cut at phi (figs. 4.2-4.4), around one end of the patch, with exact
  // membership dots; and the section across l_a (fig. 4.5) for type 1.
  const Turn t = Turn::of(at.phi);
  for (int id : model.by_name()) {
    const ContactEnvelope& e = env.contacts[static_cast<std::size_t>(id)];
    const BasicContact& c = model.contacts()[static_cast<std::size_t>(id)];
    auto [p0, p1] = cut_ends(model, c, phi);
    const double h = std::sqrt(e.h2_max.get_d());
    const double half = 2.5 * (e.r.get_d() + h * E) + 1e-3;
    SvgCanvas svg(p0.x - half, p0.y - half, p0.x + half, p0.y + half);
    draw_cut(svg, model, e, phi, "#ff7f0e", 0.35);
    svg.line(p0.x, p0.y, p1.x, p1.y, "stroke:black;stroke-width:1.2");
    TurnRange theta = arc_at(e, t);
    const int n = 21;
    int inside = 0;
    for (int ix = 0; ix < n; ++ix) {
      for (int iy = 0; iy < n; ++iy) {
        double qx = p0.x - half + 2 * half * (ix + 0.5) / n;
        double qy = p0.y - half + 2 * half * (iy + 0.5) / n;
        bool in = cut_contains(model, e, Point2{Rational(qx), Rational(qy)}, theta);
        inside += in ? 1 : 0;
        dot(svg, qx, qy, in, in ? "#000000" : "#888888");
      }
    }
    bool in_range = orientation_in_envelope(e, t);
    svg.subtitle("r = " + to_rounded(e.r, 4) + " mm, E = " + degrees_text(e.e_phi.hi) +
                 " deg; dots: exact membership (" + std::to_string(inside) + " in)" +
                 (in_range ? "" : "; phi is outside the contact's orientation range"));
    out.push_back({"cut_" + file_name(e.name) + ".svg",
                   svg.str(task.file + ": " + variant + " CUl of " + e.name + " at phi = " +
                           degrees_display(at.phi) + " deg, near one end (thesis figs. 4.2-4.4)")});
    if (c.type != ContactType::VertexOnEdge) continue;
    // Section across l_a (fig. 4.5): d_e and d_i of (4.21)-(4.26) against phi.
    double lo = 1e9, hi = -1e9;
    for (const EnvelopeSpan& s : e.spans) {
      if (s.extended.whole) {
        lo = -180;
        hi = 180;
        break;
      }
      double a = s.extended.from.radians();
      double b = s.extended.to.radians();
      if (b < a) b += 2 * std::numbers::pi;
      lo = std::min(lo, a * 180 / std::numbers::pi);
      hi = std::max(hi, b * 180 / std::numbers::pi);
    }
    if (task.orientation_window) {
      lo = std::max(lo, turn_degrees(Turn::of((*task.orientation_window)[0])) - 1);
      hi = std::min(hi, turn_degrees(Turn::of((*task.orientation_window)[1])) + 1);
    }
    if (!(lo < hi)) continue;
    // Offsets from the nominal C-surface (its distance from l_a varies by
    // h over the range; the band around it is what uncertainty adds).
    std::vector<std::pair<double, double>> de, di;
    double ymin = 0, ymax = 0;
    for (int k = 0; k <= 200; ++k) {
      double d = lo + (hi - lo) * k / 200, rad = d * std::numbers::pi / 180;
      TangentLines tl = type1_tangent_lines(model, e, rad);
      de.push_back({d, tl.d_e - tl.nominal});
      di.push_back({d, tl.d_i - tl.nominal});
      ymin = std::min(ymin, tl.d_i - tl.nominal);
      ymax = std::max(ymax, tl.d_e - tl.nominal);
    }
    const double span = std::max(ymax - ymin, 1e-6);
    ymin -= 0.25 * span;
    ymax += 0.25 * span;
    const double ys = (hi - lo) / (1.5 * (ymax - ymin));  // about 3:2
    SvgCanvas sec(lo, ymin * ys, hi, ymax * ys);
    auto scaled = [&](std::vector<std::pair<double, double>> v) {
      for (auto& [x, y] : v) y *= ys;
      return v;
    };
    sec.line(lo, 0, hi, 0, "stroke:black;stroke-width:0.8");
    // Exact membership at points across l_a's middle (away from its ends the
    // cut does not depend on where along l_a).
    const Task& tk = model.task();
    const Point2& bv = tk.moving.vertices[static_cast<std::size_t>(c.moving)];
    const Polygon& A = tk.statics[static_cast<std::size_t>(c.object)].vertices;
    const P2d a1 = pt(A[static_cast<std::size_t>(c.fixed)]);
    const P2d a2 = pt(A[static_cast<std::size_t>((c.fixed + 1) % static_cast<int>(A.size()))]);
    const double L = std::hypot(a2.x - a1.x, a2.y - a1.y);
    const P2d nu{(a2.y - a1.y) / L, -(a2.x - a1.x) / L};
    for (int k = 0; k < 25; ++k) {
      double d = lo + (hi - lo) * (k + 0.5) / 25, rad = d * std::numbers::pi / 180;
      Rational tq(std::tan(rad / 2));
      Turn tt = Turn::from_t(tq);
      const double rad_t = 2 * std::atan(tq.get_d());
      TangentLines tl = type1_tangent_lines(model, e, rad_t);
      P2d rb = rot(rad_t, pt(bv));
      for (int j = 0; j < 17; ++j) {
        double off = ymin + (ymax - ymin) * (j + 0.5) / 17;
        double dist = tl.nominal + off;
        double qx = (a1.x + a2.x) / 2 - rb.x + (dist - (-(nu.x * rb.x + nu.y * rb.y))) * nu.x;
        double qy = (a1.y + a2.y) / 2 - rb.y + (dist - (-(nu.x * rb.x + nu.y * rb.y))) * nu.y;
        bool in = orientation_in_envelope(e, tt) &&
                  cut_contains(model, e, Point2{Rational(qx), Rational(qy)}, arc_at(e, tt));
        dot(sec, d, off * ys, in, in ? "#000000" : "#999999");
      }
    }
    sec.polyline(scaled(de), "stroke:#d62728;stroke-width:1.5");
    sec.polyline(scaled(di), "stroke:#1f77b4;stroke-width:1.5");
    for (const EnvelopeSpan& s : e.spans) {
      if (s.whole) continue;
      for (const Turn* tt : {&s.lo.nominal, &s.hi.nominal}) {
        double d = turn_degrees(*tt);
        sec.line(d, ymin * ys, d, ymax * ys, "stroke:#888;stroke-dasharray:4 3");
      }
    }
    sec.subtitle(
        "phi " + std::to_string(lo).substr(0, 7) + " .. " + std::to_string(hi).substr(0, 7) +
        " deg; offset from the nominal C-surface " + std::to_string(ymin).substr(0, 6) + " .. " +
        std::to_string(ymax).substr(0, 6) +
        " mm; red d_e, blue d_i (4.21-4.26); dots: exact CU membership; dashed: nominal span ends");
    out.push_back({"section_" + file_name(e.name) + ".svg",
                   sec.str(task.file + ": " + variant + " section of CU of " + e.name +
                           " across l_a (thesis fig. 4.5)")});
  }
}

void Figures::partitions() {
  const Turn t = Turn::of(at.phi);
  // The partition at phi: every cut (CcI), the nominal slice edges (the
  // boundary between Cl and Ci).
  Slice<ExactPolicy> slice = compute_slice<ExactPolicy>(model, at.phi);
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& v : slice.vertices) {
    x0 = std::min(x0, v.at.x.get_d());
    x1 = std::max(x1, v.at.x.get_d());
    y0 = std::min(y0, v.at.y.get_d());
    y1 = std::max(y1, v.at.y.get_d());
  }
  if (x0 <= x1) {
    const double pad = 0.05 * std::max(x1 - x0, y1 - y0) + 1;
    // Every cut at phi (CcI) in its colour, then the nominal slice edges;
    // returns how many contacts' cuts were drawn.
    auto draw_partition = [&](SvgCanvas& canvas, double opacity, const std::string& edge_width) {
      std::size_t drawn = 0;
      for (int id : model.by_name()) {
        const ContactEnvelope& e = env.contacts[static_cast<std::size_t>(id)];
        if (!orientation_in_envelope(e, t)) continue;
        draw_cut(canvas, model, e, phi, svg_palette(drawn++), opacity);
      }
      for (const auto& ed : slice.edges)
        canvas.line(ed.from.x.get_d(), ed.from.y.get_d(), ed.to.x.get_d(), ed.to.y.get_d(),
                    "stroke:black;stroke-width:" + edge_width);
      return drawn;
    };
    SvgCanvas svg(x0 - pad, y0 - pad, x1 + pad, y1 + pad);
    const std::size_t k = draw_partition(svg, 0.5, "0.8");
    svg.subtitle("coloured: CcI (" + std::to_string(k) +
                 " contacts' CUl); black: the nominal C-obstacle boundary (Ci inside, Cl outside)");
    // Around the configuration: the exact partition at grid points.
    const double half =
        6 * (eps + std::sqrt(env.contacts.empty() ? 0.0 : env.contacts[0].h2_max.get_d()) * E) +
        0.5;
    SvgCanvas zoom(px - half, py - half, px + half, py + half);
    draw_partition(zoom, 0.3, "1");
    const int n = 31;
    int counts[3] = {0, 0, 0};
    for (int ix = 0; ix < n; ++ix) {
      for (int iy = 0; iy < n; ++iy) {
        double qx = px - half + 2 * half * (ix + 0.5) / n,
               qy = py - half + 2 * half * (iy + 0.5) / n;
        PartitionResult pr = partition(model, env, Rational(qx), Rational(qy), at.phi);
        ++counts[static_cast<int>(pr.part)];
        const char* colour = pr.part == Part::CcI   ? "#ff7f0e"
                             : pr.part == Part::CiI ? "#555555"
                                                    : "#2ca02c";
        dot(zoom, qx, qy, pr.part != Part::ClI, colour);
      }
    }
    zoom.subtitle("exact partition at grid points: orange CcI (" + std::to_string(counts[0]) +
                  "), grey CiI (" + std::to_string(counts[1]) + "), green hollow ClI (" +
                  std::to_string(counts[2]) + "); black: nominal slice");
    out.push_back({"partition_zoom.svg",
                   zoom.str(task.file + ": " + variant + " partition near (" + to_rounded(at.x, 3) +
                            ", " + to_rounded(at.y, 3) + ") at phi = " + degrees_display(at.phi) +
                            " deg (4.56-4.58)")});
    out.push_back({"partition.svg", svg.str(task.file + ": " + variant + " partition at phi = " +
                                            degrees_display(at.phi) + " deg (4.56-4.58)")});
  }
}

}  // namespace

nlohmann::json envelopes_json(const ContactModel& model, const Envelopes& env,
                              const std::vector<std::vector<RegionStats>>* regions) {
  const PositionUncertainty& pu = env.sources;
  const MovingUncertainty& m = pu.moving;
  auto angle = [](const Angle& a) {
    return nlohmann::json{{"deg", to_string(a.degrees)}, {"radians", bounds_json(a.radians)}};
  };
  nlohmann::json moving = {
      {"eps_v", to_string(m.eps_v)},         {"eps_pp", to_string(m.eps_pp)},
      {"eps_pd", to_string(m.eps_pd)},       {"eps_phi_d", angle(m.eps_phi_d)},
      {"eps_pr", to_string(m.eps_pr)},       {"eps_phi_r", angle(m.eps_phi_r)},
      {"eps_pg", to_string(m.eps_pg)},       {"eps_phi_g", angle(m.eps_phi_g)},
      {"eps_prpgv", to_string(m.eps_prpgv)}, {"eps_phirphig", angle(m.eps_phirphig)}};
  nlohmann::json statics = nlohmann::json::array();
  for (std::size_t k = 0; k < pu.statics.size(); ++k) {
    const StaticSources& s = pu.statics[k];
    statics.push_back({{"name", model.task().statics[k].name},
                       {"eps_v", to_string(s.eps_v)},
                       {"eps_pp", to_string(s.eps_pp)},
                       {"eps_m", s.eps_m ? nlohmann::json(to_string(*s.eps_m)) : nlohmann::json()},
                       {"eps_a", to_string(s.eps_a)}});
  }
  nlohmann::json contacts = nlohmann::json::array();
  for (int id : model.by_name()) {
    const ContactEnvelope& e = env.contacts[static_cast<std::size_t>(id)];
    nlohmann::json spans = nlohmann::json::array();
    for (const EnvelopeSpan& s : e.spans) {
      spans.push_back(
          {{"state", s.state},
           {"nominal", s.whole ? nlohmann::json("whole circle")
                               : nlohmann::json::array({orientation_json(s.lo.nominal),
                                                        orientation_json(s.hi.nominal)})},
           {"lo", end_json(s.lo)},
           {"hi", end_json(s.hi)},
           {"extended", range_json(s.extended)}});
    }
    nlohmann::json cells = nlohmann::json::array();
    for (std::size_t k = 0; k < e.cells.size(); ++k) {
      const EnvelopeCell& c = e.cells[k];
      cells.push_back({{"topology_cell", c.topology_cell},
                       {"interval", {orientation_json(c.lo), orientation_json(c.hi)}},
                       {"theta", range_json(c.theta)},
                       {"slack", decimal(c.slack, 6)},
                       {"spread_mm", c.spread}});
      if (regions) {
        const RegionStats& r = (*regions)[static_cast<std::size_t>(id)][k];
        cells.back()["region"] = {{"slack_mm", decimal(r.slack, 6)},
                                  {"total_slack_mm", decimal(r.slack + c.slack, 6)},
                                  {"primitives", r.primitives},
                                  {"tangent_pieces", r.tangent_pieces},
                                  {"polygons", r.polygons},
                                  {"holes", r.holes},
                                  {"arcs", r.arcs},
                                  {"segments", r.segments}};
      }
    }
    contacts.push_back({{"name", e.name},
                        {"type", e.type == ContactType::VertexOnEdge ? 1 : 2},
                        {"r", to_string(e.r)},
                        {"e_phi_radians", bounds_json(e.e_phi)},
                        {"tau", to_string(e.tau)},
                        {"every_rotation", e.whole_turn},
                        {"slack", decimal(e.slack, 6)},
                        {"spans", spans},
                        {"cells", cells}});
  }
  return {{"variant", env.variant == Variant::CU ? "CU" : "CUr"},
          {"slack_requested", to_string(env.requested_slack)},
          {"sources", {{"moving", moving}, {"statics", statics}}},
          {"contacts", contacts}};
}

std::string envelopes_table(const ContactModel& model, const Envelopes& cu, const Envelopes& cur,
                            const std::vector<std::vector<RegionStats>>* cu_regions) {
  std::ostringstream s;
  const MovingUncertainty& m = cu.sources.moving;
  s << "uncertainty of " << model.task().file << " (mm, deg)\n";
  s << "  moving part: eps_v " << to_rounded(m.eps_v, 6) << ", eps_pg (3.29) "
    << to_rounded(m.eps_pg, 6) << ", eps_prpgv (3.41) " << to_rounded(m.eps_prpgv, 6) << " [CUr "
    << to_rounded(cur.sources.moving.eps_prpgv, 6) << "], eps_phi_g (3.30) "
    << to_rounded(m.eps_phi_g.degrees, 6) << ", eps_phirphig (3.42) "
    << to_rounded(m.eps_phirphig.degrees, 6) << " [CUr "
    << to_rounded(cur.sources.moving.eps_phirphig.degrees, 6) << "]\n";
  for (std::size_t k = 0; k < cu.sources.statics.size(); ++k)
    s << "  static " << model.task().statics[k].name << ": eps_a (3.24/3.25) "
      << to_rounded(cu.sources.statics[k].eps_a, 6) << "\n";
  s << "  slack requested " << to_rounded(cu.requested_slack, 9) << " mm\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %-22s %4s %9s %9s %6s %11s %11s %6s %10s %10s\n", "contact",
                "type", "r", "r (CUr)", "spans", "ext lo deg", "ext hi deg", "cells", "slack mm",
                "region mm");
  s << line;
  for (int id : model.by_name()) {
    const ContactEnvelope& e = cu.contacts[static_cast<std::size_t>(id)];
    const ContactEnvelope& er = cur.contacts[static_cast<std::size_t>(id)];
    Rational lo(0), hi(0);
    bool whole = false;
    for (const EnvelopeSpan& sp : e.spans) {
      lo = std::max(lo, sp.lo.extension.hi);
      hi = std::max(hi, sp.hi.extension.hi);
      whole = whole || sp.extended.whole;
    }
    std::string region = "-";
    if (cu_regions) {
      Rational worst(0);
      for (std::size_t k = 0; k < e.cells.size(); ++k)
        worst = std::max(worst, Rational((*cu_regions)[static_cast<std::size_t>(id)][k].slack +
                                         e.cells[k].slack));
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.2e", worst.get_d());
      region = buf;
    }
    std::snprintf(line, sizeof line, "  %-22s %4d %9s %9s %6zu %11s %11s %6zu %10.2e %10s%s\n",
                  e.name.c_str(), e.type == ContactType::VertexOnEdge ? 1 : 2,
                  to_rounded(e.r, 4).c_str(), to_rounded(er.r, 4).c_str(), e.spans.size(),
                  degrees_text(lo).c_str(), degrees_text(hi).c_str(), e.cells.size(),
                  e.slack.get_d(), region.c_str(), whole ? "  (a span is the whole circle)" : "");
    s << line;
  }
  return s.str();
}

std::vector<std::pair<std::string, std::string>> envelope_pictures(const ContactModel& model,
                                                                   const Envelopes& env,
                                                                   const PictureOptions& at) {
  const MovingUncertainty& m = env.sources.moving;
  Figures f{model,
            env,
            at,
            model.task(),
            m,
            2 * std::atan2(Rational(at.phi.u()).get_d(), Rational(at.phi.w()).get_d()),
            at.x.get_d(),
            at.y.get_d(),
            m.eps_phirphig.radians.hi.get_d(),
            m.eps_prpgv.get_d(),
            env.variant == Variant::CU ? "CU" : "CUr",
            {}};
  f.parts();
  f.vertices();
  f.regions();
  f.cuts_and_sections();
  f.partitions();
  return f.out;
}

}  // namespace fineplan
