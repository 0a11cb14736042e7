#include "states/cone.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <sstream>

namespace fineplan {
namespace {

// Up to this many generators the enumeration runs on all of them at once.
constexpr std::size_t kDirectLimit = 12;

bool is_zero3(const Vec3& v) {
  return sgn(v[0]) == 0 && sgn(v[1]) == 0 && sgn(v[2]) == 0;
}

// Primitive, nonzero, without repeats (in first-seen order).
std::vector<Vec3> canonical(const std::vector<Vec3>& in) {
  std::vector<Vec3> out;
  for (const Vec3& v : in) {
    if (is_zero3(v)) continue;
    Vec3 p = primitive(v);
    if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(std::move(p));
  }
  return out;
}

bool has(const std::vector<Vec3>& set, const Vec3& v) {
  return std::find(set.begin(), set.end(), v) != set.end();
}

void add(std::vector<Vec3>& set, const Vec3& v) {
  if (is_zero3(v)) return;
  Vec3 p = primitive(v);
  if (!has(set, p)) set.push_back(std::move(p));
}

// Two independent vectors orthogonal to the nonzero v.
std::array<Vec3, 2> orthogonal_basis(const Vec3& v) {
  const Vec3 e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Vec3 u;
  for (const Vec3& k : e) {
    u = cross3(v, k);
    if (!is_zero3(u)) break;
  }
  return {u, cross3(v, u)};
}

// Every vector of `set` has a nonnegative product with c.
bool all_on_side(const std::vector<Vec3>& set, const Vec3& c) {
  return std::all_of(set.begin(), set.end(), [&](const Vec3& g) { return sgn(dot3(g, c)) >= 0; });
}

// The first nonzero cross product of two of the vectors (rank >= 2).
Vec3 some_cross(const std::vector<Vec3>& set) {
  for (std::size_t i = 0; i < set.size(); ++i)
    for (std::size_t j = i + 1; j < set.size(); ++j) {
      Vec3 c = cross3(set[i], set[j]);
      if (!is_zero3(c)) return c;
    }
  return {};
}

// The dual enumeration, written once: from the vectors `in` (generators or
// normals) of a cone K, the vectors of its dual description (normals or
// generators): rank 0: +-e_i; rank 1: the line's or ray's +-orthogonal basis
// (and the ray itself); rank 2: +-the plane's normal and the in-plane
// boundary candidates; rank 3: the +-cross products with every vector of `in`
// on their side. For generators in, the result is the facet normals of
// cone(in); for normals in, the extreme rays and lineality of {x : a.x >= 0}.
// The two are the same enumeration because the cases are self-dual in R^3.
std::vector<Vec3> dual_vectors(const std::vector<Vec3>& in) {
  std::vector<Vec3> out;
  const int r = rank3(in);
  if (r == 0) {
    for (int i = 0; i < 3; ++i) {
      Vec3 e{0, 0, 0};
      e[static_cast<std::size_t>(i)] = 1;
      add(out, e);
      add(out, negate3(e));
    }
    return out;
  }
  if (r == 1) {
    const Vec3& g = in.front();
    auto [u, v] = orthogonal_basis(g);
    for (const Vec3& b : {u, v}) {
      add(out, b);
      add(out, negate3(b));
    }
    if (!has(in, primitive(negate3(g)))) add(out, g);
    return out;
  }
  if (r == 2) {
    const Vec3 p = some_cross(in);
    add(out, p);
    add(out, negate3(p));
    for (const Vec3& g : in) {
      const Vec3 c = cross3(p, g);
      for (const Vec3& cand : {c, negate3(c)})
        if (all_on_side(in, cand)) add(out, cand);
    }
    return out;
  }
  for (std::size_t i = 0; i < in.size(); ++i)
    for (std::size_t j = i + 1; j < in.size(); ++j) {
      const Vec3 c = cross3(in[i], in[j]);
      if (is_zero3(c)) continue;
      for (const Vec3& cand : {c, negate3(c)})
        if (all_on_side(in, cand)) add(out, cand);
    }
  return out;
}

}  // namespace

Vec3 primitive(const Vec3& v) {
  if (is_zero3(v)) return v;
  mpz_class den = 1, num = 0;
  for (const Rational& q : v) mpz_lcm(den.get_mpz_t(), den.get_mpz_t(), q.get_den_mpz_t());
  Vec3 out;
  for (std::size_t i = 0; i < 3; ++i) {
    out[i] = v[i] * den;
    mpz_gcd(num.get_mpz_t(), num.get_mpz_t(), out[i].get_num_mpz_t());
  }
  for (Rational& q : out) q /= num;
  return out;
}

Vec3 cross3(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Rational dot3(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vec3 negate3(const Vec3& v) {
  return {-v[0], -v[1], -v[2]};
}

int rank3(const std::vector<Vec3>& vectors) {
  std::vector<Vec3> rows;
  for (const Vec3& v : vectors)
    if (!is_zero3(v)) rows.push_back(v);
  if (rows.empty()) return 0;
  const Vec3& first = rows.front();
  bool two = false;
  Vec3 plane;
  for (const Vec3& v : rows) {
    const Vec3 c = cross3(first, v);
    if (is_zero3(c)) continue;
    if (!two) {
      plane = c;
      two = true;
    } else if (sgn(dot3(plane, v)) != 0) {
      return 3;
    }
  }
  if (!two) return 1;
  for (const Vec3& v : rows)
    if (sgn(dot3(plane, v)) != 0) return 3;
  return 2;
}

std::string to_string(const Vec3& v) {
  std::ostringstream s;
  s << '[' << to_string(v[0]) << ", " << to_string(v[1]) << ", " << to_string(v[2]) << ']';
  return s.str();
}

Cone::Cone() : normals_(dual_vectors({})) {}

Cone Cone::direct(const std::vector<Vec3>& g) {
  Cone out;
  out.normals_ = dual_vectors(g);
  out.generators_ = dual_vectors(out.normals_);
  out.dimension_ = rank3(g);
  out.lineality_ = 3 - rank3(out.normals_);
  return out;
}

std::optional<Cone> Cone::pointed_hull(const std::vector<Vec3>& g) {
  // A direction c with c . g > 0 for every generator: the sum of the
  // generators scaled to unit l1 norm, in doubles, rounded to small integers
  // (a guess, checked exactly below; an exact sum would carry the product of
  // every generator's scale).
  std::array<double, 3> cd{0, 0, 0};
  for (const Vec3& v : g) {
    const std::array<double, 3> d{v[0].get_d(), v[1].get_d(), v[2].get_d()};
    const double l1 = std::abs(d[0]) + std::abs(d[1]) + std::abs(d[2]);
    if (!(l1 > 0) || !std::isfinite(l1)) return std::nullopt;
    for (std::size_t i = 0; i < 3; ++i) cd[i] += d[i] / l1;
  }
  const double top = std::max({std::abs(cd[0]), std::abs(cd[1]), std::abs(cd[2])});
  if (!(top > 0)) return std::nullopt;
  Vec3 c;
  for (std::size_t i = 0; i < 3; ++i)
    c[i] = Rational(static_cast<long>(std::lround(cd[i] / top * (1 << 20))));
  std::vector<Rational> h;  // c . g
  h.reserve(g.size());
  for (const Vec3& v : g) {
    h.push_back(dot3(c, v));
    if (sgn(h.back()) <= 0) return std::nullopt;
  }
  // The central projection onto the plane c . x = 1, in a basis (u, w) of
  // c's orthogonal plane, and its convex hull (Andrew's monotone chain;
  // collinear points are dropped). Without a division: a point is
  // (u . g, w . g) / (c . g) with c . g > 0, so coordinates compare by cross
  // multiplication, and the orientation of three projected points is s0 times
  // the sign of det[g_o, g_a, g_b] (s0 the orientation of the basis about c).
  auto [u, w] = orthogonal_basis(c);
  const int s0 = sgn(dot3(cross3(u, w), c));
  struct P {
    Rational x, y, h;
    std::size_t i;
  };
  std::vector<P> pts;
  pts.reserve(g.size());
  for (std::size_t i = 0; i < g.size(); ++i)
    pts.push_back({dot3(u, g[i]), dot3(w, g[i]), std::move(h[i]), i});
  std::sort(pts.begin(), pts.end(), [](const P& a, const P& b) {
    const int cx = cmp(a.x * b.h, b.x * a.h);
    return cx < 0 || (cx == 0 && a.y * b.h < b.y * a.h);
  });
  auto turn = [&](const P& o, const P& a, const P& b) {
    return s0 * sgn(dot3(g[o.i], cross3(g[a.i], g[b.i])));
  };
  std::vector<P> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = hull.size();
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const P& p = pass == 0 ? pts[k] : pts[pts.size() - 1 - k];
      while (hull.size() >= start + 2 && turn(hull[hull.size() - 2], hull.back(), p) <= 0)
        hull.pop_back();
      hull.push_back(p);
    }
    hull.pop_back();  // the last point starts the other chain
  }
  if (hull.size() < 3) {
    std::vector<Vec3> ends;
    for (const P& p : hull) ends.push_back(g[p.i]);
    if (ends.empty()) ends.push_back(g.front());
    return direct(ends);
  }
  Cone out;
  out.normals_.clear();  // {0}'s
  for (const P& p : hull) out.generators_.push_back(g[p.i]);
  const std::size_t n = out.generators_.size();
  for (std::size_t k = 0; k < n; ++k) {
    Vec3 a = primitive(cross3(out.generators_[k], out.generators_[(k + 1) % n]));
    if (sgn(dot3(a, out.generators_[(k + 2) % n])) < 0) a = negate3(a);
    out.normals_.push_back(std::move(a));
  }
  out.dimension_ = 3;
  out.lineality_ = 0;
  return out;
}

Cone Cone::from_generators(const std::vector<Vec3>& generators) {
  const std::vector<Vec3> g = canonical(generators);
  // More than three generators of a pointed cone: the 2D hull of their
  // central projection (O(k log k)).
  if (g.size() > 3)
    if (auto hull = pointed_hull(g)) return std::move(*hull);
  if (g.size() <= kDirectLimit) return direct(g);
  // Otherwise incrementally: a generator inside the cone so far changes
  // nothing; one outside makes the cone of the extreme rays so far and itself
  // (O(k r^3), r the number of extreme rays, against O(k^3)).
  Cone cur = direct({g.begin(), g.begin() + static_cast<std::ptrdiff_t>(kDirectLimit)});
  for (std::size_t i = kDirectLimit; i < g.size(); ++i) {
    if (cur.contains(g[i])) continue;
    std::vector<Vec3> next = cur.generators();
    next.push_back(g[i]);
    cur = direct(next);
  }
  return cur;
}

Cone Cone::from_normals(const std::vector<Vec3>& normals) {
  const std::vector<Vec3> a = canonical(normals);
  Cone out;
  // {x : a.x >= 0} for the generators of the dual, then its facets.
  out.generators_ = a.empty() ? dual_vectors({}) : dual_vectors(a);
  if (rank3(a) == 3 && out.generators_.empty()) return Cone();
  out.normals_ = dual_vectors(out.generators_);
  out.dimension_ = rank3(out.generators_);
  out.lineality_ = 3 - rank3(out.normals_);
  return out;
}

Cone Cone::whole_space() {
  return from_normals({});
}

bool Cone::contains(const Vec3& x) const {
  return all_on_side(normals_, x);
}

bool Cone::contains_in_relative_interior(const Vec3& x) const {
  for (const Vec3& a : normals_) {
    const int s = sgn(dot3(a, x));
    if (s < 0) return false;
    if (s == 0 && !has(normals_, primitive(negate3(a)))) return false;
  }
  return true;
}

Vec3 Cone::interior_direction() const {
  Vec3 sum{0, 0, 0};
  for (const Vec3& g : generators_)
    for (std::size_t i = 0; i < 3; ++i) sum[i] += g[i];
  if (is_zero3(sum) && !generators_.empty()) return generators_.front();
  return sum;
}

Cone intersection(const Cone& a, const Cone& b) {
  std::vector<Vec3> n = a.normals_;
  n.insert(n.end(), b.normals_.begin(), b.normals_.end());
  return Cone::from_normals(n);
}

Cone positive_hull(const Cone& a, const Cone& b) {
  std::vector<Vec3> g = a.generators_;
  g.insert(g.end(), b.generators_.begin(), b.generators_.end());
  return Cone::from_generators(g);
}

bool operator==(const Cone& a, const Cone& b) {
  return std::all_of(a.generators_.begin(), a.generators_.end(),
                     [&](const Vec3& g) { return b.contains(g); }) &&
         std::all_of(b.generators_.begin(), b.generators_.end(),
                     [&](const Vec3& g) { return a.contains(g); });
}

}  // namespace fineplan
