#include "kernel/orientation.h"

#include <cctype>

namespace fineplan {

Orientation Orientation::from_t(const Rational& t) {
  Rational c = t;
  c.canonicalize();
  return Orientation(c.get_num(), c.get_den());
}

Orientation Orientation::infinity() {
  return Orientation(Integer(1), Integer(0));
}

Rational Orientation::t() const {
  return Rational(u_, w_);
}

Rational Orientation::cos() const {
  Rational c(w_ * w_ - u_ * u_, u_ * u_ + w_ * w_);
  c.canonicalize();
  return c;
}

Rational Orientation::sin() const {
  Rational s(2 * u_ * w_, u_ * u_ + w_ * w_);
  s.canonicalize();
  return s;
}

std::string Orientation::t_string() const {
  if (is_infinite()) return "inf";
  return to_string(t());
}

std::strong_ordering operator<=>(const Orientation& a, const Orientation& b) {
  if (a.is_infinite() || b.is_infinite()) {
    if (a.is_infinite() && b.is_infinite()) return std::strong_ordering::equal;
    return a.is_infinite() ? std::strong_ordering::greater : std::strong_ordering::less;
  }
  // w > 0 on both sides: compare u_a w_b with u_b w_a.
  int c = cmp(a.u_ * b.w_, b.u_ * a.w_);
  if (c < 0) return std::strong_ordering::less;
  if (c > 0) return std::strong_ordering::greater;
  return std::strong_ordering::equal;
}

std::optional<Orientation> parse_orientation(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front())))
    text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
    text.remove_suffix(1);
  if (text.size() >= 2 && text[0] == 't' && text[1] == '=') {
    std::string_view rest = text.substr(2);
    if (rest == "inf" || rest == "+inf" || rest == "-inf") return Orientation::infinity();
    auto t = parse_input_number(rest);
    if (!t) return std::nullopt;
    return Orientation::from_t(*t);
  }
  auto degrees = parse_input_number(text);
  if (!degrees) return std::nullopt;
  return Orientation::from_degrees(*degrees);
}

}  // namespace fineplan
