// fineplan uncertainty TASK [--json F] [--svg DIR] [--at X Y PHI] [--slack S]
// [--no-regions]: the composed uncertainty and every contact's envelopes CU
// and CUr, with each cell's CGAL region.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/engine.h"
#include "apps/cli/output.h"
#include "io/envelope_output.h"
#include "uncertainty/cell_region.h"

namespace fineplan::cli {
namespace {

// The pictures are drawn in double precision: every coordinate must fit.
bool drawable(const ContactModel& model, const PictureOptions& at) {
  auto fits = [](const Rational& v) { return std::fabs(v.get_d()) < 1e150; };
  bool ok = fits(at.x) && fits(at.y);
  for (const Point2& b : model.task().moving.vertices) ok = ok && fits(b.x) && fits(b.y);
  for (const StaticObject& o : model.task().statics)
    for (const Point2& v : o.vertices) ok = ok && fits(v.x) && fits(v.y);
  return ok;
}

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

class Uncertainty final : public Command {
 public:
  const char* name() const override { return "uncertainty"; }
  const char* help() const override {
    return "the composed uncertainty and every contact's envelopes CU and CUr";
  }
  bool exact_only() const override { return true; }
  void declare(CLI::App& sub) override {
    task_.declare(sub);
    sub.add_option("--json", json_, "write the JSON here instead of standard output");
    sub.add_option("--svg", svg_dir_, "draw Uv, Ul, the cuts, sections and the partition here");
    sub.add_option("--at", at_, "draw at the configuration X Y PHI (default: the goal)")
        ->expected(3);
    sub.add_option("--slack", slack_,
                   "certified rounding slack in mm (default: 1% of the least tolerance)");
    sub.add_flag("--no-regions", no_regions_,
                 "skip the cells' CGAL circle-segment regions (JSON \"region\")");
    timeout_.declare(sub);
  }
  int run() override;

 private:
  TaskArg task_;
  std::string json_, svg_dir_, slack_;
  std::vector<std::string> at_;
  bool no_regions_ = false;
  TimeoutArg timeout_;
};

int Uncertainty::run() {
  timeout_.arm();
  OutputPlan out;
  out.file(json_, "--json");
  out.directory(svg_dir_, "--svg");
  ContactModel model = load_model(task_.path);
  std::optional<PictureOptions> at;
  if (!at_.empty()) {
    at = PictureOptions{number_arg(at_[0], "--at X"), number_arg(at_[1], "--at Y"),
                        orientation_arg(at_[2])};
  } else if (model.task().goal && model.task().goal->configuration) {
    const Configuration& g = *model.task().goal->configuration;
    at = PictureOptions{g.x, g.y, g.phi};
  } else if (model.task().start) {
    const Configuration& g = *model.task().start;
    at = PictureOptions{g.x, g.y, g.phi};
  }
  if (!svg_dir_.empty() && !at)
    throw UsageError(
        "--svg needs a configuration to draw at: give --at X Y PHI (the task has no "
        "goal or start configuration)");
  if (!svg_dir_.empty() && !drawable(model, *at))
    throw UsageError(
        "--svg draws in double precision and the task (or --at) has coordinates beyond "
        "1e150; leave out --svg, or draw a scaled copy of the task");
  const bool regions = !no_regions_;
  auto t0 = std::chrono::steady_clock::now();
  EnvelopeRun run = envelope_run(model, slack_);
  const double seconds = since(t0);
  std::vector<std::vector<RegionStats>> cu_regions, cur_regions;
  double region_seconds = 0;
  if (regions) {
    auto t1 = std::chrono::steady_clock::now();
    set_activity("building the cell regions of " + task_.path);
    Progress bar("fineplan: cell regions");
    std::size_t cu_cells = 0, total = 0;
    for (const ContactEnvelope& c : run.cu.contacts) cu_cells += c.cells.size();
    for (const ContactEnvelope& c : run.cur.contacts) total += c.cells.size();
    total += cu_cells;
    cu_regions =
        cell_region_stats(model, run.cu, [&](std::size_t d, std::size_t) { bar(d, total); });
    cur_regions = cell_region_stats(model, run.cur,
                                    [&](std::size_t d, std::size_t) { bar(cu_cells + d, total); });
    region_seconds = since(t1);
  }
  std::string json =
      nlohmann::json{{"CU", envelopes_json(model, run.cu, regions ? &cu_regions : nullptr)},
                     {"CUr", envelopes_json(model, run.cur, regions ? &cur_regions : nullptr)}}
          .dump(1) +
      "\n";
  std::vector<std::pair<std::string, std::string>> pictures;
  if (!svg_dir_.empty()) {
    set_activity("drawing the pictures of " + task_.path);
    pictures = envelope_pictures(model, run.cu, *at);
    out.put_into(svg_dir_, pictures);
  }
  if (!json_.empty()) out.put(json_, json);
  out.commit();
  std::ostream& human = json_.empty() ? std::cerr : std::cout;
  if (json_.empty()) print_result(json);
  human << envelopes_table(model, run.cu, run.cur, regions ? &cu_regions : nullptr);
  char line[128];
  std::snprintf(line, sizeof line, "topology and envelopes: %.2f s; cell regions: %.2f s\n",
                seconds, region_seconds);
  human << line;
  std::string wrote = json_;
  if (!svg_dir_.empty())
    wrote += (wrote.empty() ? "" : ", ") + std::to_string(pictures.size()) + " pictures in " +
             svg_dir_ + "/";
  if (!wrote.empty()) human << "wrote: " << wrote << "\n";
  return 0;
}

}  // namespace

std::unique_ptr<Command> make_uncertainty() {
  return std::make_unique<Uncertainty>();
}

}  // namespace fineplan::cli
