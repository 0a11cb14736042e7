#include "states/confusable.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <utility>

#include "states/envelope_regions.h"
#include "uncertainty/cell_region.h"

namespace fineplan {
namespace {

bool is_zero(const Vec3& v) {
  return sgn(v[0]) == 0 && sgn(v[1]) == 0 && sgn(v[2]) == 0;
}

// The range turned back by tau at its start and on by tau at its end; the
// whole circle when that covers it (the widened arc no longer holds both
// original ends).
TurnRange widened(const TurnRange& r, const Rational& tau) {
  if (r.whole || sgn(tau) == 0) return r;
  TurnRange w{r.from.turned(-tau), r.to.turned(tau), false};
  if (!turn_in(w, r.from) || !turn_in(w, r.to)) w.whole = true;
  return w;
}

struct Plane {
  Vec3 a;
  Rational b;
};

Vec3 add_scaled(const Vec3& x, const Rational& s, const Vec3& d) {
  return {x[0] + s * d[0], x[1] + s * d[1], x[2] + s * d[2]};
}

}  // namespace

bool windows_meet(const TurnRange& a, const TurnRange& b, const Rational& tau) {
  return ranges_overlap(widened(a, tau), widened(b, tau));
}

namespace {

// P's vertex on the planes p, q, r; nullopt when they are dependent.
std::optional<Vec3> vertex_of(const Plane& p, const Plane& q, const Plane& r) {
  const Vec3 qr = cross3(q.a, r.a), rp = cross3(r.a, p.a), pq = cross3(p.a, q.a);
  const Rational det = dot3(p.a, qr);
  if (sgn(det) == 0) return std::nullopt;
  Vec3 v;
  for (std::size_t i = 0; i < 3; ++i) v[i] = (p.b * qr[i] + q.b * rp[i] + r.b * pq[i]) / det;
  return v;
}

// An upper bound of c . g over P by weak duality: y >= 0 with
// y_p a_p + y_q a_q + y_r a_r = c gives c . g <= y . b for every g in P
// (whether or not p, q, r meet at P's maximizer); nullopt when no such y.
std::optional<Rational> dual_bound(const Plane& p, const Plane& q, const Plane& r, const Vec3& c) {
  const Vec3 qr = cross3(q.a, r.a), rp = cross3(r.a, p.a), pq = cross3(p.a, q.a);
  const Rational det = dot3(p.a, qr);
  if (sgn(det) == 0) return std::nullopt;
  const Rational yp = dot3(c, qr) / det, yq = dot3(c, rp) / det, yr = dot3(c, pq) / det;
  if (sgn(yp) < 0 || sgn(yq) < 0 || sgn(yr) < 0) return std::nullopt;
  return Rational(yp * p.b + yq * q.b + yr * r.b);
}

// The float filter: the ends of P ∩ (plane_p ∩ plane_q) in doubles, each with
// the planes that make it. It only chooses which exact checks to run.
struct FloatEnd {
  std::array<double, 3> x;
  std::size_t p, q, r;
};

std::vector<FloatEnd> float_ends(const std::vector<Plane>& planes) {
  const std::size_t m = planes.size();
  std::vector<std::array<double, 4>> f(m);
  for (std::size_t k = 0; k < m; ++k) {
    // Scaled to a largest normal component of 1 (the primitive normals can
    // have hundreds of digits: their products would overflow).
    f[k] = {planes[k].a[0].get_d(), planes[k].a[1].get_d(), planes[k].a[2].get_d(),
            planes[k].b.get_d()};
    const double top = std::max({std::fabs(f[k][0]), std::fabs(f[k][1]), std::fabs(f[k][2])});
    if (top > 0)
      for (double& x : f[k]) x /= top;
  }
  auto dot = [](const double* a, const double* b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  std::vector<FloatEnd> out;
  for (std::size_t p = 0; p < m; ++p)
    for (std::size_t q = p + 1; q < m; ++q) {
      const double* ap = f[p].data();
      const double* aq = f[q].data();
      const double d[3] = {ap[1] * aq[2] - ap[2] * aq[1], ap[2] * aq[0] - ap[0] * aq[2],
                           ap[0] * aq[1] - ap[1] * aq[0]};
      const double det = dot(d, d);
      if (!(det > 1e-24 * dot(ap, ap) * dot(aq, aq))) continue;
      const double u[3] = {aq[1] * d[2] - aq[2] * d[1], aq[2] * d[0] - aq[0] * d[2],
                           aq[0] * d[1] - aq[1] * d[0]};
      const double v[3] = {d[1] * ap[2] - d[2] * ap[1], d[2] * ap[0] - d[0] * ap[2],
                           d[0] * ap[1] - d[1] * ap[0]};
      double x0[3];
      for (int i = 0; i < 3; ++i) x0[i] = (f[p][3] * u[i] + f[q][3] * v[i]) / det;
      double lo = -HUGE_VAL, hi = HUGE_VAL;
      std::size_t rlo = m, rhi = m;
      const double tiny = 1e-12 * std::sqrt(det);
      bool parallel_out = false;
      for (std::size_t r = 0; r < m && !parallel_out; ++r) {
        if (r == p || r == q) continue;
        const double c = dot(f[r].data(), d), e = f[r][3] - dot(f[r].data(), x0);
        if (std::fabs(c) <= tiny) {
          parallel_out = e < -1e-12;  // the line misses the half-space
        } else if (c > 0 && e / c < hi) {
          hi = e / c;
          rhi = r;
        } else if (c < 0 && e / c > lo) {
          lo = e / c;
          rlo = r;
        }
      }
      if (parallel_out || rlo == m || rhi == m || lo > hi) continue;
      for (const auto& [s, r] : {std::pair{lo, rlo}, std::pair{hi, rhi}})
        out.push_back({{x0[0] + s * d[0], x0[1] + s * d[1], x0[2] + s * d[2]}, p, q, r});
    }
  return out;
}

// Unit vectors of the (f_x, f_y) plane at rational rotations near 2 pi k / n,
// and the smallest cosine of the angle between consecutive ones.
struct DiscDirections {
  std::vector<Vec3> c;
  Rational min_cos;
};

DiscDirections disc_directions(int n) {
  DiscDirections out;
  for (int k = 0; k < n; ++k) {
    Turn t;
    if (2 * k == n)
      t = Turn{Rational(1), Rational(0)};
    else
      t = Turn::from_t(Rational(std::tan(M_PI * k / n)));
    const Point2 d = t.direction();
    const Rational norm = t.u * t.u + t.w * t.w;
    out.c.push_back({d.x / norm, d.y / norm, Rational(0)});
  }
  out.min_cos = 1;
  for (std::size_t k = 0; k < out.c.size(); ++k) {
    const Rational cs = dot3(out.c[k], out.c[(k + 1) % out.c.size()]);
    if (cs < out.min_cos) out.min_cos = cs;
  }
  return out;
}

const DiscDirections& disc32() {
  static const DiscDirections d = disc_directions(32);
  return d;
}

// The exact enumeration: the ends of every segment P ∩ (plane_p ∩ plane_q).
void enumerate_ends(const Task& task, const std::vector<Plane>& planes, ForceOverlap& out) {
  const std::size_t m = planes.size();
  for (std::size_t p = 0; p < m; ++p)
    for (std::size_t q = p + 1; q < m; ++q) {
      const Vec3 d = cross3(planes[p].a, planes[q].a);
      if (is_zero(d)) continue;
      // The point of the line with d . x = 0 (Cramer: det = |d|^2).
      const Rational det = dot3(d, d);
      const Vec3 u = cross3(planes[q].a, d), v = cross3(d, planes[p].a);
      Vec3 x0;
      for (std::size_t i = 0; i < 3; ++i) x0[i] = (planes[p].b * u[i] + planes[q].b * v[i]) / det;
      std::optional<Rational> lo, hi;
      bool empty = false;
      for (std::size_t r = 0; r < m && !empty; ++r) {
        if (r == p || r == q) continue;
        const Rational c = dot3(planes[r].a, d);
        const Rational e = planes[r].b - dot3(planes[r].a, x0);
        if (sgn(c) == 0) {
          empty = sgn(e) < 0;
        } else if (sgn(c) > 0) {
          const Rational s = e / c;
          if (!hi || s < *hi) hi = s;
        } else {
          const Rational s = e / c;
          if (!lo || s > *lo) lo = s;
        }
        if (lo && hi && *lo > *hi) empty = true;
      }
      ++out.segments;
      if (empty || !lo || !hi) continue;  // (P is bounded: both ends exist)
      for (const Rational* s : {&*lo, &*hi}) {
        const Vec3 x = add_scaled(x0, *s, d);
        if (significant(task, x)) {
          out.confusable = true;
          out.witness = x;
          return;
        }
      }
    }
}

}  // namespace

// STATES.md S16, force test: P = DG_a ∩ DG_b (5.9 before the threshold; the
// offsets sum |a_i| eps_i >= 0, so 0 is in P).
namespace {

ForceOverlap overlap(const Task& task, const ForceDomain& a, const ForceDomain& b,
                     const Cone* reaction_a, const Cone* reaction_b) {
  ForceOverlap out;
  std::map<Vec3, Rational> tightest;  // one plane per (primitive) normal
  for (const ForceDomain* d : {&a, &b})
    for (const ForceDomain::HalfSpace& h : d->halfspaces) {
      auto it = tightest.find(h.normal);
      if (it == tightest.end())
        tightest.emplace(h.normal, h.offset);
      else if (h.offset < it->second)
        it->second = h.offset;
    }
  std::vector<Plane> planes;
  for (const auto& [n, off] : tightest) planes.push_back({n, off});
  // The box Ug(0) is in both (0 is in both DGr): a significant corner or
  // axis point of it is a witness at once (thresholds below the box, S15's
  // warning).
  {
    const ForceUncertainty u = force_uncertainty(task);
    const Vec3 e{u.eps_fx, u.eps_fy, u.eps_ftau};
    for (int k = 0; k < 27; ++k) {
      const Vec3 g{e[0] * (k % 3 - 1), e[1] * (k / 3 % 3 - 1), e[2] * (k / 9 - 1)};
      if (significant(task, g) && a.contains(g) && b.contains(g)) {
        out.confusable = true;
        out.witness = g;
        out.path = ForceOverlap::Path::Box;
        return out;
      }
    }
  }
  // The recession cone {d : a . d <= 0} (from the negated normals), which is
  // DGr_a ∩ DGr_b (the H-representation is exactly DGr ⊕ Ug(0)): P is
  // unbounded iff it is not {0}, and then t d is in P for every t >= 0 and
  // leaves the bounded Cyl.
  Cone recession;
  if (reaction_a && reaction_b) {
    // A generator of one in the other is a common direction (cheap); else
    // the intersection.
    std::optional<Vec3> common;
    for (const auto& [c, other] :
         {std::pair{reaction_a, reaction_b}, std::pair{reaction_b, reaction_a}})
      for (const Vec3& g : c->generators())
        if (!common && other->contains(g)) common = g;
    if (common)
      recession = Cone::from_generators({*common});
    else
      recession = intersection(*reaction_a, *reaction_b);
  } else {
    std::vector<Vec3> inward;
    for (const Plane& pl : planes) inward.push_back(negate3(pl.a));
    recession = Cone::from_normals(inward);
  }
  if (!recession.is_zero()) {
    // Scaled to a largest component of 1/1024, then doubled.
    Vec3 g = recession.interior_direction();
    Rational top = 0;
    for (const Rational& c : g) top = std::max(top, Rational(abs(c)));
    for (Rational& c : g) c /= top * 1024;
    while (!significant(task, g))
      for (Rational& c : g) c *= 2;
    out.confusable = out.unbounded = true;
    out.witness = g;
    out.path = ForceOverlap::Path::Unbounded;
    return out;
  }
  // Bounded with every offset 0 (no sensor error): P is the cone {0}.
  if (std::all_of(planes.begin(), planes.end(), [](const Plane& pl) { return sgn(pl.b) == 0; })) {
    out.path = ForceOverlap::Path::Box;
    if (significant(task, Vec3{0, 0, 0})) {
      out.confusable = true;
      out.witness = Vec3{0, 0, 0};
    }
    return out;
  }
  // Bounded: P = conv(vertices), and Cyl is convex. The float filter picks
  // the checks: a clearly significant end is solved exactly from its planes
  // (a witness once checked); otherwise duality bounds P's supports along
  // +-tau and 32 directions of the (f_x, f_y) plane inside Cyl (the 32-gon of
  // supports h <= H_f cos(theta / 2) lies in the disc: h^2 <= H_f^2 (1 + cos
  // theta) / 2). When neither settles it, the exact enumeration does.
  const Rational& hf = task.uncertainty.force_threshold[0];
  const Rational htau = task.uncertainty.force_threshold[1] / task.rho;
  if (sgn(hf) > 0 && sgn(htau) > 0 && planes.size() >= 3) {
    const std::vector<FloatEnd> ends = float_ends(planes);
    const double hf2 = Rational(hf * hf).get_d(), ht = htau.get_d();
    const FloatEnd* best = nullptr;
    double best_score = 0;
    for (const FloatEnd& e : ends) {
      const double score =
          std::max((e.x[0] * e.x[0] + e.x[1] * e.x[1]) / hf2, std::fabs(e.x[2]) / ht);
      if (score > best_score) {
        best_score = score;
        best = &e;
      }
    }
    if (best && best_score > 1 + 1e-9) {
      const auto v = vertex_of(planes[best->p], planes[best->q], planes[best->r]);
      if (v && a.contains(*v) && b.contains(*v) && significant(task, *v)) {
        out.confusable = true;
        out.witness = *v;
        out.path = ForceOverlap::Path::FloatVertex;
        return out;
      }
    } else if (!ends.empty()) {
      // At a vertex where more than three planes meet (the box's corners),
      // c is in the cone of some three of the tight normals: each triple of
      // the planes tight at the exact point is tried.
      std::map<std::size_t, std::vector<std::size_t>> tight_at;
      auto bound = [&](const Vec3& c) -> std::optional<Rational> {
        std::size_t arg = 0;
        double top = -HUGE_VAL;
        const double cd[3] = {c[0].get_d(), c[1].get_d(), c[2].get_d()};
        for (std::size_t n = 0; n < ends.size(); ++n) {
          const double val = cd[0] * ends[n].x[0] + cd[1] * ends[n].x[1] + cd[2] * ends[n].x[2];
          if (val > top) {
            top = val;
            arg = n;
          }
        }
        const FloatEnd& e = ends[arg];
        if (auto h = dual_bound(planes[e.p], planes[e.q], planes[e.r], c)) return h;
        auto it = tight_at.find(arg);
        if (it == tight_at.end()) {
          std::vector<std::size_t> tight;
          if (const auto v = vertex_of(planes[e.p], planes[e.q], planes[e.r]))
            for (std::size_t k = 0; k < planes.size(); ++k)
              if (dot3(planes[k].a, *v) == planes[k].b) tight.push_back(k);
          it = tight_at.emplace(arg, std::move(tight)).first;
        }
        const auto& t = it->second;
        for (std::size_t x = 0; x < t.size(); ++x)
          for (std::size_t y = x + 1; y < t.size(); ++y)
            for (std::size_t z = y + 1; z < t.size(); ++z)
              if (auto h = dual_bound(planes[t[x]], planes[t[y]], planes[t[z]], c)) return h;
        return std::nullopt;
      };
      bool inside = true;
      for (const Vec3& c : {Vec3{0, 0, 1}, Vec3{0, 0, -1}}) {
        const auto h = bound(c);
        inside = inside && h && *h <= htau;
      }
      const DiscDirections& disc = disc32();
      const Rational limit = hf * hf * (1 + disc.min_cos) / 2;
      for (std::size_t k = 0; k < disc.c.size() && inside; ++k) {
        const auto h = bound(disc.c[k]);
        inside = h && (*h) * (*h) <= limit;  // h >= 0: 0 is in P
      }
      if (inside) {
        out.path = ForceOverlap::Path::DualBound;
        return out;
      }
    }
  }
  out.path = ForceOverlap::Path::Enumeration;
  enumerate_ends(task, planes, out);
  return out;
}

// x rounded to the nearest multiple of 1 / den.
Rational rounded(const Rational& x, const Integer& den) {
  Rational y = x * den + Rational(1, 2);
  Integer f;
  mpz_fdiv_q(f.get_mpz_t(), y.get_num_mpz_t(), y.get_den_mpz_t());
  Rational out(f, den);
  out.canonicalize();
  return out;
}

}  // namespace

ForceOverlap force_overlap(const Task& task, const ForceDomain& a, const ForceDomain& b,
                           const Cone* reaction_a, const Cone* reaction_b) {
  ForceOverlap out = overlap(task, a, b, reaction_a, reaction_b);
  // A short witness where one near it is still in both and significant
  // (the exact sets have the box's room about the cones' directions).
  if (out.witness)
    for (const long den : {10L, 100L, 1000L, 1000000L}) {
      Vec3 g;
      for (std::size_t i = 0; i < 3; ++i) g[i] = rounded((*out.witness)[i], Integer(den));
      if (a.contains(g) && b.contains(g) && significant(task, g)) {
        out.witness = g;
        break;
      }
    }
  return out;
}

namespace {

using states_detail::EnvelopeRegions;

class Finder {
 public:
  explicit Finder(const StateModel& s)
      : s_(s), model_(s.model()), regions_(model_, s.cu(), s.topology().sweep.cells.size()) {
    for (const ObservableState& o : s.states()) {
      widened_.emplace_back();
      for (const ReactionPiece& rp : o.reaction)
        widened_.back().push_back(widened(rp.piece.range, s.observation_tau()));
    }
  }

