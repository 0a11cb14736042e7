// The critical orientations of a task's contact space (DESIGN §3-4, issue 3):
// the orientations t = tan(phi/2) at which the combinatorial structure of the
// slice (cspace/slice.h) may change. Between two consecutive ones the slice is
// combinatorially constant, which is what certifies a cell of the sweep.
//
// Every value is exact: a real algebraic number (kernel/algebraic.h) or
// t = inf (phi = 180 deg). The events (thesis 2.68-2.73, 2.84-2.86, 2.96):
//   Parallel    an edge of a static convex piece parallel to an edge of a
//               moving convex piece (diagonals included): the applicable
//               contacts can only change here;
//   Coincident  two candidate lines with parallel normals for every t become
//               the same line, their closed patches meeting;
//   Triple      three lines through one point lying on their three closed
//               patches: three candidates, or a candidate and a vertex-pair
//               point (a - R b, on the lines of the four contacts of that
//               vertex pair), or two vertex-pair points coinciding;
//   WindowEnd   an end of task.orientation_window;
//   Phi180      t = inf, whenever it is inside the window (always without one).
// critical_orientations.cpp proves that these are all, and that its pruning
// (applicability per sub-interval, interval boxes per piece of <= 10 deg)
// never drops one.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "cspace/arithmetic.h"
#include "cspace/contact_model.h"
#include "kernel/algebraic.h"

namespace fineplan {

// t = tan(phi/2), or t = inf (phi = 180 deg), which orders last; t in the
// arithmetic A (cspace/arithmetic.h).
template <class A>
struct BasicOrientationValue {
  using Root = typename A::Root;
  bool infinite = false;
  Root t{};  // meaningful when !infinite

  static BasicOrientationValue of(const Orientation& o) {
    if (o.is_infinite()) return at_infinity();
    return {false, A::root(o.t())};
  }
  static BasicOrientationValue finite(Root v) { return {false, std::move(v)}; }
  static BasicOrientationValue at_infinity() { return {true, Root{}}; }
  // "inf", or the decimal of t (certified in the exact arithmetic).
  std::string to_string(int digits = 20) const {
    return infinite ? std::string("inf") : A::to_string(t, digits);
  }
};
// -1, 0, +1 (exact, or within the float tolerance); inf is greater than
// every finite t.
template <class A>
int compare(const BasicOrientationValue<A>& a, const BasicOrientationValue<A>& b) {
  if (a.infinite || b.infinite) return static_cast<int>(a.infinite) - static_cast<int>(b.infinite);
  return A::compare(a.t, b.t);
}
// A strict weak order for sorts (exact in both arithmetics).
template <class A>
bool sort_before(const BasicOrientationValue<A>& a, const BasicOrientationValue<A>& b) {
  if (a.infinite || b.infinite) return !a.infinite && b.infinite;
  return A::root_less(a.t, b.t);
}
using OrientationValue = BasicOrientationValue<ExactArithmetic>;
inline bool operator==(const OrientationValue& a, const OrientationValue& b) {
  return compare(a, b) == 0;
}
inline bool operator<(const OrientationValue& a, const OrientationValue& b) {
  return compare(a, b) < 0;
}

enum class EventKind { Parallel, Coincident, Triple, WindowEnd, Phi180 };
const char* to_string(EventKind k);

template <class A>
struct BasicCriticalOrientation {
  BasicOrientationValue<A> at;
  // One entry per cause (several causes may share one t; merged exactly).
  std::vector<EventKind> kinds;
  // Per cause, the basic-contact ids involved, ordered by name: the two lines
  // of a Coincident event, the three lines of a Triple one (for a vertex-pair
  // point: the candidate and the type-1 and type-2 contacts of that vertex
  // pair whose points are at the starts of their edges; for two coinciding
  // vertex-pair points, those two of the first and the type-1 one of the
  // second), for a Parallel
  // one the flush contacts of the two edges (the type-1 contacts of the moving
  // edge's ends on the static edge if that edge is a real edge, the type-2
  // contacts of the static edge's ends on the moving edge if that one is);
  // empty for WindowEnd and Phi180. At t = inf only WindowEnd, Phi180 and
  // Parallel causes are recorded (t = inf is an event whenever it is in the
  // window, so the others would add nothing).
  std::vector<std::vector<int>> causes;
};
using CriticalOrientation = BasicCriticalOrientation<ExactArithmetic>;

// What the pruning did (per piece of a sub-interval between parallel events).
struct EventStats {
  // Edge pairs (static piece edge x moving piece edge) examined for
  // parallelism; their quadratics are solved once per pair of directions.
  std::size_t parallel_candidates = 0;
  // Summed over the pieces: the combinations a search without pruning would
  // consider there: every unordered triple of basic contacts, every contact
  // with every vertex pair, every pair of contacts whose normals are parallel
  // for all t, and every pair of vertex pairs at equal distances (|a - a'| =
  // |b - b'|, without which their points never coincide).
  std::size_t triple_candidates = 0;
  // Of those, dropped because they are not made of applicable contacts of the
  // sub-interval (three candidates; a candidate and a vertex pair; two
  // candidates), or because their polynomial vanishes identically.
  std::size_t pruned_by_applicability = 0;
  // Of the rest, dropped because their interval boxes over the piece share no
  // point.
  std::size_t pruned_by_box = 0;
  // Of the rest, dropped because an exact interval enclosure of their event
  // polynomial over the piece excludes zero (after removing the factor of a
  // root at a sub-interval end, an event already), or because nothing is
  // left of it.
  std::size_t pruned_by_enclosure = 0;
  // Calls of AlgebraicReal::real_roots(_in): the parallel quadratics (once per
  // pair of directions) and the combinations that survived every rule, once
  // per piece.
  std::size_t root_isolations = 0;
  // Roots that passed their exact check (in the window, inside the
  // sub-interval, the common point on the closed patches): one per
  // (polynomial, root), before merging equal orientations.
  std::size_t real_events = 0;
  // Sub-intervals between parallel events, and pieces (<= 10 deg) of them.
  std::size_t sub_intervals = 0, pieces = 0;
};

// The critical orientations inside the task's orientation window (the whole
// circle when absent), sorted, distinct (equal t merged exactly; in the float
// arithmetic within its merge tolerance), t = inf last. Instantiated for
// ExactArithmetic and FloatArithmetic.
template <class A>
std::vector<BasicCriticalOrientation<A>> basic_critical_orientations(const ContactModel& model,
                                                                     EventStats* stats = nullptr);
inline std::vector<CriticalOrientation> critical_orientations(const ContactModel& model,
                                                              EventStats* stats = nullptr) {
  return basic_critical_orientations<ExactArithmetic>(model, stats);
}

}  // namespace fineplan
