// Critical orientations (cspace/critical_orientations.h), checked three ways:
//  (a) against a brute force written here, without pruning: the roots of every
//      parallel edge pair (whole polygons), every pair of contacts with
//      parallel normals, every triple of basic contacts; each one whose slice
//      can change (the common point on the three closed patches, some member
//      applicable at the root, the point not obstacle, all decided exactly at
//      the algebraic root and point) must be among the pruned events;
//  (b) certification: inside every open interval between consecutive
//      critical orientations, exact slices at three rational orientations have
//      the same combinatorial structure;
//  (c) known events (block_corner t = 0, flush_irrational t = sqrt5 - 2);
//  (d) the pruning's statistics (root isolations <= 10 x real events).
#include "cspace/critical_orientations.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cspace/classify.h"
#include "cspace/contact_model.h"
#include "cspace/slice.h"
#include "io/task_yaml.h"
#include "kernel/certified.h"
#include "kernel/task.h"
#include "tests/support/fixtures.h"

namespace fineplan {
namespace {

namespace fs = std::filesystem;
using Poly = std::vector<Rational>;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

fs::path fixture_path(const std::string& name) {
  if (name == "block_corner") return fs::path(FINEPLAN_EXAMPLES) / "block_corner.yaml";
  return fs::path(FINEPLAN_TEST_DATA) / "corpus" / (name + ".yaml");
}

// Two tasks written here, in general position (no edge axis-parallel, no two
// edges parallel), so that triple events occur away from the parallel ones: a
// nonconvex rock against a skew quadrilateral (whole circle), and against a
// nonconvex pentagon (a window).
const char* const kIrregularWhole = R"(format: 1
static:
  - name: rock
    vertices: [[0, 0], [7, 1], [9, 5], [6, 4], [5, 8], [2, 6], [-1, 7], [1, 3]]
moving:
  name: quad
  vertices: [[0, 0], [3, 1], [2, 3], [-1, 2]]
rho: 1
)";
const char* const kIrregularWindow = R"(format: 1
static:
  - name: rock
    vertices: [[0, 0], [7, 1], [9, 5], [6, 4], [5, 8], [2, 6], [-1, 7], [1, 3]]
moving:
  name: dart
  vertices: [[-1, -1], [2, -1], [3, 1], [0, 2], [1, 0]]
orientation_window: [-35, 55]
rho: 1
)";

bool fixture_exists(const std::string& name) {
  return name.rfind("irregular", 0) == 0 || fs::exists(fixture_path(name));
}
Task load_fixture(const std::string& name) {
  if (name == "irregular_whole") return parse_task(kIrregularWhole, name);
  if (name == "irregular_window") return parse_task(kIrregularWindow, name);
  return load_task(fixture_path(name).string());
}

// ---- Independent polynomial helpers ------------------------------------------

Poly padd(Poly a, const Poly& b) {
  if (a.size() < b.size()) a.resize(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) a[i] += b[i];
  return a;
}
Poly psub(Poly a, const Poly& b) {
  if (a.size() < b.size()) a.resize(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) a[i] -= b[i];
  return a;
}
Poly pmul(const Poly& a, const Poly& b) {
  Poly r(a.size() + b.size() - 1);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  return r;
}
bool pzero(const Poly& p) {
  for (const Rational& c : p)
    if (sgn(c) != 0) return false;
  return true;
}
// (1 + t^2)(k0 + k1 cos + k2 sin)
Poly trig(const Rational& k0, const Rational& k1, const Rational& k2) {
  return {k0 + k1, 2 * k2, k0 - k1};
}
struct QL {
  Poly a, b, c;
};
QL ql(const TrigAffine<Rational>& f) {
  return {trig(f.ax[0], f.ax[1], f.ax[2]), trig(f.ay[0], f.ay[1], f.ay[2]),
          trig(f.b[0], f.b[1], f.b[2])};
}

// ---- The brute force ------------------------------------------------------------

