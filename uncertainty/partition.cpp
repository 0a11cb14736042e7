#include "uncertainty/partition.h"

#include <deque>
#include <stdexcept>

#include "kernel/certified.h"

namespace fineplan {
namespace {

// Degrees of an orientation as certified bounds, in (-180, 180].
RationalBounds degrees_of(const Orientation& phi) {
  return degrees_bounds(Turn::of(phi), Rational(1, Integer("1000000000000000000000000000000")));
}

// A rational turn below (lower) or above the orientation of `degrees`.
Turn turn_bound(const Rational& degrees, bool lower) {
  if (degrees >= 180 || degrees <= -180) return Turn{Rational(1), Rational(0)};
  RationalBounds t =
      tan_half_degrees_bounds(degrees, Rational(1, Integer("1000000000000000000000000000000")));
  return Turn::from_t(lower ? t.lo : t.hi);
}

}  // namespace

const char* to_string(Part p) {
  switch (p) {
    case Part::CcI:
      return "CcI";
    case Part::CiI:
      return "CiI";
    case Part::ClI:
      return "ClI";
  }
  return "?";
}

PartitionResult partition(const ContactModel& model, const Envelopes& env, const Rational& x,
                          const Rational& y, const Orientation& phi) {
  PartitionResult out;
  for (const ContactEnvelope& e : env.contacts)
    if (envelope_contains(model, e, x, y, phi)) out.contacts.push_back(e.contact);
  model.sort_by_name(out.contacts);
  out.nominal = classify<ExactPolicy>(model, x, y, phi).kind;
  if (!out.contacts.empty()) {
    out.part = Part::CcI;
  } else if (out.nominal == ConfigClass::Obstacle) {
    out.part = Part::CiI;
  } else if (out.nominal == ConfigClass::Free) {
    out.part = Part::ClI;
  } else {
    throw std::logic_error("partition: a nominal contact outside every CU");
  }
  return out;
}

MotionResult motion(const ContactModel& model, const Envelopes& env, const Rational& x1,
                    const Rational& y1, const Orientation& phi1, const Rational& x2,
                    const Rational& y2, const Orientation& phi2, int max_depth) {
  MotionResult out;
  out.nominal = classify<ExactPolicy>(model, x1, y1, phi1).kind;
  const Point2 p1{x1, y1}, p2{x2, y2};
  if (phi1 == phi2) {
    // A translation: exact.
    out.pieces = 1;
    Turn t = Turn::of(phi1);
    for (const ContactEnvelope& e : env.contacts) {
      if (!orientation_in_envelope(e, t)) continue;
      if (cut_meets_segment(model, e, p1, p2, arc_at(e, t))) {
        out.fine = true;
        out.contact = e.contact;
        return out;
      }
    }
    return out;
  }
  const RationalBounds d1 = degrees_of(phi1), d2 = degrees_of(phi2);
  const bool up = d2.lo > d1.hi || (d2.lo == d1.lo && d2.hi >= d1.hi);
  struct Piece {
    Rational s0, s1;
    int depth;
  };
  auto position = [&](const Rational& s) { return Point2{x1 + s * (x2 - x1), y1 + s * (y2 - y1)}; };
  // Certified degrees of phi(s) = (1 - s) phi1 + s phi2.
  auto degrees_at = [&](const Rational& s) {
    Rational lo = (1 - s) * d1.lo + s * d2.lo, hi = (1 - s) * d1.hi + s * d2.hi;
    return RationalBounds{lo, hi};
  };
  std::deque<Piece> todo{{Rational(0), Rational(1), 0}};
  while (!todo.empty()) {
    Piece pc = todo.front();
    todo.pop_front();
    ++out.pieces;
    RationalBounds a = degrees_at(pc.s0), b = degrees_at(pc.s1);
    Rational lo_deg = up ? a.lo : b.lo, hi_deg = up ? b.hi : a.hi;
    TurnRange orient{turn_bound(lo_deg, true), turn_bound(hi_deg, false), false};
    const Point2 q0 = position(pc.s0), q1 = position(pc.s1);
    const Rational sm = (pc.s0 + pc.s1) / 2;
    const Point2 qm = position(sm);
    RationalBounds m = degrees_at(sm);
    Turn m_lo = turn_bound(m.lo, true), m_hi = turn_bound(m.hi, false);
    bool open = false;
    for (const ContactEnvelope& e : env.contacts) {
      bool meets_orientation = false;
      for (const EnvelopeSpan& s : e.spans)
        meets_orientation = meets_orientation || s.extended.whole ||
                            direction_in_arc(s.extended.from.direction(), s.extended.to.direction(),
                                             orient.from.direction()) ||
                            direction_in_arc(orient.from.direction(), orient.to.direction(),
                                             s.extended.from.direction());
      if (!meets_orientation) continue;
      TurnRange theta = e.whole_turn
                            ? TurnRange{Turn{}, Turn{}, true}
                            : TurnRange{orient.from.turned(-e.tau), orient.to.turned(e.tau), false};
      if (!cut_meets_segment(model, e, q0, q1, theta)) continue;
      // Possibly in this CU: is the sample certainly in it?
      bool in_range = orientation_in_envelope(e, m_lo) && orientation_in_envelope(e, m_hi);
      if (in_range && (sign(e.tau) > 0 || e.whole_turn || m.lo == m.hi)) {
        TurnRange inner = e.whole_turn ? TurnRange{Turn{}, Turn{}, true}
                                       : TurnRange{m_hi.turned(-e.tau), m_lo.turned(e.tau), false};
        if (cut_contains(model, e, qm, inner)) {
          out.fine = true;
          out.contact = e.contact;
          out.at = sm;
          return out;
        }
      }
      open = true;
    }
    if (!open) continue;
    if (pc.depth >= max_depth || out.pieces + todo.size() >= 65536) {
      out.fine = true;
      out.certified = false;
      out.at = sm;
      return out;
    }
    todo.push_back({pc.s0, sm, pc.depth + 1});
    todo.push_back({sm, pc.s1, pc.depth + 1});
  }
  return out;
}

}  // namespace fineplan
