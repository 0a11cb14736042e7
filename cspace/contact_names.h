// The names of a list of basic contacts joined for a person (tables, picture
// labels, messages): "v0/corner.e2 v1/corner.e2". JSON writes the list itself
// (io/json_output.h, contacts_json).
#pragma once

#include <string>
#include <vector>

#include "cspace/contact_model.h"

namespace fineplan {

std::string contact_names(const ContactModel& model, const std::vector<int>& ids,
                          const char* separator = " ");

}  // namespace fineplan
