#include "uncertainty/force.h"

#include <cstddef>
#include <stdexcept>

namespace fineplan {

std::array<Rational, 3> ForceBox::lo() const {
  return {center[0] - half_width[0], center[1] - half_width[1], center[2] - half_width[2]};
}

std::array<Rational, 3> ForceBox::hi() const {
  return {center[0] + half_width[0], center[1] + half_width[1], center[2] + half_width[2]};
}

bool ForceBox::contains(const std::array<Rational, 3>& g) const {
  for (std::size_t i = 0; i < 3; ++i) {
    if (abs(g[i] - center[i]) > half_width[i]) return false;
  }
  return true;
}

ForceUncertainty force_uncertainty(const Task& task) {
  if (task.rho <= 0) throw std::invalid_argument("force_uncertainty: rho <= 0");
  ForceUncertainty u;
  u.eps_fx = task.uncertainty.force[0];   // (3.48)
  u.eps_fy = task.uncertainty.force[1];   // (3.49)
  u.eps_tau = task.uncertainty.force[2];  // (3.50)
  u.rho = task.rho;
  u.eps_ftau = u.eps_tau / u.rho;  // (4.48)
  return u;
}

ForceBox force_cube_generalized(const ForceUncertainty& u, const std::array<Rational, 3>& g) {
  // (3.51), (3.52), (4.47): |g_i - g_io| <= eps_i.
  return ForceBox{g, {u.eps_fx, u.eps_fy, u.eps_ftau}};
}

ForceBox force_cube(const ForceUncertainty& u, const Rational& fx, const Rational& fy,
                    const Rational& tau) {
  // (4.46): the third component of C3 is tau / rho.
  return force_cube_generalized(u, {fx, fy, tau / u.rho});
}

}  // namespace fineplan
