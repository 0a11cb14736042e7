// Critical orientations (DESIGN §3-4): where the slice of cspace/slice.cpp can
// change its combinatorial structure, found exactly and pruned conservatively.
//
// ---- What a slice depends on, and where it can change -------------------------
//
// Notation: t = tan(phi/2); every C-surface or along function f is
// (a0 + cos a1 + sin a2).p + (b0 + cos b1 + sin b2), and (1 + t^2) f is a
// quadratic in t per coefficient (`quad`). A vertex pair (a, b) (static vertex
// a, moving vertex b) has the point V(t) = a - R b, which lies on the lines and
// closed patches of its four contacts (b on the two static edges at a, a on the
// two moving edges at b): the patch ends of every contact are such points.
//
// The slice at a fixed t is built from (a) the applicable contacts
// (candidates), (b) on each candidate line the breakpoints: the ends of the
// candidate patches, their crossings with other candidates, and the
// vertex-pair points on them, (c) the classification of every breakpoint and
// every open piece between two (obstacle by the piece pairs' half-planes;
// contact set by the lines through the point and the along forms).
//
// (1) Applicability. Type 1 (b, e) is applicable iff b attains
//     min_{q in Q} nu_e . R q over a moving convex piece Q (e a real edge of a
//     static piece P), type 2 symmetrically. For a convex polygon the set of
//     minimizers of a linear function is a vertex or an edge; it changes from
//     one vertex to another only through a moment where it is an edge of Q
//     (with collinear "straight" vertices: the chain of that edge), i.e. an
//     edge of Q parallel to e. With diagonals of P and Q included this is a
//     Parallel event: on an open interval free of parallel events the
//     applicable set is constant, so it is computed once, exactly, at a
//     rational sample of the interval.
// (2) Breakpoints and their order. Between parallel events only these
//     changes exist: two breakpoints of one candidate line c1 meet or pass
//     each other, or a breakpoint appears or disappears.
//       - crossing c1 x c2 meets crossing c1 x c3 (c2, c3 candidates): the
//         three lines are concurrent, det = 0 (Triple, three candidates);
//       - a vertex-pair point V (a patch end of c1, or any other) meets a
//         crossing c1 x c2 or crosses c1: V is on the line of c1 or of c2,
//         F_c(V(t)) = 0 for a candidate c (Triple, candidate + vertex pair);
//       - two vertex-pair points meet: V = V' (Triple, vertex pair + vertex
//         pair; possible only if |a - a'| = |b - b'|);
//       - a crossing c1 x c2 goes to infinity: c1 and c2 become parallel; for
//         a type-1/type-2 pair that is a Parallel event, type-1/type-1 on
//         parallel static edges (type-2/type-2 on parallel moving edges) are
//         parallel for all t and can only become the same line (Coincident).
//     A crossing c1 x c2 leaves c2's patch through a patch end, a vertex-pair
//     point on c1: covered by the second rule.
// (3) Classification. Along c1 the obstacle region changes only where c1
//     meets the boundary of the union of the pairs' Minkowski sums; that
//     boundary lies on the closed patches of candidates (an inner point of a
//     diagonal-edge portion of a sum's boundary is obstacle: the moving piece
//     touches a segment that is interior to one of the polygons,
//     docs/decisions/0004), plus sum vertices, which are vertex-pair points.
//     A contact that occurs at a non-obstacle point with its point inside its
//     edge is a candidate (0004); one with its point at an edge end makes the
//     point a vertex-pair point. So the classification of a breakpoint or of
//     an open piece changes only when a candidate line or a vertex-pair point
//     passes through it: again a Triple event (or Coincident when the whole
//     line is concerned).
// A structural change at t* therefore needs, at t*, one of: a parallel edge
// pair; two candidates on one line with their closed patches meeting; three
// concurrent lines with the common point on their three closed patches, of
// the three kinds above; or t* a window end, or t = inf (always recorded).
//
// det = 0 identically gives no isolated event: for every t the three lines
// are concurrent (or two of them are the same line, or all three parallel),
// so the breakpoints they define on one another coincide for every t and
// their order never changes; the common point can only enter or leave a
// closed patch through a patch end, a vertex-pair point V, and then V lies on
// the line of one of the candidates, which the candidate + vertex-pair rule
// finds, unless F_c(V) is also identically zero for all of them, in which case
// the common point is V for every t and nothing changes. The same holds for a
// candidate + vertex pair with F_c(V) = 0 identically: V is then a fixed point
// of c's line (c is one of V's contacts, or b is c's vertex and a lies on c's
// static edge line, or the symmetric type-2 case) and its position along the
// line is constant; and for two candidates with the same line for all t.
// A root where all three lines of a triple are pairwise parallel is a
// Parallel event (type-1/type-2 normals are parallel only at those).
//
// ---- Pruning, and why it never drops a real event ------------------------------
//
// The window is split at the parallel events into open sub-intervals; each is
// split at a fixed grid of rational orientations 10 deg apart into pieces.
//  Rule A (applicability, per sub-interval): a triple must be three
//    candidates, or a candidate and a vertex pair; a coincidence two
//    candidates. Proof: by (1) the candidates are constant on the open
//    sub-interval, and by (2)-(3) a change of the slice at t* inside it needs
//    a candidate line (or two vertex-pair points, kept without this rule)
//    through the point, the other lines being candidates or lines of a
//    vertex pair whose point it is. Roots at the sub-interval's ends are
//    parallel events or window ends, events already.
//  Rule B (boxes, per piece): for every t in the piece [t0, t1] (rational
//    outer bounds), cos t and sin t lie in exact rational enclosures of
//    (1-t^2)/(1+t^2) and 2t/(1+t^2) over [t0, t1] (each is monotone between
//    t = 0 resp. t = +-1, so the extremes are at the ends or there), turned
//    into intervals outward; R b, hence every vertex-pair point a - R b, is
//    enclosed by interval arithmetic (inclusion property), and each closed
//    patch (a segment between two vertex-pair points) by the hull of its two
//    end boxes (a box is convex). At a real event t* in the piece the common
//    point lies on every closed patch involved, hence in each box: the boxes
//    share a point. So a combination whose boxes share none has no real event
//    in the piece. Three axis-parallel boxes share a point iff each two do
//    (intervals on a line that meet pairwise have a common point).
//  Rule C (enclosure, per piece): let p be the combination's event
//    polynomial (det, F_c(V), the offset difference, u x R v). If an end e of
//    the piece is an end of the sub-interval and p(e) = 0, p is divided by
//    e's minimal polynomial as long as it vanishes there (only when that
//    polynomial is linear or quadratic with e its only root in the piece's
//    range, so no other root in the piece is removed); roots at e are events
//    already. If an exact rational interval enclosure of the rest over the
//    piece (Horner's rule, or the mean-value form p(m) + p'(I)(I - m); for an
//    unbounded piece the same for s^d p(1/s) on s in [0, 1/t0]) excludes 0, it
//    has no root in the piece. Proof: every operation of interval arithmetic
//    on rational ends contains the exact range of its operands, so the
//    enclosure contains p(t*) = 0 for any root t* in the piece; the mean-value
//    form holds since p(t) = p(m) + p'(xi)(t - m) with xi in the piece.
//  Roots are then isolated only in the piece (real_roots_in on its outer
//  rational bounds) and kept only inside it (half-open, attributed once) and
//  inside the open sub-interval; each is checked exactly (signs at the root).
//  None of the rules drops a root that passes that check, so the result is
//  the same as without them (tests/critical_orientations_test.cpp compares
//  with a brute force over every triple, pair and edge pair).
#include "cspace/critical_orientations.h"

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <tuple>
#include <utility>

