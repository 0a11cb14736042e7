// fineplan plan TASK [--json F] [--dot F] [--svg F] [--depth D] [--max-repeats K]: the
// complete contingent plan of the task (thesis chapter 6, planner/plan.h): a
// direction for every node the executor can tell apart, certified on the
// sphere triangles of outcome_sphere, with the soft circuits and the
// certificate; --dot the plan's graph, --svg that graph drawn by Graphviz
// (figs 7.34-7.37). Exit 0 with a complete plan, 3 with the nodes that have none
// and what blocks each, 2 when the goal is refused (planner/final_states.h).
#include <CLI/CLI.hpp>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/engine.h"
#include "apps/cli/output.h"
#include "io/plan_output.h"
#include "planner/plan.h"

namespace fineplan::cli {
namespace {

class Plan final : public Command {
 public:
  const char* name() const override { return "plan"; }
  const char* help() const override {
    return "the complete contingent plan of the task, with its certificate (chapter 6)";
  }
  // fineplan-float plans with the float build's triangle labels
  // (OperatorModel::triangle_outcomes_float) and says so: "arithmetic": "float".
  bool exact_only() const override { return false; }
  void declare(CLI::App& sub) override {
    task_.declare(sub);
    sub.add_option("--json", json_, "write the plan file here instead of standard output");
    sub.add_option("--dot", dot_, "write the plan's graph here (Graphviz)");
    sub.add_option("--svg", svg_, "draw the plan's graph here (needs Graphviz's dot)");
    sub.add_option("--depth", options_.depth,
                   "each octant of the directions cut into 4^D triangles (0 to 5; default 3)")
        ->check(CLI::Range(0, 5));
    sub.add_option("--max-repeats", options_.max_repeats,
                   "the bound on each soft circuit's repetitions (default 3)")
        ->check(CLI::Range(1, 1000));
    timeout_.declare(sub);
  }
  int run() override {
    timeout_.arm();
    OutputPlan out;
    out.file(json_, "--json");
    out.file(dot_, "--dot");
    out.file(svg_, "--svg");
    ContactModel model = load_model(task_.path);
    warn_without_rho(model);
    Engine engine(model);
    set_activity("computing the contact space of " + task_.path);
    try {
      (void)final_states(model, engine.topology());
    } catch (const GoalRefused& e) {
      throw UsageError(task_.path + ": " + e.what());
    }
    set_activity("computing the states of " + task_.path);
    const StateModel& states = engine.states();
    set_activity("computing the confusable pairs of states of " + task_.path);
    const Confusable confusable = confusable_states(states);
    set_activity("labelling the directions of every state of " + task_.path);
    Progress bar("fineplan plan: directions");
    PlanOptions options = options_;
    options.float_labels = !Policy::exact;
    const TaskPlan plan = plan_task(
        states, engine.operators(), confusable, options,
        [&](int d, int t) { bar(static_cast<std::size_t>(d), static_cast<std::size_t>(t)); });
    const std::string json = plan_json(model, engine.topology(), plan).dump(1) + "\n";
    if (!json_.empty()) out.put(json_, json);
    const std::string dot = plan_dot(plan);
    if (!dot_.empty()) out.put(dot_, dot);
    if (!svg_.empty()) draw(out, dot);
    out.commit();
    std::ostream& human = json_.empty() ? std::cerr : std::cout;
    if (json_.empty()) print_result(json);
    human << plan_table(model, plan);
    std::string wrote = json_;
    if (!dot_.empty()) wrote += (wrote.empty() ? "" : ", ") + dot_;
    if (!svg_.empty()) wrote += (wrote.empty() ? "" : ", ") + svg_;
    if (!wrote.empty()) human << "wrote: " << wrote << "\n";
    return plan.complete() ? 0 : 3;
  }

 private:
  // The graph through Graphviz into --svg's temporary; without Graphviz the
  // picture is left out with a message (the other outputs are written).
  void draw(OutputPlan& out, const std::string& dot) {
    set_activity("drawing the plan with Graphviz");
    const std::filesystem::path src = std::filesystem::temp_directory_path() /
                                      ("fineplan-plan-" + std::to_string(::getpid()) + ".dot");
    std::ofstream(src) << dot;
    const int status = run_program({"dot", "-Tsvg", src.string(), "-o", out.temporary(svg_)});
    std::filesystem::remove(src);
    if (status != 0) {
      out.drop(svg_);
      std::cerr << "fineplan: Graphviz 'dot' did not run; the plan's picture " << svg_
                << " is left out (apt-get install graphviz)\n";
      svg_.clear();
    }
  }

  TaskArg task_;
  std::string json_, dot_, svg_;
  PlanOptions options_;
  TimeoutArg timeout_;
};

}  // namespace

std::unique_ptr<Command> make_plan() {
  return std::make_unique<Plan>();
}

}  // namespace fineplan::cli
