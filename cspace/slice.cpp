#include "cspace/slice.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <type_traits>

#include "backend/interval.h"
#include "kernel/predicate.h"

namespace fineplan {
namespace {

template <class P>
using FTof = typename P::FT;

// Exact comparisons for rationals, eps comparisons for doubles.
template <class P>
int cmp(const FTof<P>& a, const FTof<P>& b) {
  return P::compare(a, b);
}

// The order of points in sorts and maps: lexicographic in P::less (a strict
// weak order also in the float policy, whose cmp is an eps test).
template <class P>
struct PtLess {
  bool operator()(const Pt<FTof<P>>& a, const Pt<FTof<P>>& b) const {
    if (P::less(a.x, b.x)) return true;
    if (P::less(b.x, a.x)) return false;
    return P::less(a.y, b.y);
  }
};

template <class P>
Pt<FTof<P>> sub(const Pt<FTof<P>>& a, const Pt<FTof<P>>& b) {
  return {a.x - b.x, a.y - b.y};
}

template <class P>
FTof<P> dot(const Pt<FTof<P>>& a, const Pt<FTof<P>>& b) {
  return a.x * b.x + a.y * b.y;
}

template <class P>
FTof<P> abs_value(const FTof<P>& v) {
  return P::sign(v) < 0 ? FTof<P>(-v) : v;
}

// A line with, in the exact policy, an interval copy for filtering.
template <class P>
struct FLine {
  Line<FTof<P>> line;
  Line<Interval> approx;  // unused by the float policy
  static FLine make(Line<FTof<P>> l) {
    FLine f{std::move(l), {}};
    if constexpr (P::filtered)
      f.approx = {to_interval(f.line.a), to_interval(f.line.b), to_interval(f.line.c)};
    return f;
  }
};

// A point with, in the exact policy, its interval enclosure.
template <class P>
struct FPoint {
  Pt<FTof<P>> p;
  Pt<Interval> approx;
  explicit FPoint(Pt<FTof<P>> q) : p(std::move(q)) {
    if constexpr (P::filtered) approx = {to_interval(p.x), to_interval(p.y)};
  }
};

// The side of q with respect to l (predicate "slice.side"): the interval
// evaluation under the slice's protected rounding, exact when it is uncertain.
template <class P>
int sign_at(const FLine<P>& l, const FPoint<P>& q) {
  if constexpr (P::filtered) {
    static thread_local PredicateStats stats("slice.side");
    return filtered(
        stats,
        [&]() {
          return unless_uncertain(
              [&]() { return certain_sign(l.approx.at(q.approx.x, q.approx.y)); });
        },
        [&]() { return P::sign(l.line.at(q.p.x, q.p.y)); });
  }
  return P::sign(l.line.at(q.p.x, q.p.y));
}

// A pruning box; comparisons are written so that a NaN bound never excludes
// (the box stays conservative).
struct Box {
  double xlo, xhi, ylo, yhi;
  static Box everything() { return {-HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL}; }
  bool contains(double x, double y) const {
    return !(x < xlo) && !(x > xhi) && !(y < ylo) && !(y > yhi);
  }
  bool meets(const Box& o) const {
    return !(xlo > o.xhi) && !(o.xlo > xhi) && !(ylo > o.yhi) && !(o.ylo > yhi);
  }
};

// A conservative box around a segment given by exact (or float) endpoints:
// the doubles of exact values are within a relative 2^-52 (RootNumber::approx:
// 1e-15), the margin covers that many times over, and an absolute 1e-12 covers
// subnormal doubles. Beyond 1e300 (where a double may overflow) the box is
// the whole plane.
template <class P>
Box box_of(const Pt<FTof<P>>& a, const Pt<FTof<P>>& b) {
  double ax = P::to_double(a.x), ay = P::to_double(a.y), bx = P::to_double(b.x),
         by = P::to_double(b.y);
  double big = std::max({std::fabs(ax), std::fabs(ay), std::fabs(bx), std::fabs(by)});
  if constexpr (P::exact)
    if (!(big < 1e300)) return Box::everything();
  double scale = 1 + big;
  double m = scale * (P::exact ? 1e-12 : 1e-7);
  return {std::min(ax, bx) - m, std::max(ax, bx) + m, std::min(ay, by) - m, std::max(ay, by) + m};
}

template <class P>
class SliceBuilder {
 public:
  using FT = FTof<P>;
  using Point = Pt<FT>;

