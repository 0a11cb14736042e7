// fineplan classify TASK X Y PHI | --batch FILE: free / contact / obstacle.
#include <CLI/CLI.hpp>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/output.h"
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
    if (batch_.given()) {
      batch_.refuse_with(config_.words());
      ContactModel model = load_model(task_.path);
      return batch_.run([&](const std::vector<std::string>& w) {
        expect_words(w, 3, "X Y PHI");
        return answer(model, configuration_arg(w[0], w[1], w[2]));
      });
    }
    require_positional(config_.x, "X");
    require_positional(config_.y, "Y");
    require_positional(config_.phi, "PHI");
    Configuration3 c = configuration_arg(config_.x, config_.y, config_.phi);
    ContactModel model = load_model(task_.path);
    print_result(answer(model, c).dump() + "\n");
    return 0;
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
