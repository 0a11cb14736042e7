// fineplan classify TASK X Y PHI | --batch FILE: free / contact / obstacle.
#include <CLI/CLI.hpp>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/output.h"
#include "apps/cli/query.h"
#include "cspace/classify.h"
#include "io/json_output.h"

namespace fineplan::cli {
namespace {

class Classify final : public Command {
 public:
  const char* name() const override { return "classify"; }
  const char* help() const override { return "free / contact / obstacle at one configuration"; }
  void declare(CLI::App& sub) override {
    task_.declare(sub);
    config_.declare(sub);
    batch_.declare(sub);
    sub.allow_extras(false);
  }
  int run() override {
    return run_query(
        task_, batch_, {"X", "Y", "PHI"}, config_.words(),
        [](const std::vector<std::string>& w) { return configuration_arg(w[0], w[1], w[2]); },
        [](Engine& engine, const Configuration3& c) { return answer(engine.model(), c); });
  }

 private:
  static nlohmann::json answer(const ContactModel& model, const Configuration3& c) {
    return classification_json(model, classify<Policy>(model, c.x, c.y, c.phi), c.phi);
  }
  TaskArg task_;
  ConfigArg config_;
  BatchArg batch_;
};

}  // namespace

std::unique_ptr<Command> make_classify() {
  return std::make_unique<Classify>();
}

}  // namespace fineplan::cli