  SliceBuilder(const ContactModel& model, const Orientation& phi) : model_(model) {
    if constexpr (std::is_same_v<FT, Rational>) {
      c_ = phi.cos();
      s_ = phi.sin();
    } else if constexpr (std::is_same_v<FT, double>) {
      double u = phi.u().get_d(), w = phi.w().get_d();
      c_ = (w * w - u * u) / (u * u + w * w);
      s_ = 2 * u * w / (u * u + w * w);
    } else {
      c_ = P::from_rational(phi.cos());
      s_ = P::from_rational(phi.sin());
    }
    out_.orientation = phi;
  }
  // At t = tan(phi/2) given as numbers of the policy: cos = (1 - t^2)/(1 + t^2),
  // sin = 2t/(1 + t^2).
  SliceBuilder(const ContactModel& model, const FT& t,
               const std::shared_ptr<const AlgebraicReal>& root)
      : model_(model) {
    FT one = P::from_rational(Rational(1));
    c_ = (one - t * t) / (one + t * t);
    s_ = (t + t) / (one + t * t);
    out_.root = root;
  }

  Slice<P> run() {
    rotate_moving_part();
    build_pairs();
    build_patches();
    classify_lines();
    add_vertex_touches();
    emit();
    return std::move(out_);
  }

 private:
  struct HalfPlanes {
    std::vector<FLine<P>> lines;  // the pair's Minkowski sum is where all are < 0
  };
  struct Patch {
    int contact;
    Point from, to;
    Box box;
  };
  struct Group {
    Line<FT> line;
    std::vector<int> patches;
  };

  Point static_vertex(int o, int j) const {
    const Point2& a = model_.task().statics[o].vertices[j];
    return {P::from_rational(a.x), P::from_rational(a.y)};
  }

  void rotate_moving_part() {
    for (const Point2& b : model_.task().moving.vertices) {
      FT bx = P::from_rational(b.x), by = P::from_rational(b.y);
      rb_.push_back({c_ * bx - s_ * by, s_ * bx + c_ * by});
    }
  }

  // Half-planes of each pair's Minkowski sum, and the applicable contacts:
  // those whose vertex (type 1) or static vertex (type 2) attains the
  // support of its piece in the edge's normal direction.
  void build_pairs() {
    const auto& contacts = model_.contacts();
    std::set<int> applicable;
    auto& id_of = id_of_;
    for (int id = 0; id < static_cast<int>(contacts.size()); ++id) {
      const BasicContact& c = contacts[id];
      id_of[{static_cast<int>(c.type), c.moving, c.object, c.fixed}] = id;
    }
    const int nb = static_cast<int>(rb_.size());
    for (const PiecePair& pair : model_.pairs()) {
      const int o = pair.object;
      const auto& Pv = model_.static_pieces()[o][pair.static_piece];
      const auto& Qv = model_.moving_pieces()[pair.moving_piece];
      const int na = static_cast<int>(model_.task().statics[o].vertices.size());
      HalfPlanes hp;
      for (std::size_t e = 0; e < Pv.size(); ++e) {
        Point a1 = static_vertex(o, Pv[e]), a2 = static_vertex(o, Pv[(e + 1) % Pv.size()]);
        Point d = sub<P>(a2, a1);
        Point nu{d.y, -d.x};
        std::vector<FT> values;
        for (int q : Qv) values.push_back(dot<P>(nu, rb_[q]));
        FT h = *std::min_element(values.begin(), values.end(),
                                 [](const FT& a, const FT& b) { return P::less(a, b); });
        hp.lines.push_back(FLine<P>::make({nu.x, nu.y, FT(h - dot<P>(nu, a1))}));
        if ((Pv[e] + 1) % na == Pv[(e + 1) % Pv.size()])
          for (std::size_t q = 0; q < Qv.size(); ++q)
            if (cmp<P>(values[q], h) == 0) applicable.insert(id_of.at({1, Qv[q], o, Pv[e]}));
      }
      for (std::size_t e = 0; e < Qv.size(); ++e) {
        const Point &b1 = rb_[Qv[e]], &b2 = rb_[Qv[(e + 1) % Qv.size()]];
        Point g = sub<P>(b2, b1);
        Point mu{g.y, -g.x};  // R mu
        std::vector<FT> values;
        for (int a : Pv) values.push_back(dot<P>(mu, static_vertex(o, a)));
        FT h = *std::min_element(values.begin(), values.end(),
                                 [](const FT& a, const FT& b) { return P::less(a, b); });
        hp.lines.push_back(FLine<P>::make({FT(-mu.x), FT(-mu.y), FT(h - dot<P>(mu, b1))}));
        if ((Qv[e] + 1) % nb == Qv[(e + 1) % Qv.size()])
          for (std::size_t a = 0; a < Pv.size(); ++a)
            if (cmp<P>(values[a], h) == 0) applicable.insert(id_of.at({2, Qv[e], o, Pv[a]}));
      }
      pairs_.push_back(std::move(hp));
    }
    candidates_.assign(applicable.begin(), applicable.end());
  }

