// fineplan slice TASK PHI [--json F] [--svg F] [--at X Y]: the contact space
// at one orientation.
#include <CLI/CLI.hpp>

#include <iostream>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/output.h"
#include "cspace/slice.h"
#include "io/json_output.h"
#include "io/slice_svg.h"

namespace fineplan::cli {
namespace {

class SliceCommand final : public Command {
 public:
  const char* name() const override { return "slice"; }
  const char* help() const override { return "the contact space at one orientation"; }
  void declare(CLI::App& sub) override {
    task_.declare(sub);
    sub.add_option("PHI", phi_, "degrees (rounded to a rational t), or t=P/Q, t=inf")->required();
    sub.add_option("--json", json_, "write the JSON here instead of standard output");
    sub.add_option("--svg", svg_, "draw the slice as SVG here");
    sub.add_option("--at", at_, "draw the moving part with its reference point at X Y")
        ->expected(2);
  }
  int run() override {
    Orientation phi = orientation_arg(phi_);
    std::optional<std::pair<double, double>> moving_at;
    if (!at_.empty())
      moving_at = {number_arg(at_[0], "--at X").get_d(), number_arg(at_[1], "--at Y").get_d()};
    OutputPlan out;
    out.file(svg_, "--svg");
    out.file(json_, "--json");
    ContactModel model = load_model(task_.path);
    set_activity("computing the slice of " + task_.path);
    Slice<Policy> slice = compute_slice<Policy>(model, phi);
    std::string json = slice_json(model, slice).dump(1) + "\n";
    if (!svg_.empty()) {
      SvgOptions options;
      options.moving_at = moving_at;
      options.title = model.task().file;
      out.put(svg_, slice_svg(model, slice, options));
    }
    if (json_.empty()) {
      out.commit();
      print_result(json);
      return 0;
    }
    out.put(json_, json);
    out.commit();
    std::cout << "slice at phi = " << degrees_display(phi) << " deg (t = " << phi.t_string()
              << "): " << slice.vertices.size() << " vertices, " << slice.edges.size()
              << " edges -> " << json_ << (svg_.empty() ? "" : ", " + svg_) << "\n";
    return 0;
  }

 private:
  TaskArg task_;
  std::string phi_, json_, svg_;
  std::vector<std::string> at_;
};

}  // namespace

std::unique_ptr<Command> make_slice() {
  return std::make_unique<SliceCommand>();
}

}  // namespace fineplan::cli