#include "backend/interval.h"

namespace fineplan {

const char* to_string(EventKind k) {
  switch (k) {
    case EventKind::Parallel:
      return "parallel";
    case EventKind::Coincident:
      return "coincident";
    case EventKind::Triple:
      return "triple";
    case EventKind::WindowEnd:
      return "window-end";
    case EventKind::Phi180:
      return "phi180";
  }
  return "?";
}
namespace {

// ---- Numbers that do not depend on the arithmetic -----------------------------

const Rational& end_width() {
  static const Rational w(Integer(1), Integer(1) << 40);
  return w;
}

Integer floor_q(const Rational& q) {
  Integer r;
  mpz_fdiv_q(r.get_mpz_t(), q.get_num_mpz_t(), q.get_den_mpz_t());
  return r;
}

// The grid splitting sub-intervals into pieces: t = tan(5k deg) (rationals
// within 1e-30, kernel/degrees.cpp), k = -17..17, so that a piece spans at
// most 10 deg (plus 2e-30).
const std::vector<Rational>& grid() {
  static const std::vector<Rational> g = [] {
    std::vector<Rational> out;
    for (int k = -17; k <= 17; ++k) out.push_back(Orientation::from_degrees(Rational(10 * k)).t());
    return out;
  }();
  return g;
}

// The float build's boxes: the double widened by 1e-9 max(1, |v|) (its
// values are not exact, so neither are its boxes; docs/decisions/0007).
using fineplan::to_interval;  // of a Rational (backend/interval.h)
Interval to_interval(const ScaledDouble& v) {
  const double m = 1e-9 * std::max(1.0, std::abs(v.v));
  return Interval(v.v - m, v.v + m);
}

// An interval box (rule B). Its bounds come from bounds_of(), so they are
// never NaN; an infinite bound (a value beyond double's range) meets all.
struct Box {
  double xlo, xhi, ylo, yhi;
  bool meets(const Box& o) const {
    return xlo <= o.xhi && o.xlo <= xhi && ylo <= o.yhi && o.ylo <= yhi;
  }
  Box hull(const Box& o) const {
    return {std::min(xlo, o.xlo), std::max(xhi, o.xhi), std::min(ylo, o.ylo), std::max(yhi, o.yhi)};
  }
};

struct VertexPair {
  int object, a, b;  // static vertex a of object, moving vertex b
};

// The event search over the arithmetic A (cspace/arithmetic.h): the
// polynomials of the combinations, the pruning rules, the roots and their
// checks, written once.
template <class A>
class EventFinder {
  using C = typename A::Coef;
  using R = typename A::Root;
  using Poly = std::vector<C>;
  using OValue = BasicOrientationValue<A>;

  // ---- Polynomials in t ---------------------------------------------------------
  static Poly add(Poly a, const Poly& b) {
    if (a.size() < b.size()) a.resize(b.size());
    for (std::size_t i = 0; i < b.size(); ++i) a[i] += b[i];
    return a;
  }
  static Poly sub(Poly a, const Poly& b) {
    if (a.size() < b.size()) a.resize(b.size());
    for (std::size_t i = 0; i < b.size(); ++i) a[i] -= b[i];
    return a;
  }
  static Poly mul(const Poly& a, const Poly& b) {
    if (a.empty() || b.empty()) return {};
    Poly r(a.size() + b.size() - 1);
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
    return r;
  }
  static Poly scaled(Poly a, const C& k) {
    for (C& c : a) c *= k;
    return a;
  }
  static bool is_zero(const Poly& p) {
    return std::all_of(p.begin(), p.end(), [](const C& c) { return A::sign(c) == 0; });
  }
  static const Poly& one_plus_t2() {
    static const Poly p{C(1), C(0), C(1)};
    return p;
  }
  static C abs_c(const C& c) { return A::less(c, C(0)) ? C(-c) : c; }
  static const C& max_c(const C& a, const C& b) { return A::less(a, b) ? b : a; }
  static const C& min_c(const C& a, const C& b) { return A::less(b, a) ? b : a; }

  // (1 + t^2)(k0 + cos k1 + sin k2) with cos = (1-t^2)/(1+t^2), sin = 2t/(1+t^2).
  static Poly quad(const std::array<C, 3>& k) { return {k[0] + k[1], 2 * k[2], k[0] - k[1]}; }

  // The form's coefficients in the arithmetic: the exact ones, or their
  // doubles (CForm::approx) in the float build.
  static auto form(const CForm& f)
      -> std::conditional_t<A::exact, const TrigAffine<Rational>&, TrigAffine<C>> {
    if constexpr (A::exact) {
      return f.exact;
    } else {
      TrigAffine<C> out;
      for (int k = 0; k < 3; ++k) {
        out.ax[k] = ScaledDouble::of(f.approx.ax[k]);
        out.ay[k] = ScaledDouble::of(f.approx.ay[k]);
        out.b[k] = ScaledDouble::of(f.approx.b[k]);
      }
      return out;
    }
  }

