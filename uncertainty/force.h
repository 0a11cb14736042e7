// Force measurement (thesis 3.3, 3.48-3.53) and its model in C3 (4.2,
// 4.46-4.48): the box Ug around an observed generalized force. Everything is
// rational: no rounding anywhere.
//
// The generalized force of C3 is g = (f_x, f_y, tau / rho) with rho the metric
// length of 2.4.2 (DESIGN §6). The thesis calls Ug a "cube of sides eps_fx,
// eps_fy, eps_ftau"; by 3.51-3.53 and 4.47 these are half-widths: Ug is the box
// |g_i - g_io| <= eps_i (decision 0009).
#pragma once

#include <array>

#include "kernel/rational.h"
#include "kernel/task.h"

namespace fineplan {

struct ForceUncertainty {
  Rational eps_fx;    // (3.48) N
  Rational eps_fy;    // (3.49) N
  Rational eps_tau;   // (3.50) N mm
  Rational rho;       // mm, > 0
  Rational eps_ftau;  // (4.48) eps_tau / rho, N
};

// A closed axis-aligned box in F3 (components f_x, f_y, f_tau = tau / rho).
struct ForceBox {
  std::array<Rational, 3> center;      // the observed generalized force
  std::array<Rational, 3> half_width;  // eps_fx, eps_fy, eps_ftau
  std::array<Rational, 3> lo() const;
  std::array<Rational, 3> hi() const;
  // The real force g lies in the box: (3.51), (3.52), (4.47) together.
  bool contains(const std::array<Rational, 3>& g) const;
};

// From the task's uncertainty.force and rho. Throws std::invalid_argument when
// rho <= 0.
ForceUncertainty force_uncertainty(const Task& task);

// Ug about a measured force (f_x, f_y) in N and torque tau in N mm: the centre
// is (f_x, f_y, tau / rho) (4.46).
ForceBox force_cube(const ForceUncertainty& u, const Rational& fx, const Rational& fy,
                    const Rational& tau);
// Ug about an observed generalized force g (already in F3).
ForceBox force_cube_generalized(const ForceUncertainty& u, const std::array<Rational, 3>& g);

}  // namespace fineplan
