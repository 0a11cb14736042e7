// The contact-space topology in double (cspace/float_topology.h, DESIGN §9).
//
// The events are those of cspace/critical_orientations.cpp, whose top comment
// derives them (parallel, coincident, the three kinds of triple, window ends,
// phi = 180 deg); this file evaluates the same event polynomials with the
// double coefficients of the model (CForm::approx, the task's vertices as
// doubles) and finds their real roots numerically. The structure of the
// search is the exact one: the window split at the parallel roots into
// sub-intervals, candidates (applicable contacts) at a sample of each, the
// sub-intervals cut at the 10 deg grid into pieces, boxes of the closed
// patches over each piece. Unlike the exact code the boxes are double
// intervals widened by a margin, not certified enclosures, and there is no
// enclosure rule C: every combination that survives the boxes has its
// polynomial solved once (roots cached), its roots kept in the piece and
// checked on the closed patches with tolerances. Nothing here is sampled over
// orientation: every event is a root of its polynomial.
#include "cspace/float_topology.h"

#include <unsupported/Eigen/Polynomials>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <map>
#include <numbers>
#include <stdexcept>
#include <tuple>

#include "cspace/classify.h"

namespace fineplan {
namespace {

// ---- Tolerances (cspace/float_topology.h, docs/decisions/0007) --------------
constexpr double kCoefTol = 1e-12;   // coefficient ~ 0 relative to its terms
constexpr double kImagTol = 1e-7;    // root accepted as real
constexpr double kMergeTol = 1e-7;   // equal events (relative in t): ~ sqrt(2^-53)
constexpr double kInfT = 1e9;        // |t| beyond: t = inf
constexpr double kPatchTol = 1e-9;   // along / length2 outside [0, 1] by at most this
constexpr double kBoxMargin = 1e-9;  // box widening, relative to max(1, |coordinate|)
constexpr double kPointTol = 1e-6;   // mm: slice points identical (states)
constexpr double kMatchTol = 1e-6;   // compare_topologies
constexpr double kInf = HUGE_VAL;

double tol_t(double t, double rel) {
  return rel * std::max(1.0, std::abs(t));
}

// ---- Polynomials in t with the magnitude of their terms -----------------------
// c: coefficients of t^0, t^1, ...; m: for each, the sum of the absolute values
// of the products it was computed from (its rounding-error scale). A
// coefficient with |c| <= kCoefTol m is cancellation noise and counts as 0.
struct DPoly {
  std::vector<double> c, m;
};

DPoly add(const DPoly& a, const DPoly& b, double sb = 1) {
  DPoly r;
  const std::size_t n = std::max(a.c.size(), b.c.size());
  r.c.assign(n, 0);
  r.m.assign(n, 0);
  for (std::size_t i = 0; i < a.c.size(); ++i) {
    r.c[i] += a.c[i];
    r.m[i] += a.m[i];
  }
  for (std::size_t i = 0; i < b.c.size(); ++i) {
    r.c[i] += sb * b.c[i];
    r.m[i] += std::abs(sb) * b.m[i];
  }
  return r;
}
DPoly sub(const DPoly& a, const DPoly& b) {
  return add(a, b, -1);
}
DPoly mul(const DPoly& a, const DPoly& b) {
  DPoly r;
  if (a.c.empty() || b.c.empty()) return r;
  r.c.assign(a.c.size() + b.c.size() - 1, 0);
  r.m.assign(r.c.size(), 0);
  for (std::size_t i = 0; i < a.c.size(); ++i)
    for (std::size_t j = 0; j < b.c.size(); ++j) {
      r.c[i + j] += a.c[i] * b.c[j];
      r.m[i + j] += a.m[i] * b.m[j];
    }
  return r;
}
DPoly constant_poly(std::vector<double> c) {
  DPoly p;
  p.m.resize(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) p.m[i] = std::abs(c[i]);
  p.c = std::move(c);
  return p;
}
// Zeroes the noise coefficients and trims the top.
DPoly cleaned(DPoly p) {
  for (std::size_t i = 0; i < p.c.size(); ++i)
    if (std::abs(p.c[i]) <= kCoefTol * p.m[i]) p.c[i] = 0;
  while (!p.c.empty() && p.c.back() == 0) {
    p.c.pop_back();
    p.m.pop_back();
  }
  return p;
}
bool is_zero(const DPoly& p) {
  return cleaned(p).c.empty();
}
double eval(const std::vector<double>& c, double t) {
  double v = 0;
  for (std::size_t k = c.size(); k-- > 0;) v = v * t + c[k];
  return v;
}
std::vector<double> derivative(const std::vector<double>& c) {
  std::vector<double> d;
  for (std::size_t i = 1; i < c.size(); ++i) d.push_back(c[i] * static_cast<double>(i));
  return d;
}

// (1 + t^2)(k0 + cos k1 + sin k2), cos = (1-t^2)/(1+t^2), sin = 2t/(1+t^2).
DPoly quad(const std::array<double, 3>& k) {
  return {{k[0] + k[1], 2 * k[2], k[0] - k[1]},
          {std::abs(k[0]) + std::abs(k[1]), 2 * std::abs(k[2]), std::abs(k[0]) + std::abs(k[1])}};
}
const DPoly& one_plus_t2() {
  static const DPoly p = constant_poly({1, 0, 1});
  return p;
}
struct QLine {
  DPoly a, b, c;
};
QLine qline(const TrigAffine<double>& f) {
  return {quad(f.ax), quad(f.ay), quad(f.b)};
}
DPoly cross(const QLine& p, const QLine& q) {
  return sub(mul(p.a, q.b), mul(q.a, p.b));
}
// det [a b c] of three lines (the triple event, DESIGN §3).
DPoly det3(const QLine& l1, const QLine& l2, const QLine& l3) {
  DPoly m1 = sub(mul(l2.b, l3.c), mul(l3.b, l2.c));
  DPoly m2 = sub(mul(l2.a, l3.c), mul(l3.a, l2.c));
  DPoly m3 = sub(mul(l2.a, l3.b), mul(l3.a, l2.b));
  return add(sub(mul(l1.a, m1), mul(l1.b, m2)), mul(l1.c, m3));
}
struct DPoint {
  double x, y;
};
// (1 + t^2)^2 f(a - R b).
DPoly form_at_vertex_pair(const TrigAffine<double>& f, const DPoint& a, const DPoint& b) {
  DPoly px = constant_poly({a.x - b.x, 2 * b.y, a.x + b.x});
  DPoly py = constant_poly({a.y - b.y, -2 * b.x, a.y + b.y});
  return add(add(mul(quad(f.ax), px), mul(quad(f.ay), py)), mul(quad(f.b), one_plus_t2()));
}

// ---- Real roots ------------------------------------------------------------------
struct RootCounters {
  std::size_t solves = 0, companion = 0, near_real = 0;
};

// The distinct real roots of p (noise coefficients zeroed first): closed form
// for degree 1, otherwise the eigenvalues of the companion matrix (Eigen's
// PolynomialSolver, a real Schur decomposition), accepted as real when
// |Im| <= kImagTol max(1, |Re|), polished by Newton steps while they reduce
// |p|, sorted, and merged within kMergeTol.
std::vector<double> real_roots(const DPoly& poly, RootCounters& rc) {
  const DPoly p = cleaned(poly);
  std::vector<double> out;
  if (p.c.size() <= 1) return out;
  ++rc.solves;
  if (p.c.size() == 2) {
    out.push_back(-p.c[0] / p.c[1]);
    return out;
  }
  ++rc.companion;
  // Scale t so that the coefficients are balanced? Not needed at these
  // degrees (<= 8); the companion matrix is balanced by Eigen's solver.
  Eigen::VectorXd coeffs(static_cast<Eigen::Index>(p.c.size()));
  for (std::size_t i = 0; i < p.c.size(); ++i) coeffs[static_cast<Eigen::Index>(i)] = p.c[i];
  Eigen::PolynomialSolver<double, Eigen::Dynamic> solver;
  solver.compute(coeffs);
  const std::vector<double> d = derivative(p.c);
  for (Eigen::Index k = 0; k < solver.roots().size(); ++k) {
    const std::complex<double> z = solver.roots()[k];
    if (!std::isfinite(z.real())) continue;
    if (std::abs(z.imag()) > kImagTol * std::max(1.0, std::abs(z.real()))) continue;
    if (z.imag() != 0) ++rc.near_real;
    double x = z.real();
    for (int step = 0; step < 3; ++step) {
      const double fx = eval(p.c, x), dx = eval(d, x);
      if (dx == 0 || !std::isfinite(fx / dx)) break;
      const double nx = x - fx / dx;
      if (!(std::abs(eval(p.c, nx)) < std::abs(fx))) break;
      x = nx;
    }
    out.push_back(x);
  }
  std::sort(out.begin(), out.end());
  std::vector<double> merged;
  for (double r : out)
    if (merged.empty() || r - merged.back() > tol_t(r, kMergeTol)) merged.push_back(r);
  return merged;
}

// ---- The event search --------------------------------------------------------------
struct RawEvent {
  double t;
  bool infinite;
  EventKind kind;
};

struct Box {
  double xlo, xhi, ylo, yhi;
  bool meets(const Box& o) const {
    return xlo <= o.xhi && o.xlo <= xhi && ylo <= o.yhi && o.ylo <= yhi;
  }
  Box hull(const Box& o) const {
    return {std::min(xlo, o.xlo), std::max(xhi, o.xhi), std::min(ylo, o.ylo), std::max(yhi, o.yhi)};
  }
};

struct Range {
  double lo, hi;
};
Range times(const Range& r, double k) {
  return k >= 0 ? Range{r.lo * k, r.hi * k} : Range{r.hi * k, r.lo * k};
}

double cos_of(double t) {
  return (1 - t * t) / (1 + t * t);
}
double sin_of(double t) {
  return 2 * t / (1 + t * t);
}

// cos and sin over t in [lo, hi] (either may be infinite), by the monotonicity
// argument of critical_orientations.cpp's trig_enclosure, in double.
std::pair<Range, Range> trig_range(double lo, double hi) {
  auto contains = [&](double v) { return lo <= v && v <= hi; };
  const bool unbounded = std::isinf(lo) || std::isinf(hi);
  double cmax = contains(0) ? 1.0 : (hi < 0 ? cos_of(hi) : cos_of(lo));
  double cmin = unbounded ? -1.0 : std::min(cos_of(lo), cos_of(hi));
  std::vector<double> s{std::isinf(lo) ? 0.0 : sin_of(lo), std::isinf(hi) ? 0.0 : sin_of(hi)};
  if (contains(1)) s.push_back(1);
  if (contains(-1)) s.push_back(-1);
  auto [smin, smax] = std::minmax_element(s.begin(), s.end());
  return {{cmin, cmax}, {*smin, *smax}};
}

struct VertexPair {
  int object, a, b;
};
struct CoincidentPair {
  int c1, c2;
  DPoly poly;
};
struct VertexPairPair {
  int v1, v2;
  DPoly cross, dot;
};

class FloatEventFinder {
 public:
  FloatEventFinder(const ContactModel& model, FloatTopologyStats& stats)
      : model_(model), stats_(stats) {
    const auto& contacts = model_.contacts();
    for (int id = 0; id < static_cast<int>(contacts.size()); ++id) {
      const BasicContact& c = contacts[id];
      id_of_[{static_cast<int>(c.type), c.moving, c.object, c.fixed}] = id;
      surface_.push_back(qline(c.surface.approx));
      len2_.push_back(c.length2.get_d());
    }
    for (const Point2& b : model_.task().moving.vertices)
      moving_.push_back({b.x.get_d(), b.y.get_d()});
    for (int o = 0; o < static_cast<int>(model_.task().statics.size()); ++o) {
      statics_.emplace_back();
      for (const Point2& a : model_.task().statics[o].vertices)
        statics_.back().push_back({a.x.get_d(), a.y.get_d()});
      for (int j = 0; j < na(o); ++j)
        for (int i = 0; i < nb(); ++i) {
          vp_index_[{o, j, i}] = static_cast<int>(vps_.size());
          vps_.push_back({o, j, i});
        }
    }
    build_coincident_pairs();
    build_vertex_pair_pairs();
  }

