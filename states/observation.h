// What the sensors can report in each state (thesis 5.5, STATES.md S14-S16):
// the configuration observation domain DC, the force observation domain DG
// with its threshold, and the estimator that chapter 6 runs on line (P7):
// every state in which an observation (configuration, force) can occur.
//
// DC (Def 5.8, Prop 5.5): the configurations the robot can report in the
// state; outer form: the intersection of the CU envelopes of the state's
// contacts (every source of chapter 3, the observation included), decided
// exactly point by point (envelope_contains). The components of that
// intersection that meet the nominal realization (STATES.md D9) would be
// tighter; without them states with one contact set share their DC.
//
// DG (Def 5.9): (DGr ⊕ Ug(0)) \ Cyl in the gripper frame, Ug(0) the box of
// half-widths (eps_fx, eps_fy, eps_tau / rho) (4.46-4.48) and Cyl the
// threshold cylinder f_x^2 + f_y^2 <= H_f^2, |tau| <= H_tau (5.1-5.2; a force
// is significant when it is outside, A16). DGr ⊕ Ug(0) is held by its exact
// H-representation: the outward normals a among the candidates -(facets of
// DGr), +-e_i and +-(g x e_i) (g a generator) with a . g <= 0 for every
// generator, each with the offset sum |a_i| eps_i; the Minkowski sum's facets
// are among these (S15; the thesis's T map misses the apex and the cone
// edges, A17). tests/observation_test.cpp checks it against an LP.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "states/cone.h"
#include "states/reaction.h"
#include "uncertainty/envelope.h"
#include "uncertainty/force.h"

namespace fineplan {

// DGr ⊕ Ug(0): {g : a . g <= offset for every half-space}; everything when
// there is none (DGr is all of F3, or its polar is {0}).
struct ForceDomain {
  struct HalfSpace {
    Vec3 normal;  // outward, primitive
    Rational offset;
  };
  std::vector<HalfSpace> halfspaces;
  bool contains(const Vec3& g) const;
};

ForceDomain force_domain(const Cone& reaction, const ForceUncertainty& u);

// The sensed generalized force g = (f_x, f_y, tau / rho) is outside the
// threshold cylinder (5.1, 5.2 with A16's correction): f_x^2 + f_y^2 > H_f^2 or
// |tau| > H_tau.
bool significant(const Task& task, const Vec3& g);

// Does the box Ug(0) lie inside the cylinder (so that a zero force never reads
// as significant; S15's warning)?
bool box_inside_threshold(const Task& task);

struct ComplementaryStates;

// A state as the estimator sees it: its contact set, its DGr pieces and DG.
struct ObservableState {
  int state = -1;
  bool complementary = false;  // a complementary candidate (states/complementary.h)
  std::vector<int> contacts;
  std::vector<ReactionPiece> reaction;  // DGr per realization piece
  std::vector<ForceDomain> force;       // DG per piece (before the threshold)
};

class StateModel {
 public:
  // Builds CU, CUr (on `topo`), DGr and DG of every primary state.
  StateModel(const ContactModel& model, const Topology& topo);

  const ContactModel& model() const { return model_; }
  const Topology& topology() const { return topo_; }
  const Envelopes& cu() const { return cu_; }
  const Envelopes& cur() const { return cur_; }
  // The primary states, by id.
  const std::vector<ObservableState>& states() const { return states_; }
  // The complementary states added by add_complementary (ids after the
  // primary ones, in order).
  const std::vector<ObservableState>& complementary() const { return complementary_; }
  // A primary or complementary state by id.
  const ObservableState& state(int id) const;

  // Adds the complementary candidates (states/complementary.h, ids after the
  // primary states): DC the intersection of their contacts' CU (Prop 5.5 as
  // for primary states), DGr and DG on their pieces (the cells where D(CB) is
  // nonempty) by uncertain_reaction and force_domain. estimate() then lists
  // them as well. Once, before any estimate.
  void add_complementary(const ComplementaryStates& candidates);
  const ForceUncertainty& force_uncertainty() const { return force_; }
  // tau_r >= tan(eps_phi_r / 2): the half-width of the window of real
  // orientations [phi - tau_r, phi + tau_r] seen from an observed phi.
  const Rational& observation_tau() const { return tau_r_; }

  // c_o in DC(E): every contact's CU holds the observed configuration. Exact.
  bool config_observable(int state, const Rational& x, const Rational& y,
                         const Orientation& phi) const;
  // g_o in DG(E) for a real orientation within eps_phi_r of the observed phi
  // (the pieces whose range meets [phi - tau_r, phi + tau_r]), before the
  // threshold. Exact.
  bool force_observable(int state, const Orientation& phi, const Vec3& g) const;

  struct Estimate {
    bool significant = false;
    std::vector<int> candidates;  // state ids, ascending (the complementary ones last)
    bool free_possible = false;
  };
  // Every state in which the observation (x, y, phi; g in the gripper frame)
  // can occur (STATES.md P7): with a significant force, the states whose DC
  // holds the configuration and whose DG the force; without one, every state
  // whose DC holds the configuration (a light contact), and free space is
  // possible when the force is within Ug(0) of zero and the configuration is
  // not certainly inside the obstacle (partition: not CiI).
  Estimate estimate(const Rational& x, const Rational& y, const Orientation& phi,
                    const Vec3& g) const;

  // The float build of estimate (DESIGN §9): the same sets (built exactly)
  // and the same tests, every one in double with no tolerance: CU by
  // envelope_contains_float, the observation window and the pieces' ranges by
  // their angles, DG by its half-spaces rounded to double, the threshold and
  // the zero box in double, the nominal class by classify<FloatPolicy>. For
  // the benchmarks and the count of its disagreements (tests/observation_test)
  // only; `estimate` is the answer.
  Estimate estimate_float(const Rational& x, const Rational& y, const Orientation& phi,
                          const Vec3& g) const;

 private:
  const ContactModel& model_;
  const Topology& topo_;
  Envelopes cu_, cur_;
  ForceUncertainty force_;
  Rational tau_r_;  // >= tan(eps_phi_r / 2)
  std::vector<ObservableState> states_;
  std::vector<ObservableState> complementary_;
  // estimate_float's data: per state and piece, the range's angles (from,
  // counter-clockwise extent; extent < 0 for the whole circle) and the
  // half-spaces (a_x, a_y, a_tau, offset) in double.
  struct FloatPiece {
    double from = 0, extent = 0;
    std::vector<std::array<double, 4>> halfspaces;
  };
  std::vector<std::vector<FloatPiece>> float_pieces_;
  double float_tau_r_ = 0;  // 2 atan(tau_r), radians
};

}  // namespace fineplan
