// fineplan cspace TASK [--json F] [--svg DIR] [--range PHI1 PHI2] [--dot F]:
// the certified contact-space topology over the orientation window (the float
// build: its own topology in doubles, JSON only).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/output.h"
#include "cspace/topology.h"
#include "cspace/topology_diff.h"
#include "io/float_json.h"
#include "io/slice_svg.h"
#include "io/topology_output.h"

namespace fineplan::cli {
namespace {

using Files = std::vector<std::pair<std::string, std::string>>;

// The slice of every cell and event (those meeting `only` if given).
Files slice_pictures(const ContactModel& model, const Topology& topo,
                     const std::optional<std::pair<Orientation, Orientation>>& only) {
  const Sweep& sw = topo.sweep;
  OrientationValue a = only ? OrientationValue::of(only->first) : OrientationValue();
  OrientationValue b = only ? OrientationValue::of(only->second) : OrientationValue();
  Files svgs;
  char name[64];
  for (std::size_t c = 0; c < sw.cells.size(); ++c) {
    const Cell& cell = sw.cells[c];
    if (only && !((cell.from_minus_infinity || compare(cell.lo, b) < 0) && compare(a, cell.hi) < 0))
      continue;
    SvgOptions options;
    options.title = model.task().file + " cell " + std::to_string(c);
    std::snprintf(name, sizeof name, "cell_%03zu.svg", c);
    svgs.push_back({name, slice_svg(model, cell.slice, options)});
  }
  for (std::size_t k = 0; k < sw.events.size(); ++k) {
    const EventSlice& e = sw.events[k];
    if (only && (compare(a, e.event.at) > 0 || compare(e.event.at, b) > 0)) continue;
    SvgOptions options;
    options.title = model.task().file + " event " + std::to_string(k);
    std::snprintf(name, sizeof name, "event_%03zu.svg", k);
    svgs.push_back({name, e.rational ? slice_svg(model, *e.rational, options)
                                     : slice_svg(model, *e.algebraic, options)});
  }
  return svgs;
}

class Cspace final : public Command {
 public:
  const char* name() const override { return "cspace"; }
  const char* help() const override {
    return "the certified contact-space topology over the orientation window";
  }
  void declare(CLI::App& sub) override {
    task_.declare(sub);
    sub.add_option("--json", json_, "write the JSON here instead of standard output");
    sub.add_option("--svg", svg_dir_, "draw the slice of every cell and event into this directory");
    sub.add_option("--range", range_, "draw only the cells and events meeting PHI1..PHI2")
        ->expected(2);
    sub.add_option("--dot", dot_, "write G-Nom as Graphviz DOT here (and F.svg)");
    timeout_.declare(sub);
  }
  int run() override {
    timeout_.arm();
    if constexpr (Policy::exact) {
      return run_exact();
    } else {
      return run_float();
    }
  }

 private:
  int run_exact();
  int run_float();
  TaskArg task_;
  std::string json_, svg_dir_, dot_;
  std::vector<std::string> range_;
  TimeoutArg timeout_;
};

int Cspace::run_exact() {
  std::optional<std::pair<Orientation, Orientation>> only;
  if (!range_.empty()) {
    only = {orientation_arg(range_[0]), orientation_arg(range_[1])};
    if (only->second < only->first)
      throw UsageError("--range: PHI1 is above PHI2; list the lower end first");
  }
  std::string dot_svg;
  if (!dot_.empty()) dot_svg = std::filesystem::path(dot_).replace_extension(".svg").string();
  OutputPlan out;
  out.file(json_, "--json");
  out.directory(svg_dir_, "--svg");
  out.file(dot_, "--dot");
  out.file(dot_svg, "--dot's picture");
  ContactModel model = load_model(task_.path);
  Topology topo;
  {
    set_activity("computing the contact-space slices of " + task_.path);
    Progress bar("fineplan cspace: slices");
    topo = topology(model, [&](std::size_t d, std::size_t t) { bar(d, t); });
  }
  // Everything is computed before anything is written.
  set_activity("writing the outputs of " + task_.path);
  std::string json = topology_json(model, topo).dump(1) + "\n";
  Files svgs;
  if (!svg_dir_.empty()) {
    svgs = slice_pictures(model, topo, only);
    out.put_into(svg_dir_, svgs);
  }
  if (!dot_.empty()) {
    out.put(dot_, gnom_dot(model, topo));
    set_activity("drawing G-Nom with Graphviz");
    if (run_program({"dot", "-Tsvg", out.temporary(dot_), "-o", out.temporary(dot_svg)}) != 0) {
      out.drop(dot_svg);
      std::cerr << "fineplan: Graphviz 'dot' did not run; G-Nom is in " << dot_
                << " only (apt-get install graphviz to draw " << dot_svg << ")\n";
      dot_svg.clear();
    }
  }
  if (!json_.empty()) out.put(json_, json);
  out.commit();
  std::ostream& human = json_.empty() ? std::cerr : std::cout;
  if (json_.empty()) print_result(json);
  human << topology_table(model, topo);
  std::string wrote;
  if (!json_.empty()) wrote += json_;
  if (!svg_dir_.empty())
    wrote += (wrote.empty() ? "" : ", ") + std::to_string(svgs.size()) + " slice SVGs in " +
             svg_dir_ + "/";
  if (!dot_.empty()) wrote += (wrote.empty() ? "" : ", ") + dot_;
  if (!dot_svg.empty()) wrote += ", " + dot_svg;
  if (!wrote.empty()) human << "wrote: " << wrote << "\n";
  return 0;
}

// The float build of the topology (cspace/topology_diff.h), for comparison:
// JSON with doubles; pictures are drawn by the exact build.
int Cspace::run_float() {
  if (!svg_dir_.empty() || !dot_.empty() || !range_.empty())
    throw UsageError("--svg, --dot and --range are drawn by the exact 'fineplan' only");
  OutputPlan out;
  out.file(json_, "--json");
  ContactModel model = load_model(task_.path);
  FloatTopology topo;
  {
    set_activity("computing the contact-space slices of " + task_.path);
    Progress bar("fineplan-float cspace: slices");
    topo = float_topology(model, [&](std::size_t d, std::size_t t) { bar(d, t); });
  }
  std::string json = float_topology_json(model, topo).dump(1) + "\n";
  std::ostream& human = json_.empty() ? std::cerr : std::cout;
  if (!json_.empty()) out.put(json_, json);
  out.commit();
  if (json_.empty()) print_result(json);
  int dims[3] = {0, 0, 0};
  for (const FloatState& st : topo.states) ++dims[std::clamp(st.dim, 0, 2)];
  human << "contact space of " << model.task().file << " (float arithmetic): " << topo.events.size()
        << " critical orientations, " << topo.cells.size() << " cells, " << topo.states.size()
        << " states (C-faces " << dims[2] << ", C-edges " << dims[1] << ", C-vertices " << dims[0]
        << "), " << topo.adjacency.size() << " adjacencies\n";
  return 0;
}

}  // namespace

std::unique_ptr<Command> make_cspace() {
  return std::make_unique<Cspace>();
}

}  // namespace fineplan::cli