  std::vector<RawEvent> run() {
    set_domain();
    if (infinity_in_domain_) raw_.push_back({0, true, EventKind::Phi180});
    parallel_events();
    if (dlo_ < dhi_) {
      std::vector<double> cuts{dlo_};
      for (double p : parallel_roots_)
        if (p > dlo_ && p < dhi_) cuts.push_back(p);
      cuts.push_back(dhi_);
      for (std::size_t k = 0; k + 1 < cuts.size(); ++k) sub_interval(cuts[k], cuts[k + 1]);
    }
    stats_.root_solves = rc_.solves;
    stats_.companion_solves = rc_.companion;
    stats_.near_real_roots = rc_.near_real;
    stats_.candidate_events = stats_.parallel_candidates + stats_.triple_candidates;
    return std::move(raw_);
  }

 private:
  int na(int o) const { return static_cast<int>(model_.task().statics[o].vertices.size()); }
  int nb() const { return static_cast<int>(model_.task().moving.vertices.size()); }
  int contact(int type, int moving, int object, int fixed) const {
    return id_of_.at({type, moving, object, fixed});
  }
  int vp(int o, int j, int i) const { return vp_index_.at({o, j, i}); }
  std::array<int, 2> patch_ends(int id) const {
    const BasicContact& c = model_.contacts()[id];
    if (c.type == ContactType::VertexOnEdge)
      return {vp(c.object, c.fixed, c.moving),
              vp(c.object, (c.fixed + 1) % na(c.object), c.moving)};
    return {vp(c.object, c.fixed, c.moving), vp(c.object, c.fixed, (c.moving + 1) % nb())};
  }

  // The window in t (doubles; -inf / +inf for the whole circle).
  void set_domain() {
    const auto& window = model_.task().orientation_window;
    if (!window) {
      dlo_ = -kInf;
      dhi_ = kInf;
      infinity_in_domain_ = true;
      return;
    }
    const Orientation &lower = (*window)[0], &upper = (*window)[1];
    for (const Orientation* o : {&lower, &upper})
      raw_.push_back(
          {o->is_infinite() ? 0.0 : o->t().get_d(), o->is_infinite(), EventKind::WindowEnd});
    infinity_in_domain_ = upper.is_infinite();
    if (lower.is_infinite()) {
      dlo_ = dhi_ = kInf;
      return;
    }
    dlo_ = lower.t().get_d();
    dhi_ = upper.is_infinite() ? kInf : upper.t().get_d();
  }
  bool in_domain(double t) const {
    return t >= dlo_ - tol_t(t, kMergeTol) && t <= dhi_ + tol_t(t, kMergeTol);
  }

  // A finite root: dropped beyond |t| = kInfT (t = inf, an event whenever the
  // domain reaches it; outside the window otherwise).
  bool finite_root(double r) {
    if (std::abs(r) <= kInfT) return true;
    ++stats_.roots_at_infinity;
    return false;
  }

