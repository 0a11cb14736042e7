// The fineplan command line (INTERFACE §4). Exit 0 on success, 2 on refused
// input (one message naming file, line, column, key and the fix; nothing
// written), 1 on an internal error.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "cspace/c_edge_curve.h"
#include "cspace/classify.h"
#include "cspace/float_topology.h"
#include "cspace/slice.h"
#include "cspace/topology.h"
#include "cspace/validate.h"
#include "io/envelope_output.h"
#include "io/float_json.h"
#include "io/json_output.h"
#include "io/slice_svg.h"
#include "io/topology_output.h"
#include "uncertainty/cell_region.h"
#include "uncertainty/envelope.h"
#include "uncertainty/partition.h"

extern char** environ;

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

// Writes each (name, content) into the directory, creating it first.
void write_files_into(const std::string& dir,
                      const std::vector<std::pair<std::string, std::string>>& files) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw UsageError("cannot create the directory '" + dir + "': " + ec.message());
  for (const auto& [name, content] : files)
    write_file((std::filesystem::path(dir) / name).string(), content);
}

// A progress bar on standard error for runs longer than a second: redrawn in
// place on a terminal, a line every five seconds otherwise.
class Progress {
 public:
  explicit Progress(std::string what) : what_(std::move(what)), tty_(isatty(2) != 0) {}
  ~Progress() {
    if (shown_ && tty_) std::cerr << "\n";
  }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  void operator()(std::size_t done, std::size_t total) {
    const double s = elapsed();
    if (s < 1.0 || (!tty_ && s - last_ < 5.0 && done < total)) return;
    last_ = s;
    shown_ = true;
    const int width = 30;
    const int filled = total ? static_cast<int>(width * done / total) : width;
    char line[160];
    std::snprintf(line, sizeof line, "%s [%s%s] %zu/%zu %.1f s", what_.c_str(),
                  std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), done,
                  total, s);
    std::cerr << (tty_ ? "\r" : "") << line << (tty_ ? "" : "\n") << std::flush;
  }

 private:
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  std::string what_;
  bool tty_;
  bool shown_ = false;
  double last_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// Runs a program (searched in PATH) with arguments, without a shell; its exit