  Patch patch_of(int id) const {
    const BasicContact& c = model_.contacts()[id];
    const int nb = static_cast<int>(rb_.size());
    const int na = static_cast<int>(model_.task().statics[c.object].vertices.size());
    Point from, to;
    if (c.type == ContactType::VertexOnEdge) {
      const Point& b = rb_[c.moving];
      from = sub<P>(static_vertex(c.object, c.fixed), b);
      to = sub<P>(static_vertex(c.object, (c.fixed + 1) % na), b);
    } else {
      Point a = static_vertex(c.object, c.fixed);
      from = sub<P>(a, rb_[c.moving]);
      to = sub<P>(a, rb_[(c.moving + 1) % nb]);
    }
    return {id, from, to, box_of<P>(from, to)};
  }

  const Line<FT>& surface_line(int id) { return cached_line(id, false); }
  const Line<FT>& along_line(int id) { return cached_line(id, true); }
  const Line<FT>& cached_line(int id, bool along) {
    auto& cache = along ? along_lines_ : surface_lines_;
    if (cache.empty()) cache.resize(model_.contacts().size());
    if (!cache[id]) {
      const BasicContact& c = model_.contacts()[id];
      const CForm& f = along ? c.along : c.surface;
      if constexpr (std::is_same_v<FT, double>) {
        cache[id] = at_orientation(f.approx, c_, s_);
      } else if constexpr (std::is_same_v<FT, Rational>) {
        cache[id] = at_orientation(f.exact, c_, s_);
      } else {
        TrigAffine<FT> g;
        for (int i = 0; i < 3; ++i) {
          g.ax[i] = P::from_rational(f.exact.ax[i]);
          g.ay[i] = P::from_rational(f.exact.ay[i]);
          g.b[i] = P::from_rational(f.exact.b[i]);
        }
        cache[id] = at_orientation(g, c_, s_);
      }
    }
    return *cache[id];
  }

  void build_patches() {
    const int n = static_cast<int>(model_.contacts().size());
    for (int id = 0; id < n; ++id) all_patches_.push_back(patch_of(id));
    std::map<std::array<Rational, 3>, int> group_of;  // exact policy: canonical lines
    for (int id : candidates_) {
      const Line<FT>& l = surface_line(id);
      // Group by supporting line: (a, b, c) up to a nonzero factor.
      int found = -1;
      if constexpr (std::is_same_v<FT, Rational>) {
        // Canonical form: divided by a, or by b when a = 0.
        std::array<Rational, 3> key = sgn(l.a) != 0
                                          ? std::array<Rational, 3>{1, l.b / l.a, l.c / l.a}
                                          : std::array<Rational, 3>{0, 1, l.c / l.b};
        auto [it, inserted] = group_of.emplace(key, static_cast<int>(groups_.size()));
        if (!inserted) found = it->second;
      } else {
        for (int g = 0; g < static_cast<int>(groups_.size()); ++g) {
          if (same_line(groups_[g].line, l)) {
            found = g;
            break;
          }
        }
      }
      if (found < 0) {
        groups_.push_back({l, {}});
        found = static_cast<int>(groups_.size()) - 1;
      }
      groups_[found].patches.push_back(id);
    }
  }

