// fineplan partition TASK X Y PHI | --batch FILE: CcI / CiI / ClI of a
// configuration (4.56-4.58) and the contacts whose CU holds it.
#include <CLI/CLI.hpp>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/engine.h"
#include "apps/cli/output.h"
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
    if (batch_.given()) {
      batch_.refuse_with(config_.words());
      ContactModel model = load_model(task_.path);
      Engine engine(model);
      return batch_.run([&](const std::vector<std::string>& w) {
        expect_words(w, 3, "X Y PHI");
        return answer(engine, configuration_arg(w[0], w[1], w[2]));
      });
    }
    require_positional(config_.x, "X");
    require_positional(config_.y, "Y");
    require_positional(config_.phi, "PHI");
    Configuration3 c = configuration_arg(config_.x, config_.y, config_.phi);
    ContactModel model = load_model(task_.path);
    Engine engine(model);
    print_result(answer(engine, c).dump() + "\n");
    return 0;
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