  // (1 + t^2) times the coefficients of a form's line at t.
  struct QLine {
    Poly a, b, c;
  };
  static QLine qline(const TrigAffine<C>& f) { return {quad(f.ax), quad(f.ay), quad(f.b)}; }
  static Poly cross(const QLine& p, const QLine& q) { return sub(mul(p.a, q.b), mul(q.a, p.b)); }
  static Poly det3(const QLine& l1, const QLine& l2, const QLine& l3) {
    Poly m1 = sub(mul(l2.b, l3.c), mul(l3.b, l2.c));
    Poly m2 = sub(mul(l2.a, l3.c), mul(l3.a, l2.c));
    Poly m3 = sub(mul(l2.a, l3.b), mul(l3.a, l2.b));
    return add(sub(mul(l1.a, m1), mul(l1.b, m2)), mul(l1.c, m3));
  }

  struct CPt {
    C x, y;
  };
  // (1 + t^2)^2 f(a - R b): (1 + t^2)(a - R b) = (ax (1+t^2) - (1-t^2) bx + 2t by,
  // ay (1+t^2) - 2t bx - (1-t^2) by).
  static Poly form_at_vertex_pair(const TrigAffine<C>& f, const CPt& a, const CPt& b) {
    Poly px{a.x - b.x, 2 * b.y, a.x + b.x};
    Poly py{a.y - b.y, -2 * b.x, a.y + b.y};
    return add(add(mul(quad(f.ax), px), mul(quad(f.ay), py)), mul(quad(f.b), one_plus_t2()));
  }

  // Every real root of a nonzero p has |t| < 1 + max |p_i / p_d| (Cauchy).
  static C cauchy_bound(const Poly& p) {
    std::size_t d = p.size();
    while (d > 0 && A::sign(p[d - 1]) == 0) --d;
    C m(0);
    for (std::size_t i = 0; i + 1 < d; ++i) m = max_c(m, abs_c(p[i] / p[d - 1]));
    return m + 1;
  }

  // ---- Interval arithmetic on polynomials (pruning rule C) -----------------------
  struct CInterval {
    C lo, hi;
  };
  static CInterval times(const CInterval& a, const CInterval& b) {
    const C p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
    return {min_c(min_c(p[0], p[1]), min_c(p[2], p[3])),
            max_c(max_c(p[0], p[1]), max_c(p[2], p[3]))};
  }
  // The natural interval extension of p by Horner's rule: contains p(x) for
  // every x in the interval (each operation encloses its exact range).
  static CInterval horner(const Poly& p, const CInterval& x) {
    CInterval v{C(0), C(0)};
    for (auto it = p.rbegin(); it != p.rend(); ++it) {
      v = times(v, x);
      v.lo += *it;
      v.hi += *it;
    }
    return v;
  }
  static C evaluate(const Poly& p, const C& x) {
    C v(0);
    for (auto it = p.rbegin(); it != p.rend(); ++it) v = v * x + *it;
    return v;
  }
  static Poly derivative(const Poly& p) {
    Poly d;
    for (std::size_t i = 1; i < p.size(); ++i) d.push_back(p[i] * C(static_cast<long>(i)));
    return d;
  }
  static Poly trimmed(Poly p) {
    while (!p.empty() && A::sign(p.back()) == 0) p.pop_back();
    return p;
  }
  // Does p certainly not vanish on [lo, hi]? Two enclosures of p's range, each
  // containing p(t) for every t there: Horner's, and the mean-value form
  // p(m) + p'([lo, hi]) ([lo, hi] - m) (p(t) = p(m) + p'(xi)(t - m) for some xi
  // between m and t). Either excluding 0 proves there is no root (in the float
  // build: the signs are taken with its tolerance, and nothing is proved).
  static bool nonzero_on(const Poly& p, const C& lo, const C& hi) {
    const CInterval x{lo, hi};
    const CInterval h = horner(p, x);
    if (A::sign(h.lo) > 0 || A::sign(h.hi) < 0) return true;
    const C m = (lo + hi) / 2, r = (hi - lo) / 2;
    const C pm = evaluate(p, m);
    const CInterval d = horner(derivative(p), x);
    const C bound = max_c(abs_c(d.lo), abs_c(d.hi)) * r;
    return A::sign(abs_c(pm) - bound) > 0;
  }
  // The same on [lo, +inf) (lo > 0) or (-inf, hi] (hi < 0): with s = 1/t the
  // reversed polynomial s^d p(1/s) vanishes at s iff p does at t = 1/s.
  static bool nonzero_beyond(const Poly& p, const C& end) {
    Poly rev(p.rbegin(), p.rend());
    const C s = C(1) / end;
    return A::sign(s) > 0 ? nonzero_on(rev, C(0), s) : nonzero_on(rev, s, C(0));
  }
  // p / d, d dividing p exactly.
  static Poly divide_exactly(Poly p, const Poly& d) {
    p = trimmed(std::move(p));
    const Poly dd = trimmed(d);
    if (p.size() < dd.size()) return p;
    Poly q(p.size() - dd.size() + 1);
    for (std::size_t k = q.size(); k-- > 0;) {
      q[k] = p[k + dd.size() - 1] / dd.back();
      for (std::size_t i = 0; i < dd.size(); ++i) p[k + i] -= q[k] * dd[i];
    }
    return q;
  }

  // ---- Ends of t-ranges -----------------------------------------------------------
  // -inf, a finite value, or +inf.
  struct End {
    int inf = 0;  // -1, 0, +1
    R t{};
    static End finite(R v) { return {0, std::move(v)}; }
  };
  // sign(r - e)
  static int cmp_end(const R& r, const End& e) {
    if (e.inf != 0) return -e.inf;
    return A::compare(r, e.t);
  }
  static int cmp_ends(const End& a, const End& b) {
    if (a.inf != 0 || b.inf != 0) return a.inf == b.inf ? 0 : (a.inf < b.inf ? -1 : 1);
    return A::compare(a.t, b.t);
  }
  // Outer bounds of an end (nullopt: infinite).
  static std::optional<C> lower_bound_of(const End& e) {
    if (e.inf != 0) return std::nullopt;
    return A::bounds(e.t, end_width()).first;
  }
  static std::optional<C> upper_bound_of(const End& e) {
    if (e.inf != 0) return std::nullopt;
    return A::bounds(e.t, end_width()).second;
  }

