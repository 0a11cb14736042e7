#include "cspace/classify.h"

#include <cmath>

#include "backend/interval.h"
#include "kernel/algebraic.h"
#include "kernel/predicate.h"
#include "kernel/root_number.h"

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

// Signs of C-surface functions at one configuration with rational phi: a
// semi-static double filter first, exact rationals when it cannot decide
// (predicate "classify.sign").
//
// The filter evaluates f in double from doubles of its coefficients, of x, y
// and of cos, sin. Every input conversion errs by less than 2u relatively
// (u = 2^-53; mpq_get_d truncates) when the double is normal or zero, cos and
// sin computed from u, w in double by less than 13u absolutely, and each
// monomial of f passes through at most six further roundings, so
// |f_double - f| <= 24 u M with M = mag_x |x| + mag_y |y| + mag_b >= the sum
// of |monomials| (|cos|, |sin| <= 1); an underflow inside a product errs by
// at most 2^-1074, far below 40 u M for M > 1e-200. A sign is certain when
// |f_double| > 64 u M (the margin also covers the rounding of M itself).
// The exact value decides when M is so small or so large that underflow or
// overflow could matter, or when an input double is subnormal or infinite
// (no relative bound: a coefficient of 1e-315 times x = 5e119 errs by more
// than the bound, repro s1_subnormal; so does a subnormal x times 1e307).
class ExactOracle {
 public:
  ExactOracle(const Rational& x, const Rational& y, const Orientation& phi)
      : x_(x), y_(y), phi_(phi), xd_(x.get_d()), yd_(y.get_d()) {
    double u = phi.u().get_d(), w = phi.w().get_d();
    if (!std::isfinite(u) || !std::isfinite(w) || std::fabs(u) > 1e150 || w > 1e150 ||
        !within_relative_bound(x, xd_) || !within_relative_bound(y, yd_)) {
      usable_ = false;  // t or a coordinate outside double's normal range: every sign exact
      return;
    }
    double n = u * u + w * w;
    cd_ = (w * w - u * u) / n;
    sd_ = 2 * u * w / n;
    ax_ = std::fabs(xd_);
    ay_ = std::fabs(yd_);
  }

  // sign(f - k) for a constant k (k = 0 for the C-surface itself).
  int sign(const CForm& f, const Rational* k = nullptr) {
    static thread_local PredicateStats stats("classify.sign");
    return filtered(
        stats, [&]() { return approx_sign(f, k); },
        [&]() {
          exact_trig();
          Rational e = evaluate(f.exact, x_, y_, c_, s_);
          if (k) e -= *k;
          return sgn(e);
        });
  }

  std::array<Rational, 3> gradient(const CForm& f) {
    exact_trig();
    Line<Rational> l = at_orientation(f.exact, c_, s_);
    return {l.a, l.b, phi_derivative(f.exact, c_, s_).at(x_, y_)};
  }
  int rank(const std::vector<std::array<Rational, 3>>& rows) const {
    return rows.size() == 1 ? 1 : exact_rank(rows);  // a C-surface gradient is never zero
  }

 private:
  std::optional<int> approx_sign(const CForm& f, const Rational* k) const {
    if (!usable_ || !f.filterable) return std::nullopt;
    const auto& a = f.approx;
    double v = (a.ax[0] + cd_ * a.ax[1] + sd_ * a.ax[2]) * xd_ +
               (a.ay[0] + cd_ * a.ay[1] + sd_ * a.ay[2]) * yd_ +
               (a.b[0] + cd_ * a.b[1] + sd_ * a.b[2]);
    double m = f.mag_x * ax_ + f.mag_y * ay_ + f.mag_b;
    if (k) {
      const double kd = k->get_d();
      if (!within_relative_bound(*k, kd)) return std::nullopt;
      v -= kd;
      m += std::fabs(kd);
    }
    if (!(m > 1e-200 && m < 1e200)) return std::nullopt;
    const double bound = 64 * 0x1p-53 * m;
    if (v > bound) return 1;
    if (v < -bound) return -1;
    return std::nullopt;
  }

