// fineplan verify TASK PLAN: re-checks every claim of a plan file against the
// task, independently of the search (planner/verify.h), and names the first
// false one. Exit 0 valid, 3 invalid, 2 when the file cannot be read.
#include <CLI/CLI.hpp>

#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/engine.h"
#include "apps/cli/output.h"
#include "apps/cli/plan_file.h"
#include "planner/verify.h"

namespace fineplan::cli {
namespace {

class Verify final : public Command {
 public:
  const char* name() const override { return "verify"; }
  const char* help() const override {
    return "re-check every claim of a plan file against the task";
  }
  bool exact_only() const override { return true; }
  void declare(CLI::App& sub) override {
    task_.declare(sub);
    sub.add_option("PLAN", plan_path_, "the plan file (fineplan plan --json)");
    timeout_.declare(sub);
  }
  int run() override {
    timeout_.arm();
    require_positional(plan_path_, "PLAN");
    const PlanClaims claims = read_plan_file(plan_path_);
    ContactModel model = load_model(task_.path);
    Engine engine(model);
    set_activity("computing the states of " + task_.path);
    const StateModel& states = engine.states();
    set_activity("computing the confusable pairs of states of " + task_.path);
    const Confusable confusable = confusable_states(states);
    set_activity("checking the claims of " + plan_path_);
    Verdict v;
    try {
      v = verify_plan(states, engine.operators(), confusable, claims);
    } catch (const GoalRefused& e) {
      v.valid = false;
      v.first_false = std::string("goal: ") + e.what();
    }
    nlohmann::json out = {{"valid", v.valid}, {"checked", v.checked}};
    if (!v.valid) out["first_false_claim"] = v.first_false;
    print_result(out.dump() + "\n");
    std::cerr << (v.valid ? "valid: " : "invalid: ") << v.checked << " claims checked"
              << (v.valid ? "" : "; the first false one: " + v.first_false) << "\n";
    return v.valid ? 0 : 3;
  }

 private:
  TaskArg task_;
  std::string plan_path_;
  TimeoutArg timeout_;
};

}  // namespace

std::unique_ptr<Command> make_verify() {
  return std::make_unique<Verify>();
}

}  // namespace fineplan::cli