  // Enclosures of cos and sin over t in [lo, hi] (nullopt: infinite ends), as
  // outward intervals. cos = (1-t^2)/(1+t^2) is even and decreasing in |t| (-1
  // at infinity); sin = 2t/(1+t^2) increases on [-1, 1] and decreases outside
  // (0 at infinity): the extremes are at the ends, at t = 0 for cos, at t =
  // +-1 for sin.
  static std::pair<Interval, Interval> trig_enclosure(const std::optional<C>& lo,
                                                      const std::optional<C>& hi) {
    auto cos_of = [](const C& t) { return C((1 - t * t) / (1 + t * t)); };
    auto sin_of = [](const C& t) { return C(2 * t / (1 + t * t)); };
    auto contains = [&](const C& v) {
      return (!lo || !A::less(v, *lo)) && (!hi || !A::less(*hi, v));
    };
    const C cmax = contains(C(0)) ? C(1) : (hi && A::less(*hi, C(0)) ? cos_of(*hi) : cos_of(*lo));
    const C cmin = (!lo || !hi) ? C(-1) : min_c(cos_of(*lo), cos_of(*hi));
    std::vector<C> s;
    s.push_back(lo ? sin_of(*lo) : C(0));
    s.push_back(hi ? sin_of(*hi) : C(0));
    if (contains(C(1))) s.emplace_back(1);
    if (contains(C(-1))) s.emplace_back(-1);
    auto [smin, smax] = std::minmax_element(s.begin(), s.end(), A::less);
    return {Interval(to_interval(cmin).inf(), to_interval(cmax).sup()),
            Interval(to_interval(*smin).inf(), to_interval(*smax).sup())};
  }

  struct RawEvent {
    OValue at;
    EventKind kind;
    std::vector<int> cause;
  };

  // Two contacts with parallel normals for every t, and (1 + t^2)(beta2 -
  // lambda beta1) for alpha2 = lambda alpha1: zero exactly where the lines are
  // the same (identically zero: the same line for all t).
  struct CoincidentPair {
    int c1, c2;
    Poly poly;
  };

  // Two vertex pairs at equal distances, and the condition R (b - b') = a - a':
  // (1 + t^2)(u x R v) = 0 with (1 + t^2)(u . R v) > 0, u = a - a', v = b - b'.
  struct VertexPairPair {
    int v1, v2;
    Poly cross, dot;
  };

  // Lexicographic order of coefficient arrays (map keys).
  struct LexLess {
    template <std::size_t N>
    bool operator()(const std::array<C, N>& a, const std::array<C, N>& b) const {
      return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), A::less);
    }
  };

 public:
  EventFinder(const ContactModel& model, EventStats& stats) : model_(model), stats_(stats) {
    const auto& contacts = model_.contacts();
    for (int id = 0; id < static_cast<int>(contacts.size()); ++id) {
      const BasicContact& c = contacts[id];
      id_of_[{static_cast<int>(c.type), c.moving, c.object, c.fixed}] = id;
      surface_.push_back(qline(form(c.surface)));
    }
    auto point = [](const Point2& p) { return CPt{A::from_rational(p.x), A::from_rational(p.y)}; };
    for (const Point2& p : model_.task().moving.vertices) moving_.push_back(point(p));
    for (const auto& object : model_.task().statics) {
      statics_.emplace_back();
      for (const Point2& p : object.vertices) statics_.back().push_back(point(p));
    }
    const int nb = static_cast<int>(model_.task().moving.vertices.size());
    for (int o = 0; o < static_cast<int>(model_.task().statics.size()); ++o) {
      const int na = static_cast<int>(model_.task().statics[o].vertices.size());
      for (int j = 0; j < na; ++j)
        for (int i = 0; i < nb; ++i) {
          vp_index_[{o, j, i}] = static_cast<int>(vps_.size());
          vps_.push_back({o, j, i});
        }
    }
    build_coincident_pairs();
    build_vertex_pair_pairs();
  }

  std::vector<BasicCriticalOrientation<A>> run() {
    set_domain();
    if (infinity_in_domain_) push({OValue::at_infinity(), EventKind::Phi180, {}});
    parallel_events();
    if (cmp_ends(dlo_, dhi_) < 0) {
      std::vector<End> cuts{dlo_};
      for (const R& p : parallel_roots_)
        if (cmp_end(p, dlo_) > 0 && cmp_end(p, dhi_) < 0) cuts.push_back(End::finite(p));
      cuts.push_back(dhi_);
      for (std::size_t k = 0; k + 1 < cuts.size(); ++k) sub_interval(cuts[k], cuts[k + 1]);
    }
    return merge();
  }

 private:
  // ---- The domain ------------------------------------------------------------
  void set_domain() {
    const auto& window = model_.task().orientation_window;
    if (!window) {
      dlo_ = {-1, R{}};
      dhi_ = {+1, R{}};
      infinity_in_domain_ = true;
      return;
    }
    const Orientation &lower = (*window)[0], &upper = (*window)[1];
    push({OValue::of(lower), EventKind::WindowEnd, {}});
    push({OValue::of(upper), EventKind::WindowEnd, {}});
    infinity_in_domain_ = upper.is_infinite();
    if (lower.is_infinite()) {  // lower = upper = 180 deg: the window is t = inf
      dlo_ = dhi_ = {+1, R{}};
      return;
    }
    dlo_ = End::finite(A::root(lower.t()));
    dhi_ = upper.is_infinite() ? End{+1, R{}} : End::finite(A::root(upper.t()));
  }
  bool in_domain(const R& r) const { return cmp_end(r, dlo_) >= 0 && cmp_end(r, dhi_) <= 0; }

  void push(RawEvent e) { raw_.push_back(std::move(e)); }

