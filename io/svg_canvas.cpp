#include "io/svg_canvas.h"

#include <algorithm>
#include <cstdio>

namespace fineplan {
namespace {

std::string fmt(double v) {
  return svg_number(v);
}

std::string tooltip(const std::string& tip) {
  return tip.empty() ? "" : "<title>" + svg_escape(tip) + "</title>";
}

// <NAME ATTRS style='STYLE'>TIP</NAME>, or self-closed without a tip.
std::string element(const char* name, const std::string& attrs, const std::string& style,
                    const std::string& tip) {
  std::string s = std::string("<") + name + " " + attrs + " style='" + svg_escape(style) + "'";
  if (tip.empty()) return s + "/>\n";
  return s + ">" + tooltip(tip) + "</" + name + ">\n";
}

std::string text_element(double px, double py, const std::string& text, int size,
                         const std::string& style) {
  std::string s =
      "<text x='" + fmt(px) + "' y='" + fmt(py) + "' font-size='" + std::to_string(size) + "'";
  if (!style.empty()) s += " style='" + svg_escape(style) + "'";
  return s + ">" + svg_escape(text) + "</text>\n";
}

}  // namespace

std::string svg_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

const char* svg_palette(std::size_t k) {
  static const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                  "#17becf", "#8c564b", "#e377c2", "#bcbd22", "#7f7f7f"};
  return colours[k % (sizeof colours / sizeof *colours)];
}

std::string svg_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '\'')
      out += "&apos;";
    else
      out += c;
  }
  return out;
}

SvgCanvas::SvgCanvas(double x0, double y0, double x1, double y1, double pixels, double margin)
    : x0_(x0), y1_(y1), scale_(pixels / std::max({x1 - x0, y1 - y0, 1e-9})), margin_(margin) {
  w_ = 2 * margin + (x1 - x0) * scale_;
  h_ = 2 * margin + (y1 - y0) * scale_;
}

void SvgCanvas::line(double ax, double ay, double bx, double by, const std::string& style,
                     const std::string& tip) {
  body_ << element("line",
                   "x1='" + fmt(X(ax)) + "' y1='" + fmt(Y(ay)) + "' x2='" + fmt(X(bx)) + "' y2='" +
                       fmt(Y(by)) + "'",
                   style, tip);
}

void SvgCanvas::capsule(double ax, double ay, double bx, double by, double r,
                        const std::string& colour, double opacity) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "stroke-opacity:%.3f;stroke-width:%.3f;stroke-linecap:round",
                opacity, std::max(len(2 * r), 0.6));
  line(ax, ay, bx, by, "stroke:" + colour + ";" + buf);
}

void SvgCanvas::polygon(const SvgPoints& pts, const std::string& style, const std::string& tip) {
  std::string points;
  for (auto [x, y] : pts) points += fmt(X(x)) + "," + fmt(Y(y)) + " ";
  body_ << element("polygon", "points='" + points + "'", style, tip);
}

void SvgCanvas::polyline(const SvgPoints& pts, const std::string& style) {
  std::string points;
  for (auto [x, y] : pts) points += fmt(X(x)) + "," + fmt(Y(y)) + " ";
  body_ << element("polyline", "points='" + points + "'", "fill:none;" + style, "");
}

void SvgCanvas::path(const SvgPath& p, const std::string& style) {
  std::string d;
  for (const SvgPath::Step& s : p.steps_) {
    switch (s.op) {
      case 'M':
      case 'L':
        d += std::string(1, s.op) + " " + fmt(X(s.x)) + " " + fmt(Y(s.y)) + " ";
        break;
      case 'A':
        // The picture is the world seen with y up, so a counter-clockwise arc
        // looks counter-clockwise: SVG's sweep flag 0 (its y points down).
        d += "A " + fmt(len(s.r)) + " " + fmt(len(s.r)) + " 0 0 " + (s.ccw ? "0" : "1") + " " +
             fmt(X(s.x)) + " " + fmt(Y(s.y)) + " ";
        break;
      default:
        d += "Z ";
    }
  }
  body_ << element("path", "fill-rule='evenodd' d='" + d + "'", style, "");
}

void SvgCanvas::dot(double x, double y, double radius, const std::string& fill,
                    const std::string& stroke, const std::string& tip) {
  body_ << element("circle",
                   "cx='" + fmt(X(x)) + "' cy='" + fmt(Y(y)) + "' r='" + fmt(radius) + "'",
                   "fill:" + fill + ";stroke:" + stroke, tip);
}

void SvgCanvas::label(double x, double y, double dx, double dy, const std::string& text, int size,
                      const std::string& style) {
  body_ << text_element(X(x) + dx, Y(y) + dy, text, size, style);
}

void SvgCanvas::text(double px, double py, const std::string& text, int size,
                     const std::string& style) {
  (py < 0 ? header_ : body_) << text_element(px, py, text, size, style);
}

void SvgCanvas::footer_text(double px, double py, const std::string& text, int size,
                            const std::string& style) {
  footer_ << text_element(px, py, text, size, style);
}

void SvgCanvas::footer_line(double ax, double ay, double bx, double by, const std::string& style) {
  footer_ << element(
      "line", "x1='" + fmt(ax) + "' y1='" + fmt(ay) + "' x2='" + fmt(bx) + "' y2='" + fmt(by) + "'",
      style, "");
}

namespace {

// The title's font size: 14 px, smaller (down to 8 px) when a sans-serif line
// of that size (about 0.56 em a character) would run past the picture's width.
int title_size(const std::string& title, double width) {
  std::size_t chars = 0;  // UTF-8 code points
  for (unsigned char c : title) chars += (c & 0xC0) != 0x80 ? 1 : 0;
  const double fit = (width - 16) / (0.56 * static_cast<double>(std::max<std::size_t>(chars, 1)));
  return static_cast<int>(std::clamp(fit, 8.0, 14.0));
}

}  // namespace

std::string SvgCanvas::str(const std::string& title) const {
  const double width = std::max(w_, min_w_), height = 48 + h_ + footer_h_;
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << fmt(width) << "' height='"
    << fmt(height) << "' viewBox='0 -48 " << fmt(width) << " " << fmt(height)
    << "' font-family='sans-serif'>\n<title>" << svg_escape(title) << "</title>\n"
    << "<rect x='0' y='-48' width='" << fmt(width) << "' height='" << fmt(height)
    << "' fill='white'/>\n<clipPath id='view'><rect x='0' y='0' width='" << fmt(w_) << "' height='"
    << fmt(h_) << "'/></clipPath>\n<g clip-path='url(#view)'>\n"
    << body_.str() << "</g>\n"
    << text_element(8, -28, title, title_size(title, width), "") << header_.str();
  if (footer_h_ > 0)
    s << "<g transform='translate(0 " << fmt(h_) << ")'>\n" << footer_.str() << "</g>\n";
  s << "</svg>\n";
  return s.str();
}

}  // namespace fineplan
