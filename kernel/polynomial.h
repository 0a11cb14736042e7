// Univariate polynomials over Q in t = tan(phi/2), coefficients c0 + c1 t + ...
// (an empty vector is the zero polynomial; results are trimmed, so the last
// coefficient of a nonzero result is nonzero). One home for the arithmetic
// that C-edge curves (2.62-2.97), event polynomials and Q(t*) numbers share.
#pragma once

#include <utility>
#include <vector>

#include "kernel/rational.h"

namespace fineplan {

using QPoly = std::vector<Rational>;

namespace qpoly {

void trim(QPoly& p);
QPoly add(const QPoly& a, const QPoly& b);
QPoly sub(const QPoly& a, const QPoly& b);
QPoly mul(const QPoly& a, const QPoly& b);
QPoly scale(QPoly a, const Rational& k);
// Quotient and remainder of a / b (b nonzero).
std::pair<QPoly, QPoly> divmod(QPoly a, const QPoly& b);
// A greatest common divisor (not normalized; nonzero unless both are zero).
QPoly gcd(QPoly a, QPoly b);
Rational eval(const QPoly& p, const Rational& t);
// The same polynomial with integer coefficients of content 1 and a positive
// leading coefficient (p times a nonzero rational).
QPoly primitive(QPoly p);
// (1 + t^2) (k0 + k1 cos phi + k2 sin phi) with cos = (1 - t^2) / (1 + t^2),
// sin = 2t / (1 + t^2): k0 + k1 + 2 k2 t + (k0 - k1) t^2.
QPoly lift_trig(const Rational& k0, const Rational& k1, const Rational& k2);

}  // namespace qpoly
}  // namespace fineplan