class BruteForce {
 public:
  BruteForce(const ContactModel& m, const std::vector<CriticalOrientation>& events)
      : m_(m), events_(events) {
    const auto& w = m_.task().orientation_window;
    if (w) {
      if (!(*w)[0].is_infinite()) lo_ = AlgebraicReal((*w)[0].t());
      if (!(*w)[1].is_infinite()) hi_ = AlgebraicReal((*w)[1].t());
      whole_ = false;
    }
    for (const BasicContact& c : m_.contacts()) {
      surf_.push_back(ql(c.surface.exact));
      along_.push_back(ql(c.along.exact));
    }
  }

  // Roots in the window; of them, those that change the slice (checked
  // exactly, found among the pruned events or not), and those missing.
  struct Report {
    std::size_t roots = 0, real = 0, real_found = 0, missing = 0;
    std::size_t oracle_checks = 0, oracle_disagreements = 0;  // obstacle vs classify_at_root
    std::vector<std::string> misses;
  };

  Report run() {
    Report rep;
    edge_pairs(rep);
    pairs(rep);
    triples(rep);
    return rep;
  }

 private:
  bool in_window(const AlgebraicReal& r) const {
    if (whole_) return true;
    if (!lo_) return false;  // window [180, 180]
    return r.compare(*lo_) >= 0 && (!hi_ || r.compare(*hi_) <= 0);
  }
  bool has_event(const AlgebraicReal& r) const {
    OrientationValue v{false, r};
    auto it = std::lower_bound(
        events_.begin(), events_.end(), v,
        [](const CriticalOrientation& e, const OrientationValue& x) { return e.at < x; });
    return it != events_.end() && it->at == v;
  }
  void real(Report& rep, const AlgebraicReal& r, const std::string& what) {
    ++rep.real;
    if (has_event(r)) {
      ++rep.real_found;
      return;
    }
    ++rep.missing;
    if (rep.misses.size() < 20) rep.misses.push_back(what + " at t = " + r.to_decimal(20));
  }
  std::string names(std::initializer_list<int> ids) const {
    std::string s;
    for (int id : ids) s += m_.contacts()[id].name + " ";
    return s;
  }

  // Every static polygon edge against every moving polygon edge.
  void edge_pairs(Report& rep) {
    const auto& B = m_.task().moving.vertices;
    for (const StaticObject& obj : m_.task().statics) {
      const auto& A = obj.vertices;
      for (std::size_t j = 0; j < A.size(); ++j)
        for (std::size_t i = 0; i < B.size(); ++i) {
          const Point2 &a1 = A[j], &a2 = A[(j + 1) % A.size()];
          const Point2 &b1 = B[i], &b2 = B[(i + 1) % B.size()];
          Rational dx = a2.x - a1.x, dy = a2.y - a1.y, gx = b2.x - b1.x, gy = b2.y - b1.y;
          Rational X = dx * gy - dy * gx, Y = dx * gx + dy * gy;
          for (const AlgebraicReal& r : AlgebraicReal::real_roots(Poly{X, 2 * Y, -X})) {
            if (!in_window(r)) continue;
            ++rep.roots;
            real(rep, r,
                 "parallel edges " + obj.name + ".e" + std::to_string(j) + " / e" +
                     std::to_string(i));
          }
        }
    }
  }

