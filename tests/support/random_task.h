// A seeded, reproducible generator of small random tasks with deliberate
// degeneracies, for random differential testing (tests/random_diff_test.cpp;
// header-only).
//
//   RandomTask t = generate(seed);   // t.yaml: a task file (INTERFACE §1)
//
// The same seed gives the same text on every platform: the generator draws
// from its own SplitMix64 stream (no std::*_distribution, whose results are
// implementation-defined) and computes with exact rationals only.
//
// What it builds (sizes kept small: a moving part of 3-5 vertices, one or two
// static objects of 3-6 vertices):
//   moving part   rectangle or square (equal edges, parallel edges), 3-4-5
//                 right triangle, lattice triangle, trapezoid (parallel
//                 edges of different lengths), parallelogram along (1,2)
//                 (its edges are parallel to an axis-aligned static edge only
//                 at an irrational t), a square rotated by the 3-4-5 rotation,
//                 a rectangle with a cut corner (a 45-degree edge: irrational
//                 flush with axis-aligned edges), and non-convex ones: a
//                 notched pentagon (a reflex vertex) and a dart
//                 quadrilateral; vertices on lattice points, sometimes
//                 halved or thirded (simple rationals); the gripper origin
//                 at a vertex, at the origin of the shape or at a rational
//                 point; the vertex numbering starts at a random vertex.
//   statics       table (rectangle), L-shaped corner (6 vertices), wedge
//                 (triangle), notched block (a V notch a part vertex fits
//                 into), trapezoid; sometimes turned by the exact 3-4-5
//                 rotation (cos 4/5, sin 3/5: axis-aligned part edges lie
//                 flush at t = 1/3, 1/2, 3, ...), or mapped by
//                 (2,-1; 1,2) so that edges run along (2,1) (flush at an
//                 irrational t), or turned upside down; sometimes halved.
//   two statics   (for parts of at most 4 vertices; the second a table,
//                 wedge or trapezoid, to keep the brute force cheap) side by
//                 side with a gap of 0 (touching), the part's width
//                 (an exact fit), or a small rational; their floors level
//                 (collinear edges) or not.
//   window        the whole circle for the smallest tasks; else a window
//                 around a flush orientation (sometimes starting exactly at
//                 it), or [-30, 30] degrees.
// Every choice planted is listed in RandomTask::description. A generated task
// is not guaranteed valid (e.g. two statics may overlap after a rotation):
// the caller parses and validates it and counts the refusals.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "kernel/rational.h"
#include "tests/support/rationals.h"