  void exact_trig() {
    if (have_trig_) return;
    c_ = phi_.cos();
    s_ = phi_.sin();
    have_trig_ = true;
  }
  const Rational& x_;
  const Rational& y_;
  const Orientation& phi_;
  Rational c_, s_;
  bool have_trig_ = false, usable_ = true;
  double xd_, yd_, cd_ = 0, sd_ = 0, ax_ = 0, ay_ = 0;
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
  int rank(const std::vector<std::array<double, 3>>& rows) const { return float_rank(rows, 1e-9); }

 private:
  double x_, y_, c_, s_;
};

// Signs at an algebraic orientation t* = tan(phi/2), with (x, y) rational or
// in Q(t*): every value is a number of Q(t*) (kernel/root_number.h) and its
// sign the exact sign of a polynomial at t*. cos = (1 - t^2)/(1 + t^2) and
// sin = 2t/(1 + t^2); the rank is Gaussian elimination over Q(t*).
class RootOracle {
 public:
  using Row = std::array<RootNumber, 3>;
  RootOracle(RootNumber x, RootNumber y, const std::shared_ptr<const AlgebraicReal>& t)
      : x_(std::move(x)), y_(std::move(y)) {
    RootNumber tt =
        t->rational_value() ? RootNumber(*t->rational_value()) : RootNumber::generator(t);
    c_ = (1 - tt * tt) / (1 + tt * tt);
    s_ = 2 * tt / (1 + tt * tt);
  }

  int sign(const CForm& f, const Rational* k = nullptr) const {
    RootNumber v = value(f.exact, false);
    if (k) v -= *k;
    return v.sign();
  }
  Row gradient(const CForm& f) const {
    const auto& e = f.exact;
    return {lift(e.ax[0]) + c_ * e.ax[1] + s_ * e.ax[2],
            lift(e.ay[0]) + c_ * e.ay[1] + s_ * e.ay[2], value(e, true)};
  }
  int rank(std::vector<Row> rows) const {
    int rank = 0;
    for (int col = 0; col < 3 && rank < static_cast<int>(rows.size()); ++col) {
      int pivot = -1;
      for (int r = rank; r < static_cast<int>(rows.size()); ++r)
        if (rows[r][col].sign() != 0) {
          pivot = r;
          break;
        }
      if (pivot < 0) continue;
      std::swap(rows[rank], rows[pivot]);
      for (int r = rank + 1; r < static_cast<int>(rows.size()); ++r) {
        if (rows[r][col].sign() == 0) continue;
        RootNumber f = rows[r][col] / rows[rank][col];
        for (int c = col; c < 3; ++c) rows[r][c] -= f * rows[rank][c];
      }
      ++rank;
    }
    return rank;
  }

 private:
  static RootNumber lift(const Rational& q) { return RootNumber(q); }
  // f, or d f / d phi, at (x, y, t*).
  RootNumber value(const TrigAffine<Rational>& f, bool derivative) const {
    RootNumber c = derivative ? -s_ : c_, s = derivative ? c_ : s_;
    RootNumber ax = (derivative ? RootNumber(0) : lift(f.ax[0])) + c * f.ax[1] + s * f.ax[2];
    RootNumber ay = (derivative ? RootNumber(0) : lift(f.ay[0])) + c * f.ay[1] + s * f.ay[2];
    RootNumber b = (derivative ? RootNumber(0) : lift(f.b[0])) + c * f.b[1] + s * f.b[2];
    return ax * x_ + ay * y_ + b;
  }
  RootNumber x_, y_, c_, s_;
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

Classification classify_at_root(const ContactModel& model, const Rational& x, const Rational& y,
                                const AlgebraicReal& t) {
  auto root = std::make_shared<const AlgebraicReal>(t);
  RootOracle oracle(x, y, root);
  return classify_with(model, oracle);
}

Classification classify_at_root(const ContactModel& model, const RootNumber& x, const RootNumber& y,
                                const std::shared_ptr<const AlgebraicReal>& t) {
  RootOracle oracle(x, y, t);
  return classify_with(model, oracle);
}

}  // namespace fineplan
