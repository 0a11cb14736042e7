#include "io/slice_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>

#include "io/json_output.h"

namespace fineplan {
namespace {

struct View {
  double xmin, xmax, ymin, ymax, scale, margin, width, height;
  double X(double x) const { return margin + (x - xmin) * scale; }
  double Y(double y) const { return margin + (ymax - y) * scale; }
};

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

// A colour per contact set, from a palette that stays readable on white.
std::string colour(std::size_t i) {
  static const char* palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                  "#17becf", "#8c564b", "#e377c2", "#bcbd22", "#7f7f7f"};
  return palette[i % (sizeof palette / sizeof *palette)];
}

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
  std::vector<std::pair<double, double>> moving;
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
  double span = std::max({xmax - xmin, ymax - ymin, 1e-9});
  View view{xmin, xmax, ymin, ymax, 640.0 / span, 40, 0, 0};
  view.width = 2 * view.margin + (xmax - xmin) * view.scale;
  double plot_height = 2 * view.margin + (ymax - ymin) * view.scale;

  // Legend rows: one per contact set of the edges, then the vertices.
  std::map<std::string, std::size_t> set_colour;
  for (const auto& e : slice.edges) {
    std::string name = set_name(model, e.contacts);
    if (!set_colour.count(name)) set_colour.emplace(name, set_colour.size());
  }
  const double row = 14;
  double legend_height = 40 + row * (set_colour.size() + slice.vertices.size() + 2);
  view.height = plot_height + legend_height;
  double total_width = std::max(view.width, 720.0);

  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fmt(total_width) << "\" height=\""
      << fmt(view.height) << "\" viewBox=\"0 0 " << fmt(total_width) << " " << fmt(view.height)
      << "\" font-family=\"sans-serif\">\n";
  out << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  out << "<text x=\"10\" y=\"18\" font-size=\"14\">"
      << escape(options.title.empty() ? "fineplan slice" : options.title) << " — phi = "
      << escape(slice.root ? degrees_display(*slice.root, 6)
                           : degrees_display(slice.orientation, 6))
      << " deg (t = " << (slice.root ? "root of " : "")
      << escape(slice.root ? poly_text(slice.root->defining_polynomial())
                           : slice.orientation.t_string().substr(0, 40))
      << "), " << P::name << " arithmetic"
      << "</text>\n";
  auto polygon = [&](const std::vector<std::pair<double, double>>& pts, const std::string& style) {
    out << "<polygon points=\"";
    for (auto [x, y] : pts) out << fmt(view.X(x)) << "," << fmt(view.Y(y)) << " ";
    out << "\" " << style << "/>\n";
  };
  for (const auto& obj : task.statics) {
    std::vector<std::pair<double, double>> pts;
    for (const Point2& a : obj.vertices) pts.push_back({a.x.get_d(), a.y.get_d()});
    polygon(pts, "fill=\"#d9d9d9\" stroke=\"#555\" stroke-width=\"1\"");
    // Static vertex numbers.
    for (std::size_t j = 0; j < pts.size(); ++j)
      out << "<text x=\"" << fmt(view.X(pts[j].first) + 3) << "\" y=\""
          << fmt(view.Y(pts[j].second) - 3) << "\" font-size=\"9\" fill=\"#555\">"
          << escape(obj.name) << ".v" << j << "</text>\n";
  }
  polygon(moving, "fill=\"#fdd49e\" fill-opacity=\"0.6\" stroke=\"#b35806\" stroke-width=\"1.2\"");
  for (std::size_t i = 0; i < moving.size(); ++i)
    out << "<text x=\"" << fmt(view.X(moving[i].first) + 3) << "\" y=\""
        << fmt(view.Y(moving[i].second) + 10) << "\" font-size=\"9\" fill=\"#b35806\">v" << i
        << "</text>\n";
  out << "<circle cx=\"" << fmt(view.X(at.first)) << "\" cy=\"" << fmt(view.Y(at.second))
      << "\" r=\"3\" fill=\"#b35806\"/>\n";
  // C-obstacle boundary.
  for (const auto& e : slice.edges) {
    std::size_t k = set_colour.at(set_name(model, e.contacts));
    out << "<line x1=\"" << fmt(view.X(d(e.from.x))) << "\" y1=\"" << fmt(view.Y(d(e.from.y)))
        << "\" x2=\"" << fmt(view.X(d(e.to.x))) << "\" y2=\"" << fmt(view.Y(d(e.to.y)))
        << "\" stroke=\"" << colour(k) << "\" stroke-width=\"2.5\"><title>"
        << escape(set_name(model, e.contacts)) << "</title></line>\n";
  }
  for (std::size_t i = 0; i < slice.vertices.size(); ++i) {
    const auto& v = slice.vertices[i];
    out << "<circle cx=\"" << fmt(view.X(d(v.at.x))) << "\" cy=\"" << fmt(view.Y(d(v.at.y)))
        << "\" r=\"3.5\" fill=\"black\"><title>" << escape(set_name(model, v.contacts))
        << "</title></circle>\n";
    out << "<text x=\"" << fmt(view.X(d(v.at.x)) + 4) << "\" y=\"" << fmt(view.Y(d(v.at.y)) - 4)
        << "\" font-size=\"11\" font-weight=\"bold\">V" << i << "</text>\n";
  }
  // Legend.
  double y = plot_height + 10;
  out << "<text x=\"10\" y=\"" << fmt(y) << "\" font-size=\"12\" font-weight=\"bold\">"
      << "C-obstacle boundary edges by contact set (moving part drawn at (" << fmt(at.first) << ", "
      << fmt(at.second) << "))</text>\n";
  std::vector<std::pair<std::size_t, std::string>> rows;
  for (const auto& [name, k] : set_colour) rows.push_back({k, name});
  std::sort(rows.begin(), rows.end());
  for (const auto& [k, name] : rows) {
    y += row;
    out << "<line x1=\"10\" y1=\"" << fmt(y - 4) << "\" x2=\"40\" y2=\"" << fmt(y - 4)
        << "\" stroke=\"" << colour(k) << "\" stroke-width=\"3\"/>";
    out << "<text x=\"46\" y=\"" << fmt(y) << "\" font-size=\"11\">{" << escape(name)
        << "}</text>\n";
  }
  y += row * 1.5;
  out << "<text x=\"10\" y=\"" << fmt(y) << "\" font-size=\"12\" font-weight=\"bold\">"
      << "Vertices</text>\n";
  for (std::size_t i = 0; i < slice.vertices.size(); ++i) {
    y += row;
    const auto& v = slice.vertices[i];
    out << "<text x=\"10\" y=\"" << fmt(y) << "\" font-size=\"11\">V" << i << " (" << fmt(d(v.at.x))
        << ", " << fmt(d(v.at.y)) << "): {" << escape(set_name(model, v.contacts)) << "}</text>\n";
  }
  out << "</svg>\n";
  return out.str();
}

template std::string slice_svg<ExactPolicy>(const ContactModel&, const Slice<ExactPolicy>&,
                                            const SvgOptions&);
template std::string slice_svg<FloatPolicy>(const ContactModel&, const Slice<FloatPolicy>&,
                                            const SvgOptions&);
template std::string slice_svg<RootPolicy>(const ContactModel&, const Slice<RootPolicy>&,
                                           const SvgOptions&);

}  // namespace fineplan