namespace fineplan::testing_support {

struct RandomTask {
  std::uint64_t seed = 0;
  std::string yaml;         // the task file text (comments name the seed)
  std::string description;  // the degeneracies planted, "; "-separated
  bool whole_circle = false;
  std::size_t moving_vertices = 0, static_vertices = 0, statics = 0;
};

namespace random_task_detail {

// SplitMix64 (Steele, Lea, Flood 2014): a fixed, portable stream.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [lo, hi] (the modulo bias is irrelevant here).
  int between(int lo, int hi) {
    return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool chance(int num, int den) { return between(1, den) <= num; }
  template <class T>
  const T& pick(const std::vector<T>& v) {
    return v[static_cast<std::size_t>(between(0, static_cast<int>(v.size()) - 1))];
  }

 private:
  std::uint64_t s_;
};

inline Rational fr(long n, long d = 1) {
  Rational r{Integer(n), Integer(d)};
  r.canonicalize();
  return r;
}

struct P {
  Rational x, y;
};
using Poly = std::vector<P>;

inline Rational cross(const P& o, const P& a, const P& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}
inline Rational area2(const Poly& p) {
  Rational s = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const P &a = p[i], &b = p[(i + 1) % p.size()];
    s += a.x * b.y - a.y * b.x;
  }
  return s;
}
inline Poly map(const Poly& p, const Rational& a, const Rational& b, const Rational& c,
                const Rational& d, const Rational& tx = 0, const Rational& ty = 0) {
  Poly out;
  for (const P& v : p) out.push_back({a * v.x + b * v.y + tx, c * v.x + d * v.y + ty});
  return out;
}
inline Poly shift(const Poly& p, const Rational& tx, const Rational& ty) {
  return map(p, 1, 0, 0, 1, tx, ty);
}
inline Poly scaled(const Poly& p, const Rational& k) {
  return map(p, k, 0, 0, k);
}
inline Rational min_x(const Poly& p) {
  Rational m = p[0].x;
  for (const P& v : p) m = std::min(m, v.x);
  return m;
}
inline Rational max_x(const Poly& p) {
  Rational m = p[0].x;
  for (const P& v : p) m = std::max(m, v.x);
  return m;
}
inline Rational min_y(const Poly& p) {
  Rational m = p[0].y;
  for (const P& v : p) m = std::min(m, v.y);
  return m;
}
inline Rational max_y(const Poly& p) {
  Rational m = p[0].y;
  for (const P& v : p) m = std::max(m, v.y);
  return m;
}
// Counter-clockwise (reversed when clockwise; the caller validates simplicity).
inline Poly ccw(Poly p) {
  if (sgn(area2(p)) < 0) std::reverse(p.begin(), p.end());
  return p;
}
// A vertex turned so that the numbering starts elsewhere (contact names move).
inline Poly rotate_start(Poly p, int k) {
  std::rotate(p.begin(), p.begin() + (k % static_cast<int>(p.size())), p.end());
  return p;
}

inline std::string yaml_poly(const Poly& p) {
  std::ostringstream o;
  o << '[';
  for (std::size_t i = 0; i < p.size(); ++i)
    o << (i ? ", " : "") << '[' << to_string(p[i].x) << ", " << to_string(p[i].y) << ']';
  o << ']';
  return o.str();
}

// An orientation at which moving edge g lies antiparallel to static edge d
// (a flush edge-on-edge fit): t = (g x e) / (|g||e| + g . e) for e = -d, when
// |g||d| is rational; else t in double (irrational), or t = inf.
struct Flush {
  std::size_t moving_edge = 0, object = 0, static_edge = 0;
  bool rational = false, infinite = false;
  Rational t;       // rational
  double t_approx;  // always (huge for infinite)
};

inline std::vector<Flush> flushes(const Poly& B, const std::vector<Poly>& statics) {
  std::vector<Flush> out;
  for (std::size_t i = 0; i < B.size(); ++i) {
    const P& b1 = B[i];
    const P& b2 = B[(i + 1) % B.size()];
    const Rational gx = b2.x - b1.x, gy = b2.y - b1.y;
    for (std::size_t o = 0; o < statics.size(); ++o) {
      const Poly& A = statics[o];
      for (std::size_t j = 0; j < A.size(); ++j) {
        const P& a1 = A[j];
        const P& a2 = A[(j + 1) % A.size()];
        const Rational ex = a1.x - a2.x, ey = a1.y - a2.y;  // e = -d
        const Rational gg = gx * gx + gy * gy, ee = ex * ex + ey * ey;
        const Rational cr = gx * ey - gy * ex, dt = gx * ex + gy * ey;
        Flush f{i, o, j, false, false, 0, 0};
        if (auto len = rational_sqrt(gg * ee)) {
          f.rational = true;
          const Rational den = *len + dt;
          if (sgn(den) == 0) {
            f.infinite = true;
            f.t_approx = 1e300;
          } else {
            f.t = cr / den;
            f.t_approx = f.t.get_d();
          }
        } else {
          const double l = std::sqrt(gg.get_d() * ee.get_d());
          const double den = l + dt.get_d();
          if (std::abs(den) < 1e-12) {
            continue;  // cannot be: irrational length, den = 0 only when l = -dt
          }
          f.t_approx = cr.get_d() / den;
        }
        out.push_back(f);
      }
    }
  }
  return out;
}

// A rational close to x (denominator 64), for window bounds.
inline Rational near(double x) {
  return fr(static_cast<long>(std::floor(x * 64 + 0.5)), 64);
}

}  // namespace random_task_detail

