// Confusable states (thesis 5.5.3, L2866-2876; STATES.md S16, A23): two
// primary states are confusable when some observation (c_o, g_o) of the
// sensors is consistent with both. The thesis's definition is lost; the flags
// follow S16:
//   config: DC_i ∩ DC_j ≠ ∅ at a common observed orientation (L2868: "para
//     todas las orientaciones posibles" read as "for some", A23). DC is the
//     intersection of the CU envelopes of the state's contacts (Prop 5.5, S14),
//     so DC_i ∩ DC_j is the intersection of the CU envelopes of the union of
//     both contact sets. Per topology cell where every one of those contacts
//     has a CU envelope cell, the cells' regions are intersected (CellRegion,
//     a certified superset of the union of the cuts over the cell); an empty
//     intersection in every cell proves the flag false. A nonempty one sets it
//     (an outer answer) and a witness configuration is sought and certified
//     exactly with StateModel::config_observable for both states.
//   force: DG_i ∩ DG_j ⊄ Cyl (L2872 with A23: the sensor's error is included,
//     the DG-based test), over pairs of realization pieces whose orientation
//     ranges are both seen from one observation window [phi - tau_r, phi +
//     tau_r] (the pieces StateModel::force_observable consults). Exact: P =
//     DG_i ∩ DG_j by its H-representation holds 0; when its recession cone
//     (DGr_i ∩ DGr_j, from the negated normals) is not {0} it leaves the
//     bounded cylinder along a ray; otherwise P is a polytope and, Cyl being
//     convex, P ⊄ Cyl iff a vertex of P is significant. Every vertex of P is an
//     end of the segment P ∩ L for a line L = plane_p ∩ plane_q of two of its
//     planes, so the ends of those segments (all points of P) decide it:
//     O(m^3) operations for m planes, no LP. A float pass over those ends
//     picks the exact checks (a vertex solved from its three planes, or
//     duality bounds of P's supports inside Cyl); the exact enumeration runs
//     only where they do not settle it.
//   joint: both at one observed orientation: a cell whose intersection is
//     nonempty and whose orientations, widened by tau_r, see a
//     force-confusable pair of pieces (an outer answer); the witness is a
//     certified configuration with a force in both states' DG at its
//     orientation (StateModel::force_observable) that is significant.
// Every witness is exact and checked before it is reported
// (tests/confusable_test.cpp checks them again independently). Witnesses are
// sought at up to 9 rational rotations of a cell's range per pair (the
// interior point of the cells' intersection, then of the cuts' at that
// rotation); without one the flag stands as an outer answer.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "states/observation.h"

namespace fineplan {

struct ConfigWitness {
  Rational x, y;
  Orientation phi;
  int cell = -1;  // the topology cell whose regions gave it
};

struct ForceWitness {
  Vec3 g;                          // gripper frame, (f_x, f_y, tau / rho)
  int piece_i = -1, piece_j = -1;  // realization pieces of the two states
};

struct ConfusablePair {
  int i = -1, j = -1;  // state ids, i < j
  bool config = false, force = false, joint = false;
  std::optional<ConfigWitness> config_witness;
  std::optional<ForceWitness> force_witness;
  std::optional<ConfigWitness> joint_config;
  std::optional<ForceWitness> joint_force;
};

struct ConfusableStats {
  long pairs = 0;                     // unordered pairs of primary states
  long cells = 0;                     // (pair, cell) with an envelope cell for every contact
  long cells_after_bbox = 0;          // of those, whose regions' boxes meet
  long cells_nonempty = 0;            // whose regions' intersection is nonempty
  long regions = 0;                   // cell regions built (each once)
  long piece_pairs = 0;               // force tests run (pairs of pieces seen from one window)
  std::array<long, 5> force_paths{};  // of those, by ForceOverlap::Path
  long config_unwitnessed = 0;        // pairs with config true and no certified witness
  long joint_unwitnessed = 0;         // pairs with joint true and no certified witness pair
};

// The force test of one pair of force domains (before the threshold): does
// DG_a ∩ DG_b hold a significant force? `witness` is one (in both, significant).
struct ForceOverlap {
  bool confusable = false;
  bool unbounded = false;
  std::optional<Vec3> witness;
  long segments = 0;  // lines plane_p ∩ plane_q clipped exactly
  // How it was decided: a significant point of the box Ug(0) (in both), or
  // P = {0} (no sensor error, bounded);
  // P unbounded; a vertex the float filter found,
  // solved and checked exactly; P's supports bounded inside Cyl by exact
  // duality certificates; the exact enumeration.
  enum class Path { Box, Unbounded, FloatVertex, DualBound, Enumeration };
  Path path = Path::Enumeration;
};
// The recession cone is DGr_a ∩ DGr_b when the reaction cones are given
// (cheap), else computed from the negated normals of both domains.
ForceOverlap force_overlap(const Task& task, const ForceDomain& a, const ForceDomain& b,
                           const Cone* reaction_a = nullptr, const Cone* reaction_b = nullptr);

// Is there an observed orientation whose window [phi - tau, phi + tau] meets
// both closed ranges?
bool windows_meet(const TurnRange& a, const TurnRange& b, const Rational& tau);

struct Confusable {
  std::vector<ConfusablePair> pairs;  // only pairs with a flag set, by (i, j)
  ConfusableStats stats;
};

Confusable confusable_states(const StateModel& states);

}  // namespace fineplan