  // Static piece edge x moving piece edge: nu x R mu = cos (d x g) + sin (d . g)
  // (thesis 2.68, 2.84, 2.96), times (1 + t^2).
  void parallel_events() {
    for (int o = 0; o < static_cast<int>(model_.task().statics.size()); ++o) {
      const auto& A = statics_[o];
      for (const auto& P : model_.static_pieces()[o])
        for (std::size_t e = 0; e < P.size(); ++e) {
          const DPoint &a1 = A[P[e]], &a2 = A[P[(e + 1) % P.size()]];
          const double dx = a2.x - a1.x, dy = a2.y - a1.y;
          for (const auto& Q : model_.moving_pieces())
            for (std::size_t f = 0; f < Q.size(); ++f) {
              ++stats_.parallel_candidates;
              const DPoint &b1 = moving_[Q[f]], &b2 = moving_[Q[(f + 1) % Q.size()]];
              const double gx = b2.x - b1.x, gy = b2.y - b1.y;
              const double X = dx * gy - dy * gx, Y = dx * gx + dy * gy;
              const double mx = std::abs(dx * gy) + std::abs(dy * gx),
                           my = std::abs(dx * gx) + std::abs(dy * gy);
              const DPoly p{{X, 2 * Y, -X}, {mx, 2 * my, mx}};
              const DPoly pc = cleaned(p);
              for (double r : real_roots(p, rc_)) {
                if (!finite_root(r) || !in_domain(r)) continue;
                ++stats_.real_events;
                parallel_roots_.push_back(r);
                raw_.push_back({r, false, EventKind::Parallel});
              }
              if (pc.c.size() < 3 && !pc.c.empty() && infinity_in_domain_) {
                ++stats_.real_events;
                raw_.push_back({0, true, EventKind::Parallel});
              }
            }
        }
    }
    std::sort(parallel_roots_.begin(), parallel_roots_.end());
    std::vector<double> merged;
    for (double r : parallel_roots_)
      if (merged.empty() || r - merged.back() > tol_t(r, kMergeTol)) merged.push_back(r);
    parallel_roots_ = std::move(merged);
  }

  // Two contacts whose normals are parallel for every t: the six normal
  // coefficients proportional (within kCoefTol).
  void build_coincident_pairs() {
    const auto& contacts = model_.contacts();
    std::vector<std::array<double, 6>> normal;
    for (const BasicContact& c : contacts) {
      const auto& f = c.surface.approx;
      normal.push_back({f.ax[0], f.ax[1], f.ax[2], f.ay[0], f.ay[1], f.ay[2]});
    }
    for (std::size_t x = 0; x < contacts.size(); ++x)
      for (std::size_t y = x + 1; y < contacts.size(); ++y) {
        const auto &n1 = normal[x], &n2 = normal[y];
        double d11 = 0, d12 = 0, n1m = 0, n2m = 0;
        for (int k = 0; k < 6; ++k) {
          d11 += n1[k] * n1[k];
          d12 += n1[k] * n2[k];
          n1m = std::max(n1m, std::abs(n1[k]));
          n2m = std::max(n2m, std::abs(n2[k]));
        }
        bool parallel = d11 > 0;
        for (int i = 0; i < 6 && parallel; ++i)
          for (int j = i + 1; j < 6 && parallel; ++j)
            if (std::abs(n1[i] * n2[j] - n1[j] * n2[i]) > kCoefTol * n1m * n2m) parallel = false;
        if (!parallel) continue;
        const double lambda = d12 / d11;
        const auto &b1 = contacts[x].surface.approx.b, &b2 = contacts[y].surface.approx.b;
        DPoly q1 = quad(b1), q2 = quad(b2);
        for (double& v : q1.c) v *= lambda;
        for (double& v : q1.m) v *= std::abs(lambda);
        coincident_.push_back({static_cast<int>(x), static_cast<int>(y), sub(q2, q1)});
      }
  }

  // Two vertex pairs at equal distances (|a - a'| = |b - b'| within a
  // relative 1e-12): R (b - b') = a - a' where (1 + t^2)(u x R v) = 0.
  void build_vertex_pair_pairs() {
    for (int x = 0; x < static_cast<int>(vps_.size()); ++x)
      for (int y = x + 1; y < static_cast<int>(vps_.size()); ++y) {
        const DPoint &a1 = statics_[vps_[x].object][vps_[x].a], &b1 = moving_[vps_[x].b];
        const DPoint &a2 = statics_[vps_[y].object][vps_[y].a], &b2 = moving_[vps_[y].b];
        const double ux = a1.x - a2.x, uy = a1.y - a2.y, vx = b1.x - b2.x, vy = b1.y - b2.y;
        const double u2 = ux * ux + uy * uy, v2 = vx * vx + vy * vy;
        if (u2 == 0 || v2 == 0) continue;  // never, or always, the same point
        if (std::abs(u2 - v2) > kCoefTol * (u2 + v2)) continue;
        const double X = ux * vy - uy * vx, Y = ux * vx + uy * vy;
        const double mx = std::abs(ux * vy) + std::abs(uy * vx),
                     my = std::abs(ux * vx) + std::abs(uy * vy);
        vv_.push_back({x, y, DPoly{{X, 2 * Y, -X}, {mx, 2 * my, mx}},
                       DPoly{{Y, -2 * X, -Y}, {my, 2 * mx, my}}});
      }
  }

