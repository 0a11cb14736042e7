#include "planner/motion_cone.h"

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

namespace fineplan {
namespace {

using Index = std::size_t;

// More sums of normal vertices than this: the contacts are tried one by one.
constexpr std::size_t kMaxSums = 4096;

std::vector<Vec3> corners(const std::array<std::array<Rational, 2>, 3>& box) {
  std::vector<Vec3> out;
  for (int m = 0; m < 8; ++m)
    out.push_back({box[0][m & 1], box[1][(m >> 1) & 1], box[2][(m >> 2) & 1]});
  return out;
}

Vec3 scaled(const Vec3& v, const Rational& k) {
  return {v[0] * k, v[1] * k, v[2] * k};
}

Vec3 plus(const Vec3& a, const Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}

const Vec3 kZero{Rational(0), Rational(0), Rational(0)};

// l with <l, g> > 0 on every vector of `all`: the sum of the contacts'
// normal generators (the C-surfaces' normal, so that the scaled reactions
// are of one size and Lambda is tight), else the sum of the reaction cone's
// facet normals, else the sum of its generators.
std::optional<Vec3> positive_functional(const Cone& reaction,
                                        const std::vector<std::vector<Vec3>>& normals,
                                        const std::vector<Vec3>& all) {
  auto sum = [](const std::vector<Vec3>& vs) {
    return std::accumulate(vs.begin(), vs.end(), kZero, plus);
  };
  std::vector<Vec3> every_normal;
  for (const std::vector<Vec3>& n : normals)
    every_normal.insert(every_normal.end(), n.begin(), n.end());
  for (const Vec3& l : {sum(every_normal), sum(reaction.normals()), reaction.interior_direction()})
    if (std::all_of(all.begin(), all.end(), [&](const Vec3& g) { return sgn(dot3(l, g)) > 0; }))
      return l;
  return std::nullopt;
}

// Each vector scaled to <l, .> = 1.
std::vector<Vec3> normalized(const std::vector<Vec3>& vs, const Vec3& l) {
  std::vector<Vec3> out;
  for (const Vec3& v : vs) out.push_back(scaled(v, Rational(1) / dot3(l, v)));
  return out;
}

// The vertices' sums, one vertex of each set of `sets` (the vertices of the
// Minkowski sum are among them).
std::vector<Vec3> sums(const std::vector<std::vector<Vec3>>& sets) {
  std::vector<Vec3> out{kZero};
  for (const std::vector<Vec3>& set : sets) {
    std::vector<Vec3> next;
    for (const Vec3& a : out)
      for (const Vec3& b : set) next.push_back(plus(a, b));
    out = std::move(next);
  }
  return out;
}

// Lambda for the normal sums `nbar`, or nullopt when min <nbar, g^> <= 0.
std::optional<Rational> lambda_for(const std::vector<Vec3>& nbar, const std::vector<Vec3>& g,
                                   const std::vector<Vec3>& vc) {
  std::optional<Rational> least, most;
  for (const Vec3& n : nbar) {
    for (const Vec3& h : g) {
      const Rational d = dot3(n, h);
      if (!least || d < *least) least = d;
    }
    for (const Vec3& v : vc) {
      const Rational d = -dot3(n, v);
      if (!most || d > *most) most = d;
    }
  }
  if (!least || sgn(*least) <= 0) return std::nullopt;
  return sgn(*most) > 0 ? Rational(*most / *least) : Rational(0);
}

}  // namespace

std::optional<Cone> motion_cone(const OperatorPiece& piece, const VelocityBox& v) {
  const Cone& reaction = piece.reaction;
  if (reaction.is_zero() || !reaction.pointed()) return std::nullopt;
  std::vector<std::vector<Vec3>> normals;
  std::vector<Vec3> all = reaction.generators();
  for (const std::optional<Cone>& n : piece.normals) {
    if (!n || n->is_zero()) return std::nullopt;
    normals.push_back(n->generators());
    all.insert(all.end(), n->generators().begin(), n->generators().end());
  }
  const std::optional<Vec3> l = positive_functional(reaction, normals, all);
  if (!l) return std::nullopt;
  const std::vector<Vec3> g = normalized(reaction.generators(), *l);
  for (std::vector<Vec3>& n : normals) n = normalized(n, *l);
  const std::vector<Vec3> vc = corners(v);
  // Every tangency holds on its own, so any subset of the contacts bounds
  // the sum: all of them first, then each alone.
  std::size_t count = 1;
  for (const std::vector<Vec3>& n : normals) count = std::min(kMaxSums + 1, count * n.size());
  std::optional<Rational> lambda;
  if (count <= kMaxSums) lambda = lambda_for(sums(normals), g, vc);
  for (Index k = 0; k < normals.size() && !lambda; ++k) lambda = lambda_for(normals[k], g, vc);
  if (!lambda) return std::nullopt;
  std::vector<Vec3> gens = vc;
  for (const Vec3& c : vc)
    for (const Vec3& h : g) gens.push_back(plus(c, scaled(h, *lambda)));
  return Cone::from_generators(gens);
}

std::optional<Cone> state_motion_cone(const OperatorModel& ops, int state, const VelocityBox& v) {
  std::optional<Cone> out;
  for (const OperatorPiece& piece : ops.state(state).pieces) {
    const std::optional<Cone> k = motion_cone(piece, v);
    if (!k) return std::nullopt;
    out = out ? positive_hull(*out, *k) : *k;
  }
  return out;
}

bool cone_reaches(const Cone& k, const ConfigBox& from, const ConfigBox& to) {
  std::array<std::array<Rational, 2>, 3> d;
  bool zero = true;
  for (Index i = 0; i < 3; ++i) {
    d[i] = {to.lo[i] - from.hi[i], to.hi[i] - from.lo[i]};
    zero = zero && sgn(d[i][0]) <= 0 && sgn(d[i][1]) >= 0;
  }
  if (zero) return true;
  return !intersection(k, Cone::from_generators(corners(d))).is_zero();
}

}  // namespace fineplan
