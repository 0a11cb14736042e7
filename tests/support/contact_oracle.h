// The independent contact oracle of the test suites, built from plane
// geometry only (INTERFACE §2); it shares no code with cspace/ (header-only).
//
// It rotates the moving polygon exactly (rational cos, sin from t = u/w),
// calls the configuration obstacle iff the moved polygon's interior meets a
// static polygon's interior (kernel/polygon.h interiors_overlap), otherwise
// collects the basic contacts whose point lies on its closed edge
// (on_closed_segment), and ranks their C-surface gradients computed directly:
//   type 1 (moving vertex b on static edge d, nu = (d_y, -d_x)):
//     (nu, nu . (J R b))
//   type 2 (moving edge g on static vertex a, mu = (g_y, -g_x)):
//     (-R mu, (J R mu) . (a - p))
// by exact elimination written here.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "kernel/orientation.h"
#include "kernel/polygon.h"
#include "kernel/task.h"
#include "tests/support/answers.h"
#include "tests/support/rationals.h"

namespace fineplan::testing_support {

// ---------------------------------------------------------------------------
// Plane vectors.

struct Vec {
  Rational x, y;
  friend bool operator==(const Vec& a, const Vec& b) { return a.x == b.x && a.y == b.y; }
};
inline Vec operator+(const Vec& a, const Vec& b) {
  return {a.x + b.x, a.y + b.y};
}
inline Vec operator-(const Vec& a, const Vec& b) {
  return {a.x - b.x, a.y - b.y};
}
inline Vec scale(const Rational& k, const Vec& a) {
  return {k * a.x, k * a.y};
}
inline Rational dot(const Vec& a, const Vec& b) {
  return a.x * b.x + a.y * b.y;
}
inline Rational cross(const Vec& a, const Vec& b) {
  return a.x * b.y - a.y * b.x;
}
inline Vec perp(const Vec& a) {
  return {-a.y, a.x};
}  // J a
inline Vec vec(const Point2& p) {
  return {p.x, p.y};
}
inline Point2 point(const Vec& v) {
  return {v.x, v.y};
}
inline bool vec_less(const Vec& a, const Vec& b) {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

inline std::string str(const Vec& v) {
  std::ostringstream out;
  out << '(' << to_string(v.x) << ", " << to_string(v.y) << ')';
  return out.str();
}

// The rotation R(phi), exactly: cos = (w^2 - u^2) / (u^2 + w^2),
// sin = 2 u w / (u^2 + w^2) for t = u / w.
struct Rotation {
  Rational c, s;
  explicit Rotation(const Orientation& phi) {
    const Integer& u = phi.u();
    const Integer& w = phi.w();
    const Rational n = Rational(u * u + w * w);
    c = Rational(w * w - u * u) / n;
    s = Rational(2 * u * w) / n;
  }
  Vec operator()(const Vec& b) const { return {c * b.x - s * b.y, s * b.x + c * b.y}; }
};

// Rank of rows in Q^3 by Gaussian elimination with exact rationals.
inline int rank3(std::vector<std::array<Rational, 3>> m) {
  int r = 0;
  for (int col = 0; col < 3; ++col) {
    int piv = -1;
    for (int i = r; i < static_cast<int>(m.size()); ++i)
      if (sgn(m[i][col]) != 0) {
        piv = i;
        break;
      }
    if (piv < 0) continue;
    std::swap(m[r], m[piv]);
    for (int i = 0; i < static_cast<int>(m.size()); ++i) {
      if (i == r || sgn(m[i][col]) == 0) continue;
      const Rational f = m[i][col] / m[r][col];
      for (int k = 0; k < 3; ++k) m[i][k] -= f * m[r][k];
    }
    ++r;
  }
  return r;
}

// "vI/OBJ.eJ" or "eI/OBJ.vJ" (INTERFACE §2).
inline std::string contact_name(char moving, std::size_t i, const std::string& object, char fixed,
                                std::size_t j) {
  std::ostringstream out;
  out << moving << i << '/' << object << '.' << fixed << j;
  return out.str();
}

// ---------------------------------------------------------------------------
// The oracle: the class of configuration (p, phi), its basic contacts sorted
// by name, and (for a contact) the rank of their gradients.

inline Answer oracle(const Task& task, const Vec& p, const Orientation& phi) {
  const Rotation R(phi);
  const Polygon& B = task.moving.vertices;
  const std::size_t nb = B.size();
  std::vector<Vec> rb(nb);  // R b
  Polygon moved(nb);
  for (std::size_t i = 0; i < nb; ++i) {
    rb[i] = R(vec(B[i]));
    moved[i] = point(p + rb[i]);
  }
  Answer out;
  for (const StaticObject& obj : task.statics)
    if (interiors_overlap(moved, obj.vertices)) {
      out.kind = ConfigClass::Obstacle;
      return out;
    }
  std::vector<std::pair<std::string, std::array<Rational, 3>>> found;
  for (const StaticObject& obj : task.statics) {
    const Polygon& A = obj.vertices;
    const std::size_t na = A.size();
    for (std::size_t i = 0; i < nb; ++i) {
      for (std::size_t j = 0; j < na; ++j) {
        const Point2 &a1 = A[j], &a2 = A[(j + 1) % na];
        // Type 1: moved vertex i on the closed static edge j.
        if (on_closed_segment(moved[i], a1, a2)) {
          const Vec d = vec(a2) - vec(a1);
          const Vec nu{d.y, -d.x};
          found.push_back(
              {contact_name('v', i, obj.name, 'e', j), {nu.x, nu.y, dot(nu, perp(rb[i]))}});
        }
        // Type 2: static vertex j on the closed moved edge i.
        if (on_closed_segment(A[j], moved[i], moved[(i + 1) % nb])) {
          const Vec g = vec(B[(i + 1) % nb]) - vec(B[i]);
          const Vec rmu = R(Vec{g.y, -g.x});
          found.push_back({contact_name('e', i, obj.name, 'v', j),
                           {-rmu.x, -rmu.y, dot(perp(rmu), vec(A[j]) - p)}});
        }
      }
    }
  }
  if (found.empty()) return out;
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  out.kind = ConfigClass::Contact;
  std::vector<std::array<Rational, 3>> rows;
  for (const auto& [name, grad] : found) {
    out.contacts.push_back(name);
    rows.push_back(grad);
  }
  out.order = rank3(rows);
  return out;
}

// ---------------------------------------------------------------------------
// Orientations.

// The rational orientations at which a moving edge is parallel to a static
// edge (flush contacts live there), each once, in the order of the edges:
// R(theta) g parallel to +-d, t = tan(theta/2) = (g x d) / (|g||d| + g . d),
// rational iff |g||d| is.
inline std::vector<Orientation> flush_orientations(const Task& task) {
  std::set<std::pair<int, Rational>> seen;  // (is_inf, t)
  std::vector<Orientation> out;
  auto add = [&](const Orientation& o) {
    const std::pair<int, Rational> key{o.is_infinite(), o.is_infinite() ? Rational(0) : o.t()};
    if (seen.insert(key).second) out.push_back(o);
  };
  const Polygon& B = task.moving.vertices;
  for (std::size_t i = 0; i < B.size(); ++i) {
    const Vec g = vec(B[(i + 1) % B.size()]) - vec(B[i]);
    for (const StaticObject& obj : task.statics) {
      const Polygon& A = obj.vertices;
      for (std::size_t j = 0; j < A.size(); ++j) {
        const Vec d = vec(A[(j + 1) % A.size()]) - vec(A[j]);
        for (int sign : {1, -1}) {
          const Vec dd = scale(Rational(sign), d);
          auto len = rational_sqrt(dot(g, g) * dot(dd, dd));
          if (!len) continue;
          const Rational den = *len + dot(g, dd);
          if (sgn(den) == 0)
            add(Orientation::infinity());
          else
            add(Orientation::from_t(cross(g, dd) / den));
        }
      }
    }
  }
  return out;
}

// A random seed fixed per fixture name on any platform (FNV-1a).
inline std::uint64_t seed_of(const std::string& name) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : name) h = (h ^ ch) * 1099511628211ull;
  return h;
}

