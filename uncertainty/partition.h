// The partition of C under uncertainty (4.56-4.58) and the fine / gross
// motion test of definitions 4.1-4.2.
//
// CcI = the union of every contact's CU (4.56); CiI = Ci minus CcI (4.57) and
// ClI = Cl minus CcI (4.58), Ci / Cl the nominal obstacle and free sets. A
// configuration outside CcI is not a nominal contact (CU contains the nominal
// contact patch), so its nominal class decides between CiI and ClI.
#pragma once

#include <string>
#include <vector>

#include "cspace/classify.h"
#include "uncertainty/envelope.h"

namespace fineplan {

enum class Part { CcI, CiI, ClI };
const char* to_string(Part p);

struct PartitionResult {
  Part part = Part::ClI;
  std::vector<int> contacts;  // whose CU holds the configuration, ordered by name
  ConfigClass nominal = ConfigClass::Free;
};

PartitionResult partition(const ContactModel& model, const Envelopes& env, const Rational& x,
                          const Rational& y, const Orientation& phi);

// The straight path (x, y, phi) from c1 to c2 in the coordinates (x, y, phi in
// degrees), s in [0, 1]. Fine (4.1) when it meets CcI, gross (4.2) when it
// lies in ClI. Decided exactly for a translation (phi1 = phi2: the positions'
// segment ⊕ the arc of each CUl). With rotation, by bisection of s: a piece is
// cleared when its certified superset (its segment of positions against the
// cut widened to the piece's orientations) misses every CU, and the path is
// fine as soon as a sample point is certainly in a CU (the arc shrunk to the
// sample's certified orientation bounds); a piece still undecided at the
// depth limit (or when 65536 pieces are open) counts as fine with
// certified = false.
struct MotionResult {
  bool fine = false;
  bool certified = true;
  int contact = -1;        // a contact whose CU the path meets (fine)
  Rational at;             // the parameter s of a point in it, or of the undecided piece
  std::size_t pieces = 0;  // pieces examined
  ConfigClass nominal = ConfigClass::Free;  // of the path when it misses CcI
};

MotionResult motion(const ContactModel& model, const Envelopes& env, const Rational& x1,
                    const Rational& y1, const Orientation& phi1, const Rational& x2,
                    const Rational& y2, const Orientation& phi2, int max_depth = 24);

}  // namespace fineplan
