// The C-edge curve of two basic contacts (thesis 2.3.4, 2.62-2.97): at each
// orientation t = tan(phi/2) the point where their two C-surfaces meet,
//   x(t) = nx(t) / d(t),  y(t) = ny(t) / d(t),
// by Cramer's rule on the two lines (1 + t^2) F = a(t) x + b(t) y + c(t) = 0.
// The thesis writes the same curves case by case (type 1 / type 1 on two
// static edges 2.62-2.70, type 1 / type 2 2.71-2.86, type 2 / type 2
// 2.87-2.97); here one formula covers them: every coefficient is a quadratic
// in t, so d, nx, ny have degree <= 4. The C-edge itself is the part of the
// curve where both contacts are realized (on their patches, outside the
// C-obstacle): cspace/primary_states.h.
#pragma once

#include <optional>

#include "cspace/contact_model.h"
#include "kernel/polynomial.h"

namespace fineplan {

// a(t) x + b(t) y + c(t) = 0: (1 + t^2) times the contact's C-surface form.
struct LinePolys {
  QPoly a, b, c;
};
LinePolys line_polys(const BasicContact& k);

struct CEdgeCurve {
  // Integer coefficients without a common factor of all three polynomials
  // (their gcd divided out), d with a positive leading coefficient.
  QPoly nx, ny, d;
};

// nullopt when the two lines are parallel (or equal) for every t: no curve.
// A zero of d is an orientation where the two lines are parallel.
std::optional<CEdgeCurve> c_edge_curve(const BasicContact& p, const BasicContact& q);

// A slice vertex with this contact set, as a curve over an interval of
// orientations around t: the curve of the first two contacts (by position in
// `contacts`) whose lines are not parallel at t; nullopt if all are.
std::optional<CEdgeCurve> vertex_curve(const ContactModel& model, const std::vector<int>& contacts,
                                       const Rational& t);

}  // namespace fineplan