  // Vertex pair ends of a contact's patch, as (static point, moving point).
  std::array<std::pair<Point2, Point2>, 2> ends(int id) const {
    const BasicContact& c = m_.contacts()[id];
    const auto& A = m_.task().statics[c.object].vertices;
    const auto& B = m_.task().moving.vertices;
    if (c.type == ContactType::VertexOnEdge)
      return {{{A[c.fixed], B[c.moving]}, {A[(c.fixed + 1) % A.size()], B[c.moving]}}};
    return {{{A[c.fixed], B[c.moving]}, {A[c.fixed], B[(c.moving + 1) % B.size()]}}};
  }
  // A point (Dx/D, Dy/D) of the plane, polynomials in t times a common factor.
  struct PointPoly {
    Poly x, y, d;
  };
  static PointPoly vertex_pair_point(const Point2& a, const Point2& b) {
    // (1 + t^2)(a - R b)
    return {Poly{a.x - b.x, 2 * b.y, a.x + b.x}, Poly{a.y - b.y, -2 * b.x, a.y + b.y},
            Poly{1, 0, 1}};
  }
  // sign of the line form l (times (1 + t^2)) at the point, at r.
  static int sign_form(const QL& l, const PointPoly& p, const AlgebraicReal& r) {
    Poly n = padd(padd(pmul(l.a, p.x), pmul(l.b, p.y)), pmul(l.c, p.d));
    return r.sign_at(n) * r.sign_at(p.d);
  }
  bool on_closed_patch(int id, const PointPoly& p, const AlgebraicReal& r) const {
    if (sign_form(along_[id], p, r) < 0) return false;
    QL shifted = along_[id];
    shifted.c = psub(shifted.c, Poly{m_.contacts()[id].length2, 0, m_.contacts()[id].length2});
    return sign_form(shifted, p, r) <= 0;
  }

  // Applicable at an algebraic t: the vertex attains the support of its piece
  // in the edge's normal direction, for some piece pair with a real edge.
  bool applicable(int id, const AlgebraicReal& r) const {
    const BasicContact& c = m_.contacts()[id];
    const auto& A = m_.task().statics[c.object].vertices;
    const auto& B = m_.task().moving.vertices;
    const int na = static_cast<int>(A.size()), nb = static_cast<int>(B.size());
    for (const PiecePair& pair : m_.pairs()) {
      if (pair.object != c.object) continue;
      const auto& P = m_.static_pieces()[c.object][pair.static_piece];
      const auto& Q = m_.moving_pieces()[pair.moving_piece];
      auto has = [](const std::vector<int>& v, int x) {
        return std::find(v.begin(), v.end(), x) != v.end();
      };
      auto has_edge = [](const std::vector<int>& v, int from, int to) {
        for (std::size_t k = 0; k < v.size(); ++k)
          if (v[k] == from && v[(k + 1) % v.size()] == to) return true;
        return false;
      };
      bool ok = true;
      if (c.type == ContactType::VertexOnEdge) {
        if (!has(Q, c.moving) || !has_edge(P, c.fixed, (c.fixed + 1) % na)) continue;
        const Point2 &a1 = A[c.fixed], &a2 = A[(c.fixed + 1) % na];
        Rational nx = a2.y - a1.y, ny = -(a2.x - a1.x);
        for (int q : Q) {
          Rational wx = B[c.moving].x - B[q].x, wy = B[c.moving].y - B[q].y;
          // nu . R w = cos (nu . w) + sin (nu . J w), J w = (-wy, wx)
          if (r.sign_at(trig(0, nx * wx + ny * wy, -nx * wy + ny * wx)) > 0) ok = false;
        }
      } else {
        if (!has(P, c.fixed) || !has_edge(Q, c.moving, (c.moving + 1) % nb)) continue;
        const Point2 &b1 = B[c.moving], &b2 = B[(c.moving + 1) % nb];
        Rational mx = b2.y - b1.y, my = -(b2.x - b1.x);
        for (int a : P) {
          Rational wx = A[c.fixed].x - A[a].x, wy = A[c.fixed].y - A[a].y;
          // (R mu) . w = cos (mu . w) + sin (mu x w)
          if (r.sign_at(trig(0, mx * wx + my * wy, mx * wy - my * wx)) > 0) ok = false;
        }
      }
      if (ok) return true;
    }
    return false;
  }