  // Line grouping without canonical keys: exactly proportional (all 2x2
  // minors vanish), or for the float policy proportional within eps.
  bool same_line(const Line<FT>& p, const Line<FT>& q) const {
    if constexpr (P::exact) {
      return P::sign(p.a * q.b - p.b * q.a) == 0 && P::sign(p.a * q.c - p.c * q.a) == 0 &&
             P::sign(p.b * q.c - p.c * q.b) == 0;
    }
    double np = std::hypot(P::to_double(p.a), P::to_double(p.b));
    double nq = std::hypot(P::to_double(q.a), P::to_double(q.b));
    auto near = [](double u, double v) { return std::fabs(u - v) <= 1e-9; };
    double s = P::to_double(p.a * q.a + p.b * q.b) >= 0 ? 1 : -1;
    return near(P::to_double(p.a) / np, s * P::to_double(q.a) / nq) &&
           near(P::to_double(p.b) / np, s * P::to_double(q.b) / nq) &&
           near(P::to_double(p.c) / np, s * P::to_double(q.c) / nq);
  }

  // The configuration at p (on some patch) is obstacle iff it is inside some
  // pair's Minkowski sum: all of that pair's lines negative.
  bool obstacle(const FPoint<P>& q) const {
    for (const HalfPlanes& hp : pairs_) {
      bool inside = true;
      for (const FLine<P>& l : hp.lines)
        if (sign_at<P>(l, q) >= 0) {
          inside = false;
          break;
        }
      if (inside) return true;
    }
    return false;
  }

  // Does basic contact `id` occur at p: the C-surface line through p and p
  // on the closed patch (the contact point on its closed edge)?
  bool occurs(int id, const Point& p) {
    if (P::sign(surface_line(id).at(p.x, p.y)) != 0) return false;
    FT k = along_line(id).at(p.x, p.y);
    return P::sign(k) >= 0 && cmp<P>(k, P::from_rational(model_.contacts()[id].length2)) <= 0;
  }

  // Basic contacts occurring at a non-obstacle p. A contact whose point lies
  // inside its edge there is a candidate (docs/decisions/0004); one whose
  // point is an end of its edge makes p a vertex-on-vertex point, and then it
  // is one of the four contacts of that vertex pair.
  std::vector<int> contacts_at(const Point& p) {
    double x = P::to_double(p.x), y = P::to_double(p.y);
    std::vector<int> ids;
    for (int id : candidates_)
      if (all_patches_[id].box.contains(x, y) && occurs(id, p)) ids.push_back(id);
    if (auto it = touch_contacts_.find(p); it != touch_contacts_.end())
      for (int id : it->second)
        if (occurs(id, p)) ids.push_back(id);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    model_.sort_by_name(ids);
    return ids;
  }

  // The kept (contact) points: exact point -> contact set.
  const std::vector<int>* keep_point(const Point& p) {
    auto it = points_.find(p);
    if (it == points_.end()) {
      FPoint<P> q(p);
      std::optional<std::vector<int>> set;
      if (!obstacle(q)) {
        set = contacts_at(p);
        if (set->empty()) set.reset();  // not on any patch: free (cannot happen on a patch)
      }
      it = points_.emplace(p, std::move(set)).first;
    }
    return it->second ? &*it->second : nullptr;
  }

  static std::optional<Point> intersect(const Line<FT>& l1, const Point& a1, const Point& b1,
                                        const Line<FT>& l2, const Point& a2, const Point& b2) {
    FT det = l1.a * l2.b - l2.a * l1.b;
    if (P::sign(det) == 0) return std::nullopt;
    Point p{FT((l1.b * l2.c - l2.b * l1.c) / det), FT((l2.a * l1.c - l1.a * l2.c) / det)};
    if (!on_segment(p, a1, b1) || !on_segment(p, a2, b2)) return std::nullopt;
    return p;
  }