  int contact(int type, int moving, int object, int fixed) const {
    return id_of_.at({type, moving, object, fixed});
  }
  const CPt& static_vertex(int o, int j) const { return statics_[o][j]; }
  const CPt& moving_vertex(int i) const { return moving_[i]; }
  int na(int o) const { return static_cast<int>(model_.task().statics[o].vertices.size()); }
  int nb() const { return static_cast<int>(model_.task().moving.vertices.size()); }
  int vp(int o, int j, int i) const { return vp_index_.at({o, j, i}); }

  // The two vertex pairs at the ends of a contact's patch.
  std::array<int, 2> patch_ends(int id) const {
    const BasicContact& c = model_.contacts()[id];
    if (c.type == ContactType::VertexOnEdge)
      return {vp(c.object, c.fixed, c.moving),
              vp(c.object, (c.fixed + 1) % na(c.object), c.moving)};
    return {vp(c.object, c.fixed, c.moving), vp(c.object, c.fixed, (c.moving + 1) % nb())};
  }

  // ---- Parallel events -------------------------------------------------------
  static std::pair<C, C> direction_key(const C& dx, const C& dy) {
    if (A::sign(dx) != 0) return {C(1), C(dy / dx)};
    return {C(0), C(1)};
  }

  void parallel_events() {
    struct Group {
      Poly poly;
      std::vector<std::vector<int>> causes;
    };
    std::map<std::array<C, 4>, Group, LexLess> groups;
    for (int o = 0; o < static_cast<int>(model_.task().statics.size()); ++o) {
      const auto& verts = statics_[o];
      for (const auto& P : model_.static_pieces()[o])
        for (std::size_t e = 0; e < P.size(); ++e) {
          const int j1 = P[e], j2 = P[(e + 1) % P.size()];
          const bool real_static = (j1 + 1) % na(o) == j2;
          const C dx = verts[j2].x - verts[j1].x, dy = verts[j2].y - verts[j1].y;
          for (const auto& Q : model_.moving_pieces())
            for (std::size_t f = 0; f < Q.size(); ++f) {
              ++stats_.parallel_candidates;
              const int i1 = Q[f], i2 = Q[(f + 1) % Q.size()];
              const bool real_moving = (i1 + 1) % nb() == i2;
              const C gx = moving_[i2].x - moving_[i1].x, gy = moving_[i2].y - moving_[i1].y;
              const auto [k1, k2] = direction_key(dx, dy);
              const auto [k3, k4] = direction_key(gx, gy);
              auto [it, fresh] = groups.try_emplace({k1, k2, k3, k4});
              if (fresh) {
                // nu x R mu = cos (nu x mu) + sin (nu . mu), nu x mu = d x g, nu . mu = d . g.
                const C X = dx * gy - dy * gx, Y = dx * gx + dy * gy;
                it->second.poly = {X, 2 * Y, C(-X)};
              }
              std::vector<int> cause;
              if (real_static) {
                cause.push_back(contact(1, i1, o, j1));
                cause.push_back(contact(1, i2, o, j1));
              }
              if (real_moving) {
                cause.push_back(contact(2, i1, o, j1));
                cause.push_back(contact(2, i1, o, j2));
              }
              model_.sort_by_name(cause);
              it->second.causes.push_back(std::move(cause));
            }
        }
    }
    for (auto& [key, g] : groups) {
      std::vector<R> roots;
      ++stats_.root_isolations;
      for (R& r : A::real_roots(g.poly))
        if (in_domain(r)) roots.push_back(std::move(r));
      const bool at_infinity = A::sign(g.poly[2]) == 0 && infinity_in_domain_;
      stats_.real_events += roots.size() + (at_infinity ? 1 : 0);
      for (const R& r : roots) {
        parallel_roots_.push_back(r);
        const OValue at = OValue::finite(r);
        for (const auto& cause : g.causes) push({at, EventKind::Parallel, cause});
      }
      if (at_infinity)
        for (const auto& cause : g.causes)
          push({OValue::at_infinity(), EventKind::Parallel, cause});
    }
    std::sort(parallel_roots_.begin(), parallel_roots_.end(), A::root_less);
    parallel_roots_.erase(std::unique(parallel_roots_.begin(), parallel_roots_.end(),
                                      [](const R& a, const R& b) { return A::compare(a, b) == 0; }),
                          parallel_roots_.end());
  }

  // ---- Global lists ------------------------------------------------------------
  void build_coincident_pairs() {
    const auto& contacts = model_.contacts();
    // Group by the normal's six coefficients up to a factor.
    std::map<std::array<C, 6>, std::vector<int>, LexLess> by_normal;
    for (int id = 0; id < static_cast<int>(contacts.size()); ++id) {
      const TrigAffine<C>& f = form(contacts[id].surface);
      std::array<C, 6> n{f.ax[0], f.ax[1], f.ax[2], f.ay[0], f.ay[1], f.ay[2]};
      C lead;
      for (const C& v : n)
        if (A::sign(v) != 0) {
          lead = v;
          break;
        }
      for (C& v : n) v /= lead;
      by_normal[n].push_back(id);
    }
    for (const auto& [n, ids] : by_normal)
      for (std::size_t x = 0; x < ids.size(); ++x)
        for (std::size_t y = x + 1; y < ids.size(); ++y) {
          const TrigAffine<C>& f1 = form(contacts[ids[x]].surface);
          const TrigAffine<C>& f2 = form(contacts[ids[y]].surface);
          C lambda;
          for (int k = 0; k < 3; ++k) {
            if (A::sign(f1.ax[k]) != 0) lambda = f2.ax[k] / f1.ax[k];
            if (A::sign(f1.ay[k]) != 0) lambda = f2.ay[k] / f1.ay[k];
          }
          std::array<C, 3> beta;
          for (int k = 0; k < 3; ++k) beta[k] = f2.b[k] - lambda * f1.b[k];
          coincident_.push_back({ids[x], ids[y], quad(beta)});
        }
  }

