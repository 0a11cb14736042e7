// The fineplan command line (INTERFACE §4). Exit 0 on success, 2 on refused
// input (one message naming file, line, column, key and the fix; nothing
// written), 1 on an internal error.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "cspace/classify.h"
#include "cspace/json_output.h"
#include "cspace/slice.h"
#include "cspace/slice_svg.h"
#include "cspace/validate.h"

#ifndef FINEPLAN_POLICY
#define FINEPLAN_POLICY ExactPolicy
#endif

namespace fineplan {
namespace {

using Policy = FINEPLAN_POLICY;

// Refused command-line input: exit status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// TASK is a file, or `default` for the embedded block-in-corner task.
ContactModel load_model(const std::string& path) {
  Task task = (path == "default" && !std::filesystem::exists(path))
                  ? parse_task(default_task_text(), "default")
                  : load_task(path);
  ContactModel model(std::move(task));
  validate_task_geometry(model);
  return model;
}

Rational number_arg(const std::string& text, const char* what) {
  auto v = parse_rational(text);
  if (!v)
    throw UsageError(std::string(what) + " '" + text +
                     "' is not a number; write it as in a task file, e.g. 12.5 or -7/3");
  return *v;
}

Orientation orientation_arg(const std::string& text) {
  auto v = parse_orientation(text);
  if (!v)
    throw UsageError("PHI '" + text + "' is not an orientation; write degrees (-45, 12.5) or " +
                     "t=P/Q or t=inf");
  return *v;
}

// Writes a file whole or not at all: to a temporary beside it, then renamed.
void write_file(const std::string& path, const std::string& content) {
  std::string tmp = path + ".tmp-fineplan";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw UsageError("cannot write '" + path + "': check the directory exists");
    f << content;
    if (!f.flush()) throw UsageError("cannot write '" + path + "'");
  }
  std::filesystem::rename(tmp, path);
}

int run(int argc, char** argv) {
  CLI::App app{"fineplan: exact fine-motion planning under uncertainty (Suarez 1993)", "fineplan"};
  app.require_subcommand(1);
  app.set_version_flag("--version",
                       std::string("fineplan 0.1.0 (") + Policy::name + " arithmetic)");

  std::string task_path, xs, ys, phis, json_path, svg_path;
  std::vector<std::string> at;
  auto* classify_cmd =
      app.add_subcommand("classify", "free / contact / obstacle at one configuration");
  classify_cmd->add_option("TASK", task_path, "task file, or 'default'")->required();
  classify_cmd->add_option("X", xs, "x (mm), exact: 12.5, -7/3")->required();
  classify_cmd->add_option("Y", ys, "y (mm)")->required();
  classify_cmd->add_option("PHI", phis, "degrees, or t=P/Q, t=inf")->required();
  // Negative numbers are values, not options.
  classify_cmd->allow_extras(false);

  auto* slice_cmd = app.add_subcommand("slice", "the contact space at one orientation");
  slice_cmd->add_option("TASK", task_path, "task file, or 'default'")->required();
  slice_cmd->add_option("PHI", phis, "degrees (rounded to a rational t), or t=P/Q, t=inf")
      ->required();
  slice_cmd->add_option("--json", json_path, "write the JSON here instead of standard output");
  slice_cmd->add_option("--svg", svg_path, "draw the slice as SVG here");
  slice_cmd->add_option("--at", at, "draw the moving part with its reference point at X Y")
      ->expected(2);

  for (auto* sub : {classify_cmd, slice_cmd}) sub->positionals_at_end(false);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "fineplan: " << e.what() << " (see fineplan --help)\n";
    return 2;
  }

  if (*classify_cmd) {
    Rational x = number_arg(xs, "X"), y = number_arg(ys, "Y");
    Orientation phi = orientation_arg(phis);
    ContactModel model = load_model(task_path);
    Classification c = classify<Policy>(model, x, y, phi);
    std::cout << classification_json(model, c, phi).dump() << "\n";
    return 0;
  }
  if (*slice_cmd) {
    Orientation phi = orientation_arg(phis);
    std::optional<std::pair<double, double>> moving_at;
    if (!at.empty()) {
      moving_at = {number_arg(at[0], "--at X").get_d(), number_arg(at[1], "--at Y").get_d()};
    }
    ContactModel model = load_model(task_path);
    Slice<Policy> slice = compute_slice<Policy>(model, phi);
    std::string json = slice_json(model, slice).dump(1) + "\n";
    std::string svg;
    if (!svg_path.empty()) {
      SvgOptions options;
      options.moving_at = moving_at;
      options.title = model.task().file;
      svg = slice_svg(model, slice, options);
    }
    if (!svg_path.empty()) write_file(svg_path, svg);
    if (json_path.empty()) {
      std::cout << json;
    } else {
      write_file(json_path, json);
      std::cout << "slice at phi = " << phi.degrees_decimal(12) << " deg (t = " << phi.t_string()
                << "): " << slice.vertices.size() << " vertices, " << slice.edges.size()
                << " edges -> " << json_path << (svg_path.empty() ? "" : ", " + svg_path) << "\n";
    }
    return 0;
  }
  return 2;
}

}  // namespace
}  // namespace fineplan

int main(int argc, char** argv) {
  try {
    return fineplan::run(argc, argv);
  } catch (const fineplan::TaskError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const fineplan::UsageError& e) {
    std::cerr << "fineplan: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "fineplan: internal error: " << e.what() << "\n";
    return 1;
  }
}
