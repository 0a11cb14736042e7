// fineplan locate TASK X Y PHI | --batch FILE: the classification and the
// primary state holding the configuration (null when free or in the obstacle).
#include <CLI/CLI.hpp>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/engine.h"
#include "apps/cli/output.h"
#include "apps/cli/query.h"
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
    return run_query(
        task_, batch_, {"X", "Y", "PHI"}, config_.words(),
        [](const std::vector<std::string>& w) { return configuration_arg(w[0], w[1], w[2]); },
        [](Engine& engine, const Configuration3& c) { return answer(engine, c); });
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
