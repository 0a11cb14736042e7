#include "cspace/c_edge_curve.h"

namespace fineplan {

using qpoly::mul;
using qpoly::sub;

LinePolys line_polys(const BasicContact& k) {
  const auto& f = k.surface.exact;
  return {qpoly::lift_trig(f.ax[0], f.ax[1], f.ax[2]), qpoly::lift_trig(f.ay[0], f.ay[1], f.ay[2]),
          qpoly::lift_trig(f.b[0], f.b[1], f.b[2])};
}

std::optional<CEdgeCurve> c_edge_curve(const BasicContact& p, const BasicContact& q) {
  const LinePolys lp = line_polys(p), lq = line_polys(q);
  // a1 x + b1 y = -c1, a2 x + b2 y = -c2.
  CEdgeCurve r{sub(mul(lp.b, lq.c), mul(lq.b, lp.c)), sub(mul(lq.a, lp.c), mul(lp.a, lq.c)),
               sub(mul(lp.a, lq.b), mul(lq.a, lp.b))};
  if (r.d.empty()) return std::nullopt;
  // Lowest terms: divide the common factor of all three (often 1 + t^2).
  QPoly common = qpoly::gcd(qpoly::gcd(r.d, r.nx), r.ny);
  if (common.size() > 1) {
    r.nx = qpoly::divmod(r.nx, common).first;
    r.ny = qpoly::divmod(r.ny, common).first;
    r.d = qpoly::divmod(r.d, common).first;
  }
  // Integer coefficients without a common factor: scale all three by the
  // lcm of their denominators over the gcd of the numerators, d's leading
  // coefficient positive.
  Integer l = 1, g = 0;
  for (const QPoly* poly : {&r.nx, &r.ny, &r.d})
    for (const Rational& c : *poly) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), c.get_den_mpz_t());
  for (const QPoly* poly : {&r.nx, &r.ny, &r.d})
    for (const Rational& c : *poly) {
      Rational v = c * l;
      mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), v.get_num_mpz_t());
    }
  Rational k = Rational(l) / Rational(g);
  if (sgn(r.d.back()) < 0) k = -k;
  r.nx = qpoly::scale(r.nx, k);
  r.ny = qpoly::scale(r.ny, k);
  r.d = qpoly::scale(r.d, k);
  return r;
}

std::optional<CEdgeCurve> vertex_curve(const ContactModel& model, const std::vector<int>& contacts,
                                       const Rational& t) {
  for (std::size_t i = 0; i < contacts.size(); ++i)
    for (std::size_t j = i + 1; j < contacts.size(); ++j) {
      auto cv = c_edge_curve(model.contacts()[contacts[i]], model.contacts()[contacts[j]]);
      if (cv && qpoly::eval(cv->d, t) != 0) return cv;
    }
  return std::nullopt;
}

}  // namespace fineplan