// ---------------------------------------------------------------------------
// Sampling configurations (the classification tests).

// A box around the objects: the statics' bounding box grown by a bound on |b|
// over the moving part's vertices (|b_x| + |b_y| >= |b|) and a margin of 1.
struct SampleBox {
  Rational xlo, xhi, ylo, yhi;
};
inline SampleBox sampling_box(const Task& task) {
  Rational r = 0;
  for (const Point2& b : task.moving.vertices) r = std::max(r, Rational(abs(b.x) + abs(b.y)));
  SampleBox box;
  bool first = true;
  for (const StaticObject& o : task.statics)
    for (const Point2& a : o.vertices) {
      if (first || a.x < box.xlo) box.xlo = a.x;
      if (first || a.x > box.xhi) box.xhi = a.x;
      if (first || a.y < box.ylo) box.ylo = a.y;
      if (first || a.y > box.yhi) box.yhi = a.y;
      first = false;
    }
  const Rational m = r + 1;
  box.xlo -= m, box.xhi += m, box.ylo -= m, box.yhi += m;
  return box;
}

// The position at orientation phi where one basic contact of static object o
// occurs exactly, and its name with k:
//   type 1 (vertex i on edge j):  p = a_j + k (a_{j+1} - a_j) - R b_i
//   type 2 (edge i on vertex j):  p = a_j - R b_i - k R (b_{i+1} - b_i)
struct ContactPosition {
  Vec p;
  std::string how;
};
inline ContactPosition contact_position(const Task& task, std::size_t o, std::size_t i,
                                        std::size_t j, const Orientation& phi, const Rational& k,
                                        bool type1) {
  const Polygon& B = task.moving.vertices;
  const Polygon& A = task.statics[o].vertices;
  const Rotation R(phi);
  ContactPosition out;
  if (type1) {
    out.p = vec(A[j]) + scale(k, vec(A[(j + 1) % A.size()]) - vec(A[j])) - R(vec(B[i]));
    out.how = contact_name('v', i, task.statics[o].name, 'e', j);
  } else {
    out.p = vec(A[j]) - R(vec(B[i])) - scale(k, R(vec(B[(i + 1) % B.size()]) - vec(B[i])));
    out.how = contact_name('e', i, task.statics[o].name, 'v', j);
  }
  out.how += " k=" + to_string(k);
  return out;
}

}  // namespace fineplan::testing_support
