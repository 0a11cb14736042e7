// Draws of real configurations in the states of a task, for the deviated-world
// tests of chapter 5 (observation_test, operators_test): a state, one of its
// pieces, a real orientation inside the piece's cell (or just outside it,
// where only deviations realize the state) and a point of one of its contacts
// in the real (deviated) world.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "cspace/classify.h"
#include "cspace/policy.h"
#include "cspace/topology.h"
#include "kernel/task_validate.h"
#include "states/reaction.h"
#include "states/wrench.h"
#include "tests/support/deviated_world.h"

namespace fineplan::testing_support {

inline Orientation orientation_of(const Turn& t) {
  if (sign(t.w) == 0) return Orientation::infinity();
  return Orientation::from_t(t.u / t.w);
}

inline bool in_window(const Task& task, const Orientation& phi) {
  if (!task.orientation_window) return true;
  const auto& w = *task.orientation_window;
  return w[0] <= phi && phi <= w[1];
}

// A rational t inside the cell or, one draw in four, just outside an end (by up
// to `reach` in t), where only deviations realize the state.
inline Rational draw_t(const Cell& cell, Sampler& s, const Rational& reach) {
  const Rational width(1, 1000000);
  Rational lo = cell.from_minus_infinity ? Rational(-50) : cell.lo.t.bounds(width).first;
  Rational hi = cell.hi.infinite ? Rational(50) : cell.hi.t.bounds(width).second;
  if (cell.from_minus_infinity) lo = hi - 50;
  if (cell.hi.infinite) hi = lo + 50;
  if (s.chance(4))
    return s.chance(2) ? Rational(lo - reach * s.unit()) : Rational(hi + reach * s.unit());
  return lo + (hi - lo) * s.unit();
}

struct RealDraw {
  int state = -1;  // the nominal state drawn
  Rational x, y;
  Orientation phi;
  Classification real;  // the real configuration's class and contacts
};

// One draw: nullopt outside the orientation window. `real` is the model of the
// deviated task `real_task`.
inline std::optional<RealDraw> draw_real(const Topology& topo, const Task& task,
                                         const ContactModel& real, const Task& real_task,
                                         Sampler& s, const Rational& reach) {
  const PrimaryState& e =
      topo.states
          .states[static_cast<std::size_t>(s.below(static_cast<long>(topo.states.states.size())))];
  const std::vector<StatePiece> pieces = state_pieces(topo, e.id);
  const StatePiece& piece =
      pieces[static_cast<std::size_t>(s.below(static_cast<long>(pieces.size())))];
  RealDraw d;
  d.state = e.id;
  if (piece.cell >= 0) {
    d.phi = Orientation::from_t(
        draw_t(topo.sweep.cells[static_cast<std::size_t>(piece.cell)], s, reach));
  } else {
    d.phi = orientation_of(piece.range.from);
  }
  if (!in_window(task, d.phi)) return std::nullopt;
  const int h = e.contacts[static_cast<std::size_t>(s.below(static_cast<long>(e.contacts.size())))];
  const BasicContact& c = real.contacts()[static_cast<std::size_t>(h)];
  const Point2 p = contact_position(c, real_task, Turn::of(d.phi), s.unit());
  d.x = p.x;
  d.y = p.y;
  d.real = classify<ExactPolicy>(real, p.x, p.y, d.phi);
  return d;
}

// Up to `worlds` valid deviated worlds of `task` (deviated static objects that
// overlap are not one: touching_statics loses most draws), of at most
// 20 * worlds draws: f(real_task, real_model) for every one; how many there
// were.
template <class F>
int for_each_world(const Task& task, const DeviationBounds& b, Sampler& s, int worlds, F&& f) {
  int n = 0;
  for (int attempt = 0; n < worlds && attempt < 20 * worlds; ++attempt) {
    const Deviation dev = draw_deviation(task, b, s, s.chance(2) ? 0 : (s.chance(2) ? 1 : -1));
    const Task real_task = deviated_task(task, dev);
    try {
      validate(real_task, SourceMap{});
    } catch (const TaskError&) {
      continue;
    }
    ++n;
    const ContactModel real(real_task);
    f(real_task, real);
  }
  return n;
}

// The real C-surface normals and friction cones of the contacts `ids` at a
// draw, world frame (states/wrench.h at the real configuration of the real
// model): what the bounds over deviations must hold.
struct RealContacts {
  std::vector<Vec3> normals;            // W_h(n) = the C-surface gradients, world
  std::vector<std::array<Vec3, 2>> fc;  // the friction cones' edges, world
};

inline RealContacts real_contacts(const ContactModel& real, const std::vector<int>& ids,
                                  const RealDraw& d, const Rational& mu, const Rational& rho) {
  RealContacts out;
  for (int id : ids) {
    const FrictionCone fc = friction_cone(
        contact_frame(real, real.contacts()[static_cast<std::size_t>(id)], d.x, d.y, d.phi), mu,
        rho);
    out.normals.push_back(fc.normal);
    out.fc.push_back(fc.edges);
  }
  return out;
}

}  // namespace fineplan::testing_support
