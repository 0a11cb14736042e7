// fineplan view TASK [--plan PLAN] [--html F] [--state S] [--step DEG]: the
// contact space in (x, y, q = rho phi) as one self-contained HTML page
// (io/view_scene.h, io/view_html.h): the C-obstacle boundary by contact, the
// C-edges and C-vertices, the slice at a chosen orientation, one state's DR
// and DC, and a plan file's approach and nodes. Display only: the surfaces
// are sampled in double from the exact cells and curves. Exit 0, 2 on bad
// input or a plan file that cannot be read.
#include <CLI/CLI.hpp>

#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/engine.h"
#include "apps/cli/output.h"
#include "apps/cli/plan_file.h"
#include "io/view_html.h"
#include "io/view_scene.h"

namespace fineplan::cli {
namespace {

class View final : public Command {
 public:
  const char* name() const override { return "view"; }
  const char* help() const override {
    return "the contact space, a state's DR and DC and a plan as a 3-D page for the browser";
  }
  bool exact_only() const override { return true; }
  void declare(CLI::App& sub) override {
    task_.declare(sub);
    sub.add_option("--plan", plan_path_, "a plan file (fineplan plan --json) to draw");
    sub.add_option("--html", html_, "write the page here (default: fineplan-view.html)");
    state_option_ =
        sub.add_option("--state", state_,
                       "the state whose DR and DC are drawn (default: the goal's state; -1: none)")
            ->check(CLI::Range(-1, 1000000));
    sub.add_option("--step", step_,
                   "the orientation step of the surfaces and slices, degrees (default 1)")
        ->check(CLI::Range(0.05, 30.0));
    timeout_.declare(sub);
  }
  int run() override {
    timeout_.arm();
    if (html_.empty()) html_ = "fineplan-view.html";
    OutputPlan out;
    out.file(html_, "--html");
    nlohmann::json plan;
    if (!plan_path_.empty()) (void)read_plan_file(plan_path_, &plan);
    // three.js first: a missing package is refused before the work.
    ViewerAssets assets;
    try {
      assets = viewer_assets(three_directory());
    } catch (const ViewerAssetsMissing& e) {
      throw UsageError(e.what());
    }
    ContactModel model = load_model(task_.path);
    Engine engine(model);
    // DR and DC need both envelopes (whose run holds the topology); without a
    // state to focus on, the topology alone.
    const bool focus = state_given() ? state_ >= 0 : model.task().goal.has_value();
    set_activity("computing the contact space of " + task_.path);
    const EnvelopeRun* env = focus ? &engine.envelopes() : nullptr;
    const Topology& topo = env != nullptr ? env->topo : engine.topology();
    const int n = static_cast<int>(topo.states.states.size());
    if (state_ >= n)
      throw UsageError("--state " + std::to_string(state_) + ": " + task_.path +
                       " has states 0 to " + std::to_string(n - 1));
    ViewOptions options;
    options.step_deg = step_;
    options.focus_state = !focus ? -1 : state_given() ? state_ : goal_state_or_none(model, topo);
    if (env != nullptr) {
      options.cu = &env->cu;
      options.cur = &env->cur;
    }
    options.plan = plan_path_.empty() ? nullptr : &plan;
    set_activity("sampling the contact space of " + task_.path + " for the page");
    const nlohmann::json scene = view_scene(model, topo, options);
    out.put(html_, view_html(scene, assets));
    out.commit();
    const auto& c = scene["counts"];
    std::cerr << "wrote: " << html_ << " (" << c["states"] << " states, " << c["triangles"]
              << " triangles, " << c["curves"] << " C-edge curves, " << c["points"]
              << " C-vertices, " << c["slices"] << " slices"
              << (scene["focus"].is_null() ? std::string()
                                           : ", DR and DC of s" + scene["focus"]["state"].dump())
              << (plan_path_.empty() ? std::string() : ", the plan of " + plan_path_)
              << "); open it in a browser\n";
    return 0;
  }

 private:
  bool state_given() const { return state_option_->count() > 0; }

  TaskArg task_;
  std::string plan_path_, html_;
  int state_ = -1;
  CLI::Option* state_option_ = nullptr;
  double step_ = 1;
  TimeoutArg timeout_;
};

}  // namespace

std::unique_ptr<Command> make_view() {
  return std::make_unique<View>();
}

}  // namespace fineplan::cli
