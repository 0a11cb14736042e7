// Orientations of the moving part, parametrized by t = tan(phi/2) (DESIGN §2).
//
// A rational orientation is stored homogeneously as a primitive integer pair
// (u : w) with t = u / w and w >= 0; phi = 180 deg is (1 : 0), t = inf. Then
//   cos(phi) = (w^2 - u^2) / (u^2 + w^2),   sin(phi) = 2 u w / (u^2 + w^2),
// so a polygon rotated by a rational orientation has rational vertices.
#pragma once

#include <compare>
#include <optional>
#include <string>
#include <string_view>

#include "kernel/rational.h"

namespace fineplan {

class Orientation {
 public:
  Orientation() : u_(0), w_(1) {}  // phi = 0
  static Orientation from_t(const Rational& t);
  static Orientation infinity();
  // The rational t nearest in simplicity to tan(phi/2): the rational with the
  // smallest denominator within 1e-30 of tan(phi/2) (MPFR, kernel/degrees.cpp).
  // phi is taken modulo 360 into (-180, 180]; exactly 180 gives t = inf.
  static Orientation from_degrees(const Rational& degrees);

  bool is_infinite() const { return w_ == 0; }
  // t = u / w; requires !is_infinite().
  Rational t() const;
  const Integer& u() const { return u_; }
  const Integer& w() const { return w_; }
  Rational cos() const;
  Rational sin() const;

  // phi in degrees as a decimal with at least `digits` correct significant
  // digits (MPFR; kernel/degrees.cpp).
  std::string degrees_decimal(int digits = 32) const;
  // "P/Q", "P" or "inf".
  std::string t_string() const;

  // Orders by phi in (-180, 180]: by t, with t = inf last.
  friend std::strong_ordering operator<=>(const Orientation& a, const Orientation& b);
  friend bool operator==(const Orientation& a, const Orientation& b) {
    return a.u_ == b.u_ && a.w_ == b.w_;
  }

 private:
  Orientation(Integer u, Integer w) : u_(std::move(u)), w_(std::move(w)) {}
  Integer u_, w_;
};

// Reads an orientation in the task-file syntax: degrees (`-45`, `12.5`, `1/3`),
// `t=P/Q` (exact tan(phi/2)) or `t=inf`. Returns nullopt when malformed.
std::optional<Orientation> parse_orientation(std::string_view text);

}  // namespace fineplan
