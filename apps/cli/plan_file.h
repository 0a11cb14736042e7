// A plan file (fineplan plan --json) read for `verify` and `view`: its JSON
// and its claims (io/plan_output.h, plan_claims), or UsageError (exit 2)
// naming the file and what is wrong.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "planner/verify.h"

namespace fineplan::cli {

// The claims; the file's JSON too when `json` is given.
PlanClaims read_plan_file(const std::string& path, nlohmann::json* json = nullptr);

}  // namespace fineplan::cli
