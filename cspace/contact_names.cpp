#include "cspace/contact_names.h"

#include <cstddef>

namespace fineplan {

std::string contact_names(const ContactModel& model, const std::vector<int>& ids,
                          const char* separator) {
  std::string s;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (i > 0) s += separator;
    s += model.contacts()[static_cast<std::size_t>(ids[i])].name;
  }
  return s;
}

}  // namespace fineplan