  // Obstacle at the algebraic configuration: some piece pair not separated.
  bool obstacle(const PointPoly& p, const AlgebraicReal& r) const {
    auto separated_by = [&](const std::vector<CForm>& forms) {
      for (const CForm& f : forms)
        if (sign_form(ql(f.exact), p, r) < 0) return false;
      return true;
    };
    for (const PiecePair& pair : m_.pairs()) {
      bool sep = false;
      for (const auto& forms : pair.static_edges)
        if ((sep = separated_by(forms))) break;
      if (!sep)
        for (const auto& forms : pair.moving_edges)
          if ((sep = separated_by(forms))) break;
      if (!sep) return true;
    }
    return false;
  }

  // Pairs of contacts whose normals are parallel for every t: where they are
  // the same line with meeting closed patches and both applicable.
  void pairs(Report& rep) {
    const int n = static_cast<int>(m_.contacts().size());
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        const QL &p = surf_[i], &q = surf_[j];
        if (!pzero(psub(pmul(p.a, q.b), pmul(q.a, p.b)))) continue;
        Poly ac = psub(pmul(p.a, q.c), pmul(q.a, p.c)), bc = psub(pmul(p.b, q.c), pmul(q.b, p.c));
        if (pzero(ac) && pzero(bc)) continue;  // the same line for every t
        const Poly& main = pzero(ac) ? bc : ac;
        const Poly& other = pzero(ac) ? ac : bc;
        for (const AlgebraicReal& r : AlgebraicReal::real_roots(main)) {
          if (!in_window(r) || r.sign_at(other) != 0) continue;
          ++rep.roots;
          bool meet = false;
          for (auto [x, y] : {std::pair{i, j}, std::pair{j, i}})
            for (const auto& [a, b] : ends(y))
              if (on_closed_patch(x, vertex_pair_point(a, b), r)) meet = true;
          if (!meet || !applicable(i, r) || !applicable(j, r)) continue;
          real(rep, r, "coincidence " + names({i, j}));
        }
      }
  }

  // Every triple of basic contacts.
  void triples(Report& rep) {
    const int n = static_cast<int>(m_.contacts().size());
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        const QL &li = surf_[i], &lj = surf_[j];
        Poly m1a = psub(pmul(li.b, lj.c), pmul(lj.b, li.c));
        Poly m2a = psub(pmul(li.a, lj.c), pmul(lj.a, li.c));
        Poly m3a = psub(pmul(li.a, lj.b), pmul(lj.a, li.b));
        for (int k = j + 1; k < n; ++k) {
          const QL& lk = surf_[k];
          // det with rows i, j, k expanded along row k.
          Poly det = padd(psub(pmul(lk.a, m1a), pmul(lk.b, m2a)), pmul(lk.c, m3a));
          if (pzero(det)) continue;
          for (const AlgebraicReal& r : AlgebraicReal::real_roots(det)) {
            if (!in_window(r)) continue;
            ++rep.roots;
            check_triple({i, j, k}, r, rep);
          }
        }
      }
  }

  void check_triple(const std::array<int, 3>& ids, const AlgebraicReal& r, Report& rep) {
    std::optional<PointPoly> x;
    for (auto [p, q] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 2}}) {
      const QL &lp = surf_[ids[p]], &lq = surf_[ids[q]];
      Poly d = psub(pmul(lp.a, lq.b), pmul(lq.a, lp.b));
      if (r.sign_at(d) == 0) continue;
      x = PointPoly{psub(pmul(lp.b, lq.c), pmul(lq.b, lp.c)),
                    psub(pmul(lq.a, lp.c), pmul(lp.a, lq.c)), d};
      break;
    }
    if (!x) return;  // pairwise parallel: only at parallel events (checked above)
    for (int id : ids)
      if (!on_closed_patch(id, *x, r)) return;
    bool any = false;
    for (int id : ids) any = any || applicable(id, r);
    if (!any) return;
    const bool obst = obstacle(*x, r);
    // At a rational t the point is rational: the same answer from classify.h.
    if (auto t = r.rational_value()) {
      auto at = [&](const Poly& p) {
        Rational v(0);
        for (auto it = p.rbegin(); it != p.rend(); ++it) v = v * *t + *it;
        return v;
      };
      const Rational d = at(x->d);
      const Classification c = classify_at_root(m_, at(x->x) / d, at(x->y) / d, r);
      ++rep.oracle_checks;
      if ((c.kind == ConfigClass::Obstacle) != obst) ++rep.oracle_disagreements;
    }
    if (obst) return;
    real(rep, r, "triple " + names({ids[0], ids[1], ids[2]}));
  }

  const ContactModel& m_;
  const std::vector<CriticalOrientation>& events_;
  bool whole_ = true;
  std::optional<AlgebraicReal> lo_, hi_;
  std::vector<QL> surf_, along_;
};

