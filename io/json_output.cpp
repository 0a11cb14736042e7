#include "io/json_output.h"

#include <cstdio>
#include <stdexcept>

#include "kernel/certified.h"

namespace fineplan {

nlohmann::json orientation_json(const Orientation& phi) {
  return {{"t", phi.t_string()}, {"deg", phi.degrees_decimal()}};
}

std::string degrees_decimal(const AlgebraicReal& t, int digits) {
  if (auto q = t.rational_value()) return Orientation::from_t(*q).degrees_decimal(digits);
  // phi = 2 atan(t) is increasing in t: bounds of t give bounds of phi.
  Rational width(1, Integer(1) << 40);
  for (int round = 0; round < 40; ++round) {
    auto [lo, hi] = t.bounds(width);
    Rational dlo = 2 * atan2_degrees_bounds(lo, 1, width).lo;
    Rational dhi = 2 * atan2_degrees_bounds(hi, 1, width).hi;
    if (sgn(dlo) == sgn(dhi)) {
      if (auto common = common_decimal(dlo, dhi, digits)) return *common;
      std::string a = to_decimal(dlo, digits);
      // phi may be a decimal itself (t = tan(15 deg) = 2 - sqrt(3) is phi = 30
      // deg): the truncations of the two bounds then differ forever. Once the
      // bounds are 10^-(digits + 2) apart relatively, either one has `digits`
      // correct significant digits; the lower one is written.
      Rational gap = (dhi - dlo) * Rational(Integer(10) * 10);
      Rational scale = abs(dlo);
      for (int i = 0; i < digits; ++i) gap *= 10;
      if (gap <= scale) return a;
    }
    width /= Integer(1) << 40;
  }
  throw std::runtime_error("degrees_decimal: no convergence");
}

nlohmann::json orientation_json(const AlgebraicReal& t) {
  if (auto q = t.rational_value()) return orientation_json(Orientation::from_t(*q));
  const std::vector<Integer>& p = t.defining_polynomial();
  nlohmann::json poly = nlohmann::json::array();
  for (const Integer& c : p) poly.push_back(c.get_str());
  // A short isolating interval: decimal ends of growing precision around t,
  // accepted once t is the only root of the polynomial inside.
  Rational lo, hi;
  for (Integer scale = 10;; scale *= 10) {
    auto [l, h] = t.bounds(Rational(1, scale));
    Integer fl, ch;
    Rational ls = l * scale, hs = h * scale;
    mpz_fdiv_q(fl.get_mpz_t(), ls.get_num_mpz_t(), ls.get_den_mpz_t());
    mpz_cdiv_q(ch.get_mpz_t(), hs.get_num_mpz_t(), hs.get_den_mpz_t());
    lo = Rational(fl - 1, scale);
    hi = Rational(ch + 1, scale);
    lo.canonicalize();
    hi.canonicalize();
    if (AlgebraicReal::real_roots_in(p, lo, hi).size() == 1 && t.compare(lo) > 0 &&
        t.compare(hi) < 0)
      break;
  }
  return {{"t", {{"poly", poly}, {"interval", {to_string(lo), to_string(hi)}}}},
          {"deg", degrees_decimal(t)}};
}

nlohmann::json coordinate_json(const RootNumber& v) {
  if (auto q = v.rational_value()) return to_string(*q);
  nlohmann::json num = nlohmann::json::array(), den = nlohmann::json::array();
  for (const Rational& c : v.num()) num.push_back(to_string(c));
  for (const Rational& c : v.den()) den.push_back(to_string(c));
  return {{"num", num}, {"den", den}};
}

std::string degrees_display(const Orientation& phi, int places) {
  return to_rounded(*parse_rational(phi.degrees_decimal(places + 20)), places);
}

std::string degrees_display(const AlgebraicReal& t, int places) {
  return to_rounded(*parse_rational(degrees_decimal(t, places + 20)), places);
}

nlohmann::json coordinate_json(const Rational& v) {
  return to_string(v);
}

nlohmann::json coordinate_json(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return std::string(buf);
}

namespace {
std::string decimal(const Rational& v) {
  return to_decimal(v);
}
std::string decimal(const RootNumber& v) {
  return v.to_decimal();
}
std::string decimal(double v) {
  return coordinate_json(v).get<std::string>();
}

template <class FT>
nlohmann::json pair_json(const Pt<FT>& p) {
  return nlohmann::json::array({coordinate_json(p.x), coordinate_json(p.y)});
}
template <class FT>
nlohmann::json pair_decimal(const Pt<FT>& p) {
  return nlohmann::json::array({decimal(p.x), decimal(p.y)});
}
}  // namespace

nlohmann::json contacts_json(const ContactModel& model, const std::vector<int>& ids) {
  nlohmann::json out = nlohmann::json::array();
  for (int id : ids) out.push_back(model.contacts()[id].name);
  return out;
}

nlohmann::json classification_json(const ContactModel& model, const Classification& c,
                                   const Orientation& phi) {
  return {{"class", to_string(c.kind)},
          {"contacts", contacts_json(model, c.contacts)},
          {"order", c.order},
          {"orientation", orientation_json(phi)}};
}

template <class P>
nlohmann::json slice_json(const ContactModel& model, const Slice<P>& slice) {
  nlohmann::json vertices = nlohmann::json::array(), edges = nlohmann::json::array();
  for (const auto& v : slice.vertices)
    vertices.push_back({{"at", pair_json(v.at)},
                        {"at_decimal", pair_decimal(v.at)},
                        {"contacts", contacts_json(model, v.contacts)}});
  for (const auto& e : slice.edges)
    edges.push_back({{"from", pair_json(e.from)},
                     {"to", pair_json(e.to)},
                     {"from_decimal", pair_decimal(e.from)},
                     {"to_decimal", pair_decimal(e.to)},
                     {"contacts", contacts_json(model, e.contacts)}});
  return {{"orientation",
           slice.root ? orientation_json(*slice.root) : orientation_json(slice.orientation)},
          {"arithmetic", P::name},
          {"vertices", vertices},
          {"edges", edges}};
}

template nlohmann::json slice_json<ExactPolicy>(const ContactModel&, const Slice<ExactPolicy>&);
template nlohmann::json slice_json<FloatPolicy>(const ContactModel&, const Slice<FloatPolicy>&);
template nlohmann::json slice_json<RootPolicy>(const ContactModel&, const Slice<RootPolicy>&);

}  // namespace fineplan
