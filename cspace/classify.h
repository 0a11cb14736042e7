// What touches what at one configuration (INTERFACE §2), decided through the
// C-surface functions of the basic contacts and of the convex piece pairs.
#pragma once

#include <memory>
#include <vector>

#include "cspace/contact_model.h"
#include "cspace/policy.h"

namespace fineplan {

class AlgebraicReal;
class RootNumber;

enum class ConfigClass { Free, Contact, Obstacle };
const char* to_string(ConfigClass c);

struct Classification {
  ConfigClass kind = ConfigClass::Free;
  std::vector<int> contacts;  // occurring basic contacts, ordered by name
  int order = 0;              // rank of their C-surface gradients in (x, y, q)
};

// The configuration (x, y, phi) with rational phi. ExactPolicy: every sign
// exact (a semi-static double filter, exact fallback, counted as predicate
// "classify.sign", kernel/predicate.h).
// FloatPolicy: doubles with FloatPolicy::eps.
template <class P>
Classification classify(const ContactModel& model, const Rational& x, const Rational& y,
                        const Orientation& phi);

// The configuration (x, y, phi) with t = tan(phi/2) a real algebraic number:
// every sign is the exact sign of a polynomial in t at the root.
Classification classify_at_root(const ContactModel& model, const Rational& x, const Rational& y,
                                const AlgebraicReal& t);
// The same with (x, y) in Q(t*) (e.g. a vertex of an event slice).
Classification classify_at_root(const ContactModel& model, const RootNumber& x, const RootNumber& y,
                                const std::shared_ptr<const AlgebraicReal>& t);

// Rank of a set of vectors in Q^3 (exact Gaussian elimination).
int exact_rank(std::vector<std::array<Rational, 3>> rows);
int float_rank(std::vector<std::array<double, 3>> rows, double eps);

}  // namespace fineplan