// ---- Slice structure ------------------------------------------------------------

struct Structure {
  std::vector<std::vector<std::string>> vertices, edges;
  friend bool operator==(const Structure&, const Structure&) = default;
};

Structure structure(const ContactModel& model, const Rational& t) {
  const Slice<ExactPolicy> s = compute_slice<ExactPolicy>(model, Orientation::from_t(t));
  auto names = [&](const std::vector<int>& ids) {
    std::vector<std::string> out;
    for (int id : ids) out.push_back(model.contacts()[id].name);
    return out;
  };
  Structure out;
  for (const auto& v : s.vertices) out.vertices.push_back(names(v.contacts));
  for (const auto& e : s.edges) out.edges.push_back(names(e.contacts));
  std::sort(out.vertices.begin(), out.vertices.end());
  std::sort(out.edges.begin(), out.edges.end());
  return out;
}

// Rationals near 1/4, 1/2 and 3/4 of the finite interval (a, b) (each the
// simplest within 1/16 of its width), with a < b given by rational bounds.
std::vector<Rational> quarter_points(const AlgebraicReal& a, const AlgebraicReal& b) {
  Rational width(1, 1 << 20);
  for (;;) {
    const Rational lo = a.bounds(width).second, hi = b.bounds(width).first;
    if (lo < hi && width * 100 <= hi - lo) {
      const Rational w = hi - lo, r = w / 16;
      std::vector<Rational> out;
      for (int k = 1; k <= 3; ++k) {
        const Rational x = lo + w * k / 4;
        out.push_back(simplest_rational(x - r, x + r));
      }
      return out;
    }
    width /= 1 << 10;
  }
}

// Three rationals spread over the open interval (lo, hi) (nullopt: infinite):
// the quarter points, in t or, for an unbounded cell, in u = -1/t.
std::vector<Rational> three_samples(const std::optional<AlgebraicReal>& lo,
                                    const std::optional<AlgebraicReal>& hi) {
  if (lo && hi) return quarter_points(*lo, *hi);
  auto inverted = [](const std::vector<Rational>& us) {
    std::vector<Rational> ts;
    for (const Rational& u : us) ts.push_back(-1 / u);
    return ts;
  };
  const Rational w(1, 1 << 30);
  if (lo && lo->compare(Rational(0)) > 0) {  // t in (lo, inf): u in (-1/L, 0), L >= lo
    const Rational L = lo->bounds(w).second;
    return inverted(quarter_points(AlgebraicReal(Rational(-1 / L)), AlgebraicReal()));
  }
  if (hi && hi->compare(Rational(0)) < 0) {  // t in (-inf, hi): u in (0, -1/H), H <= hi
    const Rational H = hi->bounds(w).first;
    return inverted(quarter_points(AlgebraicReal(), AlgebraicReal(Rational(-1 / H))));
  }
  if (lo) {
    const Rational a = lo->bounds(Rational(1, 1024)).second;
    return {a + 1, a + 10, a + 100};
  }
  if (hi) {
    const Rational b = hi->bounds(Rational(1, 1024)).first;
    return {b - 1, b - 10, b - 100};
  }
  return {Rational(-1), Rational(0), Rational(1)};
}

