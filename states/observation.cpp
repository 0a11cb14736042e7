#include "states/observation.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>

#include "cspace/classify.h"
#include "cspace/policy.h"

#include "states/complementary.h"
#include "uncertainty/partition.h"
#include "uncertainty/position.h"

namespace fineplan {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// The counter-clockwise angle from a to b in [0, 2 pi).
double ccw_extent(double a, double b) {
  double e = std::fmod(b - a, kTwoPi);
  if (e < 0) e += kTwoPi;
  return e;
}

// Do the arcs [a, a + ea] and [b, b + eb] meet (extent < 0: the circle)?
bool arcs_meet(double a, double ea, double b, double eb) {
  if (ea < 0 || eb < 0) return true;
  return ccw_extent(a, b) <= ea || ccw_extent(b, a) <= eb;
}

}  // namespace

bool ForceDomain::contains(const Vec3& g) const {
  return std::all_of(halfspaces.begin(), halfspaces.end(),
                     [&](const HalfSpace& h) { return dot3(h.normal, g) <= h.offset; });
}

ForceDomain force_domain(const Cone& reaction, const ForceUncertainty& u) {
  ForceDomain out;
  if (reaction.is_whole_space()) return out;
  const Vec3 eps{u.eps_fx, u.eps_fy, u.eps_ftau};
  const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::vector<Vec3> candidates;
  for (const Vec3& a : reaction.normals()) candidates.push_back(negate3(a));
  for (const Vec3& e : axes) {
    candidates.push_back(e);
    candidates.push_back(negate3(e));
    for (const Vec3& g : reaction.generators()) {
      const Vec3 c = cross3(g, e);
      candidates.push_back(c);
      candidates.push_back(negate3(c));
    }
  }
  std::vector<Vec3> kept;
  for (const Vec3& c : candidates) {
    if (sgn(c[0]) == 0 && sgn(c[1]) == 0 && sgn(c[2]) == 0) continue;
    const Vec3 a = primitive(c);
    if (std::find(kept.begin(), kept.end(), a) != kept.end()) continue;
    const bool polar = std::all_of(reaction.generators().begin(), reaction.generators().end(),
                                   [&](const Vec3& g) { return sgn(dot3(a, g)) <= 0; });
    if (!polar) continue;
    kept.push_back(a);
    Rational offset = 0;
    for (std::size_t i = 0; i < 3; ++i) offset += abs(a[i]) * eps[i];
    out.halfspaces.push_back({a, offset});
  }
  return out;
}

bool significant(const Task& task, const Vec3& g) {
  const Rational& hf = task.uncertainty.force_threshold[0];
  const Rational& htau = task.uncertainty.force_threshold[1];
  return g[0] * g[0] + g[1] * g[1] > hf * hf || abs(g[2]) * task.rho > htau;
}

bool box_inside_threshold(const Task& task) {
  const auto& e = task.uncertainty.force;
  const auto& h = task.uncertainty.force_threshold;
  return e[0] * e[0] + e[1] * e[1] <= h[0] * h[0] && e[2] <= h[1];
}

StateModel::StateModel(const ContactModel& model, const Topology& topo)
    : model_(model),
      topo_(topo),
      cu_(envelopes(model, topo, Variant::CU, default_envelope_slack(model.task()))),
      cur_(envelopes(model, topo, Variant::CUr, default_envelope_slack(model.task()))),
      force_(::fineplan::force_uncertainty(model.task())) {
  const Rational slack(1, 1000000000);
  const MovingUncertainty mu = moving_uncertainty(model.task(), Variant::CU, slack);
  tau_r_ = tan_half_up(mu.eps_phi_r.radians.hi, slack).value_or(Rational(1000000));
  const auto reactions = uncertain_reactions(model, topo, cur_);
  for (const PrimaryState& s : topo.states.states) {
    ObservableState o;
    o.state = s.id;
    o.contacts = s.contacts;
    o.reaction = reactions[static_cast<std::size_t>(s.id)];
    for (const ReactionPiece& rp : o.reaction) o.force.push_back(force_domain(rp.cone, force_));
    states_.push_back(std::move(o));
  }
  // The float build's copies.
  float_tau_r_ = 2 * std::atan(tau_r_.get_d());
  for (const ObservableState& o : states_) {
    std::vector<FloatPiece> pieces;
    for (std::size_t i = 0; i < o.reaction.size(); ++i) {
      const TurnRange& r = o.reaction[i].piece.range;
      FloatPiece fp;
      if (r.whole) {
        fp.extent = -1;
      } else {
        fp.from = r.from.radians();
        fp.extent = ccw_extent(fp.from, r.to.radians());
      }
      for (const ForceDomain::HalfSpace& h : o.force[i].halfspaces)
        fp.halfspaces.push_back(
            {h.normal[0].get_d(), h.normal[1].get_d(), h.normal[2].get_d(), h.offset.get_d()});
      pieces.push_back(std::move(fp));
    }
    float_pieces_.push_back(std::move(pieces));
  }
}

const ObservableState& StateModel::state(int id) const {
  const auto k = static_cast<std::size_t>(id);
  return k < states_.size() ? states_[k] : complementary_.at(k - states_.size());
}

