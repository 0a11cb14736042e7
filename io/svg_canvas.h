// The one SVG canvas of fineplan's pictures (decision 0012): a view of world
// millimetres with y up, clipped, with a header above it (the title and a
// subtitle line) and an optional footer below it (a legend), one palette, and
// every text escaped, every number svg_number's. Used by the slice picture (io/slice_svg.cpp) and
// the envelope pictures (io/envelope_output.cpp).
#pragma once

#include <cstddef>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fineplan {

// Colour k of a palette that stays readable on white (contact sets, cells).
const char* svg_palette(std::size_t k);
// A picture coordinate or length: two decimals, a hundredth of a pixel.
std::string svg_number(double v);
// s with <, > and & written as entities (element text and attribute values).
std::string svg_escape(const std::string& s);

// A path in world coordinates: segments and circular arcs of at most half a
// circle each.
class SvgPath {
 public:
  void move(double x, double y) { steps_.push_back({'M', 0, false, x, y}); }
  void line(double x, double y) { steps_.push_back({'L', 0, false, x, y}); }
  // An arc of radius r to (x, y), counter-clockwise in the world when ccw.
  void arc(double r, bool ccw, double x, double y) { steps_.push_back({'A', r, ccw, x, y}); }
  void close() { steps_.push_back({'Z', 0, false, 0, 0}); }

 private:
  friend class SvgCanvas;
  struct Step {
    char op;
    double r;
    bool ccw;
    double x, y;
  };
  std::vector<Step> steps_;
};

using SvgPoints = std::vector<std::pair<double, double>>;

class SvgCanvas {
 public:
  // The world box [x0, x1] x [y0, y1], `pixels` long along its longer side,
  // inside a `margin` of pixels on every side.
  SvgCanvas(double x0, double y0, double x1, double y1, double pixels = 640, double margin = 0);

  // World -> view pixels (y down), and a world length in pixels.
  double X(double x) const { return margin_ + (x - x0_) * scale_; }
  double Y(double y) const { return margin_ + (y1_ - y) * scale_; }
  double len(double d) const { return d * scale_; }
  double view_width() const { return w_; }
  double view_height() const { return h_; }

  // In world coordinates, clipped to the view. `style` is a CSS declaration
  // list; `tip`, when not empty, a tooltip (an SVG <title>).
  void line(double ax, double ay, double bx, double by, const std::string& style,
            const std::string& tip = "");
  // A segment thickened by r with round caps: the segment ⊕ disc(r), at least
  // 0.6 pixels wide.
  void capsule(double ax, double ay, double bx, double by, double r, const std::string& colour,
               double opacity);
  void polygon(const SvgPoints& pts, const std::string& style, const std::string& tip = "");
  void polyline(const SvgPoints& pts, const std::string& style);
  // Filled even-odd (holes are cycles too).
  void path(const SvgPath& p, const std::string& style);
  // A disc of `radius` pixels.
  void dot(double x, double y, double radius, const std::string& fill, const std::string& stroke,
           const std::string& tip = "");
  // Text at a world point moved by (dx, dy) pixels.
  void label(double x, double y, double dx, double dy, const std::string& text, int size,
             const std::string& style = "");

  // Text in view pixels; above the view (py < 0) it belongs to the header.
  void text(double px, double py, const std::string& text, int size = 13,
            const std::string& style = "");
  // The header's second line.
  void subtitle(const std::string& text) { this->text(8, -8, text, 12); }

  // The footer below the view: `height` pixels, drawn in pixels from its top
  // left corner; the picture is at least `min_width` pixels wide.
  void footer(double height, double min_width) {
    footer_h_ = height;
    min_w_ = min_width;
  }
  void footer_text(double px, double py, const std::string& text, int size,
                   const std::string& style = "");
  void footer_line(double ax, double ay, double bx, double by, const std::string& style);

  std::string str(const std::string& title) const;

 private:
  double x0_, y1_, scale_, margin_, w_ = 0, h_ = 0, footer_h_ = 0, min_w_ = 0;
  std::ostringstream body_, header_, footer_;
};

}  // namespace fineplan