// ---- Tests ----------------------------------------------------------------------

const std::vector<std::string>& fixtures() {
  static const std::vector<std::string> all = [] {
    std::vector<std::string> out{"block_corner", "irregular_whole", "irregular_window"};
    for (const char* n :
         {"flush_irrational", "flush_rational", "phi_180", "vertex_on_vertex", "collinear_edges",
          "touching_statics", "two_static_objects", "u_shaped_part", "pocket", "nonconvex_pair"})
      if (fixture_exists(n)) out.push_back(n);
    return out;
  }();
  return all;
}
// The brute force is cubic in the number of basic contacts: the fixtures
// with at most 80 of them.
std::vector<std::string> brute_fixtures() {
  std::vector<std::string> out;
  for (const std::string& f : fixtures())
    if (ContactModel(load_fixture(f)).contacts().size() <= 80) out.push_back(f);
#ifdef __SANITIZE_ADDRESS__
  // The sanitizer build runs ten to thirty times slower: there the brute force
  // (71 s for all fixtures in the release build, which runs them all) checks
  // memory and undefined behaviour on the three smallest fixtures only.
  std::erase_if(out, [](const std::string& f) {
    return f != "flush_rational" && f != "vertex_on_vertex" && f != "phi_180";
  });
#endif
  return out;
}

struct Name {
  std::string operator()(const ::testing::TestParamInfo<std::string>& i) const { return i.param; }
};

void expect_sorted_inside_window(const ContactModel& model,
                                 const std::vector<CriticalOrientation>& events) {
  for (std::size_t k = 0; k + 1 < events.size(); ++k)
    EXPECT_LT(compare(events[k].at, events[k + 1].at), 0) << "not sorted and distinct at " << k;
  const auto& w = model.task().orientation_window;
  for (const CriticalOrientation& e : events) {
    EXPECT_EQ(e.kinds.size(), e.causes.size());
    EXPECT_FALSE(e.kinds.empty());
    if (!w) continue;
    EXPECT_GE(compare(e.at, OrientationValue::of((*w)[0])), 0) << e.at.to_string();
    EXPECT_LE(compare(e.at, OrientationValue::of((*w)[1])), 0) << e.at.to_string();
  }
  if (w) {
    ASSERT_FALSE(events.empty());
    EXPECT_EQ(compare(events.front().at, OrientationValue::of((*w)[0])), 0);
    EXPECT_EQ(compare(events.back().at, OrientationValue::of((*w)[1])), 0);
  } else {
    ASSERT_FALSE(events.empty());
    EXPECT_TRUE(events.back().at.infinite);
  }
}

class BruteForceTest : public ::testing::TestWithParam<std::string> {};

TEST_P(BruteForceTest, PrunedEventsContainEveryRealBruteForceEvent) {
  ContactModel model(load_fixture(GetParam()));
  auto t0 = Clock::now();
  EventStats stats;
  const auto events = critical_orientations(model, &stats);
  const double pruned_time = seconds_since(t0);
  expect_sorted_inside_window(model, events);
  t0 = Clock::now();
  const BruteForce::Report rep = BruteForce(model, events).run();
  std::cout << "[ brute    ] " << GetParam() << ": " << model.contacts().size() << " contacts, "
            << events.size() << " critical orientations (" << pruned_time << " s); brute force "
            << rep.roots << " roots in the window, " << rep.real << " of them real changes, "
            << rep.real_found << " found, " << rep.missing << " missing; obstacle test agrees with "
            << "classify_at_root at " << rep.oracle_checks - rep.oracle_disagreements << " of "
            << rep.oracle_checks << " rational points (" << seconds_since(t0) << " s)\n";
  EXPECT_EQ(rep.oracle_disagreements, 0u);
  EXPECT_EQ(rep.missing, 0u);
  for (const std::string& m : rep.misses) ADD_FAILURE() << "missing: " << m;
}

