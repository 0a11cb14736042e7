#include "apps/cli/plan_file.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "apps/cli/args.h"
#include "io/plan_output.h"

namespace fineplan::cli {

PlanClaims read_plan_file(const std::string& path, nlohmann::json* json) {
  std::ifstream in(path);
  if (!in) throw UsageError(path + ": cannot read the plan file");
  std::ostringstream text;
  text << in.rdbuf();
  try {
    nlohmann::json j = nlohmann::json::parse(text.str());
    PlanClaims claims = plan_claims(j);
    if (json != nullptr) *json = std::move(j);
    return claims;
  } catch (const nlohmann::json::parse_error& e) {
    throw UsageError(path + ": not JSON (" + e.what() + ")");
  } catch (const std::runtime_error& e) {
    throw UsageError(path + ": " + e.what());
  }
}

}  // namespace fineplan::cli