  ConfusablePair pair(int i, int j, ConfusableStats& stats);
  long regions_built() const { return regions_.built(); }

 private:
  bool certified(int i, int j, const Rational& x, const Rational& y, const Orientation& phi) const {
    return s_.config_observable(i, x, y, phi) && s_.config_observable(j, x, y, phi);
  }

  // A certified configuration at observed rotation t (the n-th candidate of
  // cell c): the interior point of the cell's intersection, or of the
  // intersection of the cuts at t.
  std::optional<ConfigWitness> witness_at(int i, int j, const std::vector<int>& contacts,
                                          const std::optional<Point2>& cell_point, const Turn& t,
                                          std::size_t c, std::size_t n) {
    const auto p =
        regions_.witness_at(contacts, cell_point, t, c, n,
                            [&](const Rational& x, const Rational& y, const Orientation& phi) {
                              return certified(i, j, x, y, phi);
                            });
    if (!p) return std::nullopt;
    return ConfigWitness{p->x, p->y, states_detail::orientation_of(t), static_cast<int>(c)};
  }

  const StateModel& s_;
  const ContactModel& model_;
  EnvelopeRegions regions_;
  std::vector<std::vector<TurnRange>> widened_;  // [state][piece]: range widened by tau_r
};

ConfusablePair Finder::pair(int i, int j, ConfusableStats& stats) {
  ConfusablePair out;
  out.i = i;
  out.j = j;
  const Task& task = model_.task();
  const Rational& tau = s_.observation_tau();
  const ObservableState& a = s_.states()[static_cast<std::size_t>(i)];
  const ObservableState& b = s_.states()[static_cast<std::size_t>(j)];

  // force (L2872, S16): pieces seen from one observation window, each pair
  // tested once (on demand: the flag needs one confusable pair, the joint
  // flag only those its cells see).
  struct Overlap {
    std::size_t k, l;
    Vec3 g;
  };
  const auto& wa = widened_[static_cast<std::size_t>(i)];
  const auto& wb = widened_[static_cast<std::size_t>(j)];
  std::vector<std::pair<std::size_t, std::size_t>> seen;  // pieces seen from one window
  for (std::size_t k = 0; k < a.reaction.size(); ++k)
    for (std::size_t l = 0; l < b.reaction.size(); ++l)
      if (ranges_overlap(wa[k], wb[l])) seen.emplace_back(k, l);
  std::map<std::pair<std::size_t, std::size_t>, std::optional<Vec3>> tested;
  auto test = [&](std::size_t k, std::size_t l) -> const std::optional<Vec3>& {
    auto it = tested.find({k, l});
    if (it != tested.end()) return it->second;
    ++stats.piece_pairs;
    const ForceOverlap ov =
        force_overlap(task, a.force[k], b.force[l], &a.reaction[k].cone, &b.reaction[l].cone);
    ++stats.force_paths[static_cast<std::size_t>(ov.path)];
    return tested.emplace(std::pair{k, l}, ov.confusable ? ov.witness : std::nullopt).first->second;
  };
  // First the pairs whose reaction cones share a generator's direction (P
  // unbounded, decided at once), then the others.
  auto shares = [&](std::size_t k, std::size_t l) {
    const Cone& ca = a.reaction[k].cone;
    const Cone& cb = b.reaction[l].cone;
    return std::any_of(ca.generators().begin(), ca.generators().end(),
                       [&](const Vec3& g) { return cb.contains(g); }) ||
           std::any_of(cb.generators().begin(), cb.generators().end(),
                       [&](const Vec3& g) { return ca.contains(g); });
  };
  for (int round = 0; round < 2 && !out.force; ++round)
    for (const auto& [k, l] : seen) {
      if (round == 0 && !shares(k, l)) continue;
      if (const auto& g = test(k, l)) {
        out.force = true;
        out.force_witness = ForceWitness{*g, static_cast<int>(k), static_cast<int>(l)};
        break;
      }
    }

  // config (L2868, L2870, S14, S16): per topology cell, the intersection of
  // the CU cell regions of both contact sets.
  std::vector<int> contacts = a.contacts;
  contacts.insert(contacts.end(), b.contacts.begin(), b.contacts.end());
  std::sort(contacts.begin(), contacts.end());
  contacts.erase(std::unique(contacts.begin(), contacts.end()), contacts.end());
  // At most this many candidate rotations are tried for witnesses per pair
  // (the flags stay outer answers without them).
  int budget = 9;
  for (std::size_t c = 0; c < regions_.cells(); ++c) {
    if (out.config_witness && (out.joint_config || !out.force)) break;
    bool all = true;
    for (int h : contacts) all = all && regions_.has_cell(static_cast<std::size_t>(h), c);
    if (!all) continue;
    ++stats.cells;
    std::vector<const EnvelopeRegions::Region*> regions;
    for (int h : contacts) regions.push_back(&regions_.region(static_cast<std::size_t>(h), c));
    bool boxes = true;
    for (std::size_t p = 0; p < regions.size() && boxes; ++p)
      for (std::size_t q = p + 1; q < regions.size() && boxes; ++q)
        boxes = regions[p]->box && regions[q]->box &&
                states_detail::boxes_meet(*regions[p]->box, *regions[q]->box);
    if (!boxes || !regions.front()->box) continue;
    ++stats.cells_after_bbox;
    CellRegion meet = regions.front()->region;
    for (std::size_t p = 1; p < regions.size() && !meet.is_empty(); ++p)
      meet = intersection(meet, regions[p]->region);
    if (meet.is_empty()) continue;
    ++stats.cells_nonempty;
    out.config = true;
    // The cell's observed orientations (the first contact's envelope cell).
    const EnvelopeCell& ec = regions_.envelope_cell(static_cast<std::size_t>(contacts.front()), c);
    const TurnRange cell_range{ec.lo, ec.hi, false};
    std::vector<Overlap> here;  // force-confusable pieces this cell can see
    if (out.force)
      for (const auto& [k, l] : seen)
        if (ranges_overlap(cell_range, wa[k]) && ranges_overlap(cell_range, wb[l]))
          if (const auto& g = test(k, l)) here.push_back({k, l, *g});
    if (!here.empty()) out.joint = true;
    if (out.config_witness && (here.empty() || out.joint_config)) continue;
    const std::optional<Point2> point = meet.interior_point();
    const std::vector<Turn>& cand = regions_.candidates(c, ec.lo, ec.hi);
    for (std::size_t n = 0; n < cand.size(); ++n) {
      if ((out.config_witness && out.joint_config) || budget == 0) break;
      --budget;
      const auto w = witness_at(i, j, contacts, point, cand[n], c, n);
      if (!w) continue;
      if (!out.config_witness) out.config_witness = w;
      if (out.joint_config) continue;
      // The observation window at the witness's orientation sees both pieces
      // (whose DGs hold the significant o.g).
      const Turn at = Turn::of(w->phi);
      const TurnRange window{at.turned(-tau), at.turned(tau), false};
      for (const Overlap& o : here) {
        if (ranges_overlap(window, a.reaction[o.k].piece.range) &&
            ranges_overlap(window, b.reaction[o.l].piece.range) && significant(task, o.g)) {
          out.joint_config = w;
          out.joint_force = ForceWitness{o.g, static_cast<int>(o.k), static_cast<int>(o.l)};
          break;
        }
      }
    }
  }
  if (out.config && !out.config_witness) ++stats.config_unwitnessed;
  if (out.joint && !out.joint_config) ++stats.joint_unwitnessed;
  return out;
}

}  // namespace

Confusable confusable_states(const StateModel& states) {
  Confusable out;
  Finder finder(states);
  const int n = static_cast<int>(states.states().size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      ++out.stats.pairs;
      ConfusablePair p = finder.pair(i, j, out.stats);
      if (p.config || p.force || p.joint) out.pairs.push_back(std::move(p));
    }
  out.stats.regions = finder.regions_built();
  return out;
}

}  // namespace fineplan