void StateModel::add_complementary(const ComplementaryStates& candidates) {
  const Task& task = model_.task();
  const ReactionUncertainty u = reaction_uncertainty(task);
  for (const ComplementaryState& c : candidates.states) {
    if (c.id != static_cast<int>(states_.size() + complementary_.size()))
      throw std::invalid_argument("add_complementary: ids must follow the states' ids");
    ObservableState o;
    o.state = c.id;
    o.complementary = true;
    o.contacts = c.contacts;
    for (const StatePiece& p : c.pieces) {
      Cone cone = uncertain_reaction(model_, u, c.contacts, p.range, task.friction, task.rho);
      o.force.push_back(force_domain(cone, force_));
      o.reaction.push_back({p, std::move(cone)});
    }
    complementary_.push_back(std::move(o));
  }
}

bool StateModel::config_observable(int state, const Rational& x, const Rational& y,
                                   const Orientation& phi) const {
  const ObservableState& s = this->state(state);
  return std::all_of(s.contacts.begin(), s.contacts.end(), [&](int h) {
    return envelope_contains(model_, cu_.contacts[static_cast<std::size_t>(h)], x, y, phi);
  });
}

bool StateModel::force_observable(int state, const Orientation& phi, const Vec3& g) const {
  const ObservableState& s = this->state(state);
  const Turn at = Turn::of(phi);
  const TurnRange window{at.turned(-tau_r_), at.turned(tau_r_), false};
  for (std::size_t i = 0; i < s.reaction.size(); ++i)
    if (ranges_overlap(window, s.reaction[i].piece.range) && s.force[i].contains(g)) return true;
  return false;
}

StateModel::Estimate StateModel::estimate(const Rational& x, const Rational& y,
                                          const Orientation& phi, const Vec3& g) const {
  Estimate out;
  out.significant = significant(model_.task(), g);
  // The partition query decides every contact's CU once (its `contacts`) and
  // the part; DC(E) is then a lookup per contact of the state.
  const PartitionResult part = partition(model_, cu_, x, y, phi);
  std::vector<char> held(model_.contacts().size(), 0);
  for (int h : part.contacts) held[static_cast<std::size_t>(h)] = 1;
  for (const auto* list : {&states_, &complementary_})
    for (const ObservableState& s : *list) {
      const bool dc = std::all_of(s.contacts.begin(), s.contacts.end(),
                                  [&](int h) { return held[static_cast<std::size_t>(h)] != 0; });
      if (!dc) continue;
      if (out.significant && !force_observable(s.state, phi, g)) continue;
      out.candidates.push_back(s.state);
    }
  const Vec3 eps{force_.eps_fx, force_.eps_fy, force_.eps_ftau};
  bool zero_possible = true;
  for (std::size_t i = 0; i < 3; ++i) zero_possible = zero_possible && abs(g[i]) <= eps[i];
  out.free_possible = zero_possible && part.part != Part::CiI;
  return out;
}

StateModel::Estimate StateModel::estimate_float(const Rational& x, const Rational& y,
                                                const Orientation& phi, const Vec3& g) const {
  const double xd = x.get_d(), yd = y.get_d();
  const double phid = Turn::of(phi).radians();
  const double g0 = g[0].get_d(), g1 = g[1].get_d(), g2 = g[2].get_d();
  const Task& task = model_.task();
  const double hf = task.uncertainty.force_threshold[0].get_d();
  const double htau = task.uncertainty.force_threshold[1].get_d();
  Estimate out;
  out.significant = g0 * g0 + g1 * g1 > hf * hf || std::abs(g2) * task.rho.get_d() > htau;
  std::vector<char> held(model_.contacts().size(), 0);
  bool any = false;
  for (const ContactEnvelope& e : cu_.contacts)
    if (envelope_contains_float(model_, e, xd, yd, phid)) {
      held[static_cast<std::size_t>(e.contact)] = 1;
      any = true;
    }
  const double window_from = phid - float_tau_r_, window_extent = 2 * float_tau_r_;
  for (const ObservableState& s : states_) {
    const bool dc = std::all_of(s.contacts.begin(), s.contacts.end(),
                                [&](int h) { return held[static_cast<std::size_t>(h)] != 0; });
    if (!dc) continue;
    if (out.significant) {
      bool dg = false;
      for (const FloatPiece& p : float_pieces_[static_cast<std::size_t>(s.state)]) {
        if (!arcs_meet(window_from, window_extent, p.from, p.extent)) continue;
        dg = std::all_of(p.halfspaces.begin(), p.halfspaces.end(),
                         [&](const auto& h) { return h[0] * g0 + h[1] * g1 + h[2] * g2 <= h[3]; });
        if (dg) break;
      }
      if (!dg) continue;
    }
    out.candidates.push_back(s.state);
  }
  const bool zero_possible = std::abs(g0) <= force_.eps_fx.get_d() &&
                             std::abs(g1) <= force_.eps_fy.get_d() &&
                             std::abs(g2) <= force_.eps_ftau.get_d();
  const bool inside =
      !any && classify<FloatPolicy>(model_, x, y, phi).kind == ConfigClass::Obstacle;
  out.free_possible = zero_possible && !inside;
  return out;
}

}  // namespace fineplan