  // p is on the segment's line; is it between the ends?
  static bool on_segment(const Point& p, const Point& a, const Point& b) {
    auto between = [](const FT& v, const FT& lo, const FT& hi) {
      return cmp<P>(v, lo < hi ? lo : hi) >= 0 && cmp<P>(v, lo < hi ? hi : lo) <= 0;
    };
    return between(p.x, a.x, b.x) && between(p.y, a.y, b.y);
  }

  // Collinear points on a line ordered by the coordinate along which the
  // line is a graph.
  static bool use_x(const Line<FT>& l) { return cmp<P>(abs_value<P>(l.b), abs_value<P>(l.a)) >= 0; }
  static FT param(const Line<FT>& l, const Point& p) { return use_x(l) ? p.x : p.y; }
  static Point at_param(const Line<FT>& l, const FT& t) {
    if (use_x(l)) return {t, FT(-(l.a * t + l.c) / l.b)};
    return {FT(-(l.b * t + l.c) / l.a), t};
  }

  void classify_lines() {
    // Vertex-on-vertex points: where a contact can occur without its patch
    // being a candidate (DESIGN §3; a contact occurring with its point inside
    // its edge is always a candidate).
    const int nb = static_cast<int>(rb_.size());
    for (int o = 0; o < static_cast<int>(model_.task().statics.size()); ++o) {
      const int na = static_cast<int>(model_.task().statics[o].vertices.size());
      for (int j = 0; j < na; ++j)
        for (int i = 0; i < nb; ++i) {
          Point t = sub<P>(static_vertex(o, j), rb_[i]);
          touches_.push_back(t);
          touch_xy_.push_back({P::to_double(t.x), P::to_double(t.y)});
          auto& ids = touch_contacts_[t];
          for (auto key : {std::tuple{1, i, o, j}, std::tuple{1, i, o, (j + na - 1) % na},
                           std::tuple{2, i, o, j}, std::tuple{2, (i + nb - 1) % nb, o, j}})
            ids.push_back(id_of_.at(key));
        }
    }

    for (const Group& g : groups_) {
      std::vector<FT> breaks;
      for (int id : g.patches) {
        const Patch& pa = all_patches_[id];
        breaks.push_back(param(g.line, pa.from));
        breaks.push_back(param(g.line, pa.to));
        for (const Group& h : groups_) {
          if (&h == &g) continue;
          for (int jd : h.patches) {
            const Patch& pb = all_patches_[jd];
            if (!pa.box.meets(pb.box)) continue;
            if (auto x = intersect(g.line, pa.from, pa.to, h.line, pb.from, pb.to))
              breaks.push_back(param(g.line, *x));
          }
        }
        for (std::size_t k = 0; k < touches_.size(); ++k) {
          if (!pa.box.contains(touch_xy_[k].first, touch_xy_[k].second)) continue;
          const Point& t = touches_[k];
          if (P::sign(g.line.at(t.x, t.y)) == 0 && on_segment(t, pa.from, pa.to))
            breaks.push_back(param(g.line, t));
        }
      }
      std::sort(breaks.begin(), breaks.end(),
                [](const FT& a, const FT& b) { return P::less(a, b); });
      breaks.erase(std::unique(breaks.begin(), breaks.end(),
                               [](const FT& a, const FT& b) { return cmp<P>(a, b) == 0; }),
                   breaks.end());
      walk_line(g, breaks);
    }
  }

