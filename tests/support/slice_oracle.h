// The exact slice checks (a)-(f) of slice_oracle_test.cpp: the C-obstacle at
// one orientation built with CGAL three ways, and the check of a
// compute_slice<ExactPolicy> result against it and against the contact
// oracle; moved here so that random_diff_test runs the same reference
// (header-only; CGAL is included by the tests that include this file only).
// What each check means: slice_oracle_test.cpp.
#pragma once

// Sanitizer builds (the debug preset: ASan + UBSan, -fno-sanitize-recover)
// cannot run CGAL's arrangements: CGAL 5.5.1 downcasts arrangement face
// handles in a way UBSan's vptr check rejects (Arrangement_2_iterators.h:293
// and :458, reached from minkowski_sum_2 and from Polygon_set_2), and the run
// aborts inside CGAL. There the CGAL checks (a)-(c) are compiled out and only
// the oracle checks (d)-(f) run; the release build runs everything.
#if defined(__SANITIZE_ADDRESS__)
#define FINEPLAN_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
#define FINEPLAN_SANITIZED 1
#endif
#endif

#ifndef FINEPLAN_SANITIZED
#include <CGAL/Gmpq.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Small_side_angle_bisector_decomposition_2.h>
#include <CGAL/minkowski_sum_2.h>
#endif

#include <algorithm>
#include <array>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cspace/classify.h"  // ConfigClass only
#include "cspace/contact_model.h"
#include "cspace/slice.h"
#include "kernel/polygon.h"
#include "kernel/task.h"
#include "tests/support/answers.h"
#include "tests/support/contact_oracle.h"
#include "tests/support/rationals.h"

