// The fixtures of STATES.md S1 (thesis 5.1, figs 5.1-5.4; tests/data/states/):
// a vertex v0 of a wedge near the apex of a triangular ridge, on one of the
// two contiguous edges l_a1 = ridge.e1, l_a2 = ridge.e2. The two single-contact
// states v0/ridge.e1 and v0/ridge.e2 get the confusable verdicts of S16
// (states/confusable.h):
//   adjacent_edges_force_separable (figs 5.1-5.2): config only;
//   adjacent_edges_torque_only (fig 5.3): config only, although the (f_x, f_y)
//     projections of the two DGs overlap at a significant force;
//   adjacent_edges_confusable (fig 5.4): config, force and joint.
// Checked independently of the library's H-representations and vertex
// enumeration: every witness again (the configuration with envelope_contains
// per contact, the force with CGAL's exact LP against the generators of both
// pieces' DGr and the box Ug(0), the threshold written out here); a force
// verdict "false" by LP bounds on DG_i ∩ DG_j (a box that lies inside the
// threshold cylinder), for every pair of pieces seen from one observation
// window; the (f_x, f_y) projections by the same LPs in two coordinates.
#include <CGAL/Gmpz.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "states/confusable.h"
#include "tests/support/names.h"

namespace fineplan {
namespace {

using Program = CGAL::Quadratic_program<CGAL::Gmpz>;

std::string states_path(const std::string& name) {
  return std::string(FINEPLAN_TEST_DATA) + "/states/" + name + ".yaml";
}

struct World {
  Task task;
  ContactModel model;
  Topology topo;
  StateModel states;
  Confusable confusable;
  explicit World(const std::string& name)
      : task(load_task(states_path(name))),
        model(task),
        topo(topology(model)),
        states(model, topo),
        confusable(confusable_states(states)) {}
};

const World& world(const std::string& name) {
  static std::map<std::string, std::unique_ptr<World>> cache;
  auto& w = cache[name];
  if (!w) w = std::make_unique<World>(name);
  return *w;
}

// The one primary state whose contact set is exactly {contact}; -1 if there
// is none or more than one.
int single_contact_state(const World& w, const std::string& contact) {
  int found = -1, count = 0;
  for (const PrimaryState& s : w.topo.states.states) {
    const auto names = testing_support::contact_names(w.model, s.contacts);
    if (names.size() == 1 && names[0] == contact) {
      found = s.id;
      ++count;
    }
  }
  return count == 1 ? found : -1;
}

// The pair (i, j) as reported (the pairs with no flag set are not listed).
ConfusablePair pair_of(const World& w, int i, int j) {
  if (i > j) std::swap(i, j);
  for (const ConfusablePair& p : w.confusable.pairs)
    if (p.i == i && p.j == j) return p;
  ConfusablePair none;
  none.i = i;
  none.j = j;
  return none;
}

// ---------------------------------------------------------------------------
// Exact LPs over the V-representation cone(gens) ⊕ box(eps), in the first
// `dim` coordinates (dim = 2 drops the torque: the (f_x, f_y) projection of
// the sum is the projection of the cone plus the box of (eps_fx, eps_fy)).

CGAL::Gmpz gmpz(const Integer& z) {
  return CGAL::Gmpz(z.get_mpz_t());
}

Integer lcm(const Integer& a, const Integer& b) {
  Integer out;
  mpz_lcm(out.get_mpz_t(), a.get_mpz_t(), b.get_mpz_t());
  return out;
}

Rational rational(const CGAL::Quotient<CGAL::Gmpz>& q) {
  Rational r(Integer(q.numerator().mpz()), Integer(q.denominator().mpz()));
  r.canonicalize();
  return r;
}

// Row i's scale: the lcm of the denominators of the generators' i-th
// coordinates, eps_i and the extra values.
Integer row_scale(const std::vector<std::vector<Vec3>>& cones, const Vec3& eps, std::size_t i,
                  const std::vector<Rational>& extra) {
  Integer d = eps[i].get_den();
  for (const auto& gens : cones)
    for (const Vec3& g : gens) d = lcm(d, g[i].get_den());
  for (const Rational& r : extra) d = lcm(d, r.get_den());
  return d;
}

// g (its first dim coordinates) in cone(gens) ⊕ box(eps): "G lambda + s = g,
// lambda >= 0, |s_i| <= eps_i", row i scaled to integers.
bool lp_in_sum(const std::vector<Vec3>& gens, const Vec3& eps, const Vec3& g, int dim) {
  Program lp(CGAL::EQUAL, true, 0, false, 0);
  const int n = static_cast<int>(gens.size());
  for (int i = 0; i < dim; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const Integer d = row_scale({gens}, eps, ui, {g[ui]});
    for (int j = 0; j < n; ++j) {
      const Rational v = gens[static_cast<std::size_t>(j)][ui] * d;
      lp.set_a(j, i, gmpz(v.get_num()));
    }
    const Rational e = eps[ui] * d, b = g[ui] * d;
    lp.set_a(n + i, i, 1);
    lp.set_l(n + i, true, -gmpz(e.get_num()));
    lp.set_u(n + i, true, gmpz(e.get_num()));
    lp.set_b(i, gmpz(b.get_num()));
  }
  return !CGAL::solve_linear_program(lp, CGAL::Gmpz()).is_infeasible();
}

struct Extreme {
  bool feasible = false, bounded = false;
  Rational value;  // max of coordinate k over the intersection
  Vec3 at;         // a maximizer (coordinates beyond dim are 0)
};

// max (sign * p_k) over p in (cone(A) ⊕ box) ∩ (cone(B) ⊕ box), first dim
// coordinates. Variables: lambda_A, lambda_B >= 0, s_A, s_B in the box (scaled
// by the row's D_i: s' = D_i s); rows: A lambda_A + s_A - B lambda_B - s_B = 0;
// objective: minimize -sign * D_k (A lambda_A + s_A)_k.
Extreme lp_extreme(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const Vec3& eps, int dim,
                   int k, int sign) {
  Program lp(CGAL::EQUAL, true, 0, false, 0);
  const int na = static_cast<int>(a.size()), nb = static_cast<int>(b.size());
  const int sa = na + nb, sb = sa + dim;  // first s_A, first s_B variable
  std::vector<Integer> scale(static_cast<std::size_t>(dim));
  for (int i = 0; i < dim; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const Integer d = row_scale({a, b}, eps, ui, {});
    scale[ui] = d;
    for (int j = 0; j < na; ++j) {
      const Rational v = a[static_cast<std::size_t>(j)][ui] * d;
      lp.set_a(j, i, gmpz(v.get_num()));
    }
    for (int j = 0; j < nb; ++j) {
      const Rational v = -b[static_cast<std::size_t>(j)][ui] * d;
      lp.set_a(na + j, i, gmpz(v.get_num()));
    }
    const Rational e = eps[ui] * d;
    for (int s : {sa + i, sb + i}) {
      lp.set_a(s, i, s == sa + i ? 1 : -1);
      lp.set_l(s, true, -gmpz(e.get_num()));
      lp.set_u(s, true, gmpz(e.get_num()));
    }
    lp.set_b(i, 0);
  }
  const auto uk = static_cast<std::size_t>(k);
  for (int j = 0; j < na; ++j) {
    const Rational v = -sign * a[static_cast<std::size_t>(j)][uk] * scale[uk];
    lp.set_c(j, gmpz(v.get_num()));
  }
  lp.set_c(sa + k, -sign);
  const auto sol = CGAL::solve_linear_program(lp, CGAL::Gmpz());
  Extreme out;
  out.feasible = !sol.is_infeasible();
  out.bounded = sol.is_optimal();
  if (!out.bounded) return out;
  out.value = -rational(sol.objective_value()) / Rational(scale[uk]);
  std::vector<Rational> x;
  for (auto it = sol.variable_values_begin(); it != sol.variable_values_end(); ++it)
    x.push_back(rational(*it));
  const int nvars = sb + dim;
  x.resize(static_cast<std::size_t>(nvars), Rational(0));
  out.at = {Rational(0), Rational(0), Rational(0)};
  for (int i = 0; i < dim; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const int si = sa + i;
    Rational p = x[static_cast<std::size_t>(si)] / Rational(scale[ui]);
    for (int j = 0; j < na; ++j)
      p += a[static_cast<std::size_t>(j)][ui] * x[static_cast<std::size_t>(j)];
    out.at[ui] = p;
  }
  return out;
}

// The box [lo_i, hi_i] of the intersection of the two sums (first dim
// coordinates) by 2 dim LPs; nullopt when a side is unbounded.
struct Bounds {
  Vec3 lo, hi;
};
std::optional<Bounds> lp_bounds(const std::vector<Vec3>& a, const std::vector<Vec3>& b,
                                const Vec3& eps, int dim) {
  Bounds out;
  for (int k = 0; k < dim; ++k) {
    const Extreme up = lp_extreme(a, b, eps, dim, k, 1), down = lp_extreme(a, b, eps, dim, k, -1);
    if (!up.bounded || !down.bounded) return std::nullopt;
    out.hi[static_cast<std::size_t>(k)] = up.value;
    out.lo[static_cast<std::size_t>(k)] = -down.value;
  }
  return out;
}

// Outside the threshold cylinder (5.1, 5.2 with A16), written out again:
// f_x^2 + f_y^2 > H_f^2 or |tau| > H_tau, tau = rho f_tau.
bool outside_cylinder(const Task& t, const Vec3& g) {
  const Rational hf = t.uncertainty.force_threshold[0], ht = t.uncertainty.force_threshold[1];
  return g[0] * g[0] + g[1] * g[1] > hf * hf || abs(g[2]) * t.rho > ht;
}

Rational max_square(const Rational& lo, const Rational& hi) {
  const Rational a = lo * lo, b = hi * hi;
  return a > b ? a : b;
}

// How far the box reaches, for the report (< 1 inside the cylinder): f_x^2 +
// f_y^2 at its farthest corner over H_f^2, and max |tau| over H_tau.
struct Reach {
  double disc = 0, torque = 0;
};
Reach box_reach(const Task& t, const Bounds& b) {
  const Rational hf = t.uncertainty.force_threshold[0], ht = t.uncertainty.force_threshold[1];
  const Rational r2 = max_square(b.lo[0], b.hi[0]) + max_square(b.lo[1], b.hi[1]);
  const Rational tau2 = max_square(b.lo[2], b.hi[2]) * t.rho * t.rho;
  return {Rational(r2 / (hf * hf)).get_d(), std::sqrt(Rational(tau2 / (ht * ht)).get_d())};
}

// The box lies in the cylinder (dim 3) or in the disc of radius H_f (dim 2):
// its farthest corner is not significant.

bool box_in_cylinder(const Task& t, const Bounds& b, int dim) {
  const Rational hf = t.uncertainty.force_threshold[0], ht = t.uncertainty.force_threshold[1];
  const bool disc = max_square(b.lo[0], b.hi[0]) + max_square(b.lo[1], b.hi[1]) <= hf * hf;
  if (dim == 2) return disc;
  return disc && abs(b.lo[2]) * t.rho <= ht && abs(b.hi[2]) * t.rho <= ht;
}

Vec3 eps_of(const StateModel& s) {
  const ForceUncertainty& u = s.force_uncertainty();
  return {u.eps_fx, u.eps_fy, u.eps_ftau};
}

// ---------------------------------------------------------------------------

// The fixture's pair: v0/ridge.e1 and v0/ridge.e2 (l_a1, l_a2 of fig 5.1).
struct Pair {
  int i = -1, j = -1;
  ConfusablePair flags;
};
Pair the_pair(const World& w) {
  Pair p;
  p.i = single_contact_state(w, "v0/ridge.e1");
  p.j = single_contact_state(w, "v0/ridge.e2");
  if (p.i >= 0 && p.j >= 0) p.flags = pair_of(w, p.i, p.j);
  return p;
}

// Every witness of the pair, checked again.
void check_witnesses(const World& w, const ConfusablePair& p) {
  const Vec3 eps = eps_of(w.states);
  auto config_holds = [&](const ConfigWitness& c) {
    for (int s : {p.i, p.j})
      for (int h : w.topo.states.states[static_cast<std::size_t>(s)].contacts)
        if (!envelope_contains(w.model, w.states.cu().contacts[static_cast<std::size_t>(h)], c.x,
                               c.y, c.phi))
          return false;
    return true;
  };
  auto force_holds = [&](const ForceWitness& f) {
    const auto& a = w.states.states()[static_cast<std::size_t>(p.i)];
    const auto& b = w.states.states()[static_cast<std::size_t>(p.j)];
    const auto& ra = a.reaction.at(static_cast<std::size_t>(f.piece_i));
    const auto& rb = b.reaction.at(static_cast<std::size_t>(f.piece_j));
    return outside_cylinder(w.task, f.g) &&
           windows_meet(ra.piece.range, rb.piece.range, w.states.observation_tau()) &&
           lp_in_sum(ra.cone.generators(), eps, f.g, 3) &&
           lp_in_sum(rb.cone.generators(), eps, f.g, 3);
  };
  if (p.config_witness) {
    EXPECT_TRUE(config_holds(*p.config_witness));
  }
  if (p.force_witness) {
    EXPECT_TRUE(force_holds(*p.force_witness)) << to_string(p.force_witness->g);
  }
  if (p.joint_config) {
    ASSERT_TRUE(p.joint_force);
    EXPECT_TRUE(config_holds(*p.joint_config));
    EXPECT_TRUE(force_holds(*p.joint_force));
    EXPECT_TRUE(w.states.force_observable(p.i, p.joint_config->phi, p.joint_force->g));
    EXPECT_TRUE(w.states.force_observable(p.j, p.joint_config->phi, p.joint_force->g));
  }
}

struct PiecePair {
  const ReactionPiece* a;
  const ReactionPiece* b;
};
// The pairs of realization pieces of the two states seen from one
// observation window (the pieces the force flag consults).
std::vector<PiecePair> piece_pairs(const World& w, int i, int j) {
  std::vector<PiecePair> out;
  const auto& a = w.states.states()[static_cast<std::size_t>(i)];
  const auto& b = w.states.states()[static_cast<std::size_t>(j)];
  for (const ReactionPiece& ra : a.reaction)
    for (const ReactionPiece& rb : b.reaction)
      if (windows_meet(ra.piece.range, rb.piece.range, w.states.observation_tau()))
        out.push_back({&ra, &rb});
  return out;
}

// Force "false", independently: for every pair of pieces the LP box of
// DG_i ∩ DG_j (in dim coordinates) is bounded and inside the cylinder (dim 3)
// or the disc H_f (dim 2). Returns the largest reach (see box_reach).
Reach expect_apart(const World& w, const Pair& p, int dim) {
  const auto pairs = piece_pairs(w, p.i, p.j);
  EXPECT_FALSE(pairs.empty());
  Reach reach;
  for (const PiecePair& pp : pairs) {
    const auto b =
        lp_bounds(pp.a->cone.generators(), pp.b->cone.generators(), eps_of(w.states), dim);
    if (!b) {
      ADD_FAILURE() << "the intersection is unbounded in " << dim << " coordinates";
      continue;
    }
    EXPECT_TRUE(box_in_cylinder(w.task, *b, dim))
        << "box [" << to_string(b->lo) << ", " << to_string(b->hi) << "] in " << dim
        << " coordinates";
    const Reach r = box_reach(w.task, *b);
    reach.disc = std::max(reach.disc, r.disc);
    reach.torque = std::max(reach.torque, r.torque);
  }
  return reach;
}

void expect_single_contact_states(const Pair& p) {
  ASSERT_GE(p.i, 0) << "one state {v0/ridge.e1}";
  ASSERT_GE(p.j, 0) << "one state {v0/ridge.e2}";
}

// Figs 5.1-5.2: the DCs overlap near the apex, the widened friction cones c1,
// c2 are disjoint: even the (f_x, f_y) projections of the DGs stay apart.
TEST(S1Fixtures, ForceSeparableFigs51And52) {
  const World& w = world("adjacent_edges_force_separable");
  const Pair p = the_pair(w);
  expect_single_contact_states(p);
  EXPECT_TRUE(p.flags.config);
  EXPECT_FALSE(p.flags.force);
  EXPECT_FALSE(p.flags.joint);
  ASSERT_TRUE(p.flags.config_witness) << "a certified configuration in both DCs";
  check_witnesses(w, p.flags);
  const Reach reach3 = expect_apart(w, p, 3), reach2 = expect_apart(w, p, 2);
  std::cout << "[ fig 5.2  ] DG_i ∩ DG_j reaches (f_x^2 + f_y^2) / H_f^2 <= " << reach3.disc
            << ", |tau| / H_tau <= " << reach3.torque << "; in (f_x, f_y) alone " << reach2.disc
            << "\n";
}

// Fig 5.3: the (f_x, f_y) projections overlap at a significant force, the
// full DGs (with the torque) do not outside the cylinder.
TEST(S1Fixtures, TorqueOnlyFig53) {
  const World& w = world("adjacent_edges_torque_only");
  const Pair p = the_pair(w);
  expect_single_contact_states(p);
  EXPECT_TRUE(p.flags.config);
  EXPECT_FALSE(p.flags.force);
  EXPECT_FALSE(p.flags.joint);
  ASSERT_TRUE(p.flags.config_witness) << "a certified configuration in both DCs";
  check_witnesses(w, p.flags);
  const Reach reach3 = expect_apart(w, p, 3);
  // The thesis's reading (L2454): a positive torque on l_a1, a negative one
  // on l_a2 (the lines of action pass on either side of P_r).
  for (const PiecePair& pp : piece_pairs(w, p.i, p.j)) {
    for (const Vec3& g : pp.a->cone.generators()) EXPECT_GT(sgn(g[2]), 0) << to_string(g);
    for (const Vec3& g : pp.b->cone.generators()) EXPECT_LT(sgn(g[2]), 0) << to_string(g);
  }
  // Without the torque: the largest f_y in both projections, on some pair of
  // pieces, is a significant force in both (checked again by feasibility).
  const Vec3 eps = eps_of(w.states);
  const Rational hf = w.task.uncertainty.force_threshold[0];
  std::optional<Vec3> overlap;
  for (const PiecePair& pp : piece_pairs(w, p.i, p.j)) {
    const Extreme e = lp_extreme(pp.a->cone.generators(), pp.b->cone.generators(), eps, 2, 1, 1);
    if (!e.bounded || e.at[0] * e.at[0] + e.at[1] * e.at[1] <= hf * hf) continue;
    EXPECT_TRUE(lp_in_sum(pp.a->cone.generators(), eps, e.at, 2));
    EXPECT_TRUE(lp_in_sum(pp.b->cone.generators(), eps, e.at, 2));
    overlap = e.at;
    break;
  }
  ASSERT_TRUE(overlap) << "no significant (f_x, f_y) in both projections";
  const double fy = Rational((*overlap)[1] / hf).get_d();
  std::cout << "[ fig 5.3  ] DG_i ∩ DG_j reaches (f_x^2 + f_y^2) / H_f^2 <= " << reach3.disc
            << ", |tau| / H_tau <= " << reach3.torque << "; the (f_x, f_y) projections share "
            << to_string(*overlap) << " (f_y = " << fy << " H_f)\n";
}

// Fig 5.4: the normals differ by less than 2 atan mu, c1 and c2 overlap: a
// significant force in both DGs, at a configuration in both DCs.
TEST(S1Fixtures, ConfusableFig54) {
  const World& w = world("adjacent_edges_confusable");
  const Pair p = the_pair(w);
  expect_single_contact_states(p);
  EXPECT_TRUE(p.flags.config);
  EXPECT_TRUE(p.flags.force);
  EXPECT_TRUE(p.flags.joint);
  ASSERT_TRUE(p.flags.config_witness);
  ASSERT_TRUE(p.flags.force_witness);
  ASSERT_TRUE(p.flags.joint_config);
  check_witnesses(w, p.flags);
  // The force witness by the LP in both cones ⊕ box, and significant.
  const Vec3& g = p.flags.force_witness->g;
  const auto& a = w.states.states()[static_cast<std::size_t>(p.i)];
  const auto& b = w.states.states()[static_cast<std::size_t>(p.j)];
  EXPECT_TRUE(lp_in_sum(
      a.reaction.at(static_cast<std::size_t>(p.flags.force_witness->piece_i)).cone.generators(),
      eps_of(w.states), g, 3));
  EXPECT_TRUE(lp_in_sum(
      b.reaction.at(static_cast<std::size_t>(p.flags.force_witness->piece_j)).cone.generators(),
      eps_of(w.states), g, 3));
  EXPECT_TRUE(outside_cylinder(w.task, g));
  // Not only one force: c1 and c2 share directions, so DG_i ∩ DG_j is
  // unbounded (f_y grows without bound in both) on the witness's pieces.
  const Extreme up = lp_extreme(
      a.reaction[static_cast<std::size_t>(p.flags.force_witness->piece_i)].cone.generators(),
      b.reaction[static_cast<std::size_t>(p.flags.force_witness->piece_j)].cone.generators(),
      eps_of(w.states), 3, 1, 1);
  EXPECT_TRUE(up.feasible);
  EXPECT_FALSE(up.bounded) << "max f_y = " << up.value;
  std::cout << "[ fig 5.4  ] force witness " << to_string(g) << "\n";
}

}  // namespace
}  // namespace fineplan
