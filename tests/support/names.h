// Contact names of a set of basic-contact ids, for test messages (header-only).
#pragma once

#include <string>
#include <vector>

#include "cspace/contact_model.h"

namespace fineplan::testing_support {

inline std::vector<std::string> contact_names(const ContactModel& m, const std::vector<int>& ids) {
  std::vector<std::string> out;
  out.reserve(ids.size());
  for (int id : ids) out.push_back(m.contacts()[id].name);
  return out;
}

}  // namespace fineplan::testing_support