  // Candidates at a double sample strictly inside a sub-interval: the support
  // vertices of each piece pair's edges (cspace/slice.cpp's rule), ties within
  // FloatPolicy::eps relative to max(1, |h|).
  std::vector<int> applicable_at(double t) const {
    const double c = cos_of(t), s = sin_of(t);
    auto offset = [&](const CForm& f) {
      const auto& b = f.approx.b;
      return b[0] + c * b[1] + s * b[2];
    };
    std::vector<int> out;
    for (const PiecePair& pair : model_.pairs()) {
      const int o = pair.object;
      const auto& P = model_.static_pieces()[o][pair.static_piece];
      const auto& Q = model_.moving_pieces()[pair.moving_piece];
      for (std::size_t e = 0; e < P.size(); ++e) {
        if ((P[e] + 1) % na(o) != P[(e + 1) % P.size()]) continue;
        std::vector<double> v;
        for (const CForm& f : pair.static_edges[e]) v.push_back(offset(f));
        const double h = *std::min_element(v.begin(), v.end());
        for (std::size_t q = 0; q < Q.size(); ++q)
          if (v[q] - h <= FloatPolicy::eps * std::max(1.0, std::abs(h)))
            out.push_back(contact(1, Q[q], o, P[e]));
      }
      for (std::size_t e = 0; e < Q.size(); ++e) {
        if ((Q[e] + 1) % nb() != Q[(e + 1) % Q.size()]) continue;
        std::vector<double> v;
        for (const CForm& f : pair.moving_edges[e]) v.push_back(offset(f));
        const double h = *std::min_element(v.begin(), v.end());
        for (std::size_t a = 0; a < P.size(); ++a)
          if (v[a] - h <= FloatPolicy::eps * std::max(1.0, std::abs(h)))
            out.push_back(contact(2, Q[e], o, P[a]));
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  static double sample(double lo, double hi) {
    if (std::isinf(lo) && std::isinf(hi)) return 0;
    if (std::isinf(lo)) return hi - std::max(1.0, std::abs(hi));
    if (std::isinf(hi)) return lo + std::max(1.0, std::abs(lo));
    return lo + (hi - lo) / 2;
  }

  void sub_interval(double lo, double hi) {
    ++stats_.sub_intervals;
    sub_lo_ = lo;
    sub_hi_ = hi;
    candidates_ = applicable_at(sample(lo, hi));
    std::vector<bool> is_candidate(model_.contacts().size(), false);
    for (int id : candidates_) is_candidate[id] = true;
    coincident_here_.clear();
    for (std::size_t k = 0; k < coincident_.size(); ++k)
      if (is_candidate[coincident_[k].c1] && is_candidate[coincident_[k].c2])
        coincident_here_.push_back(k);
    std::vector<double> cuts{lo};
    for (const double g : grid())
      if (g > lo && g < hi) cuts.push_back(g);
    cuts.push_back(hi);
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) piece(cuts[k], cuts[k + 1], k == 0);
  }

  static const std::vector<double>& grid() {
    static const std::vector<double> g = [] {
      std::vector<double> out;
      for (int k = -17; k <= 17; ++k) out.push_back(std::tan(5.0 * k * std::numbers::pi / 180));
      return out;
    }();
    return g;
  }

  void piece(double lo, double hi, bool first) {
    ++stats_.pieces;
    piece_lo_ = lo;
    piece_hi_ = hi;
    piece_first_ = first;
    compute_boxes();
    const std::size_t N = model_.contacts().size(), n = candidates_.size(), V = vps_.size();
    auto choose3 = [](std::size_t m) { return m < 3 ? 0 : m * (m - 1) * (m - 2) / 6; };
    const std::size_t universe = choose3(N) + N * V + coincident_.size() + vv_.size();
    const std::size_t generated = choose3(n) + n * V + coincident_here_.size() + vv_.size();
    stats_.triple_candidates += universe;
    stats_.pruned_by_applicability += universe - generated;
    std::size_t survivors = 0;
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
    for (int c : candidates_)
      for (int v = 0; v < static_cast<int>(V); ++v) {
        if (!patch_box_[c].meets(vp_box_[v])) continue;
        ++survivors;
        candidate_vertex_pair(c, v);
      }
    for (std::size_t k : coincident_here_) {
      const CoincidentPair& cp = coincident_[k];
      if (!patch_box_[cp.c1].meets(patch_box_[cp.c2])) continue;
      ++survivors;
      coincidence(k);
    }
    for (std::size_t k = 0; k < vv_.size(); ++k) {
      if (!vp_box_[vv_[k].v1].meets(vp_box_[vv_[k].v2])) continue;
      ++survivors;
      vertex_pairs_meet(k);
    }
    stats_.pruned_by_box += generated - survivors;
  }

  // Double boxes of every vertex-pair point a - R b over the piece, widened by
  // kBoxMargin max(1, |coordinate|), and of the candidates' closed patches.
  void compute_boxes() {
    auto [cr, sr] = trig_range(piece_lo_, piece_hi_);
    vp_box_.resize(vps_.size());
    for (std::size_t v = 0; v < vps_.size(); ++v) {
      const DPoint& a = statics_[vps_[v].object][vps_[v].a];
      const DPoint& b = moving_[vps_[v].b];
      const Range cx = times(cr, b.x), sy = times(sr, b.y), sx = times(sr, b.x),
                  cy = times(cr, b.y);
      const Range rbx{cx.lo - sy.hi, cx.hi - sy.lo}, rby{sx.lo + cy.lo, sx.hi + cy.hi};
      Box box{a.x - rbx.hi, a.x - rbx.lo, a.y - rby.hi, a.y - rby.lo};
      auto widen = [](double& l, double& h) {
        const double m = kBoxMargin * std::max({1.0, std::abs(l), std::abs(h)});
        l -= m;
        h += m;
      };
      widen(box.xlo, box.xhi);
      widen(box.ylo, box.yhi);
      vp_box_[v] = box;
    }
    patch_box_.resize(model_.contacts().size());
    for (int id : candidates_) {
      auto [e1, e2] = patch_ends(id);
      patch_box_[id] = vp_box_[e1].hull(vp_box_[e2]);
    }
  }

  // The cached roots of a polynomial, kept for this piece: in [lo, hi) (the
  // first piece open at lo), away from the sub-interval's ends (events
  // already), finite and in the window.
  std::vector<double> roots_in_piece(const std::vector<double>& roots) {
    std::vector<double> out;
    for (double r : roots) {
      if (r < piece_lo_ || r >= piece_hi_ || (piece_first_ && r == piece_lo_)) continue;
      if ((!std::isinf(sub_lo_) && r - sub_lo_ <= tol_t(r, kMergeTol)) ||
          (!std::isinf(sub_hi_) && sub_hi_ - r <= tol_t(r, kMergeTol))) {
        ++stats_.roots_at_sub_interval_ends;
        continue;
      }
      if (!finite_root(r)) continue;
      out.push_back(r);
    }
    return out;
  }

  void record(double t, EventKind kind) {
    ++stats_.real_events;
    raw_.push_back({t, false, kind});
  }

  // k = along / length2 at the point within [-kPatchTol, 1 + kPatchTol].
  bool on_patch(int id, double x, double y, double c, double s) const {
    const double al = at_orientation(model_.contacts()[id].along.approx, c, s).at(x, y);
    const double l2 = len2_[id];
    return al >= -kPatchTol * l2 && al <= l2 * (1 + kPatchTol);
  }
  DPoint vertex_pair_point(int v, double c, double s) const {
    const DPoint& a = statics_[vps_[v].object][vps_[v].a];
    const DPoint& b = moving_[vps_[v].b];
    return {a.x - (c * b.x - s * b.y), a.y - (s * b.x + c * b.y)};
  }
  bool vertex_pair_on_patch(int id, int v, double t) const {
    const double c = cos_of(t), s = sin_of(t);
    const DPoint p = vertex_pair_point(v, c, s);
    return on_patch(id, p.x, p.y, c, s);
  }

  void triple(const std::array<int, 3>& ids) {
    auto [it, fresh] = det_roots_.try_emplace(ids);
    if (fresh) {
      const DPoly det = det3(surface_[ids[0]], surface_[ids[1]], surface_[ids[2]]);
      it->second.zero = is_zero(det);
      if (!it->second.zero) it->second.roots = real_roots(det, rc_);
    }
    if (it->second.zero) {  // concurrent for every t: no isolated event
      ++stats_.pruned_by_applicability;
      return;
    }
    for (double r : roots_in_piece(it->second.roots))
      if (triple_on_patches(ids, r)) record(r, EventKind::Triple);
  }

  // The common point of the three lines at t, by Cramer's rule from the
  // best-conditioned pair (thesis 2.62-2.97), on the three closed patches.
  bool triple_on_patches(const std::array<int, 3>& ids, double t) const {
    const double c = cos_of(t), s = sin_of(t);
    std::array<Line<double>, 3> l;
    for (int k = 0; k < 3; ++k)
      l[k] = at_orientation(model_.contacts()[ids[k]].surface.approx, c, s);
    static constexpr int kPairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
    double best = 0;
    int bp = -1;
    for (int q = 0; q < 3; ++q) {
      const Line<double>&p1 = l[kPairs[q][0]], &p2 = l[kPairs[q][1]];
      const double d = p1.a * p2.b - p2.a * p1.b;
      const double scale = std::hypot(p1.a, p1.b) * std::hypot(p2.a, p2.b);
      if (scale > 0 && std::abs(d) / scale > best) {
        best = std::abs(d) / scale;
        bp = q;
      }
    }
    if (bp < 0 || best <= kCoefTol) return false;  // pairwise parallel: a parallel event
    const Line<double>&p1 = l[kPairs[bp][0]], &p2 = l[kPairs[bp][1]];
    const double d = p1.a * p2.b - p2.a * p1.b;
    const double x = (p1.b * p2.c - p2.b * p1.c) / d, y = (p2.a * p1.c - p1.a * p2.c) / d;
    for (int id : ids)
      if (!on_patch(id, x, y, c, s)) return false;
    return true;
  }

  void candidate_vertex_pair(int c, int v) {
    auto [it, fresh] = vp_roots_.try_emplace({c, v});
    if (fresh) {
      const VertexPair& w = vps_[v];
      const DPoly g = form_at_vertex_pair(model_.contacts()[c].surface.approx,
                                          statics_[w.object][w.a], moving_[w.b]);
      it->second.zero = is_zero(g);
      if (!it->second.zero) it->second.roots = real_roots(g, rc_);
    }
    if (it->second.zero) {  // v is a fixed point of c's line
      ++stats_.pruned_by_applicability;
      return;
    }
    for (double r : roots_in_piece(it->second.roots))
      if (vertex_pair_on_patch(c, v, r)) record(r, EventKind::Triple);
  }

  void coincidence(std::size_t k) {
    Cached& cached = coincident_roots_[k];
    if (!cached.done) {
      cached.done = true;
      cached.zero = is_zero(coincident_[k].poly);
      if (!cached.zero) cached.roots = real_roots(coincident_[k].poly, rc_);
    }
    if (cached.zero) {
      ++stats_.pruned_by_applicability;
      return;
    }
    const CoincidentPair& cp = coincident_[k];
    for (double r : roots_in_piece(cached.roots)) {
      bool meet = false;
      for (auto [p, q] : {std::pair{cp.c1, cp.c2}, std::pair{cp.c2, cp.c1}})
        for (int v : patch_ends(q))
          if (!meet && vertex_pair_on_patch(p, v, r)) meet = true;
      if (meet) record(r, EventKind::Coincident);
    }
  }

  void vertex_pairs_meet(std::size_t k) {
    Cached& cached = vv_roots_[k];
    if (!cached.done) {
      cached.done = true;
      cached.roots = real_roots(vv_[k].cross, rc_);
    }
    for (double r : roots_in_piece(cached.roots))
      if (eval(vv_[k].dot.c, r) > 0) record(r, EventKind::Triple);
  }

  struct Cached {
    bool done = false, zero = false;
    std::vector<double> roots;
  };

  const ContactModel& model_;
  FloatTopologyStats& stats_;
  RootCounters rc_;
  std::map<std::tuple<int, int, int, int>, int> id_of_;
  std::vector<QLine> surface_;
  std::vector<double> len2_;
  std::vector<DPoint> moving_;
  std::vector<std::vector<DPoint>> statics_;
  std::vector<VertexPair> vps_;
  std::map<std::tuple<int, int, int>, int> vp_index_;
  std::vector<CoincidentPair> coincident_;
  std::vector<VertexPairPair> vv_;
  std::map<std::size_t, Cached> coincident_roots_, vv_roots_;
  std::map<std::array<int, 3>, Cached> det_roots_;
  std::map<std::pair<int, int>, Cached> vp_roots_;

  double dlo_ = 0, dhi_ = 0;
  bool infinity_in_domain_ = false;
  std::vector<double> parallel_roots_;
  std::vector<RawEvent> raw_;

  std::vector<int> candidates_;
  std::vector<std::size_t> coincident_here_;
  double sub_lo_ = 0, sub_hi_ = 0, piece_lo_ = 0, piece_hi_ = 0;
  bool piece_first_ = false;
  std::vector<Box> vp_box_, patch_box_;
};

// Sorted (t = inf last), merged within kMergeTol of a group's first t.
std::vector<FloatEvent> merge_events(std::vector<RawEvent> raw) {
  std::sort(raw.begin(), raw.end(), [](const RawEvent& a, const RawEvent& b) {
    if (a.infinite != b.infinite) return b.infinite;
    return a.t < b.t;
  });
  std::vector<FloatEvent> out;
  for (std::size_t i = 0; i < raw.size();) {
    std::size_t j = i;
    FloatEvent e;
    e.t = raw[i].t;
    e.infinite = raw[i].infinite;
    while (j < raw.size() && raw[j].infinite == raw[i].infinite &&
           (raw[i].infinite || raw[j].t - raw[i].t <= tol_t(raw[i].t, kMergeTol))) {
      e.kinds.push_back(raw[j].kind);
      ++j;
    }
    std::sort(e.kinds.begin(), e.kinds.end());
    e.kinds.erase(std::unique(e.kinds.begin(), e.kinds.end()), e.kinds.end());
    out.push_back(std::move(e));
    i = j;
  }
  return out;
}

Orientation orientation_of(double t, bool infinite) {
  return infinite ? Orientation::infinity() : Orientation::from_t(Rational(t));
}

// ---- Primary states in double (the rules of cspace/primary_states.cpp) -----------

struct DPt {
  double x, y;
};
bool same(const DPt& a, const DPt& b) {
  return std::abs(a.x - b.x) <= kPointTol && std::abs(a.y - b.y) <= kPointTol;
}
// p on the segment [a, b] (distance to its line and along position within
// kPointTol); open excludes the ends.
bool on_segment(const DPt& p, const DPt& a, const DPt& b, bool open) {
  const double dx = b.x - a.x, dy = b.y - a.y, px = p.x - a.x, py = p.y - a.y;
  const double len = std::hypot(dx, dy);
  if (len <= kPointTol) return !open && same(p, a);
  if (std::abs(dx * py - dy * px) > kPointTol * len) return false;
  const double k = (dx * px + dy * py) / len;  // mm along the segment
  return open ? (k > kPointTol && k < len - kPointTol) : (k >= -kPointTol && k <= len + kPointTol);
}

struct Elements {
  std::vector<DPt> vertex;
  std::vector<std::vector<int>> vertex_set;
  std::vector<std::pair<DPt, DPt>> edge;
  std::vector<std::vector<int>> edge_set;
};
Elements elements_of(const Slice<FloatPolicy>& s) {
  Elements e;
  for (const auto& v : s.vertices) {
    e.vertex.push_back({v.at.x, v.at.y});
    e.vertex_set.push_back(v.contacts);
  }
  for (const auto& x : s.edges) {
    e.edge.push_back({{x.from.x, x.from.y}, {x.to.x, x.to.y}});
    e.edge_set.push_back(x.contacts);
  }
  return e;
}

struct UnionFind {
  std::vector<int> parent;
  int add() {
    parent.push_back(static_cast<int>(parent.size()));
    return parent.back();
  }
  int find(int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

// A cell vertex as a curve over its cell: x = nx / d, y = ny / d (Cramer's
// rule on two lines of its contact set, thesis 2.62-2.97), in double.
struct Curve {
  DPoly nx, ny, d;
};

double eval_mag(const DPoly& p, double t) {
  return eval(p.m, std::abs(t));
}

// The limit of n / d at the event: the value when d does not vanish there
// (|d| > kCoefTol x its magnitude); otherwise L'Hopital (n and d vanish
// together on a bounded curve) with the first derivative of d that does not.
// At t = inf the ratio of the coefficients of the highest degree of d that is
// not noise.
double curve_limit(const DPoly& n, const DPoly& d, double t, bool infinite) {
  if (infinite) {
    const DPoly dc = cleaned(d);
    if (dc.c.empty()) return std::nan("");
    const std::size_t k = dc.c.size() - 1;
    return k < n.c.size() ? n.c[k] / dc.c[k] : 0.0;
  }
  std::vector<double> nn = n.c, dd = d.c, dm = d.m;
  for (int order = 0; order < 5 && !dd.empty(); ++order) {
    const double dv = eval(dd, t);
    if (std::abs(dv) > 1e-9 * std::max(eval(dm, std::abs(t)), 1e-300)) return eval(nn, t) / dv;
    nn = derivative(nn);
    dd = derivative(dd);
    dm = derivative(dm);
  }
  return std::nan("");
}

QLine contact_qline(const ContactModel& model, int id) {
  return qline(model.contacts()[id].surface.approx);
}

void build_states(const ContactModel& model, FloatTopology& topo) {
  UnionFind uf;
  std::vector<std::pair<int, int>> adjacent;
  struct Node {
    std::vector<int> contacts;
    int dim, cell, event;
    bool edge;
    int element;
  };
  std::vector<Node> nodes;
  auto node = [&](const std::vector<int>& set, int dim, int cell, int event, bool edge,
                  int element) {
    nodes.push_back({set, dim, cell, event, edge, element});
    return uf.add();
  };
  const std::size_t nc = topo.cells.size(), ne = topo.events.size();
  std::vector<std::vector<int>> cell_vnode(nc), cell_enode(nc), ev_vnode(ne), ev_enode(ne);
  std::vector<Elements> ev_el(ne), cell_el(nc);
  for (std::size_t k = 0; k < ne; ++k) {
    ev_el[k] = elements_of(topo.events[k].slice);
    const Elements& el = ev_el[k];
    for (std::size_t j = 0; j < el.vertex.size(); ++j)
      ev_vnode[k].push_back(node(el.vertex_set[j], 0, -1, static_cast<int>(k), false, j));
    for (std::size_t j = 0; j < el.edge.size(); ++j)
      ev_enode[k].push_back(node(el.edge_set[j], 1, -1, static_cast<int>(k), true, j));
    for (std::size_t j = 0; j < el.edge.size(); ++j)
      for (std::size_t v = 0; v < el.vertex.size(); ++v)
        if (same(el.vertex[v], el.edge[j].first) || same(el.vertex[v], el.edge[j].second))
          adjacent.push_back({ev_enode[k][j], ev_vnode[k][v]});
  }
  const bool whole = !model.task().orientation_window.has_value();
  for (std::size_t c = 0; c < nc; ++c) {
    const FloatCell& cell = topo.cells[c];
    cell_el[c] = elements_of(cell.slice);
    const Elements& sl = cell_el[c];
    const double ts = cell.sample_t;
    for (std::size_t j = 0; j < sl.vertex.size(); ++j)
      cell_vnode[c].push_back(node(sl.vertex_set[j], 1, c, -1, false, j));
    for (std::size_t j = 0; j < sl.edge.size(); ++j)
      cell_enode[c].push_back(node(sl.edge_set[j], 2, c, -1, true, j));
    // Each vertex as a curve: the best-conditioned pair of its contacts at
    // the sample (exact: the first non-parallel pair).
    std::vector<Curve> curves;
    std::vector<bool> has_curve;
    for (std::size_t v = 0; v < sl.vertex.size(); ++v) {
      const auto& set = sl.vertex_set[v];
      double best = 0;
      Curve bc;
      for (std::size_t i = 0; i < set.size(); ++i)
        for (std::size_t j = i + 1; j < set.size(); ++j) {
          const QLine p = contact_qline(model, set[i]), q = contact_qline(model, set[j]);
          DPoly d = cross(p, q);
          const double rel = std::abs(eval(d.c, ts)) / std::max(eval_mag(d, ts), 1e-300);
          if (rel > best) {
            best = rel;
            bc = {sub(mul(p.b, q.c), mul(q.b, p.c)), sub(mul(q.a, p.c), mul(p.a, q.c)),
                  std::move(d)};
          }
        }
      has_curve.push_back(best > 1e-9);
      curves.push_back(std::move(bc));
    }
    std::map<std::pair<int, int>, int> vertex_at;
    for (std::size_t j = 0; j < sl.edge.size(); ++j)
      for (std::size_t v = 0; v < sl.vertex.size(); ++v) {
        const bool at_from = same(sl.vertex[v], sl.edge[j].first);
        if (at_from || same(sl.vertex[v], sl.edge[j].second)) {
          adjacent.push_back({cell_enode[c][j], cell_vnode[c][v]});
          vertex_at[{static_cast<int>(j), at_from ? 0 : 1}] = static_cast<int>(v);
        }
      }
    const std::size_t lo_event = whole ? (c == 0 ? ne - 1 : c - 1) : c;
    const std::size_t hi_event = whole ? c : c + 1;
    for (std::size_t k : {lo_event, hi_event}) {
      const FloatEvent& ev = topo.events[k];
      std::vector<DPt> lim;
      std::vector<bool> lim_ok;
      for (std::size_t v = 0; v < curves.size(); ++v) {
        DPt p{std::nan(""), std::nan("")};
        if (has_curve[v])
          p = {curve_limit(curves[v].nx, curves[v].d, ev.t, ev.infinite),
               curve_limit(curves[v].ny, curves[v].d, ev.t, ev.infinite)};
        lim.push_back(p);
        lim_ok.push_back(std::isfinite(p.x) && std::isfinite(p.y));
      }
      const Elements& el = ev_el[k];
      auto relate = [&](int cell_node, int event_node) {
        adjacent.push_back({cell_node, event_node});
        if (nodes[cell_node].contacts == nodes[event_node].contacts) uf.join(cell_node, event_node);
      };
      for (std::size_t v = 0; v < curves.size(); ++v) {
        if (!lim_ok[v]) continue;
        for (std::size_t x = 0; x < el.vertex.size(); ++x)
          if (same(lim[v], el.vertex[x])) relate(cell_vnode[c][v], ev_vnode[k][x]);
        for (std::size_t x = 0; x < el.edge.size(); ++x)
          if (on_segment(lim[v], el.edge[x].first, el.edge[x].second, true))
            relate(cell_vnode[c][v], ev_enode[k][x]);
      }
      for (std::size_t j = 0; j < sl.edge.size(); ++j) {
        auto i1 = vertex_at.find({static_cast<int>(j), 0});
        auto i2 = vertex_at.find({static_cast<int>(j), 1});
        if (i1 == vertex_at.end() || i2 == vertex_at.end()) continue;
        if (!lim_ok[i1->second] || !lim_ok[i2->second]) continue;
        const DPt &p1 = lim[i1->second], &p2 = lim[i2->second];
        for (std::size_t x = 0; x < el.vertex.size(); ++x)
          if (on_segment(el.vertex[x], p1, p2, false)) relate(cell_enode[c][j], ev_vnode[k][x]);
        for (std::size_t x = 0; x < el.edge.size(); ++x) {
          const auto& [q1, q2] = el.edge[x];
          const DPt mid{(q1.x + q2.x) / 2, (q1.y + q2.y) / 2};
          if (on_segment(p1, q1, q2, true) || on_segment(p2, q1, q2, true) ||
              on_segment(mid, p1, p2, false))
            relate(cell_enode[c][j], ev_enode[k][x]);
        }
      }
    }
  }
  // States: the components, sampled at their highest-dimensional element.
  std::map<int, int> state_of_root;
  std::vector<int> state_of(nodes.size());
  std::vector<const Node*> sample_node;
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    const int r = uf.find(static_cast<int>(n));
    auto [it, inserted] = state_of_root.emplace(r, static_cast<int>(topo.states.size()));
    if (inserted) {
      FloatState s;
      s.id = it->second;
      s.contacts = nodes[n].contacts;
      s.dim = -1;
      topo.states.push_back(s);
      sample_node.push_back(nullptr);
    }
    state_of[n] = it->second;
    if (nodes[n].dim > topo.states[it->second].dim) {
      topo.states[it->second].dim = nodes[n].dim;
      sample_node[it->second] = &nodes[n];
    }
  }
  auto position = [&](const Node& n) {
    if (n.cell >= 0) return 2 * n.cell + (whole ? 0 : 1);
    return 2 * n.event + (whole ? 1 : 0);
  };
  // The span as in primary_states.cpp: first to last occupied position; on
  // the whole circle the positions are circular and the span is the
  // complement of the longest circular run of unoccupied ones.
  const int positions = static_cast<int>(nc + ne);
  std::vector<std::vector<bool>> occupied(topo.states.size(), std::vector<bool>(positions));
  for (std::size_t n = 0; n < nodes.size(); ++n) occupied[state_of[n]][position(nodes[n])] = true;
  std::vector<std::pair<int, int>> span(topo.states.size());
  for (std::size_t st = 0; st < topo.states.size(); ++st) {
    const auto& occ = occupied[st];
    int first = 0, last = positions - 1;
    while (!occ[first]) ++first;
    while (!occ[last]) --last;
    if (whole) {
      int best_len = 0, best_end = -1;
      for (int start = 0; start < positions; ++start) {
        if (occ[start] || !occ[(start + positions - 1) % positions]) continue;
        int len = 0;
        while (len < positions && !occ[(start + len) % positions]) ++len;
        if (len > best_len) {
          best_len = len;
          best_end = (start + len) % positions;
        }
      }
      if (best_len == 0) {
        topo.states[st].whole_circle = true;
      } else {
        first = best_end;
        last = (best_end - best_len - 1 + 2 * positions) % positions;
        topo.states[st].wraps = first > last;
      }
    }
    span[st] = {first, last};
  }
  // (t, infinite) of a span end; a cell is open: its bounding event's side.
  auto value_at = [&](int pos, bool low) -> std::pair<double, bool> {
    const int p = pos - (whole ? 0 : 1);
    if (p % 2 == 0) {
      const FloatCell& c = topo.cells[p / 2];
      if (low) return {c.from_minus_infinity ? -kInf : c.lo, c.from_minus_infinity};
      return {c.hi, std::isinf(c.hi)};
    }
    const FloatEvent& e = topo.events[(pos - (whole ? 1 : 0)) / 2];
    return {e.infinite ? kInf : e.t, e.infinite};
  };
  for (std::size_t s = 0; s < topo.states.size(); ++s) {
    FloatState& st = topo.states[s];
    if (st.whole_circle) {
      st.lo_t = -kInf;
      st.hi_t = kInf;
      st.lo_infinite = st.hi_infinite = true;
    } else {
      std::tie(st.lo_t, st.lo_infinite) = value_at(span[s].first, true);
      std::tie(st.hi_t, st.hi_infinite) = value_at(span[s].second, false);
    }
    const Node& n = *sample_node[s];
    const Elements& el = n.cell >= 0 ? cell_el[n.cell] : ev_el[n.event];
    const DPt p = n.edge ? DPt{(el.edge[n.element].first.x + el.edge[n.element].second.x) / 2,
                               (el.edge[n.element].first.y + el.edge[n.element].second.y) / 2}
                         : el.vertex[n.element];
    st.x = p.x;
    st.y = p.y;
    Orientation phi;
    if (n.cell >= 0) {
      st.t = topo.cells[n.cell].sample_t;
      phi = orientation_of(st.t, false);
    } else {
      const FloatEvent& e = topo.events[n.event];
      st.t_infinite = e.infinite;
      st.t = e.infinite ? kInf : e.t;
      phi = orientation_of(e.t, e.infinite);
    }
    st.order = classify<FloatPolicy>(model, Rational(p.x), Rational(p.y), phi).order;
  }
  for (auto [a, b] : adjacent) {
    const int sa = state_of[a], sb = state_of[b];
    if (sa != sb) topo.adjacency.emplace_back(std::min(sa, sb), std::max(sa, sb));
  }
  std::sort(topo.adjacency.begin(), topo.adjacency.end());
  topo.adjacency.erase(std::unique(topo.adjacency.begin(), topo.adjacency.end()),
                       topo.adjacency.end());
}

// ---- JSON helpers --------------------------------------------------------------------
std::string decimal17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
double approx(const AlgebraicReal& t) {
  auto [lo, hi] = t.bounds(Rational(1, Integer(1) << 80));
  return Rational((lo + hi) / 2).get_d();
}
double approx(const OrientationValue& v) {
  return v.infinite ? kInf : approx(v.t);
}

Slice<FloatPolicy> to_float_slice(const Slice<ExactPolicy>& s) {
  Slice<FloatPolicy> out;
  out.orientation = s.orientation;
  for (const auto& v : s.vertices)
    out.vertices.push_back({{v.at.x.get_d(), v.at.y.get_d()}, v.contacts});
  for (const auto& e : s.edges)
    out.edges.push_back(
        {{e.from.x.get_d(), e.from.y.get_d()}, {e.to.x.get_d(), e.to.y.get_d()}, e.contacts});
  return out;
}
Slice<FloatPolicy> to_float_slice(const Slice<RootPolicy>& s, double t) {
  Slice<FloatPolicy> out;
  out.orientation = Orientation::from_t(Rational(t));
  for (const auto& v : s.vertices)
    out.vertices.push_back({{v.at.x.approx(), v.at.y.approx()}, v.contacts});
  for (const auto& e : s.edges)
    out.edges.push_back(
        {{e.from.x.approx(), e.from.y.approx()}, {e.to.x.approx(), e.to.y.approx()}, e.contacts});
  return out;
}

void note(TopologyDiff& d, std::string line) {
  if (d.details.size() < 40) d.details.push_back(std::move(line));
}
std::string span_text(const FloatState& s) {
  if (s.whole_circle) return "the whole circle";
  return std::string(s.wraps ? "through 180 deg " : "") + "t in [" + decimal17(s.lo_t) + ", " +
         decimal17(s.hi_t) + "]";
}
std::string describe(const ContactModel& model, const FloatState& s) {
  std::string c;
  for (int id : s.contacts) c += (c.empty() ? "" : ",") + model.contacts()[id].name;
  return "{" + c + "} dim " + std::to_string(s.dim) + " " + span_text(s) + " at (" +
         decimal17(s.x) + ", " + decimal17(s.y) + ", " + decimal17(s.t) + ")";
}

bool t_close(double a, double b) {
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::abs(a - b) <= tol_t(b, kMatchTol);
}

}  // namespace

FloatTopology float_topology(const ContactModel& model,
                             const std::function<void(std::size_t, std::size_t)>& progress) {
  FloatTopology topo;
  std::vector<RawEvent> raw = FloatEventFinder(model, topo.stats).run();
  topo.events = merge_events(std::move(raw));
  topo.stats.merged_events = topo.events.size();
  const bool whole = !model.task().orientation_window.has_value();
  struct Span {
    double lo, hi;
    bool from_minus_inf;
  };
  std::vector<Span> spans;
  auto value = [](const FloatEvent& e) { return e.infinite ? kInf : e.t; };
  if (whole && !topo.events.empty()) spans.push_back({-kInf, value(topo.events.front()), true});
  for (std::size_t i = 0; i + 1 < topo.events.size(); ++i)
    spans.push_back({value(topo.events[i]), value(topo.events[i + 1]), false});
  const std::size_t total = spans.size() + topo.events.size();
  std::size_t done = 0;
  auto tick = [&] {
    ++done;
    if (progress) progress(done, total);
  };
  for (const Span& s : spans) {
    FloatCell cell;
    cell.lo = s.lo;
    cell.hi = s.hi;
    cell.from_minus_infinity = s.from_minus_inf;
    if (std::isinf(s.lo) && std::isinf(s.hi))
      cell.sample_t = 0;
    else if (std::isinf(s.lo))
      cell.sample_t = s.hi - std::max(1.0, std::abs(s.hi));
    else if (std::isinf(s.hi))
      cell.sample_t = s.lo + std::max(1.0, std::abs(s.lo));
    else
      cell.sample_t = s.lo + (s.hi - s.lo) / 2;
    cell.slice = compute_slice<FloatPolicy>(model, orientation_of(cell.sample_t, false));
    topo.cells.push_back(std::move(cell));
    tick();
  }
  for (FloatEvent& e : topo.events) {
    e.slice = compute_slice<FloatPolicy>(model, orientation_of(e.t, e.infinite));
    tick();
  }
  build_states(model, topo);
  return topo;
}

FloatTopology float_topology_from_exact(const ContactModel& model, const Sweep& sweep,
                                        const PrimaryStates& ps) {
  (void)model;
  FloatTopology f;
  for (const EventSlice& e : sweep.events) {
    FloatEvent fe;
    fe.infinite = e.event.at.infinite;
    fe.t = fe.infinite ? 0.0 : approx(e.event.at.t);
    fe.kinds = e.event.kinds;
    std::sort(fe.kinds.begin(), fe.kinds.end());
    fe.kinds.erase(std::unique(fe.kinds.begin(), fe.kinds.end()), fe.kinds.end());
    fe.slice = e.rational ? to_float_slice(*e.rational) : to_float_slice(*e.algebraic, fe.t);
    f.events.push_back(std::move(fe));
  }
  for (const Cell& c : sweep.cells) {
    FloatCell fc;
    fc.from_minus_infinity = c.from_minus_infinity;
    fc.lo = c.from_minus_infinity ? -kInf : approx(c.lo);
    fc.hi = approx(c.hi);
    fc.sample_t = c.sample.t().get_d();
    fc.slice = to_float_slice(c.slice);
    f.cells.push_back(std::move(fc));
  }
  for (const PrimaryState& s : ps.states) {
    FloatState fs;
    fs.id = s.id;
    fs.contacts = s.contacts;
    fs.order = s.order;
    fs.dim = s.dim;
    fs.wraps = s.wraps;
    fs.whole_circle = s.whole_circle;
    fs.lo_infinite = s.lo_from_minus_infinity || s.lo.infinite;
    fs.lo_t = s.lo_from_minus_infinity ? -kInf : approx(s.lo);
    fs.hi_infinite = s.hi.infinite;
    fs.hi_t = approx(s.hi);
    const Slice<FloatPolicy>& sl = s.cell >= 0 ? f.cells[s.cell].slice : f.events[s.event].slice;
    if (s.on_edge) {
      const auto& e = sl.edges[s.element];
      fs.x = (e.from.x + e.to.x) / 2;
      fs.y = (e.from.y + e.to.y) / 2;
    } else {
      fs.x = sl.vertices[s.element].at.x;
      fs.y = sl.vertices[s.element].at.y;
    }
    if (s.cell >= 0) {
      fs.t = f.cells[s.cell].sample_t;
    } else {
      fs.t_infinite = f.events[s.event].infinite;
      fs.t = fs.t_infinite ? kInf : f.events[s.event].t;
    }
    f.states.push_back(std::move(fs));
  }
  for (auto [a, b] : ps.graph.edges()) f.adjacency.emplace_back(a, b);
  return f;
}

TopologyDiff compare_topologies(const ContactModel& model, const Sweep& exact_sweep,
                                const PrimaryStates& exact_states, const FloatTopology& f) {
  const FloatTopology e = float_topology_from_exact(model, exact_sweep, exact_states);
  TopologyDiff d;
  d.exact_events = e.events.size();
  d.float_events = f.events.size();
  d.exact_states = e.states.size();
  d.float_states = f.states.size();
  d.exact_adjacency = e.adjacency.size();
  d.float_adjacency = f.adjacency.size();
  // Events: both sorted in the order of phi; a merge walk.
  auto key = [](const FloatEvent& x) { return x.infinite ? kInf : x.t; };
  std::size_t i = 0, j = 0;
  while (i < e.events.size() || j < f.events.size()) {
    if (i < e.events.size() && j < f.events.size() && t_close(key(f.events[j]), key(e.events[i]))) {
      ++i, ++j;
      continue;
    }
    const bool missing =
        j == f.events.size() || (i < e.events.size() && key(e.events[i]) < key(f.events[j]));
    if (missing) {
      note(d, "event missing: t = " + decimal17(key(e.events[i])));
      ++d.events_missing, ++i;
    } else {
      note(d, "event extra: t = " + decimal17(key(f.events[j])));
      ++d.events_extra, ++j;
    }
  }
  // States: one to one on (contacts, dim) with matching spans.
  std::map<std::pair<std::vector<int>, int>, std::vector<int>> float_by_key;
  for (std::size_t s = 0; s < f.states.size(); ++s)
    float_by_key[{f.states[s].contacts, f.states[s].dim}].push_back(static_cast<int>(s));
  std::vector<bool> used(f.states.size(), false);
  for (const FloatState& s : e.states) {
    bool found = false;
    auto it = float_by_key.find({s.contacts, s.dim});
    if (it != float_by_key.end())
      for (int k : it->second) {
        const FloatState& g = f.states[k];
        if (used[k] || g.wraps != s.wraps || g.whole_circle != s.whole_circle ||
            !t_close(g.lo_t, s.lo_t) || !t_close(g.hi_t, s.hi_t))
          continue;
        used[k] = true;
        found = true;
        break;
      }
    if (!found && s.dim >= 0 && s.dim <= 2) {
      note(d, "state missing: " + describe(model, s));
      ++d.states_missing;
      ++d.missing_by_dim[s.dim];
    }
  }
  for (std::size_t k = 0; k < f.states.size(); ++k)
    if (!used[k] && f.states[k].dim >= 0 && f.states[k].dim <= 2) {
      note(d, "state extra: " + describe(model, f.states[k]));
      ++d.states_extra;
      ++d.extra_by_dim[f.states[k].dim];
    }
  // C-vertices: on their contact set, nearest first.
  std::vector<bool> vused(f.states.size(), false);
  for (const FloatState& s : e.states) {
    if (s.dim != 0) continue;
    int best = -1;
    double best_dist = kInf;
    for (std::size_t k = 0; k < f.states.size(); ++k) {
      const FloatState& g = f.states[k];
      if (g.dim != 0 || vused[k] || g.contacts != s.contacts) continue;
      const double dt = (std::isinf(g.t) || std::isinf(s.t))
                            ? (g.t == s.t ? 0.0 : kInf)
                            : std::abs(g.t - s.t) / std::max(1.0, std::abs(s.t));
      const double dist = std::max({std::abs(g.x - s.x), std::abs(g.y - s.y), dt});
      if (dist < best_dist) {
        best_dist = dist;
        best = static_cast<int>(k);
      }
    }
    if (best < 0) {
      ++d.c_vertices_missing;
      continue;
    }
    vused[best] = true;
    if (best_dist > kMatchTol) ++d.c_vertices_moved;
  }
  for (std::size_t k = 0; k < f.states.size(); ++k)
    if (f.states[k].dim == 0 && !vused[k]) ++d.c_vertices_extra;
  return d;
}

}  // namespace fineplan