INSTANTIATE_TEST_SUITE_P(Fixtures, BruteForceTest,
                         ::testing::ValuesIn(testing_support::split_long(brute_fixtures(), false)),
                         Name());
INSTANTIATE_TEST_SUITE_P(Long, BruteForceTest,
                         ::testing::ValuesIn(testing_support::split_long(brute_fixtures(), true)),
                         Name());

class CertificationTest : public ::testing::TestWithParam<std::string> {};

TEST_P(CertificationTest, SliceStructureIsConstantBetweenCriticalOrientations) {
  ContactModel model(load_fixture(GetParam()));
  const auto t0 = Clock::now();
  EventStats st;
  const auto events = critical_orientations(model, &st);
  const double secs = seconds_since(t0);
  expect_sorted_inside_window(model, events);
  // The open cells: between consecutive events, and without a window also
  // (-inf, first) (t = inf is the last event, so (last finite, inf) is one).
  std::vector<std::pair<std::optional<AlgebraicReal>, std::optional<AlgebraicReal>>> cells;
  if (!model.task().orientation_window && !events.front().at.infinite)
    cells.push_back({std::nullopt, events.front().at.t});
  for (std::size_t k = 0; k + 1 < events.size(); ++k) {
    if (events[k].at.infinite) break;
    std::optional<AlgebraicReal> hi;
    if (!events[k + 1].at.infinite) hi = events[k + 1].at.t;
    cells.push_back({events[k].at.t, hi});
  }
  std::size_t slices = 0;
  for (const auto& [lo, hi] : cells) {
    const std::vector<Rational> ts = three_samples(lo, hi);
    const Structure first = structure(model, ts[0]);
    ++slices;
    for (std::size_t k = 1; k < ts.size(); ++k) {
      const Structure other = structure(model, ts[k]);
      ++slices;
      EXPECT_TRUE(other == first) << GetParam() << ": the slices at t = " << to_string(ts[0])
                                  << " and t = " << to_string(ts[k]) << " differ (cell ("
                                  << (lo ? lo->to_decimal(12) : "-inf") << ", "
                                  << (hi ? hi->to_decimal(12) : "inf")
                                  << "): " << first.vertices.size() << "/" << first.edges.size()
                                  << " vs " << other.vertices.size() << "/" << other.edges.size()
                                  << " vertices/edges";
    }
  }
  std::map<EventKind, int> kinds;
  for (const CriticalOrientation& e : events)
    for (EventKind k : std::set<EventKind>(e.kinds.begin(), e.kinds.end())) ++kinds[k];
  std::cout << "[ certify  ] " << GetParam() << ": " << events.size() << " critical orientations (";
  for (auto [k, n] : kinds) std::cout << n << " " << to_string(k) << ", ";
  std::cout << "in " << secs << " s; " << st.root_isolations << " root isolations, "
            << st.real_events << " real events); " << cells.size() << " cells, " << slices
            << " slices equal per cell\n";
}

INSTANTIATE_TEST_SUITE_P(Fixtures, CertificationTest, ::testing::ValuesIn(fixtures()), Name());

bool has_parallel_at(const std::vector<CriticalOrientation>& events, const AlgebraicReal& t) {
  for (const CriticalOrientation& e : events)
    if (!e.at.infinite && e.at.t == t)
      return std::find(e.kinds.begin(), e.kinds.end(), EventKind::Parallel) != e.kinds.end();
  return false;
}

