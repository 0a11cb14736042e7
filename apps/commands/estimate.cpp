// fineplan estimate TASK X Y PHI FX FY TAU | --batch FILE: every state in
// which the observation can occur (thesis 5.5, 6.3.1; STATES.md P7): the
// observed gripper configuration (X, Y, PHI) and the sensed force (FX, FY in N,
// TAU in N mm, gripper frame).
#include <CLI/CLI.hpp>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/engine.h"
#include "apps/cli/output.h"
#include "apps/cli/query.h"
#include "io/json_output.h"
#include "io/states_output.h"

namespace fineplan::cli {
namespace {

struct Observation {
  Configuration3 c;
  Rational fx, fy, tau;
};

class Estimate final : public Command {
 public:
  const char* name() const override { return "estimate"; }
  const char* help() const override {
    return "the states in which an observed configuration and sensed force can occur";
  }
  // fineplan-float answers with StateModel::estimate_float (its sets built
  // exactly, every test in double) and says so: "arithmetic": "float".
  bool exact_only() const override { return false; }
  void declare(CLI::App& sub) override {
    task_.declare(sub);
    config_.declare(sub, "X", "Y", "PHI", "observed x (mm), exact: 12.5, -7/3", "observed y (mm)",
                    "observed orientation: degrees, or t=P/Q, t=inf");
    sub.add_option("FX", fx_, "sensed force x (N, gripper frame)");
    sub.add_option("FY", fy_, "sensed force y (N, gripper frame)");
    sub.add_option("TAU", tau_,
                   "sensed torque about the reference point (N mm, counter-clockwise)");
    batch_.declare(sub);
    timeout_.declare(sub);
  }
  int run() override {
    timeout_.arm();
    std::vector<std::string> words = config_.words();
    words.insert(words.end(), {fx_, fy_, tau_});
    return run_query(
        task_, batch_, {"X", "Y", "PHI", "FX", "FY", "TAU"}, words,
        [](const std::vector<std::string>& w) {
          return Observation{configuration_arg(w[0], w[1], w[2]), number_arg(w[3], "FX"),
                             number_arg(w[4], "FY"), number_arg(w[5], "TAU")};
        },
        [](Engine& engine, const Observation& o) { return answer(engine, o); });
  }

 private:
  static nlohmann::json answer(Engine& engine, const Observation& o) {
    const ContactModel& model = engine.model();
    check_in_window(model, o.c.phi, "PHI");
    // The complementary candidates in the exact build (the float build's
    // estimate_float knows the primary states only).
    const StateModel& states = Policy::exact ? engine.states_with_complementary() : engine.states();
    const Vec3 g{o.fx, o.fy, o.tau / model.task().rho};
    const StateModel::Estimate e = Policy::exact ? states.estimate(o.c.x, o.c.y, o.c.phi, g)
                                                 : states.estimate_float(o.c.x, o.c.y, o.c.phi, g);
    nlohmann::json out = estimate_json(model, states, e, o.c.phi);
    if (!Policy::exact) out["arithmetic"] = "float";
    return out;
  }

  TaskArg task_;
  ConfigArg config_;
  std::string fx_, fy_, tau_;
  BatchArg batch_;
  TimeoutArg timeout_;
};

}  // namespace

std::unique_ptr<Command> make_estimate() {
  return std::make_unique<Estimate>();
}

}  // namespace fineplan::cli
