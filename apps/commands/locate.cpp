// fineplan locate TASK X Y PHI | --batch FILE: the classification and the
// primary state holding the configuration (null when free or in the obstacle).
#include <CLI/CLI.hpp>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/engine.h"
#include "apps/cli/output.h"
#include "io/json_output.h"
#include "io/topology_output.h"

namespace fineplan::cli {
namespace {

class Locate final : public Command {
 public:
  const char* name() const override { return "locate"; }
  const char* help() const override {
    return "the primary state (or free / obstacle) of a configuration";
  }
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
    const Topology& topo = engine.topology();
    ConfigurationLocation loc = locate(model, topo, c.x, c.y, c.phi);
    nlohmann::json out = classification_json(model, loc.classification, c.phi);
    out["state"] = loc.state >= 0 ? state_json(model, topo, loc.state) : nlohmann::json();
    return out;
  }
  TaskArg task_;
  ConfigArg config_;
  BatchArg batch_;
  TimeoutArg timeout_;
};

}  // namespace

std::unique_ptr<Command> make_locate() {
  return std::make_unique<Locate>();
}

}  // namespace fineplan::cli