TEST(CriticalOrientations, BlockCornerFloorParallelToBlockBottomAtZero) {
  ContactModel model(load_task(fixture_path("block_corner").string()));
  const auto events = critical_orientations(model);
  EXPECT_TRUE(has_parallel_at(events, AlgebraicReal(Rational(0))));
  // The flush contacts of the floor (corner.e2) and the block's bottom (e0).
  bool flush = false;
  for (const CriticalOrientation& e : events) {
    if (e.at.infinite || !(e.at.t == Rational(0))) continue;
    std::vector<int> want{*model.find("e0/corner.v2"), *model.find("e0/corner.v3"),
                          *model.find("v0/corner.e2"), *model.find("v1/corner.e2")};
    model.sort_by_name(want);
    for (std::size_t k = 0; k < e.kinds.size(); ++k)
      flush = flush || (e.kinds[k] == EventKind::Parallel && e.causes[k] == want);
  }
  EXPECT_TRUE(flush) << "no parallel cause with the four flush contacts of floor and bottom";
}

TEST(CriticalOrientations, FlushIrrationalAtSqrt5Minus2) {
  const fs::path p = fixture_path("flush_irrational");
  if (!fs::exists(p)) GTEST_SKIP() << "no fixture " << p;
  ContactModel model(load_task(p.string()));
  const auto events = critical_orientations(model);
  const AlgebraicReal t =
      AlgebraicReal::from_isolating_interval({Integer(-1), Integer(4), Integer(1)}, 0, 1);
  EXPECT_TRUE(has_parallel_at(events, t)) << "no parallel event at t = " << t.to_decimal();
  EXPECT_FALSE(t.is_rational());
}

TEST(CriticalOrientations, Phi180IsAnEventWithoutAWindow) {
  const fs::path p = fixture_path("phi_180");
  if (!fs::exists(p)) GTEST_SKIP() << "no fixture " << p;
  ContactModel model(load_task(p.string()));
  const auto events = critical_orientations(model);
  ASSERT_FALSE(events.empty());
  const CriticalOrientation& last = events.back();
  ASSERT_TRUE(last.at.infinite);
  EXPECT_NE(std::find(last.kinds.begin(), last.kinds.end(), EventKind::Phi180), last.kinds.end());
  // The table's edges are parallel to the key's at phi = 180 too.
  EXPECT_NE(std::find(last.kinds.begin(), last.kinds.end(), EventKind::Parallel), last.kinds.end());
}

TEST(CriticalOrientations, BlockCornerStats) {
  ContactModel model(load_task(fixture_path("block_corner").string()));
  EventStats s;
  const auto t0 = Clock::now();
  const auto events = critical_orientations(model, &s);
  const double secs = seconds_since(t0);
  std::cout << "[ stats    ] block_corner: " << events.size() << " critical orientations in "
            << secs << " s; sub-intervals " << s.sub_intervals << ", pieces " << s.pieces
            << "; parallel candidates " << s.parallel_candidates << ", triple candidates "
            << s.triple_candidates << ", pruned by applicability " << s.pruned_by_applicability
            << ", pruned by box " << s.pruned_by_box << ", pruned by enclosure "
            << s.pruned_by_enclosure << ", root isolations " << s.root_isolations
            << ", real events " << s.real_events << "\n";
  for (const CriticalOrientation& e : events) {
    std::cout << "             t = " << e.at.to_string(12) << ":";
    std::map<EventKind, int> count;
    for (EventKind k : e.kinds) ++count[k];
    for (auto [k, c] : count) std::cout << " " << c << " " << to_string(k);
    std::cout << "\n";
  }
  EXPECT_GT(s.real_events, 0u);
  EXPECT_LE(s.root_isolations, 10 * s.real_events);
  // Accounting: every combination is pruned by one rule or isolated once; the
  // other isolations are the parallel quadratics (one per pair of directions).
  ASSERT_GE(s.triple_candidates,
            s.pruned_by_applicability + s.pruned_by_box + s.pruned_by_enclosure);
  const std::size_t isolated =
      s.triple_candidates - s.pruned_by_applicability - s.pruned_by_box - s.pruned_by_enclosure;
  ASSERT_GE(s.root_isolations, isolated);
  EXPECT_LE(s.root_isolations - isolated, s.parallel_candidates);
}

}  // namespace
}  // namespace fineplan
