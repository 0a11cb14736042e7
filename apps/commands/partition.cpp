// fineplan partition TASK X Y PHI | --batch FILE: CcI / CiI / ClI of a
// configuration (4.56-4.58) and the contacts whose CU holds it.
#include <CLI/CLI.hpp>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/engine.h"
#include "apps/cli/output.h"
#include "apps/cli/query.h"
#include "io/json_output.h"
#include "uncertainty/partition.h"

namespace fineplan::cli {
namespace {

class Partition final : public Command {
 public:
  const char* name() const override { return "partition"; }
  const char* help() const override { return "CcI / CiI / ClI of a configuration (4.56-4.58)"; }
  bool exact_only() const override { return true; }
  void declare(CLI::App& sub) override {
    task_.declare(sub);
    config_.declare(sub);
    batch_.declare(sub);
    timeout_.declare(sub);
  }
  int run() override {
    timeout_.arm();
    return run_query(
        task_, batch_, {"X", "Y", "PHI"}, config_.words(),
        [](const std::vector<std::string>& w) { return configuration_arg(w[0], w[1], w[2]); },
        [](Engine& engine, const Configuration3& c) { return answer(engine, c); });
  }

 private:
  static nlohmann::json answer(Engine& engine, const Configuration3& c) {
    const ContactModel& model = engine.model();
    check_in_window(model, c.phi, "PHI");
    PartitionResult p = partition(model, engine.envelopes().cu, c.x, c.y, c.phi);
    nlohmann::json names = nlohmann::json::array();
    for (int k : p.contacts) names.push_back(model.contacts()[static_cast<std::size_t>(k)].name);
    return {{"part", to_string(p.part)},
            {"contacts", names},
            {"nominal", to_string(p.nominal)},
            {"orientation", orientation_json(c.phi)}};
  }
  TaskArg task_;
  ConfigArg config_;
  BatchArg batch_;
  TimeoutArg timeout_;
};

}  // namespace

std::unique_ptr<Command> make_partition() {
  return std::make_unique<Partition>();
}

}  // namespace fineplan::cli