namespace fineplan::testing_support {

struct Seg {
  Vec a, b;
};

#ifndef FINEPLAN_SANITIZED
// ---------------------------------------------------------------------------
// The C-obstacle with CGAL, three ways.

using K = CGAL::Simple_cartesian<CGAL::Gmpq>;
using CPoint = K::Point_2;
using CPolygon = CGAL::Polygon_2<K>;
using CPwh = CGAL::Polygon_with_holes_2<K>;
using CSet = CGAL::Polygon_set_2<K>;

inline CGAL::Gmpq gq(const Rational& q) {
  return CGAL::Gmpq(q.get_mpq_t());
}
inline Rational rq(const CGAL::Gmpq& g) {
  return Rational(g.mpq());
}
inline CPoint cpoint(const Vec& v) {
  return CPoint(gq(v.x), gq(v.y));
}
inline Vec from_cgal(const CPoint& p) {
  return {rq(p.x()), rq(p.y())};
}

inline CPolygon cpolygon(const std::vector<Vec>& vs) {
  CPolygon poly;
  for (const Vec& v : vs) poly.push_back(cpoint(v));
  return poly;
}

// Ear clipping of a simple counter-clockwise polygon (exact): straight
// vertices are dropped, then strictly convex ears whose closed triangle holds
// no other vertex are cut off.
inline std::vector<std::array<Vec, 3>> triangulate(std::vector<Vec> poly) {
  std::vector<std::array<Vec, 3>> out;
  auto turn = [](const Vec& a, const Vec& b, const Vec& c) { return sgn(cross(b - a, c - a)); };
  auto in_closed_triangle = [&](const Vec& p, const Vec& a, const Vec& b, const Vec& c) {
    return turn(a, b, p) >= 0 && turn(b, c, p) >= 0 && turn(c, a, p) >= 0;
  };
  while (poly.size() > 3) {
    const std::size_t n = poly.size();
    bool cut = false;
    for (std::size_t i = 0; i < n && !cut; ++i) {
      const Vec &a = poly[(i + n - 1) % n], &b = poly[i], &c = poly[(i + 1) % n];
      const int t = turn(a, b, c);
      if (t == 0) {  // straight vertex: the region stays the same without it
        poly.erase(poly.begin() + i);
        cut = true;
        break;
      }
      if (t < 0) continue;
      bool empty = true;
      for (std::size_t k = 0; k < n && empty; ++k) {
        const Vec& q = poly[k];
        if (q == a || q == b || q == c) continue;
        if (in_closed_triangle(q, a, b, c)) empty = false;
      }
      if (!empty) continue;
      out.push_back({a, b, c});
      poly.erase(poly.begin() + i);
      cut = true;
    }
    if (!cut) throw std::runtime_error("ear clipping found no ear");
  }
  if (poly.size() == 3 && turn(poly[0], poly[1], poly[2]) > 0)
    out.push_back({poly[0], poly[1], poly[2]});
  return out;
}

// Convex hull (monotone chain, collinear points dropped), counter-clockwise.
inline std::vector<Vec> convex_hull(std::vector<Vec> pts) {
  std::sort(pts.begin(), pts.end(), vec_less);
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Vec> h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && sgn(cross(h[k - 1] - h[k - 2], pts[i] - h[k - 2])) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, lo = k + 1; i-- > 0;) {
    while (k >= lo && sgn(cross(h[k - 1] - h[k - 2], pts[i] - h[k - 2])) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}

inline CSet sum_by_triangles(const std::vector<Vec>& A, const std::vector<Vec>& M) {
  const auto ta = triangulate(A), tm = triangulate(M);
  std::vector<CPolygon> pieces;
  for (const auto& s : ta)
    for (const auto& t : tm) {
      std::vector<Vec> pts;
      for (const Vec& a : s)
        for (const Vec& m : t) pts.push_back(a + m);
      pieces.push_back(cpolygon(convex_hull(pts)));
    }
  CSet out;
  out.join(pieces.begin(), pieces.end());
  return out;
}

inline bool same_set(const CSet& a, const CSet& b) {
  CSet d = a;
  d.symmetric_difference(b);
  return d.is_empty();
}

struct CObstacle {
  static constexpr bool available = true;
  CSet set;                   // the closed (regularized) C-obstacle
  std::vector<Seg> boundary;  // its outer boundaries and holes
  int holes = 0;
  std::vector<std::string> notes;  // strategy disagreements
  bool trusted = true;
  bool in_closure(const Vec& x) const {
    return set.oriented_side(cpoint(x)) != CGAL::ON_NEGATIVE_SIDE;
  }
  bool in_interior(const Vec& x) const {
    return set.oriented_side(cpoint(x)) == CGAL::ON_POSITIVE_SIDE;
  }
};

inline CObstacle c_obstacle(const Task& task, const Orientation& phi) {
  const Rotation R(phi);
  std::vector<Vec> M;  // -R B, still counter-clockwise
  for (const Point2& b : task.moving.vertices) M.push_back(scale(Rational(-1), R(vec(b))));
  CObstacle out;
  for (const StaticObject& obj : task.statics) {
    std::vector<Vec> A;
    for (const Point2& a : obj.vertices) A.push_back(vec(a));
    const CPolygon pa = cpolygon(A), pm = cpolygon(M);
    const CSet ssab(
        CGAL::minkowski_sum_2(pa, pm, CGAL::Small_side_angle_bisector_decomposition_2<K>()));
    const CSet tri = sum_by_triangles(A, M);
    if (!same_set(ssab, tri)) {
      out.notes.push_back(obj.name + ": CGAL's SSAB decomposition differs from the triangles");
      out.trusted = false;
    }
    const CSet rc(CGAL::minkowski_sum_2(pa, pm));
    if (!same_set(rc, tri))
      out.notes.push_back(obj.name +
                          ": CGAL's reduced convolution differs from the decompositions");
    out.set.join(tri);
  }
  std::vector<CPwh> parts;
  out.set.polygons_with_holes(std::back_inserter(parts));
  auto add_edges = [&](const CPolygon& poly) {
    for (auto e = poly.edges_begin(); e != poly.edges_end(); ++e)
      out.boundary.push_back({from_cgal(e->source()), from_cgal(e->target())});
  };
  for (const CPwh& part : parts) {
    add_edges(part.outer_boundary());
    for (auto h = part.holes_begin(); h != part.holes_end(); ++h) {
      add_edges(*h);
      ++out.holes;
    }
  }
  return out;
}

#else  // FINEPLAN_SANITIZED: no C-obstacle; checks (a)-(c) are skipped.

struct CObstacle {
  static constexpr bool available = false;
  std::vector<Seg> boundary;
  int holes = 0;
  std::vector<std::string> notes;
  bool trusted = true;
  bool in_closure(const Vec&) const { return true; }
  bool in_interior(const Vec&) const { return true; }
};

inline CObstacle c_obstacle(const Task&, const Orientation&) {
  return {};
}

#endif  // FINEPLAN_SANITIZED

// ---------------------------------------------------------------------------
// Covering one segment by collinear pieces.

inline bool collinear(const Vec& p, const Vec& q, const Vec& x) {
  return sgn(cross(q - p, x - p)) == 0;
}
inline Rational param(const Vec& p, const Vec& q, const Vec& x) {
  return dot(x - p, q - p) / dot(q - p, q - p);
}
inline Vec at(const Vec& p, const Vec& q, const Rational& s) {
  return p + scale(s, q - p);
}

struct Cover {
  std::vector<std::pair<Rational, Rational>> open, closed;  // lo < hi, in the segment's parameter
  std::vector<Rational> points;
  void add_segment(const Vec& p, const Vec& q, const Vec& a, const Vec& b, bool is_open) {
    if (!collinear(p, q, a) || !collinear(p, q, b)) return;
    Rational s = param(p, q, a), t = param(p, q, b);
    if (t < s) std::swap(s, t);
    (is_open ? open : closed).push_back({s, t});
  }
  void add_point(const Vec& p, const Vec& q, const Vec& x) {
    if (collinear(p, q, x)) points.push_back(param(p, q, x));
  }
  bool covers(const Rational& s) const {
    for (const auto& [lo, hi] : open)
      if (lo < s && s < hi) return true;
    for (const auto& [lo, hi] : closed)
      if (lo <= s && s <= hi) return true;
    return std::find(points.begin(), points.end(), s) != points.end();
  }
  // Parameters in [0, 1] (the ends only when `ends`) at which the cover has
  // a gap: each breakpoint and each midpoint between breakpoints is tested,
  // which decides every point since the cover is constant between them.
  std::vector<Rational> gaps(bool ends) const {
    std::vector<Rational> br{0, 1};
    auto take = [&](const Rational& s) {
      if (0 < s && s < 1) br.push_back(s);
    };
    for (const auto& [lo, hi] : open) take(lo), take(hi);
    for (const auto& [lo, hi] : closed) take(lo), take(hi);
    for (const Rational& s : points) take(s);
    std::sort(br.begin(), br.end());
    br.erase(std::unique(br.begin(), br.end()), br.end());
    std::vector<Rational> out;
    for (std::size_t i = 0; i < br.size(); ++i) {
      const bool end = i == 0 || i + 1 == br.size();
      if ((!end || ends) && !covers(br[i])) out.push_back(br[i]);
      if (i + 1 < br.size()) {
        const Rational mid = (br[i] + br[i + 1]) / 2;
        if (!covers(mid)) out.push_back(mid);
      }
    }
    return out;
  }
};

// ---------------------------------------------------------------------------

struct SliceCheck {
  explicit SliceCheck(const ContactModel& m) : model(m) {}
  const ContactModel& model;
  int failures = 0;
  std::ostringstream log;

  template <class... T>
  void fail(const T&... parts) {
    ++failures;
    if (failures <= 12) {
      log << "  - ";
      (log << ... << parts);
      log << "\n";
    }
  }

  std::vector<std::string> names(const std::vector<int>& ids) const {
    std::vector<std::string> out;
    for (int id : ids) out.push_back(model.contacts()[id].name);
    return out;
  }
};

// Checks (a)-(f) of one slice against the trusted C-obstacle; counts slit
// edges into `slits`.
inline void check_slice(const Task& task, const Orientation& phi, const CObstacle& cob,
                        const Slice<ExactPolicy>& slice, SliceCheck& ck, int& slits) {
  std::vector<Vec> verts;
  for (const auto& v : slice.vertices) verts.push_back({v.at.x, v.at.y});
  struct E {
    Vec a, b;
    std::vector<std::string> contacts;
  };
  std::vector<E> edges;
  for (const auto& e : slice.edges) {
    const Vec a{e.from.x, e.from.y}, b{e.to.x, e.to.y};
    if (a == b)
      ck.fail("(e) zero-length edge at ", str(a));  // and left out of the checks below
    else
      edges.push_back({a, b, ck.names(e.contacts)});
  }

  // (a) the boundary is covered by the slice.
  for (const Seg& s : cob.boundary) {
    Cover cover;
    for (const E& e : edges) cover.add_segment(s.a, s.b, e.a, e.b, true);
    for (const Vec& v : verts) cover.add_point(s.a, s.b, v);
    for (const Rational& g : cover.gaps(true))
      ck.fail("(a) boundary point ", str(at(s.a, s.b, g)), " of the Minkowski edge ", str(s.a), "-",
              str(s.b), " is on no slice edge or vertex");
  }

  // (b) every slice edge is on the boundary or a slit.
  for (const E& e : edges) {
    if (!vec_less(e.a, e.b)) ck.fail("(e) edge ", str(e.a), "-", str(e.b), " not from < to");
    if (!cob.available) continue;
    Cover cover;
    for (const Seg& s : cob.boundary) cover.add_segment(e.a, e.b, s.a, s.b, false);
    bool slit = false;
    for (const Rational& g : cover.gaps(false)) {
      const Vec x = at(e.a, e.b, g);
      const Vec n = perp(e.b - e.a);
      const Vec off = scale(Rational(1, 1000000000) / (abs(n.x) + abs(n.y)), n);
      const bool both = oracle(task, x + off, phi).kind == ConfigClass::Obstacle &&
                        oracle(task, x - off, phi).kind == ConfigClass::Obstacle;
      if (!cob.in_interior(x) || !both)
        ck.fail("(b) slice edge ", str(e.a), "-", str(e.b), " at ", str(x),
                " is neither on the Minkowski boundary nor a slit");
      slit = true;
    }
    slits += slit;
  }

  // (c) vertices in the closed sum; (d) contact sets.
  for (std::size_t i = 0; i < verts.size(); ++i) {
    const Vec& v = verts[i];
    if (!cob.in_closure(v)) ck.fail("(c) slice vertex ", str(v), " is outside the C-obstacle");
    const Answer o = oracle(task, v, phi);
    const auto want = ck.names(slice.vertices[i].contacts);
    if (o.kind != ConfigClass::Contact || o.contacts != want)
      ck.fail("(d) vertex ", str(v), ": slice ", describe_contacts({ConfigClass::Contact, want}),
              ", oracle ", describe_contacts(o));
  }
  for (const E& e : edges)
    for (const Rational& k : {Rational(1, 4), Rational(1, 2), Rational(3, 4)}) {
      const Vec x = at(e.a, e.b, k);
      const Answer o = oracle(task, x, phi);
      if (o.kind != ConfigClass::Contact || o.contacts != e.contacts)
        ck.fail("(d) edge ", str(e.a), "-", str(e.b), " at ", str(x), ": slice ",
                describe_contacts({ConfigClass::Contact, e.contacts}), ", oracle ",
                describe_contacts(o));
    }

  // (e) planar graph of maximal segments.
  std::set<std::pair<Rational, Rational>> vset;
  for (const Vec& v : verts) vset.insert({v.x, v.y});
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const E& e = edges[i];
    for (const Vec& end : {e.a, e.b})
      if (!vset.count({end.x, end.y}))
        ck.fail("(e) edge ", str(e.a), "-", str(e.b), ": endpoint ", str(end), " is no vertex");
    for (const Vec& v : verts)
      if (collinear(e.a, e.b, v)) {
        const Rational s = param(e.a, e.b, v);
        if (0 < s && s < 1)
          ck.fail("(e) vertex ", str(v), " inside edge ", str(e.a), "-", str(e.b));
      }
    for (std::size_t j = i + 1; j < edges.size(); ++j) {
      const E& g = edges[j];
      if (collinear(e.a, e.b, g.a) && collinear(e.a, e.b, g.b)) {
        Rational s = param(e.a, e.b, g.a), t = param(e.a, e.b, g.b);
        if (t < s) std::swap(s, t);
        if (s < 1 && t > 0)
          ck.fail("(e) edges ", str(e.a), "-", str(e.b), " and ", str(g.a), "-", str(g.b),
                  " overlap");
      } else if (segments_cross_properly(point(e.a), point(e.b), point(g.a), point(g.b))) {
        ck.fail("(e) edges ", str(e.a), "-", str(e.b), " and ", str(g.a), "-", str(g.b), " cross");
      }
    }
  }
  for (std::size_t i = 0; i < verts.size(); ++i) {
    std::vector<const E*> at_v;
    for (const E& e : edges)
      if (e.a == verts[i] || e.b == verts[i]) at_v.push_back(&e);
    const auto own = ck.names(slice.vertices[i].contacts);
    if (at_v.size() == 2 && at_v[0]->contacts == own && at_v[1]->contacts == own &&
        collinear(at_v[0]->a, at_v[0]->b, at_v[1]->a) &&
        collinear(at_v[0]->a, at_v[0]->b, at_v[1]->b))
      ck.fail("(e) vertex ", str(verts[i]), " splits two collinear edges with its own set");
  }

  // (f) completeness: every exact contact configuration of a basic contact.
  {
    const Rotation R(phi);
    const Polygon& B = task.moving.vertices;
    std::vector<Rational> ks{Rational(1, 7)};  // k = m/12 and one odd one
    for (int m = 0; m <= 12; ++m) ks.push_back(frac(m, 12));
    for (const StaticObject& obj : task.statics) {
      const Polygon& A = obj.vertices;
      for (std::size_t i = 0; i < B.size(); ++i)
        for (std::size_t j = 0; j < A.size(); ++j)
          for (const Rational& k : ks) {
            const Vec a1 = vec(A[j]), a2 = vec(A[(j + 1) % A.size()]);
            const Vec b1 = R(vec(B[i])), b2 = R(vec(B[(i + 1) % B.size()]));
            for (const Vec& p : {a1 + scale(k, a2 - a1) - b1, a1 - b1 - scale(k, b2 - b1)}) {
              const Answer o = oracle(task, p, phi);
              if (o.kind != ConfigClass::Contact) continue;
              std::optional<std::vector<std::string>> on;
              for (std::size_t m = 0; m < verts.size() && !on; ++m)
                if (verts[m] == p) on = ck.names(slice.vertices[m].contacts);
              for (const E& e : edges) {
                if (on) break;
                if (!collinear(e.a, e.b, p)) continue;
                const Rational s = param(e.a, e.b, p);
                if (0 < s && s < 1) on = e.contacts;
              }
              if (!on)
                ck.fail("(f) contact configuration ", str(p), " ", describe_contacts(o),
                        " is not on the slice");
              else if (*on != o.contacts)
                ck.fail("(f) at ", str(p), ": slice ",
                        describe_contacts({ConfigClass::Contact, *on}), ", oracle ",
                        describe_contacts(o));
            }
          }
    }
  }
}

}  // namespace fineplan::testing_support