  void build_vertex_pair_pairs() {
    auto same_point = [](const CPt& p, const CPt& q) {
      return A::sign(p.x - q.x) == 0 && A::sign(p.y - q.y) == 0;
    };
    for (int x = 0; x < static_cast<int>(vps_.size()); ++x)
      for (int y = x + 1; y < static_cast<int>(vps_.size()); ++y) {
        const CPt &a1 = static_vertex(vps_[x].object, vps_[x].a), &b1 = moving_vertex(vps_[x].b);
        const CPt &a2 = static_vertex(vps_[y].object, vps_[y].a), &b2 = moving_vertex(vps_[y].b);
        // never, or always, the same point
        if (same_point(a1, a2) || same_point(b1, b2)) continue;
        const C ux = a1.x - a2.x, uy = a1.y - a2.y, vx = b1.x - b2.x, vy = b1.y - b2.y;
        if (A::sign(ux * ux + uy * uy - (vx * vx + vy * vy)) != 0) continue;
        const C X = ux * vy - uy * vx, Y = ux * vx + uy * vy;
        vv_.push_back({x, y, Poly{X, 2 * Y, C(-X)}, Poly{Y, -2 * X, C(-Y)}});
      }
  }

  // ---- One sub-interval between parallel events --------------------------------
  static C sample(const End& lo, const End& hi) {
    if constexpr (A::exact) {
      if (lo.inf == 0 && hi.inf == 0) return A::between(lo.t, hi.t);
      if (lo.inf == 0) return Rational(floor_q(*upper_bound_of(lo)) + 1);
      if (hi.inf == 0) return Rational(floor_q(*lower_bound_of(hi)) - 1);
      return Rational(0);
    } else {
      if (lo.inf == 0 && hi.inf == 0) return A::between(lo.t, hi.t);
      if (lo.inf == 0) return ScaledDouble::of(lo.t + std::max(1.0, std::abs(lo.t)));
      if (hi.inf == 0) return ScaledDouble::of(hi.t - std::max(1.0, std::abs(hi.t)));
      return C(0);
    }
  }