// The task of `seed` (see the top of this file).
inline RandomTask generate(std::uint64_t seed) {
  using namespace random_task_detail;
  Rng rng(seed);
  std::vector<std::string> notes;

  // ---- The moving part (part frame).
  Poly B;
  const int kind = rng.between(0, 8);
  switch (kind) {
    case 0: {  // rectangle / square
      const int w = rng.between(1, 4), h = rng.chance(1, 3) ? w : rng.between(1, 4);
      B = {{0, 0}, {w, 0}, {w, h}, {0, h}};
      notes.push_back(w == h ? "part: square (equal edges)" : "part: rectangle");
      break;
    }
    case 1: {  // 3-4-5 right triangle
      const int s = rng.between(1, 2);
      B = {{0, 0}, {4 * s, 0}, {0, 3 * s}};
      notes.push_back("part: 3-4-5 triangle (hypotenuse along (-4,3))");
      break;
    }
    case 2: {  // lattice triangle
      for (;;) {
        B = {{rng.between(0, 4), rng.between(0, 4)},
             {rng.between(0, 4), rng.between(0, 4)},
             {rng.between(0, 4), rng.between(0, 4)}};
        if (sgn(area2(B)) != 0) break;
      }
      B = ccw(B);
      notes.push_back("part: lattice triangle");
      break;
    }
    case 3: {  // trapezoid
      const int a = rng.between(3, 5), c = rng.between(1, (a - 1) / 2), h = rng.between(1, 3);
      B = {{0, 0}, {a, 0}, {a - c, h}, {c, h}};
      notes.push_back("part: isosceles trapezoid (parallel edges, equal legs)");
      break;
    }
    case 4: {  // parallelogram along (1,2)
      const int w = rng.between(1, 3);
      B = {{0, 0}, {w, 0}, {w + 1, 2}, {1, 2}};
      notes.push_back("part: parallelogram with edges along (1,2) (irrational flush with axes)");
      break;
    }
    case 5: {  // square turned by 3-4-5
      const int s = rng.between(1, 2);
      B = {{0, 0}, {4 * s, 3 * s}, {s, 7 * s}, {-3 * s, 4 * s}};
      notes.push_back("part: 5-square turned by the 3-4-5 rotation");
      break;
    }
    case 6: {  // notched pentagon (reflex vertex)
      const int w = 2 * rng.between(1, 2), h = rng.between(2, 3), d = rng.between(1, h - 1);
      B = {{0, 0}, {w, 0}, {w, h}, {w / 2, d}, {0, h}};
      notes.push_back("part: notched pentagon (non-convex, V notch)");
      break;
    }
    case 7: {  // dart
      const int w = rng.between(3, 4);
      B = {{0, 0}, {w, 0}, {1, 1}, {0, w}};
      notes.push_back("part: dart quadrilateral (non-convex)");
      break;
    }
    default: {  // L-ish notch: a rectangle with a corner cut (pentagon)
      const int w = rng.between(2, 4), h = rng.between(2, 3);
      B = {{0, 0}, {w, 0}, {w, h - 1}, {w - 1, h}, {0, h}};
      notes.push_back("part: rectangle with a cut corner (45-degree edge, irrational flush)");
      break;
    }
  }
  if (rng.chance(1, 5)) {
    const int d = rng.between(2, 3);
    B = scaled(B, fr(1, d));
    notes.push_back("part scaled by 1/" + std::to_string(d));
  }
  // The gripper origin: a vertex, the shape's own origin, or a rational point.
  {
    const int o = rng.between(0, 2);
    if (o == 0) {
      const P v = B[static_cast<std::size_t>(rng.between(0, static_cast<int>(B.size()) - 1))];
      B = shift(B, -v.x, -v.y);
      notes.push_back("grasp point at a vertex");
    } else if (o == 1) {
      B = shift(B, fr(-rng.between(0, 4), 2), fr(-rng.between(0, 4), 2));
    }
  }
  B = rotate_start(B, rng.between(0, static_cast<int>(B.size()) - 1));
  const Rational part_w = max_x(B) - min_x(B);

  // ---- The static objects (world frame).
  // The second object is one of the smaller kinds (table, wedge, trapezoid),
  // to keep the brute force over triples cheap.
  auto make_static = [&](std::vector<std::string>& n, bool small) {
    Poly A;
    const int k = small ? std::vector<int>{0, 2, 4}[rng.between(0, 2)] : rng.between(0, 4);
    const int W = rng.between(3, 8), H = rng.between(1, 3);
    switch (k) {
      case 0:
        A = {{0, 0}, {W, 0}, {W, H}, {0, H}};
        n.push_back("table");
        break;
      case 1: {
        const int t = rng.between(1, 2), hh = H + rng.between(2, 4);
        A = {{0, 0}, {W, 0}, {W, t}, {t, t}, {t, hh}, {0, hh}};
        n.push_back("L corner (6 vertices, a reflex corner)");
        break;
      }
      case 2:
        A = {{0, 0}, {W, 0}, {rng.between(0, W), H + rng.between(0, 2)}};
        n.push_back("wedge");
        break;
      case 3: {
        const int d = rng.between(1, H);
        const int m = rng.between(1, W - 1);
        A = {{0, 0}, {W, 0}, {W, H + 1}, {m, H + 1 - d}, {0, H + 1}};
        n.push_back("notched block (V notch)");
        break;
      }
      default: {
        const int c = rng.between(1, W / 2 > 1 ? W / 2 - 1 : 1);
        A = {{0, 0}, {W, 0}, {W - c, H}, {c, H}};
        n.push_back("trapezoid");
        break;
      }
    }
    const int tr = rng.between(0, 9);
    if (tr < 2) {
      A = map(A, fr(4, 5), fr(-3, 5), fr(3, 5), fr(4, 5));
      n.back() += " turned by 3-4-5 (rational flush with axis edges)";
    } else if (tr < 3) {
      A = map(A, 2, -1, 1, 2);  // along (2,1) and (-1,2), lengths * sqrt5
      n.back() += " mapped by (2,-1;1,2) (edges along (2,1): irrational flush)";
    } else if (tr < 4) {
      A = map(A, 1, 0, 0, 1);
      A = map(A, -1, 0, 0, -1);  // upside down: a ceiling
      n.back() += " upside down";
    }
    if (rng.chance(1, 6)) {
      A = scaled(A, fr(1, 2));
      n.back() += ", halved";
    }
    return rotate_start(A, rng.between(0, static_cast<int>(A.size()) - 1));
  };
  std::vector<Poly> statics;
  std::vector<std::string> snotes;
  statics.push_back(make_static(snotes, false));
  statics[0] = shift(statics[0], rng.between(-2, 2), rng.between(-3, 0));
  if (rng.chance(3, 10) && B.size() <= 4) {
    Poly S = make_static(snotes, true);
    const int g = rng.between(0, 3);
    Rational gap;
    if (g == 0) {
      gap = 0;
      snotes.push_back("statics touching");
    } else if (g == 1) {
      gap = part_w;
      snotes.push_back("gap between statics = part width (exact fit)");
    } else {
      gap = fr(rng.between(1, 6), 2);
    }
    Rational dy = min_y(statics[0]) - min_y(S);
    if (rng.chance(1, 2))
      snotes.push_back("floors level (collinear edges)");
    else
      dy += fr(rng.between(-4, 4), 2);
    S = shift(S, max_x(statics[0]) + gap - min_x(S), dy);
    statics.push_back(S);
  }
  for (const std::string& s : snotes) notes.push_back("static: " + s);

  // ---- The window.
  RandomTask out;
  out.seed = seed;
  out.moving_vertices = B.size();
  out.statics = statics.size();
  for (const Poly& A : statics) out.static_vertices += A.size();
  const std::vector<Flush> fl = flushes(B, statics);
  std::size_t n_rational = 0, n_irrational = 0;
  for (const Flush& f : fl) (f.rational ? n_rational : n_irrational)++;
  notes.push_back(std::to_string(n_rational) + " rational and " + std::to_string(n_irrational) +
                  " irrational flush edge pairs");
  std::string window;
  const bool small = B.size() * out.static_vertices <= 16;
  if (small && rng.chance(1, 2)) {
    out.whole_circle = true;
    notes.push_back("window: whole circle");
  } else if (!fl.empty() && rng.chance(4, 5)) {
    // Around one flush orientation (finite).
    std::vector<Flush> finite;
    for (const Flush& f : fl)
      if (!f.infinite && std::abs(f.t_approx) < 8) finite.push_back(f);
    if (!finite.empty()) {
      const Flush& f = rng.pick(finite);
      const Rational w = fr(1, rng.between(4, 16));
      Rational lo, hi;
      if (f.rational && rng.chance(1, 3)) {
        lo = f.t;  // the window starts exactly at the flush orientation
        hi = f.t + w;
        notes.push_back("window starts at the flush t=" + to_string(f.t));
      } else {
        const Rational c = f.rational ? f.t : near(f.t_approx);
        lo = c - w;
        hi = c + w;
        notes.push_back(std::string("window around a ") +
                        (f.rational ? "rational flush t=" + to_string(f.t)
                                    : "irrational flush t~" + std::to_string(f.t_approx)));
      }
      window = "[t=" + to_string(lo) + ", t=" + to_string(hi) + "]";
    }
  }
  if (!out.whole_circle && window.empty()) {
    window = "[-30, 30]";
    notes.push_back("window: [-30, 30] degrees");
  }

  std::ostringstream y;
  y << "# random task, seed " << seed << " (tests/support/random_task.h)\n";
  for (const std::string& n : notes) y << "# " << n << "\n";
  y << "format: 1\nstatic:\n";
  for (std::size_t o = 0; o < statics.size(); ++o)
    y << "  - name: s" << o << "\n    vertices: " << yaml_poly(statics[o]) << "\n";
  y << "moving:\n  name: part\n  vertices: " << yaml_poly(B) << "\n";
  if (!window.empty()) y << "orientation_window: " << window << "\n";
  y << "rho: 1\n";
  out.yaml = y.str();
  for (std::size_t i = 0; i < notes.size(); ++i) out.description += (i ? "; " : "") + notes[i];
  return out;
}

}  // namespace fineplan::testing_support
