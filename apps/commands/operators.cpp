// fineplan operators TASK X Y PHI [--json F] [--svg F] [--depth D]: the sphere
// of commanded directions of the state at the nominal configuration (X, Y,
// PHI) (as locate), partitioned into spherical triangles with exact rational
// vertices, each labelled with the outcomes that are possible somewhere on it
// in phase 2 (thesis 5.6, fig. 6.6's redistribution; states/operators.h
// outcome_sphere), and an equal-area picture of it.
#include <CLI/CLI.hpp>

#include <iostream>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/engine.h"
#include "apps/cli/output.h"
#include "io/operators_output.h"

namespace fineplan::cli {
namespace {

class Operators final : public Command {
 public:
  const char* name() const override { return "operators"; }
  const char* help() const override {
    return "the directions of a state partitioned by possible outcome, with a picture";
  }
  bool exact_only() const override { return true; }
  void declare(CLI::App& sub) override {
    task_.declare(sub);
    config_.declare(sub, "X", "Y", "PHI", "nominal x (mm), exact: 12.5, -7/3", "nominal y (mm)",
                    "nominal orientation: degrees, or t=P/Q, t=inf");
    sub.add_option("--json", json_, "write the JSON here instead of standard output");
    sub.add_option("--svg", svg_, "draw the partition here (equal-area, both hemispheres)");
    sub.add_option("--depth", depth_, "each octant cut into 4^D triangles (0 to 6; default 4)")
        ->check(CLI::Range(0, 6));
    timeout_.declare(sub);
  }
  int run() override {
    timeout_.arm();
    require_positional(config_.x, "X");
    require_positional(config_.y, "Y");
    require_positional(config_.phi, "PHI");
    const Configuration3 c = configuration_arg(config_.x, config_.y, config_.phi);
    OutputPlan out;
    out.file(json_, "--json");
    out.file(svg_, "--svg");
    ContactModel model = load_model(task_.path);
    Engine engine(model);
    const int state = contact_state(engine, c);
    const Topology& topo = engine.topology();
    const OperatorModel& ops = engine.operators();
    set_activity("partitioning the directions of state " + std::to_string(state));
    const std::vector<SphereTriangle> tris = outcome_sphere(ops, state, depth_);
    const std::string json = operators_json(model, topo, state, depth_, tris).dump(1) + "\n";
    if (!json_.empty()) out.put(json_, json);
    if (!svg_.empty()) out.put(svg_, operators_svg(model, topo, state, tris));
    out.commit();
    std::ostream& human = json_.empty() ? std::cerr : std::cout;
    if (json_.empty()) print_result(json);
    human << operators_table(model, topo, state, tris);
    std::string wrote = json_;
    if (!svg_.empty()) wrote += (wrote.empty() ? "" : ", ") + svg_;
    if (!wrote.empty()) human << "wrote: " << wrote << "\n";
    return 0;
  }

 private:
  TaskArg task_;
  ConfigArg config_;
  std::string json_, svg_;
  int depth_ = 4;
  TimeoutArg timeout_;
};

}  // namespace

std::unique_ptr<Command> make_operators() {
  return std::make_unique<Operators>();
}

}  // namespace fineplan::cli
