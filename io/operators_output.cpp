#include "io/operators_output.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <sstream>

#include "io/json_output.h"
#include "io/svg_canvas.h"

namespace fineplan {
namespace {

using Label = std::vector<int>;  // -2 self, -1 free, then state ids

Label label_of(const Outcomes& o) {
  Label l;
  if (o.self) l.push_back(-2);
  if (o.free) l.push_back(-1);
  l.insert(l.end(), o.states.begin(), o.states.end());
  return l;
}

std::array<double, 3> unit(const Vec3& v) {
  std::array<double, 3> d{v[0].get_d(), v[1].get_d(), v[2].get_d()};
  const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (double& x : d) x /= n;
  return d;
}

// The solid angle of a spherical triangle (Van Oosterom and Strackee), over 4 pi.
double area_fraction(const std::array<Vec3, 3>& t) {
  const auto a = unit(t[0]), b = unit(t[1]), c = unit(t[2]);
  auto dot = [](const std::array<double, 3>& u, const std::array<double, 3>& v) {
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  };
  const double triple = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                        a[2] * (b[0] * c[1] - b[1] * c[0]);
  const double omega = 2 * std::atan2(std::fabs(triple), 1 + dot(a, b) + dot(b, c) + dot(c, a));
  return omega / (4 * std::numbers::pi);
}

std::map<Label, std::vector<const SphereTriangle*>> regions(
    const std::vector<SphereTriangle>& triangles) {
  std::map<Label, std::vector<const SphereTriangle*>> out;
  for (const SphereTriangle& t : triangles) out[label_of(t.possible)].push_back(&t);
  return out;
}

nlohmann::json outcomes_json(const ContactModel& model, const Topology& topo, const Label& l) {
  nlohmann::json out = nlohmann::json::array();
  for (int k : l) {
    if (k == -2) {
      out.push_back("self");
    } else if (k == -1) {
      out.push_back("free");
    } else {
      out.push_back(
          {{"state", k},
           {"contacts",
            contacts_json(model, topo.states.states[static_cast<std::size_t>(k)].contacts)}});
    }
  }
  return out;
}

std::string label_text(const Label& l) {
  std::string s;
  for (int k : l) {
    if (!s.empty()) s += ", ";
    if (k == -2) {
      s += "self";
    } else if (k == -1) {
      s += "free";
    } else {
      s += 's';
      s += std::to_string(k);
    }
  }
  return s.empty() ? "(none)" : s;
}

std::string state_line(const ContactModel& model, const Topology& topo, int state) {
  std::string s = "state " + std::to_string(state) + ":";
  for (int id : topo.states.states[static_cast<std::size_t>(state)].contacts)
    s += " " + model.contacts()[static_cast<std::size_t>(id)].name;
  return s;
}

}  // namespace

nlohmann::json operators_json(const ContactModel& model, const Topology& topo, int state, int depth,
                              const std::vector<SphereTriangle>& triangles) {
  nlohmann::json regs = nlohmann::json::array();
  for (const auto& [label, tris] : regions(triangles)) {
    nlohmann::json ts = nlohmann::json::array();
    double area = 0;
    for (const SphereTriangle* t : tris) {
      nlohmann::json v = nlohmann::json::array();
      for (const Vec3& d : t->vertices)
        v.push_back({to_string(d[0]), to_string(d[1]), to_string(d[2])});
      ts.push_back(std::move(v));
      area += area_fraction(t->vertices);
    }
    regs.push_back({{"outcomes", outcomes_json(model, topo, label)},
                    {"triangles", std::move(ts)},
                    {"area_fraction", area}});
  }
  return {{"state",
           {{"id", state},
            {"contacts",
             contacts_json(model, topo.states.states[static_cast<std::size_t>(state)].contacts)}}},
          {"depth", depth},
          {"frame", "world"},
          {"coordinates", "(x, y, q = rho phi)"},
          {"phase", 2},
          {"regions", std::move(regs)}};
}

std::string operators_table(const ContactModel& model, const Topology& topo, int state,
                            const std::vector<SphereTriangle>& triangles) {
  std::ostringstream out;
  const auto regs = regions(triangles);
  out << "directions of " << state_line(model, topo, state) << "; " << regs.size()
      << " regions of constant possible outcomes (phase 2, outer)\n";
  out << "   share  triangles  outcomes\n";
  for (const auto& [label, tris] : regs) {
    double area = 0;
    for (const SphereTriangle* t : tris) area += area_fraction(t->vertices);
    char head[48];
    std::snprintf(head, sizeof head, "  %5.1f%%  %9zu  ", 100 * area, tris.size());
    out << head << label_text(label) << "\n";
  }
  return out.str();
}

std::string operators_svg(const ContactModel& model, const Topology& topo, int state,
                          const std::vector<SphereTriangle>& triangles) {
  const double gap = 3.4, r = std::sqrt(2.0);
  SvgCanvas svg(-1.6, -1.75, gap + 1.6, 1.6, 900, 20);
  const auto regs = regions(triangles);
  std::map<Label, std::size_t> colour;
  for (const auto& [label, tris] : regs) colour[label] = colour.size();
  // Lambert's azimuthal equal-area projection about +q (left) or -q (right).
  auto project = [&](const std::array<double, 3>& d, bool upper) {
    const double z = upper ? d[2] : -d[2];
    const double k = std::sqrt(2 / std::max(1 + z, 1e-12));
    return std::pair<double, double>{(upper ? 0 : gap) + k * d[0], k * d[1]};
  };
  for (const auto& [label, tris] : regs) {
    const std::string fill = svg_palette(colour[label]);
    std::string style = "fill:";
    style += fill;
    style += ";stroke:";
    style += fill;
    style += ";stroke-width:0.5";
    for (const SphereTriangle* t : tris) {
      // A triangle lies in one hemisphere: the octahedron's faces do.
      const bool upper =
          sgn(t->vertices[0][2]) + sgn(t->vertices[1][2]) + sgn(t->vertices[2][2]) > 0;
      SvgPoints pts;
      for (int e = 0; e < 3; ++e) {
        const auto a = unit(t->vertices[static_cast<std::size_t>(e)]);
        const auto b = unit(t->vertices[static_cast<std::size_t>((e + 1) % 3)]);
        for (int k = 0; k < 4; ++k) {
          const double s = k / 4.0;
          std::array<double, 3> m{a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]),
                                  a[2] + s * (b[2] - a[2])};
          const double n = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
          for (double& x : m) x /= n;
          pts.push_back(project(m, upper));
        }
      }
      svg.polygon(pts, style, label_text(label));
    }
  }
  const std::string axis = "stroke:#555;stroke-width:0.8";
  for (double cx : {0.0, gap}) {
    SvgPath circle;
    circle.move(cx + r, 0);
    circle.arc(r, true, cx - r, 0);
    circle.arc(r, true, cx + r, 0);
    svg.path(circle, "fill:none;stroke:#333;stroke-width:1.2");
    svg.line(cx - r, 0, cx + r, 0, axis);
    svg.line(cx, -r, cx, r, axis);
    svg.label(cx + r, 0, 4, 4, "+x", 12);
    svg.label(cx, r, 4, -4, "+y", 12);
  }
  svg.label(0, -r, -60, 22, "t_q >= 0 (seen from +q)", 13);
  svg.label(gap, -r, -60, 22, "t_q <= 0 (seen through the sphere)", 13);
  svg.subtitle(state_line(model, topo, state) +
               "; equal-area: a region's area is its share of the directions");
  const double rows = static_cast<double>(regs.size());
  svg.footer(18 * rows + 30, 900);
  double y = 16;
  svg.footer_text(10, y, "possible outcomes (phase 2, with velocity uncertainty; outer)", 12);
  for (const auto& [label, tris] : regs) {
    y += 18;
    double area = 0;
    for (const SphereTriangle* t : tris) area += area_fraction(t->vertices);
    char share[32];
    std::snprintf(share, sizeof share, "%5.1f%%  ", 100 * area);
    svg.footer_line(10, y - 4, 34, y - 4,
                    std::string("stroke:") + svg_palette(colour[label]) + ";stroke-width:10");
    svg.footer_text(42, y, share + label_text(label), 12);
  }
  return svg.str(model.task().file + ": the commanded directions of state " +
                 std::to_string(state) + " by possible outcome (thesis figs. 6.6, 7.29-7.32)");
}

}  // namespace fineplan
