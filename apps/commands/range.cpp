// fineplan range TASK PHI1 PHI2: the primary states meeting [PHI1, PHI2].
#include <CLI/CLI.hpp>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/engine.h"
#include "apps/cli/output.h"
#include "io/json_output.h"
#include "io/topology_output.h"

namespace fineplan::cli {
namespace {

class Range final : public Command {
 public:
  const char* name() const override { return "range"; }
  const char* help() const override {
    return "the primary states meeting an orientation range PHI1..PHI2";
  }
  bool exact_only() const override { return true; }
  void declare(CLI::App& sub) override {
    task_.declare(sub);
    sub.add_option("PHI1", phi1_, "lower end: degrees, or t=P/Q, t=inf")->required();
    sub.add_option("PHI2", phi2_, "upper end")->required();
    timeout_.declare(sub);
  }
  int run() override {
    timeout_.arm();
    Orientation lo = orientation_arg(phi1_), hi = orientation_arg(phi2_);
    if (hi < lo) throw UsageError("PHI1 is above PHI2; list the lower end first");
    ContactModel model = load_model(task_.path);
    Engine engine(model);
    const Topology& topo = engine.topology();
    nlohmann::json states = nlohmann::json::array();
    for (int id : states_meeting(topo, lo, hi)) states.push_back(state_json(model, topo, id));
    print_result(
        nlohmann::json{{"range", {orientation_json(lo), orientation_json(hi)}}, {"states", states}}
            .dump(1) +
        "\n");
    return 0;
  }

 private:
  TaskArg task_;
  std::string phi1_, phi2_;
  TimeoutArg timeout_;
};

}  // namespace

std::unique_ptr<Command> make_range() {
  return std::make_unique<Range>();
}

}  // namespace fineplan::cli