  // Candidates at an orientation t strictly between parallel events (the
  // rule of cspace/slice.cpp's build_pairs).
  std::vector<int> applicable_at(const C& t) const {
    const C c = (1 - t * t) / (1 + t * t), s = 2 * t / (1 + t * t);
    auto offset = [&](const CForm& f) {
      const auto& b = form(f).b;
      return C(b[0] + c * b[1] + s * b[2]);
    };
    std::vector<int> out;
    for (const PiecePair& pair : model_.pairs()) {
      const int o = pair.object;
      const auto& P = model_.static_pieces()[o][pair.static_piece];
      const auto& Q = model_.moving_pieces()[pair.moving_piece];
      // At p = 0 a type-1 function is nu . R b - nu . a1: its minimizers over
      // Q are the support vertices; type 2 likewise over P.
      for (std::size_t e = 0; e < P.size(); ++e) {
        if ((P[e] + 1) % na(o) != P[(e + 1) % P.size()]) continue;
        std::vector<C> v;
        for (const CForm& f : pair.static_edges[e]) v.push_back(offset(f));
        const C h = *std::min_element(v.begin(), v.end(), A::less);
        for (std::size_t q = 0; q < Q.size(); ++q)
          if (A::sign(v[q] - h) == 0) out.push_back(contact(1, Q[q], o, P[e]));
      }
      for (std::size_t e = 0; e < Q.size(); ++e) {
        if ((Q[e] + 1) % nb() != Q[(e + 1) % Q.size()]) continue;
        std::vector<C> v;
        for (const CForm& f : pair.moving_edges[e]) v.push_back(offset(f));
        const C h = *std::min_element(v.begin(), v.end(), A::less);
        for (std::size_t a = 0; a < P.size(); ++a)
          if (A::sign(v[a] - h) == 0) out.push_back(contact(2, Q[e], o, P[a]));
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  void sub_interval(const End& lo, const End& hi) {
    ++stats_.sub_intervals;
    candidates_ = applicable_at(sample(lo, hi));
    is_candidate_.assign(model_.contacts().size(), false);
    for (int id : candidates_) is_candidate_[id] = true;
    coincident_here_.clear();
    for (std::size_t k = 0; k < coincident_.size(); ++k)
      if (is_candidate_[coincident_[k].c1] && is_candidate_[coincident_[k].c2])
        coincident_here_.push_back(k);

    std::vector<End> cuts{lo};
    for (const Rational& g : grid()) {
      const R ga = A::root(g);
      if (cmp_end(ga, lo) > 0 && cmp_end(ga, hi) < 0) cuts.push_back(End::finite(ga));
    }
    cuts.push_back(hi);
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k)
      piece(cuts[k], cuts[k + 1], k == 0, k + 2 == cuts.size());
  }

  // ---- One piece ---------------------------------------------------------------
  void piece(const End& lo, const End& hi, bool first, bool last) {
    ++stats_.pieces;
    piece_lo_ = &lo;
    piece_hi_ = &hi;
    piece_first_ = first;
    piece_last_ = last;
    rlo_ = lower_bound_of(lo);
    rhi_ = upper_bound_of(hi);
    compute_boxes();

    const std::size_t N = model_.contacts().size(), n = candidates_.size(), V = vps_.size();
    auto choose3 = [](std::size_t m) { return m < 3 ? 0 : m * (m - 1) * (m - 2) / 6; };
    const std::size_t universe = choose3(N) + N * V + coincident_.size() + vv_.size();
    const std::size_t generated = choose3(n) + n * V + coincident_here_.size() + vv_.size();
    stats_.triple_candidates += universe;
    stats_.pruned_by_applicability += universe - generated;
    std::size_t survivors = 0;

    // Three candidates.
    for (std::size_t x = 0; x < n; ++x)
      for (std::size_t y = x + 1; y < n; ++y) {
        const int i = candidates_[x], j = candidates_[y];
        if (!patch_box_[i].meets(patch_box_[j])) continue;
        for (std::size_t z = y + 1; z < n; ++z) {
          const int k = candidates_[z];
          if (!patch_box_[i].meets(patch_box_[k]) || !patch_box_[j].meets(patch_box_[k])) continue;
          ++survivors;
          triple({i, j, k});
        }
      }
    // A candidate and a vertex pair.
    for (int c : candidates_)
      for (int v = 0; v < static_cast<int>(V); ++v) {
        if (!patch_box_[c].meets(vp_box_[v])) continue;
        ++survivors;
        candidate_vertex_pair(c, v);
      }
    // Two candidates with parallel normals.
    for (std::size_t k : coincident_here_) {
      const CoincidentPair& cp = coincident_[k];
      if (!patch_box_[cp.c1].meets(patch_box_[cp.c2])) continue;
      ++survivors;
      coincidence(cp);
    }
    // Two vertex pairs.
    for (const VertexPairPair& w : vv_) {
      if (!vp_box_[w.v1].meets(vp_box_[w.v2])) continue;
      ++survivors;
      vertex_pairs_meet(w);
    }
    stats_.pruned_by_box += generated - survivors;
  }

  void compute_boxes() {
    ProtectRounding protect;
    auto [ic, is] = trig_enclosure(rlo_, rhi_);
    std::vector<std::pair<Interval, Interval>> rb;
    for (const CPt& b : moving_) {
      Interval bx = to_interval(b.x), by = to_interval(b.y);
      rb.push_back({ic * bx - is * by, is * bx + ic * by});
    }
    vp_box_.resize(vps_.size());
    for (std::size_t v = 0; v < vps_.size(); ++v) {
      const CPt& a = static_vertex(vps_[v].object, vps_[v].a);
      Interval x = to_interval(a.x) - rb[vps_[v].b].first;
      Interval y = to_interval(a.y) - rb[vps_[v].b].second;
      const auto [xlo, xhi] = bounds_of(x);
      const auto [ylo, yhi] = bounds_of(y);
      vp_box_[v] = {xlo, xhi, ylo, yhi};
    }
    patch_box_.resize(model_.contacts().size());
    for (int id : candidates_) {
      auto [e1, e2] = patch_ends(id);
      patch_box_[id] = vp_box_[e1].hull(vp_box_[e2]);
    }
  }

  // Removes from p the factor vanishing at a sub-interval end e (rule C):
  // roots at e are events already, and the open sub-interval excludes e. Done
  // when e's defining polynomial d is linear or quadratic (then irreducible:
  // the minimal polynomial, which divides p whenever p(e) = 0) and e is d's
  // only root in the piece's rational range (d changes sign across it), so no
  // other root in the piece is removed. The float build has no minimal
  // polynomial and keeps p (its roots at e are dropped as equal to e).
  Poly deflated(Poly p, const End& e) const {
    if constexpr (!A::exact) {
      (void)e;
      return p;
    } else {
      if (e.inf != 0) return p;
      std::vector<Integer> di = e.t.defining_polynomial();
      if (di.size() > 3) return p;
      Poly d(di.begin(), di.end());
      if (di.size() == 3 &&
          (!rlo_ || !rhi_ || sgn(evaluate(d, *rlo_)) * sgn(evaluate(d, *rhi_)) >= 0))
        return p;
      while (!is_zero(p) && e.t.sign_at(p) == 0) p = divide_exactly(std::move(p), d);
      return p;
    }
  }

  // Rule C: the polynomial certainly does not vanish on the piece.
  bool excluded(const Poly& p) const {
    if (rlo_ && rhi_) return nonzero_on(p, *rlo_, *rhi_);
    if (rlo_ && A::sign(*rlo_) > 0) return nonzero_beyond(p, *rlo_);
    if (rhi_ && A::sign(*rhi_) < 0) return nonzero_beyond(p, *rhi_);
    return false;
  }

  // The roots of p kept for this piece: after rule C, isolated on its outer
  // bounds, then kept inside the piece (attributed to the piece whose lower
  // end they are at) and inside the open sub-interval.
  std::vector<R> roots_in_piece(const Poly& poly) {
    Poly p = poly;
    if (piece_first_) p = deflated(std::move(p), *piece_lo_);
    if (piece_last_) p = deflated(std::move(p), *piece_hi_);
    p = trimmed(std::move(p));
    std::vector<R> out;
    if (p.size() <= 1 || excluded(p)) {
      ++stats_.pruned_by_enclosure;
      return out;
    }
    ++stats_.root_isolations;
    const C bound = cauchy_bound(p);
    const C lo = rlo_ ? *rlo_ : C(-bound), hi = rhi_ ? *rhi_ : bound;
    if (A::less(hi, lo)) return out;
    for (R& r : A::real_roots_in(p, lo, hi)) {
      const int c = cmp_end(r, *piece_lo_);
      if (c < 0 || (c == 0 && piece_first_) || cmp_end(r, *piece_hi_) >= 0) continue;
      out.push_back(std::move(r));
    }
    return out;
  }

  void record(const R& r, EventKind kind, std::vector<int> cause) {
    ++stats_.real_events;
    model_.sort_by_name(cause);
    push({OValue::finite(r), kind, std::move(cause)});
  }

  const Poly& along_at(int id, int v) {
    auto [it, fresh] = along_at_.try_emplace({id, v});
    if (fresh) {
      const VertexPair& w = vps_[v];
      it->second = form_at_vertex_pair(form(model_.contacts()[id].along),
                                       static_vertex(w.object, w.a), moving_vertex(w.b));
    }
    return it->second;
  }
  C length2(int id) const { return A::from_rational(model_.contacts()[id].length2); }
  // Vertex pair v on the closed patch of contact id at r (given that it is on
  // its line): 0 <= along <= length2.
  bool vertex_pair_on_patch(int id, int v, const R& r) {
    const Poly& n = along_at(id, v);
    if (A::sign_at(r, n) < 0) return false;
    const Poly m = sub(n, scaled(mul(one_plus_t2(), one_plus_t2()), length2(id)));
    return A::sign_at(r, m) <= 0;
  }

  void triple(const std::array<int, 3>& ids) {
    auto [it, fresh] = det_.try_emplace(ids);
    if (fresh) it->second = det3(surface_[ids[0]], surface_[ids[1]], surface_[ids[2]]);
    const Poly& det = it->second;
    if (is_zero(det)) {  // concurrent for every t: no isolated event (see the top)
      ++stats_.pruned_by_applicability;
      return;
    }
    for (const R& r : roots_in_piece(det))
      if (triple_on_patches(ids, r)) record(r, EventKind::Triple, {ids[0], ids[1], ids[2]});
  }

  // The three lines meet at r (det = 0); is their common point on the three
  // closed patches? It is (Dx/D, Dy/D) by Cramer's rule from two lines not
  // parallel at r, and (1 + t^2) D along(X) = A Dx + B Dy + C D.
  bool triple_on_patches(const std::array<int, 3>& ids, const R& r) {
    static constexpr int kPairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
    for (const auto& pq : kPairs) {
      const QLine &lp = surface_[ids[pq[0]]], &lq = surface_[ids[pq[1]]];
      const Poly d = cross(lp, lq);
      const int sd = A::sign_at(r, d);
      if (sd == 0) continue;
      const Poly dx = sub(mul(lp.b, lq.c), mul(lq.b, lp.c));
      const Poly dy = sub(mul(lq.a, lp.c), mul(lp.a, lq.c));
      const Poly d_scaled = mul(one_plus_t2(), d);
      for (int id : ids) {
        const QLine al = qline(form(model_.contacts()[id].along));
        const Poly n = add(add(mul(al.a, dx), mul(al.b, dy)), mul(al.c, d));
        if (A::sign_at(r, n) * sd < 0) return false;
        if (A::sign_at(r, sub(n, scaled(d_scaled, length2(id)))) * sd > 0) return false;
      }
      return true;
    }
    return false;  // pairwise parallel at r: a parallel event (see the top)
  }

  void candidate_vertex_pair(int c, int v) {
    auto [it, fresh] = line_at_.try_emplace({c, v});
    if (fresh) {
      const VertexPair& w = vps_[v];
      it->second = form_at_vertex_pair(form(model_.contacts()[c].surface),
                                       static_vertex(w.object, w.a), moving_vertex(w.b));
    }
    const Poly& g = it->second;
    if (is_zero(g)) {  // v is a fixed point of c's line (see the top)
      ++stats_.pruned_by_applicability;
      return;
    }
    const VertexPair& w = vps_[v];
    for (const R& r : roots_in_piece(g))
      if (vertex_pair_on_patch(c, v, r))
        record(r, EventKind::Triple,
               {c, contact(1, w.b, w.object, w.a), contact(2, w.b, w.object, w.a)});
  }

  // Two closed segments on one line meet iff an end of one lies on the other.
  void coincidence(const CoincidentPair& cp) {
    if (is_zero(cp.poly)) {  // the same line for every t
      ++stats_.pruned_by_applicability;
      return;
    }
    for (const R& r : roots_in_piece(cp.poly)) {
      bool meet = false;
      for (auto [p, q] : {std::pair{cp.c1, cp.c2}, std::pair{cp.c2, cp.c1}})
        for (int v : patch_ends(q))
          if (!meet && vertex_pair_on_patch(p, v, r)) meet = true;
      if (meet) record(r, EventKind::Coincident, {cp.c1, cp.c2});
    }
  }

  void vertex_pairs_meet(const VertexPairPair& w) {
    for (const R& r : roots_in_piece(w.cross)) {
      if (A::sign_at(r, w.dot) <= 0) continue;
      const VertexPair &p = vps_[w.v1], &q = vps_[w.v2];
      record(r, EventKind::Triple,
             {contact(1, p.b, p.object, p.a), contact(2, p.b, p.object, p.a),
              contact(1, q.b, q.object, q.a)});
    }
  }

  // ---- Merging -------------------------------------------------------------------
  // Sorted in an exact order; equal orientations (exactly, or within the
  // float tolerance of the group's first) merged.
  std::vector<BasicCriticalOrientation<A>> merge() {
    std::sort(raw_.begin(), raw_.end(),
              [](const RawEvent& a, const RawEvent& b) { return sort_before(a.at, b.at); });
    std::vector<BasicCriticalOrientation<A>> out;
    for (std::size_t i = 0; i < raw_.size();) {
      std::size_t j = i;
      std::vector<std::pair<EventKind, std::vector<int>>> causes;
      while (j < raw_.size() && compare(raw_[j].at, raw_[i].at) == 0) {
        causes.emplace_back(raw_[j].kind, raw_[j].cause);
        ++j;
      }
      std::sort(causes.begin(), causes.end());
      causes.erase(std::unique(causes.begin(), causes.end()), causes.end());
      BasicCriticalOrientation<A> co;
      co.at = raw_[i].at;
      for (auto& [k, c] : causes) {
        co.kinds.push_back(k);
        co.causes.push_back(std::move(c));
      }
      out.push_back(std::move(co));
      i = j;
    }
    return out;
  }

  const ContactModel& model_;
  EventStats& stats_;
  std::map<std::tuple<int, int, int, int>, int> id_of_;
  std::vector<QLine> surface_;
  std::vector<CPt> moving_;
  std::vector<std::vector<CPt>> statics_;
  std::vector<VertexPair> vps_;
  std::map<std::tuple<int, int, int>, int> vp_index_;
  std::vector<CoincidentPair> coincident_;
  std::vector<VertexPairPair> vv_;

  End dlo_, dhi_;
  bool infinity_in_domain_ = false;
  std::vector<R> parallel_roots_;
  std::vector<RawEvent> raw_;

  std::vector<int> candidates_;
  std::vector<bool> is_candidate_;
  std::vector<std::size_t> coincident_here_;

  const End* piece_lo_ = nullptr;
  const End* piece_hi_ = nullptr;
  bool piece_first_ = false, piece_last_ = false;
  std::optional<C> rlo_, rhi_;
  std::vector<Box> vp_box_, patch_box_;

  std::map<std::array<int, 3>, Poly> det_;
  std::map<std::pair<int, int>, Poly> line_at_, along_at_;
};

}  // namespace

template <class A>
std::vector<BasicCriticalOrientation<A>> basic_critical_orientations(const ContactModel& model,
                                                                     EventStats* stats) {
  EventStats local;
  EventStats& st = stats ? *stats : local;
  st = EventStats{};
  return EventFinder<A>(model, st).run();
}

template std::vector<BasicCriticalOrientation<ExactArithmetic>>
basic_critical_orientations<ExactArithmetic>(const ContactModel&, EventStats*);
template std::vector<BasicCriticalOrientation<FloatArithmetic>>
basic_critical_orientations<FloatArithmetic>(const ContactModel&, EventStats*);

}  // namespace fineplan