// status, or -1 when it cannot be started.
int run_program(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The contact with this name, or exit status 2.
int contact_arg(const ContactModel& model, const std::string& name) {
  if (auto id = model.find(name)) return *id;
  throw UsageError("'" + name + "' is not a basic contact of " + model.task().file +
                   "; write vI/OBJ.eJ or eI/OBJ.vJ (INTERFACE §2), e.g. " +
                   model.contacts()[model.by_name().front()].name);
}

void check_in_window(const ContactModel& model, const Orientation& phi, const char* what) {
  const auto& w = model.task().orientation_window;
  if (w && (phi < (*w)[0] || (*w)[1] < phi))
    throw UsageError(std::string(what) + " (phi = " + degrees_display(phi) +
                     " deg) is outside the orientation window [" + degrees_display((*w)[0]) + ", " +
                     degrees_display((*w)[1]) + "] deg of " + model.task().file +
                     "; choose an orientation inside it");
}

nlohmann::json poly_json(const QPoly& p) {
  nlohmann::json out = nlohmann::json::array();
  for (const Rational& c : p) out.push_back(to_string(c));
  return out;
}

struct UncertaintyArgs {
  std::string task, json, svg_dir, slack, contact;
  bool regions = true;  // uncertainty: build every cell's CGAL region
  std::vector<std::string> at;
  std::array<std::string, 6> config;  // X1 Y1 PHI1 X2 Y2 PHI2 (member / partition: the first 3)
};

// The topology and both envelopes of a task, with a progress bar.
struct EnvelopeRun {
  Topology topo;
  Envelopes cu, cur;
};
EnvelopeRun envelope_run(const ContactModel& model, const std::string& slack_text) {
  Rational slack = default_envelope_slack(model.task());
  if (!slack_text.empty()) {
    slack = number_arg(slack_text, "--slack");
    if (sign(slack) <= 0) throw UsageError("--slack must be positive, e.g. 1/100000");
  }
  EnvelopeRun run;
  {
    Progress bar("fineplan: contact-space slices");
    run.topo = topology(model, [&](std::size_t d, std::size_t t) { bar(d, t); });
  }
  run.cu = envelopes(model, run.topo, Variant::CU, slack);
  run.cur = envelopes(model, run.topo, Variant::CUr, slack);
  return run;
}

int run_uncertainty(const std::string& command, const UncertaintyArgs& a) {
  if (command == "member" || command == "partition") {
    Rational x = number_arg(a.config[0], "X"), y = number_arg(a.config[1], "Y");
    Orientation phi = orientation_arg(a.config[2]);
    ContactModel model = load_model(a.task);
    int id = command == "member" ? contact_arg(model, a.contact) : -1;
    check_in_window(model, phi, "PHI");
    EnvelopeRun run = envelope_run(model, "");
    if (command == "member") {
      const std::size_t k = static_cast<std::size_t>(id);
      std::cout << nlohmann::json{{"CU", envelope_contains(model, run.cu.contacts[k], x, y, phi)},
                                  {"CUr", envelope_contains(model, run.cur.contacts[k], x, y, phi)},
                                  {"orientation", orientation_json(phi)}}
                       .dump()
                << "\n";
      return 0;
    }
    PartitionResult p = partition(model, run.cu, x, y, phi);
    nlohmann::json names = nlohmann::json::array();
    for (int c : p.contacts) names.push_back(model.contacts()[static_cast<std::size_t>(c)].name);
    std::cout << nlohmann::json{{"part", to_string(p.part)},
                                {"contacts", names},
                                {"nominal", to_string(p.nominal)},
                                {"orientation", orientation_json(phi)}}
                     .dump()
              << "\n";
    return 0;
  }
  if (command == "motion") {
    Rational x1 = number_arg(a.config[0], "X1"), y1 = number_arg(a.config[1], "Y1");
    Orientation phi1 = orientation_arg(a.config[2]);
    Rational x2 = number_arg(a.config[3], "X2"), y2 = number_arg(a.config[4], "Y2");
    Orientation phi2 = orientation_arg(a.config[5]);
    ContactModel model = load_model(a.task);
    check_in_window(model, phi1, "PHI1");
    check_in_window(model, phi2, "PHI2");
    EnvelopeRun run = envelope_run(model, "");
    MotionResult m = motion(model, run.cu, x1, y1, phi1, x2, y2, phi2);
    if (!m.fine && m.nominal == ConfigClass::Obstacle)
      throw UsageError(
          "the path lies in CiI (certainly inside a static object) and meets no CU; "
          "choose configurations outside the obstacles");
    nlohmann::json out{{"kind", m.fine ? "fine" : "gross"},
                       {"certified", m.certified},
                       {"pieces", m.pieces},
                       {"from", {to_string(x1), to_string(y1), orientation_json(phi1)}},
                       {"to", {to_string(x2), to_string(y2), orientation_json(phi2)}}};
    if (m.contact >= 0) {
      out["contact"] = model.contacts()[static_cast<std::size_t>(m.contact)].name;
      if (phi1 != phi2) out["at_s"] = to_string(m.at);
    }
    std::cout << out.dump() << "\n";
    return 0;
  }
  // uncertainty
  ContactModel model = load_model(a.task);
  std::optional<PictureOptions> at;
  if (!a.at.empty()) {
    at = PictureOptions{number_arg(a.at[0], "--at X"), number_arg(a.at[1], "--at Y"),
                        orientation_arg(a.at[2])};
  } else if (model.task().goal && model.task().goal->configuration) {
    const Configuration& g = *model.task().goal->configuration;
    at = PictureOptions{g.x, g.y, g.phi};
  } else if (model.task().start) {
    const Configuration& g = *model.task().start;
    at = PictureOptions{g.x, g.y, g.phi};
  }
  if (!a.svg_dir.empty() && !at)
    throw UsageError(
        "--svg needs a configuration to draw at: give --at X Y PHI (the task has no "
        "goal or start configuration)");
  if (!a.svg_dir.empty()) {
    // The pictures are drawn in double precision.
    bool drawable = std::fabs(at->x.get_d()) < 1e150 && std::fabs(at->y.get_d()) < 1e150;
    for (const Point2& b : model.task().moving.vertices)
      drawable = drawable && std::fabs(b.x.get_d()) < 1e150 && std::fabs(b.y.get_d()) < 1e150;
    for (const StaticObject& o : model.task().statics)
      for (const Point2& v : o.vertices)
        drawable = drawable && std::fabs(v.x.get_d()) < 1e150 && std::fabs(v.y.get_d()) < 1e150;
    if (!drawable)
      throw UsageError(
          "--svg draws in double precision and the task (or --at) has coordinates beyond "
          "1e150; leave out --svg, or draw a scaled copy of the task");
  }
  auto t0 = std::chrono::steady_clock::now();
  EnvelopeRun run = envelope_run(model, a.slack);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<std::vector<RegionStats>> cu_regions, cur_regions;
  double region_seconds = 0;
  if (a.regions) {
    auto t1 = std::chrono::steady_clock::now();
    Progress bar("fineplan: cell regions");
    std::size_t cu_cells = 0, total = 0;
    for (const ContactEnvelope& c : run.cu.contacts) cu_cells += c.cells.size();
    for (const ContactEnvelope& c : run.cur.contacts) total += c.cells.size();
    total += cu_cells;
    cu_regions =
        cell_region_stats(model, run.cu, [&](std::size_t d, std::size_t) { bar(d, total); });
    cur_regions = cell_region_stats(model, run.cur,
                                    [&](std::size_t d, std::size_t) { bar(cu_cells + d, total); });
    region_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  }
  std::string json =
      nlohmann::json{{"CU", envelopes_json(model, run.cu, a.regions ? &cu_regions : nullptr)},
                     {"CUr", envelopes_json(model, run.cur, a.regions ? &cur_regions : nullptr)}}
          .dump(1) +
      "\n";
  std::vector<std::pair<std::string, std::string>> pictures;
  if (!a.svg_dir.empty()) {
    pictures = envelope_pictures(model, run.cu, *at);
    write_files_into(a.svg_dir, pictures);
  }
  std::ostream& human = a.json.empty() ? std::cerr : std::cout;
  if (a.json.empty()) {
    std::cout << json;
  } else {
    write_file(a.json, json);
  }
  human << envelopes_table(model, run.cu, run.cur, a.regions ? &cu_regions : nullptr);
  char line[128];
  std::snprintf(line, sizeof line, "topology and envelopes: %.2f s; cell regions: %.2f s\n",
                seconds, region_seconds);
  human << line;
  std::string wrote = a.json;
  if (!a.svg_dir.empty())
    wrote += (wrote.empty() ? "" : ", ") + std::to_string(pictures.size()) + " pictures in " +
             a.svg_dir + "/";
  if (!wrote.empty()) human << "wrote: " << wrote << "\n";
  return 0;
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

  std::string svg_dir, dot_path, c1, c2, phi2s;
  std::vector<std::string> range;
  auto* cspace_cmd = app.add_subcommand(
      "cspace", "the certified contact-space topology over the orientation window");
  cspace_cmd->add_option("TASK", task_path, "task file, or 'default'")->required();
  cspace_cmd->add_option("--json", json_path, "write the JSON here instead of standard output");
  cspace_cmd->add_option("--svg", svg_dir,
                         "draw the slice of every cell and event into this directory");
  cspace_cmd->add_option("--range", range, "draw only the cells and events meeting PHI1..PHI2")
      ->expected(2);
  cspace_cmd->add_option("--dot", dot_path, "write G-Nom as Graphviz DOT here (and F.svg)");

  auto* locate_cmd =
      app.add_subcommand("locate", "the primary state (or free / obstacle) of a configuration");
  locate_cmd->add_option("TASK", task_path, "task file, or 'default'")->required();
  locate_cmd->add_option("X", xs, "x (mm), exact: 12.5, -7/3")->required();
  locate_cmd->add_option("Y", ys, "y (mm)")->required();
  locate_cmd->add_option("PHI", phis, "degrees, or t=P/Q, t=inf")->required();

  auto* range_cmd =
      app.add_subcommand("range", "the primary states meeting an orientation range PHI1..PHI2");
  range_cmd->add_option("TASK", task_path, "task file, or 'default'")->required();
  range_cmd->add_option("PHI1", phis, "lower end: degrees, or t=P/Q, t=inf")->required();
  range_cmd->add_option("PHI2", phi2s, "upper end")->required();

  auto* curve_cmd = app.add_subcommand(
      "curve", "the C-edge curve of two basic contacts as a rational function of t = tan(phi/2)");
  curve_cmd->add_option("TASK", task_path, "task file, or 'default'")->required();
  curve_cmd->add_option("CONTACT1", c1, "a basic contact, e.g. v0/corner.e2")->required();
  curve_cmd->add_option("CONTACT2", c2, "another one")->required();

  std::string slack_text, contact_name, x2s, y2s, phi2b;
  std::vector<std::string> picture_at;
  bool no_regions = false;
  auto* uncertainty_cmd = app.add_subcommand(
      "uncertainty", "the composed uncertainty and every contact's envelopes CU and CUr");
  uncertainty_cmd->add_option("TASK", task_path, "task file, or 'default'")->required();
  uncertainty_cmd->add_option("--json", json_path,
                              "write the JSON here instead of standard output");
  uncertainty_cmd->add_option("--svg", svg_dir,
                              "draw Uv, Ul, the cuts, sections and the partition here");
  uncertainty_cmd
      ->add_option("--at", picture_at, "draw at the configuration X Y PHI (default: the goal)")
      ->expected(3);
  uncertainty_cmd->add_option(
      "--slack", slack_text, "certified rounding slack in mm (default: 1% of the least tolerance)");
  uncertainty_cmd->add_flag("--no-regions", no_regions,
                            "skip the cells' CGAL circle-segment regions (JSON \"region\")");
  auto* member_cmd = app.add_subcommand("member", "is a configuration in a contact's CU and CUr?");
  member_cmd->add_option("TASK", task_path, "task file, or 'default'")->required();
  member_cmd->add_option("CONTACT", contact_name, "a basic contact, e.g. v0/corner.e2")->required();
  member_cmd->add_option("X", xs, "x (mm), exact: 12.5, -7/3")->required();
  member_cmd->add_option("Y", ys, "y (mm)")->required();
  member_cmd->add_option("PHI", phis, "degrees, or t=P/Q, t=inf")->required();
  auto* partition_cmd =
      app.add_subcommand("partition", "CcI / CiI / ClI of a configuration (4.56-4.58)");
  partition_cmd->add_option("TASK", task_path, "task file, or 'default'")->required();
  partition_cmd->add_option("X", xs, "x (mm), exact: 12.5, -7/3")->required();
  partition_cmd->add_option("Y", ys, "y (mm)")->required();
  partition_cmd->add_option("PHI", phis, "degrees, or t=P/Q, t=inf")->required();
  auto* motion_cmd = app.add_subcommand(
      "motion",
      "fine or gross (definitions 4.1-4.2): the straight path between two configurations");
  motion_cmd->add_option("TASK", task_path, "task file, or 'default'")->required();
  motion_cmd->add_option("X1", xs, "start x (mm)")->required();
  motion_cmd->add_option("Y1", ys, "start y (mm)")->required();
  motion_cmd->add_option("PHI1", phis, "start orientation")->required();
  motion_cmd->add_option("X2", x2s, "end x (mm)")->required();
  motion_cmd->add_option("Y2", y2s, "end y (mm)")->required();
  motion_cmd->add_option("PHI2", phi2b, "end orientation")->required();
  for (auto* sub : {classify_cmd, slice_cmd, cspace_cmd, locate_cmd, range_cmd, curve_cmd,
                    uncertainty_cmd, member_cmd, partition_cmd, motion_cmd})
    sub->positionals_at_end(false);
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
      std::cout << "slice at phi = " << degrees_display(phi) << " deg (t = " << phi.t_string()
                << "): " << slice.vertices.size() << " vertices, " << slice.edges.size()
                << " edges -> " << json_path << (svg_path.empty() ? "" : ", " + svg_path) << "\n";
    }
    return 0;
  }
  if (*curve_cmd) {
    ContactModel model = load_model(task_path);
    const int a = contact_arg(model, c1), b = contact_arg(model, c2);
    if (a == b)
      throw UsageError("CONTACT1 and CONTACT2 are the same contact; name two different ones");
    auto cv = c_edge_curve(model.contacts()[a], model.contacts()[b]);
    if (!cv)
      throw UsageError("the C-surfaces of " + c1 + " and " + c2 +
                       " are parallel at every orientation: they have no C-edge curve");
    nlohmann::json parallel = nlohmann::json::array();
    for (const AlgebraicReal& r : AlgebraicReal::real_roots(cv->d))
      parallel.push_back(orientation_json(OrientationValue{false, r}));
    std::cout << nlohmann::json{{"contacts", {c1, c2}},
                                {"variable", "t = tan(phi/2)"},
                                {"x", {{"num", poly_json(cv->nx)}, {"den", poly_json(cv->d)}}},
                                {"y", {{"num", poly_json(cv->ny)}, {"den", poly_json(cv->d)}}},
                                // the finite t where d = 0: the lines are parallel
                                {"parallel_at", parallel}}
                     .dump(1)
              << "\n";
    return 0;
  }
  if constexpr (Policy::exact) {
    if (*uncertainty_cmd || *member_cmd || *partition_cmd || *motion_cmd)
      return run_uncertainty(*uncertainty_cmd ? "uncertainty"
                             : *member_cmd    ? "member"
                             : *partition_cmd ? "partition"
                                              : "motion",
                             UncertaintyArgs{task_path,
                                             json_path,
                                             svg_dir,
                                             slack_text,
                                             contact_name,
                                             !no_regions,
                                             picture_at,
                                             {xs, ys, phis, x2s, y2s, phi2b}});
    if (*locate_cmd) {
      Rational x = number_arg(xs, "X"), y = number_arg(ys, "Y");
      Orientation phi = orientation_arg(phis);
      ContactModel model = load_model(task_path);
      check_in_window(model, phi, "PHI");
      Topology topo = topology(model);
      ConfigurationLocation loc = locate(model, topo, x, y, phi);
      nlohmann::json out = classification_json(model, loc.classification, phi);
      out["state"] = loc.state >= 0 ? state_json(model, topo, loc.state) : nlohmann::json();
      std::cout << out.dump() << "\n";
      return 0;
    }
    if (*range_cmd) {
      Orientation lo = orientation_arg(phis), hi = orientation_arg(phi2s);
      if (hi < lo) throw UsageError("PHI1 is above PHI2; list the lower end first");
      ContactModel model = load_model(task_path);
      Topology topo = topology(model);
      nlohmann::json states = nlohmann::json::array();
      for (int id : states_meeting(topo, lo, hi)) states.push_back(state_json(model, topo, id));
      std::cout << nlohmann::json{{"range", {orientation_json(lo), orientation_json(hi)}},
                                  {"states", states}}
                       .dump(1)
                << "\n";
      return 0;
    }
    if (*cspace_cmd) {
      std::optional<std::pair<Orientation, Orientation>> only;
      if (!range.empty()) {
        only = {orientation_arg(range[0]), orientation_arg(range[1])};
        if (only->second < only->first)
          throw UsageError("--range: PHI1 is above PHI2; list the lower end first");
      }
      ContactModel model = load_model(task_path);
      Topology topo;
      {
        Progress bar("fineplan cspace: slices");
        topo = topology(model, [&](std::size_t d, std::size_t t) { bar(d, t); });
      }
      // Everything is computed before anything is written.
      std::string json = topology_json(model, topo).dump(1) + "\n";
      std::vector<std::pair<std::string, std::string>> svgs;
      if (!svg_dir.empty()) {
        const Sweep& sw = topo.sweep;
        OrientationValue a = only ? OrientationValue::of(only->first) : OrientationValue();
        OrientationValue b = only ? OrientationValue::of(only->second) : OrientationValue();
        char name[64];
        for (std::size_t c = 0; c < sw.cells.size(); ++c) {
          const Cell& cell = sw.cells[c];
          if (only &&
              !((cell.from_minus_infinity || compare(cell.lo, b) < 0) && compare(a, cell.hi) < 0))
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
      }
      std::string dot = dot_path.empty() ? std::string() : gnom_dot(model, topo);
      if (!svg_dir.empty()) write_files_into(svg_dir, svgs);
      std::string dot_svg;
      if (!dot_path.empty()) {
        write_file(dot_path, dot);
        std::filesystem::path svg = dot_path;
        svg.replace_extension(".svg");
        dot_svg = svg.string();
        const std::string tmp = dot_svg + ".tmp-fineplan";
        if (run_program({"dot", "-Tsvg", dot_path, "-o", tmp}) == 0) {
          std::filesystem::rename(tmp, dot_svg);
        } else {
          std::filesystem::remove(tmp);
          std::cerr << "fineplan: Graphviz 'dot' did not run; G-Nom is in " << dot_path
                    << " only (apt-get install graphviz to draw " << dot_svg << ")\n";
          dot_svg.clear();
        }
      }
      std::ostream& human = json_path.empty() ? std::cerr : std::cout;
      if (json_path.empty()) {
        std::cout << json;
      } else {
        write_file(json_path, json);
      }
      human << topology_table(model, topo);
      std::string wrote;
      if (!json_path.empty()) wrote += json_path;
      if (!svg_dir.empty())
        wrote += (wrote.empty() ? "" : ", ") + std::to_string(svgs.size()) + " slice SVGs in " +
                 svg_dir + "/";
      if (!dot_path.empty()) wrote += (wrote.empty() ? "" : ", ") + dot_path;
      if (!dot_svg.empty()) wrote += ", " + dot_svg;
      if (!wrote.empty()) human << "wrote: " << wrote << "\n";
      return 0;
    }
  } else {
    if (*cspace_cmd) {
      // The float build of the topology (cspace/float_topology.h), for
      // comparison: JSON with doubles; pictures are drawn by the exact build.
      if (!svg_dir.empty() || !dot_path.empty() || !range.empty())
        throw UsageError("--svg, --dot and --range are drawn by the exact 'fineplan' only");
      ContactModel model = load_model(task_path);
      FloatTopology topo;
      {
        Progress bar("fineplan-float cspace: slices");
        topo = float_topology(model, [&](std::size_t d, std::size_t t) { bar(d, t); });
      }
      std::string json = float_topology_json(model, topo).dump(1) + "\n";
      std::ostream& human = json_path.empty() ? std::cerr : std::cout;
      if (json_path.empty()) {
        std::cout << json;
      } else {
        write_file(json_path, json);
      }
      int dims[3] = {0, 0, 0};
      for (const FloatState& st : topo.states) ++dims[std::clamp(st.dim, 0, 2)];
      human << "contact space of " << model.task().file
            << " (float arithmetic): " << topo.events.size() << " critical orientations, "
            << topo.cells.size() << " cells, " << topo.states.size() << " states (C-faces "
            << dims[2] << ", C-edges " << dims[1] << ", C-vertices " << dims[0] << "), "
            << topo.adjacency.size() << " adjacencies\n";
      return 0;
    }
    if (*locate_cmd || *range_cmd || *uncertainty_cmd || *member_cmd || *partition_cmd ||
        *motion_cmd)
      throw UsageError(
          "locate, range, uncertainty, member, partition and motion are queries of "
          "the exact build; use 'fineplan'");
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
