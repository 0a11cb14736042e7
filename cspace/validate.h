// The refusals of INTERFACE §1 that need contact geometry.
#pragma once

#include "cspace/contact_model.h"

namespace fineplan {

// Throws TaskError when the start configuration is not free (it touches or
// overlaps a static object), naming the start's line and column.
void validate_task_geometry(const ContactModel& model);

}  // namespace fineplan
