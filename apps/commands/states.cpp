// fineplan states TASK [--json F] [--svg DIR]: the states of the task (thesis chapter 5):
// every primary state with its contact set, order, kind and orientation
// pieces, per piece its nominal reaction directions DGr_n (5.3.2) as an exact
// cone in the gripper frame, and per piece of its realization under deviation
// the reaction cone DGr (5.4.2) and the force domain DGr ⊕ Ug(0) of DG (5.5.2);
// then the complementary states (S2, states/complementary.h: contact sets that
// occur only under deviation, with their pieces and a certified witness of
// D(CB), ids after the primary ones) and the confusable pairs of states
// (5.5.3, states/confusable.h).
// --svg draws DR and DC, DGr in the dual plane and DG (io/states_svg.h).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/engine.h"
#include "apps/cli/output.h"
#include "cspace/topology.h"
#include "io/states_output.h"
#include "io/states_svg.h"
#include "states/complementary.h"
#include "states/confusable.h"
#include "states/observation.h"
#include "states/reaction.h"

namespace fineplan::cli {
namespace {

// The pictures are drawn in double precision: every coordinate must fit.
bool drawable(const ContactModel& model) {
  auto fits = [](const Rational& v) { return std::fabs(v.get_d()) < 1e150; };
  bool ok = fits(model.task().rho);
  for (const Point2& b : model.task().moving.vertices) ok = ok && fits(b.x) && fits(b.y);
  for (const StaticObject& o : model.task().statics)
    for (const Point2& v : o.vertices) ok = ok && fits(v.x) && fits(v.y);
  return ok;
}

class States final : public Command {
 public:
  const char* name() const override { return "states"; }
  const char* help() const override {
    return "the states of the task: contact sets, pieces, nominal reaction cones (chapter 5)";
  }
  bool exact_only() const override { return true; }
  void declare(CLI::App& sub) override {
    task_.declare(sub);
    sub.add_option("--json", json_, "write the JSON here instead of standard output");
    sub.add_option("--svg", svg_dir_, "draw DR and DC, DGr in the dual plane and DG here");
    timeout_.declare(sub);
  }
  int run() override;

 private:
  TaskArg task_;
  std::string json_, svg_dir_;
  TimeoutArg timeout_;
};

int States::run() {
  timeout_.arm();
  OutputPlan out;
  out.file(json_, "--json");
  out.directory(svg_dir_, "--svg");
  ContactModel model = load_model(task_.path);
  warn_without_rho(model);
  if (!svg_dir_.empty() && !drawable(model))
    throw UsageError(
        "--svg draws in double precision and the task has coordinates beyond 1e150; leave out "
        "--svg, or draw a scaled copy of the task");
  const auto t0 = std::chrono::steady_clock::now();
  Topology topo;
  {
    set_activity("computing the contact-space slices of " + task_.path);
    Progress bar("fineplan states: slices");
    topo = topology(model, [&](std::size_t d, std::size_t t) { bar(d, t); });
  }
  set_activity("computing the nominal reaction cones of " + task_.path);
  const auto reactions = nominal_reactions(model, topo);
  set_activity("computing the envelopes and the reaction cones under deviation of " + task_.path);
  const StateModel observable(model, topo);
  set_activity("computing the confusable pairs of states of " + task_.path);
  const auto t1 = std::chrono::steady_clock::now();
  const Confusable confusable = confusable_states(observable);
  const auto t2 = std::chrono::steady_clock::now();
  set_activity("computing the complementary states of " + task_.path);
  const ComplementaryStates complementary = complementary_states(observable);
  const auto t3 = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(t3 - t0).count();
  const double pairs_seconds = std::chrono::duration<double>(t2 - t1).count();
  const double complementary_seconds = std::chrono::duration<double>(t3 - t2).count();
  set_activity("writing the outputs of " + task_.path);
  nlohmann::json j = states_json(model, topo, reactions, observable, &complementary);
  j["confusable"] = confusable_json(confusable);
  const std::vector<Contiguity> contiguity = possible_contiguity(observable);
  j["contiguity"] = contiguity_json(contiguity);
  const std::string json = j.dump(1) + "\n";
  std::vector<std::pair<std::string, std::string>> pictures;
  if (!svg_dir_.empty()) {
    set_activity("drawing the pictures of " + task_.path);
    pictures = states_pictures(observable, reactions);
    out.put_into(svg_dir_, pictures);
  }
  if (!json_.empty()) out.put(json_, json);
  out.commit();
  std::ostream& human = json_.empty() ? std::cerr : std::cout;
  if (json_.empty()) print_result(json);
  human << states_table(model, topo, reactions, observable, &complementary);
  human << contiguity_table(contiguity);
  human << confusable_table(model, topo, confusable);
  char line[128];
  std::snprintf(line, sizeof line,
                "time: %.2f s (confusable pairs %.2f s, complementary states %.2f s)\n", seconds,
                pairs_seconds, complementary_seconds);
  human << line;
  std::string wrote = json_;
  if (!svg_dir_.empty())
    wrote += (wrote.empty() ? "" : ", ") + std::to_string(pictures.size()) + " pictures in " +
             svg_dir_ + "/";
  if (!wrote.empty()) human << "wrote: " << wrote << "\n";
  return 0;
}

}  // namespace

std::unique_ptr<Command> make_states() {
  return std::make_unique<States>();
}

}  // namespace fineplan::cli
