#include "apps/cli/args.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "apps/cli/output.h"
#include "cspace/validate.h"
#include "io/json_output.h"
#include "io/task_yaml.h"
#include "kernel/task.h"

namespace fineplan::cli {

ContactModel load_model(const std::string& path) {
  set_activity("reading " + path);
  Task task = (path == "default" && !std::filesystem::exists(path))
                  ? parse_task(default_task_text(), "default")
                  : load_task(path);
  ContactModel model(std::move(task));
  validate_task_geometry(model);
  return model;
}

namespace {

// A number too large for fineplan (kernel/rational.h kMaxInputDigits).
void refuse_if_too_large(std::string_view text, const char* what) {
  if (text.substr(0, 2) == "t=") text.remove_prefix(2);
  bool too_large = false;
  parse_input_number(text, &too_large);
  if (too_large)
    throw UsageError(std::string(what) + " '" + std::string(text.substr(0, 40)) +
                     (text.size() > 40 ? "...'" : "'") + " has more than " +
                     std::to_string(kMaxInputDigits) +
                     " digits in its numerator or denominator; fineplan reads numbers of up to " +
                     std::to_string(kMaxInputDigits) + " digits");
}

}  // namespace

Rational number_arg(const std::string& text, const char* what) {
  auto v = parse_input_number(text);
  if (!v) {
    refuse_if_too_large(text, what);
    throw UsageError(std::string(what) + " '" + text +
                     "' is not a number; write it as in a task file, e.g. 12.5 or -7/3");
  }
  return *v;
}

Orientation orientation_arg(const std::string& text, const char* what) {
  auto v = parse_orientation(text);
  if (!v) {
    refuse_if_too_large(text, what);
    throw UsageError(std::string(what) + " '" + text +
                     "' is not an orientation; write degrees (-45, 12.5) or t=P/Q or t=inf");
  }
  return *v;
}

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

void TaskArg::declare(CLI::App& sub) {
  sub.add_option("TASK", path, "task file, or 'default'")->required();
}

void ConfigArg::declare(CLI::App& sub, const char* xn, const char* yn, const char* pn,
                        const char* x_help, const char* y_help, const char* phi_help) {
  x_name = xn;
  y_name = yn;
  phi_name = pn;
  sub.add_option(xn, x, x_help);
  sub.add_option(yn, y, y_help);
  sub.add_option(pn, phi, phi_help);
}

Configuration3 configuration_arg(const std::string& x, const std::string& y, const std::string& phi,
                                 const char* x_name, const char* y_name, const char* phi_name) {
  Rational xv = number_arg(x, x_name), yv = number_arg(y, y_name);
  (void)phi_name;  // the orientation's message says PHI, as it always has
  return {xv, yv, orientation_arg(phi)};
}

void require_positional(const std::string& value, const char* name) {
  if (value.empty()) throw CLI::RequiredError(name);
}

void BatchArg::declare(CLI::App& sub) {
  sub.add_option("--batch", file,
                 "answer the queries of FILE, one a line (the arguments after TASK), one JSON "
                 "line each on standard output ('-': standard input)");
}

void BatchArg::refuse_with(const std::vector<std::string>& positionals) const {
  for (const std::string& p : positionals)
    if (!p.empty())
      throw UsageError("--batch takes the queries from " + file +
                       "; give only TASK on the command line (got '" + p + "')");
}

int BatchArg::run(
    const std::function<nlohmann::json(const std::vector<std::string>&)>& query) const {
  std::ifstream in;
  if (file != "-") {
    if (std::filesystem::is_directory(file))
      throw UsageError("--batch '" + file + "' is a directory; name a file of queries");
    in.open(file);
    if (!in) throw UsageError("--batch '" + file + "' cannot be read; check the file exists");
  }
  std::istream& lines = file == "-" ? std::cin : in;
  int status = 0;
  std::string line;
  for (std::size_t n = 1; std::getline(lines, line); ++n) {
    std::istringstream split(line);
    std::vector<std::string> words;
    for (std::string w; split >> w;) words.push_back(w);
    if (words.empty() || words.front()[0] == '#') continue;
    nlohmann::json answer;
    try {
      answer = query(words);
    } catch (const UsageError& e) {
      answer = {{"line", n}, {"error", e.what()}};
      status = 2;
    } catch (const TaskError& e) {
      answer = {{"line", n}, {"error", e.what()}};
      status = 2;
    }
    print_line(answer.dump());
  }
  if (lines.bad()) throw UsageError("--batch '" + file + "': reading failed");
  return status;
}

void expect_words(const std::vector<std::string>& words, std::size_t n, const char* usage) {
  if (words.size() != n)
    throw UsageError("a query is " + std::string(usage) + " (" + std::to_string(n) +
                     " words), this line has " + std::to_string(words.size()));
}

namespace {
constexpr char kMark = '\x1f';
}

std::vector<std::string> mark_values(int argc, char** argv) {
  std::vector<std::string> out;
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    const bool option_like = i > 1 && a.size() > 1 && a[0] == '-' && a[1] != '-' && a != "-h" &&
                             !(a[1] >= '0' && a[1] <= '9');
    out.push_back(option_like ? kMark + a : a);
  }
  return out;
}

std::string unmark(const std::string& text) {
  std::string out;
  for (char c : text)
    if (c != kMark) out += c;
  return out;
}

}  // namespace fineplan::cli
