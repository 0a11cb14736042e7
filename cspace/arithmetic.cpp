#include "cspace/arithmetic.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <unsupported/Eigen/Polynomials>

namespace fineplan {

double ExactArithmetic::to_double(const AlgebraicReal& r) {
  auto [lo, hi] = r.bounds(Rational(1, Integer(1) << 80));
  return Rational((lo + hi) / 2).get_d();
}

namespace {

double tol_t(double t) {
  return FloatTolerances::merge * std::max(1.0, std::abs(t));
}

double eval(const std::vector<double>& c, double t) {
  double v = 0;
  for (auto it = c.rbegin(); it != c.rend(); ++it) v = v * t + *it;
  return v;
}

}  // namespace

int FloatArithmetic::compare(double a, double b) {
  if (std::abs(a - b) <= tol_t(b)) return 0;
  return a < b ? -1 : 1;
}

int FloatArithmetic::sign_at(double r, const std::vector<ScaledDouble>& p) {
  double v = 0, m = 0;
  const double ar = std::abs(r);
  for (auto it = p.rbegin(); it != p.rend(); ++it) {
    v = v * r + it->v;
    m = m * ar + it->scale;
  }
  if (!(std::abs(v) > FloatTolerances::value * m)) return 0;
  return v > 0 ? 1 : -1;
}

std::vector<double> FloatArithmetic::real_roots(const std::vector<ScaledDouble>& poly) {
  std::vector<double> c;
  for (const ScaledDouble& x : poly) c.push_back(sign(x) == 0 ? 0.0 : x.v);
  while (!c.empty() && c.back() == 0) c.pop_back();
  std::vector<double> out;
  if (c.size() <= 1) return out;
  if (c.size() == 2) {
    out.push_back(-c[0] / c[1]);
  } else {
    Eigen::VectorXd coeffs(static_cast<Eigen::Index>(c.size()));
    for (std::size_t i = 0; i < c.size(); ++i) coeffs[static_cast<Eigen::Index>(i)] = c[i];
    Eigen::PolynomialSolver<double, Eigen::Dynamic> solver;
    solver.compute(coeffs);
    std::vector<double> d;
    for (std::size_t i = 1; i < c.size(); ++i) d.push_back(c[i] * static_cast<double>(i));
    for (Eigen::Index k = 0; k < solver.roots().size(); ++k) {
      const std::complex<double> z = solver.roots()[k];
      if (!std::isfinite(z.real())) continue;
      if (std::abs(z.imag()) > FloatTolerances::imaginary * std::max(1.0, std::abs(z.real())))
        continue;
      double x = z.real();
      for (int step = 0; step < 3; ++step) {
        const double fx = eval(c, x), dx = eval(d, x);
        if (dx == 0 || !std::isfinite(fx / dx)) break;
        const double nx = x - fx / dx;
        if (!(std::abs(eval(c, nx)) < std::abs(fx))) break;
        x = nx;
      }
      out.push_back(x);
    }
  }
  std::sort(out.begin(), out.end());
  std::vector<double> merged;
  for (double r : out) {
    if (!std::isfinite(r) || std::abs(r) > FloatTolerances::at_infinity) continue;
    if (merged.empty() || r - merged.back() > tol_t(r))
      merged.push_back(r == 0 ? 0.0 : r);  // no -0
  }
  return merged;
}

std::vector<double> FloatArithmetic::real_roots_in(const std::vector<ScaledDouble>& p,
                                                   const ScaledDouble& lo, const ScaledDouble& hi) {
  std::vector<double> out;
  for (double r : real_roots(p))
    if (compare(r, lo.v) >= 0 && compare(r, hi.v) <= 0) out.push_back(r);
  return out;
}

std::string FloatArithmetic::to_string(double r, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", std::clamp(digits, 1, 17), r);
  return buf;
}

}  // namespace fineplan
