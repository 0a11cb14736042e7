#include "io/slice_svg.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "io/exact_json.h"
#include "io/svg_canvas.h"

namespace fineplan {
namespace {

std::string set_name(const ContactModel& model, const std::vector<int>& ids) {
  std::string s;
  for (std::size_t i = 0; i < ids.size(); ++i) s += (i ? " " : "") + model.contacts()[ids[i]].name;
  return s;
}

std::string poly_text(const std::vector<Integer>& c) {
  std::string out;
  for (std::size_t k = c.size(); k-- > 0;) {
    if (c[k] == 0) continue;
    std::string coef = Integer(abs(c[k])).get_str();
    out += sgn(c[k]) < 0 ? (out.empty() ? "-" : " - ") : (out.empty() ? "" : " + ");
    if (coef != "1" || k == 0) out += coef;
    if (k >= 1) out += "t";
    if (k >= 2) {
      out += '^';
      out += std::to_string(k);
    }
  }
  return out;
}

}  // namespace

template <class P>
std::string slice_svg(const ContactModel& model, const Slice<P>& slice, const SvgOptions& options) {
  const Task& task = model.task();
  auto d = [](const auto& v) { return P::to_double(v); };
  // Moving part at the chosen reference point.
  double c = slice.orientation.cos().get_d(), s = slice.orientation.sin().get_d();
  if (slice.root) {  // an irrational event orientation: drawn at its double
    auto [lo, hi] = slice.root->bounds(Rational(1, 1000000000));
    const double t = Rational((lo + hi) / 2).get_d();
    c = (1 - t * t) / (1 + t * t);
    s = 2 * t / (1 + t * t);
  }
  std::pair<double, double> at{0, 0};
  if (options.moving_at) {
    at = *options.moving_at;
  } else if (!slice.vertices.empty()) {
    auto best = std::max_element(
        slice.vertices.begin(), slice.vertices.end(),
        [](const auto& a, const auto& b) { return a.contacts.size() < b.contacts.size(); });
    at = {d(best->at.x), d(best->at.y)};
  }
  SvgPoints moving;
  for (const Point2& b : task.moving.vertices) {
    double bx = b.x.get_d(), by = b.y.get_d();
    moving.push_back({at.first + c * bx - s * by, at.second + s * bx + c * by});
  }
  // Bounds over everything drawn.
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  auto grow = [&](double x, double y) {
    xmin = std::min(xmin, x);
    xmax = std::max(xmax, x);
    ymin = std::min(ymin, y);
    ymax = std::max(ymax, y);
  };
  for (const auto& obj : task.statics)
    for (const Point2& a : obj.vertices) grow(a.x.get_d(), a.y.get_d());
  for (const auto& e : slice.edges) {
    grow(d(e.from.x), d(e.from.y));
    grow(d(e.to.x), d(e.to.y));
  }
  for (const auto& v : slice.vertices) grow(d(v.at.x), d(v.at.y));
  for (auto [x, y] : moving) grow(x, y);
  if (xmin > xmax) xmin = xmax = ymin = ymax = 0;
  SvgCanvas svg(xmin, ymin, xmax, ymax, 640, 40);

  // Legend rows: one per contact set of the edges, then the vertices.
  std::map<std::string, std::size_t> set_colour;
  for (const auto& e : slice.edges) {
    std::string name = set_name(model, e.contacts);
    if (!set_colour.count(name)) set_colour.emplace(name, set_colour.size());
  }
  const double row = 14;
  svg.footer(40 + row * static_cast<double>(set_colour.size() + slice.vertices.size() + 2), 720);
  svg.subtitle(
      "phi = " +
      (slice.root ? degrees_display(*slice.root, 6) : degrees_display(slice.orientation, 6)) +
      " deg (t = " +
      (slice.root ? "root of " + poly_text(slice.root->defining_polynomial())
                  : slice.orientation.t_string().substr(0, 40)) +
      "), " + P::name + " arithmetic");
  for (const auto& obj : task.statics) {
    SvgPoints pts;
    for (const Point2& a : obj.vertices) pts.push_back({a.x.get_d(), a.y.get_d()});
    svg.polygon(pts, "fill:#d9d9d9;stroke:#555;stroke-width:1");
    // Static vertex numbers.
    for (std::size_t j = 0; j < pts.size(); ++j)
      svg.label(pts[j].first, pts[j].second, 3, -3, obj.name + ".v" + std::to_string(j), 9,
                "fill:#555");
  }
  svg.polygon(moving, "fill:#fdd49e;fill-opacity:0.6;stroke:#b35806;stroke-width:1.2");
  for (std::size_t i = 0; i < moving.size(); ++i)
    svg.label(moving[i].first, moving[i].second, 3, 10, "v" + std::to_string(i), 9, "fill:#b35806");
  svg.dot(at.first, at.second, 3, "#b35806", "none");
  // C-obstacle boundary.
  for (const auto& e : slice.edges) {
    const std::string name = set_name(model, e.contacts);
    svg.line(d(e.from.x), d(e.from.y), d(e.to.x), d(e.to.y),
             std::string("stroke:") + svg_palette(set_colour.at(name)) + ";stroke-width:2.5", name);
  }
  for (std::size_t i = 0; i < slice.vertices.size(); ++i) {
    const auto& v = slice.vertices[i];
    svg.dot(d(v.at.x), d(v.at.y), 3.5, "black", "none", set_name(model, v.contacts));
    svg.label(d(v.at.x), d(v.at.y), 4, -4, "V" + std::to_string(i), 11, "font-weight:bold");
  }
  // Legend.
  double y = 10;
  svg.footer_text(10, y,
                  "C-obstacle boundary edges by contact set (moving part drawn at (" +
                      svg_number(at.first) + ", " + svg_number(at.second) + "))",
                  12, "font-weight:bold");
  std::vector<std::pair<std::size_t, std::string>> rows;
  for (const auto& [name, k] : set_colour) rows.push_back({k, name});
  std::sort(rows.begin(), rows.end());
  for (const auto& [k, name] : rows) {
    y += row;
    svg.footer_line(10, y - 4, 40, y - 4,
                    std::string("stroke:") + svg_palette(k) + ";stroke-width:3");
    svg.footer_text(46, y, "{" + name + "}", 11);
  }
  y += row * 1.5;
  svg.footer_text(10, y, "Vertices", 12, "font-weight:bold");
  for (std::size_t i = 0; i < slice.vertices.size(); ++i) {
    y += row;
    const auto& v = slice.vertices[i];
    svg.footer_text(10, y,
                    "V" + std::to_string(i) + " (" + svg_number(d(v.at.x)) + ", " +
                        svg_number(d(v.at.y)) + "): {" + set_name(model, v.contacts) + "}",
                    11);
  }
  return svg.str(options.title.empty() ? "fineplan slice" : options.title);
}

template std::string slice_svg<ExactPolicy>(const ContactModel&, const Slice<ExactPolicy>&,
                                            const SvgOptions&);
template std::string slice_svg<FloatPolicy>(const ContactModel&, const Slice<FloatPolicy>&,
                                            const SvgOptions&);
template std::string slice_svg<RootPolicy>(const ContactModel&, const Slice<RootPolicy>&,
                                           const SvgOptions&);

}  // namespace fineplan
