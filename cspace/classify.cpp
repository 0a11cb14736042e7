#include "cspace/classify.h"

#include <cmath>

namespace fineplan {

const char* to_string(ConfigClass c) {
  switch (c) {
    case ConfigClass::Free:
      return "free";
    case ConfigClass::Contact:
      return "contact";
    case ConfigClass::Obstacle:
      return "obstacle";
  }
  return "?";
}

int exact_rank(std::vector<std::array<Rational, 3>> rows) {
  int rank = 0;
  for (int col = 0; col < 3 && rank < static_cast<int>(rows.size()); ++col) {
    int pivot = -1;
    for (int r = rank; r < static_cast<int>(rows.size()); ++r) {
      if (rows[r][col] != 0) {
        pivot = r;
        break;
      }
    }
    if (pivot < 0) continue;
    std::swap(rows[rank], rows[pivot]);
    for (int r = rank + 1; r < static_cast<int>(rows.size()); ++r) {
      if (rows[r][col] == 0) continue;
      Rational f = rows[r][col] / rows[rank][col];
      for (int c = col; c < 3; ++c) rows[r][c] -= f * rows[rank][c];
    }
    ++rank;
  }
  return rank;
}

int float_rank(std::vector<std::array<double, 3>> rows, double eps) {
  // Rows are scaled to unit length first, so eps is relative.
  for (auto& r : rows) {
    double n = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    if (n > 0)
      for (double& v : r) v /= n;
  }
  int rank = 0;
  for (int col = 0; col < 3 && rank < static_cast<int>(rows.size()); ++col) {
    int pivot = -1;
    double best = eps;
    for (int r = rank; r < static_cast<int>(rows.size()); ++r) {
      if (std::fabs(rows[r][col]) > best) {
        best = std::fabs(rows[r][col]);
        pivot = r;
      }
    }
    if (pivot < 0) continue;
    std::swap(rows[rank], rows[pivot]);
    for (int r = rank + 1; r < static_cast<int>(rows.size()); ++r) {
      double f = rows[r][col] / rows[rank][col];
      for (int c = col; c < 3; ++c) rows[r][c] -= f * rows[rank][c];
    }
    ++rank;
  }
  return rank;
}

namespace {

// Signs of C-surface functions at one configuration with rational phi:
// interval filter first, exact rationals when the filter cannot decide.
class ExactOracle {
 public:
  ExactOracle(const Rational& x, const Rational& y, const Orientation& phi)
      : x_(x), y_(y), c_(phi.cos()), s_(phi.sin()),
        xi_(to_interval(x)), yi_(to_interval(y)), ci_(to_interval(c_)), si_(to_interval(s_)) {}

  // sign(f - k) for a constant k (k = 0 for the C-surface itself).
  int sign(const CForm& f, const Rational* k = nullptr) {
    Interval v = evaluate(f.interval, xi_, yi_, ci_, si_);
    if (k) v -= to_interval(*k);
    if (auto s = certain_sign(v)) {
      ++filter_counters().filter_success;
      return *s;
    }
    ++filter_counters().exact_fallback;
    Rational e = evaluate(f.exact, x_, y_, c_, s_);
    if (k) e -= *k;
    return sgn(e);
  }

  std::array<Rational, 3> gradient(const CForm& f) const {
    Line<Rational> l = at_orientation(f.exact, c_, s_);
    return {l.a, l.b, phi_derivative(f.exact, c_, s_).at(x_, y_)};
  }
  int rank(const std::vector<std::array<Rational, 3>>& rows) const { return exact_rank(rows); }

 private:
  ProtectRounding protect_;
  Rational x_, y_, c_, s_;
  Interval xi_, yi_, ci_, si_;
};

class FloatOracle {
 public:
  FloatOracle(const Rational& x, const Rational& y, const Orientation& phi)
      : x_(x.get_d()), y_(y.get_d()) {
    double u = phi.u().get_d(), w = phi.w().get_d();
    double n = u * u + w * w;
    c_ = (w * w - u * u) / n;
    s_ = 2 * u * w / n;
  }
  int sign(const CForm& f, const Rational* k = nullptr) const {
    double v = evaluate(f.approx, x_, y_, c_, s_);
    if (k) v -= k->get_d();
    return FloatPolicy::sign(v);
  }
  std::array<double, 3> gradient(const CForm& f) const {
    Line<double> l = at_orientation(f.approx, c_, s_);
    return {l.a, l.b, phi_derivative(f.approx, c_, s_).at(x_, y_)};
  }
  int rank(const std::vector<std::array<double, 3>>& rows) const {
    return float_rank(rows, 1e-9);
  }

 private:
  double x_, y_, c_, s_;
};

}  // namespace

// The classification itself, over any sign oracle. Convex pieces P of a
// static object and Q of the moving part have intersecting interiors iff no
// edge line of either separates them (separating axes); an edge of P
// separates iff every type-1 function of that edge with the vertices of Q is
// >= 0, an edge of Q iff every type-2 function with the vertices of P is.
// The interiors of the whole polygons meet iff those of some pair of pieces
// do (an open set meets the interiors of the pieces off their diagonals).
// Not obstacle, the boundaries meet iff some basic contact occurs: its
// C-surface function is zero and its point lies on the closed edge.
template <class Oracle>
Classification classify_with(const ContactModel& model, Oracle& oracle) {
  Classification out;
  auto separated_by = [&](const std::vector<CForm>& forms) {
    for (const CForm& f : forms)
      if (oracle.sign(f) < 0) return false;
    return true;
  };
  for (const PiecePair& pair : model.pairs()) {
    bool separated = false;
    for (const auto& forms : pair.static_edges)
      if ((separated = separated_by(forms))) break;
    if (!separated)
      for (const auto& forms : pair.moving_edges)
        if ((separated = separated_by(forms))) break;
    if (!separated) {
      out.kind = ConfigClass::Obstacle;
      return out;
    }
  }
  const auto& contacts = model.contacts();
  using Row = decltype(oracle.gradient(contacts.front().surface));
  std::vector<Row> rows;
  for (int id = 0; id < static_cast<int>(contacts.size()); ++id) {
    const BasicContact& c = contacts[id];
    if (oracle.sign(c.surface) != 0) continue;
    if (oracle.sign(c.along) < 0 || oracle.sign(c.along, &c.length2) > 0) continue;
    out.contacts.push_back(id);
    rows.push_back(oracle.gradient(c.surface));
  }
  if (out.contacts.empty()) return out;
  out.kind = ConfigClass::Contact;
  model.sort_by_name(out.contacts);
  out.order = oracle.rank(rows);
  return out;
}

template <>
Classification classify<ExactPolicy>(const ContactModel& model, const Rational& x,
                                     const Rational& y, const Orientation& phi) {
  ExactOracle oracle(x, y, phi);
  return classify_with(model, oracle);
}

template <>
Classification classify<FloatPolicy>(const ContactModel& model, const Rational& x,
                                     const Rational& y, const Orientation& phi) {
  FloatOracle oracle(x, y, phi);
  return classify_with(model, oracle);
}

}  // namespace fineplan