  // Along one candidate line: keep the contact pieces, merge equal
  // neighbours into maximal open segments.
  void walk_line(const Group& g, const std::vector<FT>& breaks) {
    const int m = static_cast<int>(breaks.size());
    std::vector<Point> pts;
    for (const FT& t : breaks) pts.push_back(at_param(g.line, t));
    std::vector<const std::vector<int>*> point_set(m), piece_set(m > 0 ? m - 1 : 0);
    for (int i = 0; i < m; ++i) point_set[i] = keep_point(pts[i]);
    for (int i = 0; i + 1 < m; ++i) {
      FT mid = (breaks[i] + breaks[i + 1]) / 2;
      bool covered = false;
      for (int id : g.patches) {
        FT u = param(g.line, all_patches_[id].from), v = param(g.line, all_patches_[id].to);
        if (cmp<P>(u, v) > 0) std::swap(u, v);
        if (cmp<P>(u, breaks[i]) <= 0 && cmp<P>(v, breaks[i + 1]) >= 0) {
          covered = true;
          break;
        }
      }
      if (!covered) continue;
      Point p = at_param(g.line, mid);
      FPoint<P> q(p);
      if (obstacle(q)) continue;
      auto set = contacts_at(p);
      if (set.empty()) continue;
      piece_sets_.push_back(std::move(set));
      piece_set[i] = &piece_sets_.back();
    }
    for (int i = 0; i + 1 < m;) {
      if (!piece_set[i]) {
        ++i;
        continue;
      }
      int j = i;
      while (j + 2 < m && piece_set[j + 1] && *piece_set[j + 1] == *piece_set[i] &&
             point_set[j + 1] && *point_set[j + 1] == *piece_set[i]) {
        absorbed_.insert(pts[j + 1]);
        ++j;
      }
      Point from = pts[i], to = pts[j + 1];
      if (PtLess<P>()(to, from)) std::swap(from, to);
      out_.edges.push_back({from, to, *piece_set[i]});
      endpoints_.insert(from);
      endpoints_.insert(to);
      i = j + 1;
    }
  }

  void add_vertex_touches() {
    for (const Point& t : touches_) keep_point(t);
  }

  void emit() {
    for (const auto& [p, set] : points_) {
      if (!set) continue;
      if (absorbed_.count(p) && !endpoints_.count(p)) continue;
      out_.vertices.push_back({p, *set});
    }
    std::sort(out_.edges.begin(), out_.edges.end(), [](const auto& e, const auto& f) {
      PtLess<P> less;
      if (less(e.from, f.from)) return true;
      if (less(f.from, e.from)) return false;
      return less(e.to, f.to);
    });
  }

  const ContactModel& model_;
  FT c_, s_;
  std::vector<Point> rb_;
  std::vector<HalfPlanes> pairs_;
  std::vector<int> candidates_;
  std::vector<Patch> all_patches_;
  std::vector<Group> groups_;
  std::vector<Point> touches_;
  std::vector<std::pair<double, double>> touch_xy_;
  std::map<Point, std::vector<int>, PtLess<P>> touch_contacts_;
  std::map<std::tuple<int, int, int, int>, int> id_of_;  // (type, moving, object, fixed) -> id
  std::vector<std::optional<Line<FT>>> surface_lines_, along_lines_;
  std::map<Point, std::optional<std::vector<int>>, PtLess<P>> points_;
  std::set<Point, PtLess<P>> absorbed_, endpoints_;
  std::deque<std::vector<int>> piece_sets_;
  Slice<P> out_;
};

}  // namespace

template <class P>
Slice<P> compute_slice(const ContactModel& model, const Orientation& phi) {
  std::optional<ProtectRounding> protect;
  if constexpr (P::filtered) protect.emplace();
  return SliceBuilder<P>(model, phi).run();
}

Slice<RootPolicy> compute_slice_at_root(const ContactModel& model,
                                        const std::shared_ptr<const AlgebraicReal>& t) {
  if (auto q = t->rational_value()) {
    // A rational root: the slice is the rational one, written in Q(t*).
    RootNumber tq = RootNumber(*q);
    return SliceBuilder<RootPolicy>(model, tq, t).run();
  }
  RootNumber theta = RootNumber::generator(t);
  return SliceBuilder<RootPolicy>(model, theta, t).run();
}

template Slice<ExactPolicy> compute_slice<ExactPolicy>(const ContactModel&, const Orientation&);
template Slice<FloatPolicy> compute_slice<FloatPolicy>(const ContactModel&, const Orientation&);

}  // namespace fineplan
