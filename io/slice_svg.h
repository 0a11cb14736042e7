// A picture of one slice for a person: the static objects, the moving part at
// a chosen position, the C-obstacle boundary coloured by contact set, and the
// slice's vertices numbered, with a legend of their contact sets.
#pragma once

#include <optional>
#include <string>

#include "cspace/slice.h"

namespace fineplan {

struct SvgOptions {
  // Where to draw the moving part (its reference point P_r); default: the
  // slice vertex with the most contacts.
  std::optional<std::pair<double, double>> moving_at;
  std::string title;
};

template <class P>
std::string slice_svg(const ContactModel& model, const Slice<P>& slice, const SvgOptions& options);

}  // namespace fineplan
