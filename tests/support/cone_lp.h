// CGAL's exact linear programs over polyhedral cones, the independent check
// of the chapter-5 tests (observation, confusable, S1 fixtures): membership in
// cone(gens) ⊕ box(eps) by "G lambda + s = g, lambda >= 0, |s_i| <= eps_i",
// each row scaled to integers (header-only; CGAL stays out of the library's
// headers, not out of the tests).
#pragma once

#include <CGAL/Gmpz.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <cstddef>
#include <vector>

#include "kernel/rational.h"
#include "states/wrench.h"

namespace fineplan::testing_support {

using Program = CGAL::Quadratic_program<CGAL::Gmpz>;

inline CGAL::Gmpz gmpz(const Integer& z) {
  return CGAL::Gmpz(z.get_mpz_t());
}

inline Integer lcm(const Integer& a, const Integer& b) {
  Integer out;
  mpz_lcm(out.get_mpz_t(), a.get_mpz_t(), b.get_mpz_t());
  return out;
}

// Row i's scale: the lcm of the denominators of the generators' i-th
// coordinates, eps_i and the extra values.
inline Integer row_scale(const std::vector<std::vector<Vec3>>& cones, const Vec3& eps,
                         std::size_t i, const std::vector<Rational>& extra) {
  Integer d = eps[i].get_den();
  for (const auto& gens : cones)
    for (const Vec3& g : gens) d = lcm(d, g[i].get_den());
  for (const Rational& r : extra) d = lcm(d, r.get_den());
  return d;
}

// g (its first dim coordinates) in cone(gens) ⊕ box(eps).
inline bool lp_in_sum(const std::vector<Vec3>& gens, const Vec3& eps, const Vec3& g, int dim = 3) {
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

}  // namespace fineplan::testing_support
