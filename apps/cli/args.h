// Shared arguments of the fineplan commands: TASK, a configuration X Y PHI
// (declared once, under any names), numbers and orientations with the
// messages of refused input, contact names, and --batch.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cspace/contact_model.h"
#include "cspace/policy.h"
#include "kernel/orientation.h"
#include "kernel/rational.h"

#ifndef FINEPLAN_POLICY
#define FINEPLAN_POLICY ExactPolicy
#endif

namespace CLI {
class App;
}

namespace fineplan::cli {

using Policy = FINEPLAN_POLICY;

// Refused command-line input: exit status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// TASK is a file, or `default` for the embedded block-in-corner task.
ContactModel load_model(const std::string& path);

Rational number_arg(const std::string& text, const char* what);
// `what` names the argument in the message (PHI, PHI1, --at PHI).
Orientation orientation_arg(const std::string& text, const char* what = "PHI");
// The contact with this name, or UsageError.
int contact_arg(const ContactModel& model, const std::string& name);
void check_in_window(const ContactModel& model, const Orientation& phi, const char* what);

// The positional TASK.
struct TaskArg {
  std::string path;
  void declare(CLI::App& sub);
};

// A configuration X Y PHI, declared under the given names. Not required by
// CLI11 (a --batch run gives none): require() says which one is missing.
struct ConfigArg {
  std::string x, y, phi;
  const char *x_name = "X", *y_name = "Y", *phi_name = "PHI";
  void declare(CLI::App& sub, const char* x_name = "X", const char* y_name = "Y",
               const char* phi_name = "PHI", const char* x_help = "x (mm), exact: 12.5, -7/3",
               const char* y_help = "y (mm)", const char* phi_help = "degrees, or t=P/Q, t=inf");
  std::vector<std::string> words() const { return {x, y, phi}; }
};

struct Configuration3 {
  Rational x, y;
  Orientation phi;
};
// X Y PHI from three words, with the names of the messages.
Configuration3 configuration_arg(const std::string& x, const std::string& y, const std::string& phi,
                                 const char* x_name = "X", const char* y_name = "Y",
                                 const char* phi_name = "PHI");

// A required positional of a command that also takes --batch: CLI11 does not
// require it, this does, with CLI11's message (exit 2).
void require_positional(const std::string& value, const char* name);

// --batch FILE: one query a line (the command's arguments after TASK; blank
// lines and lines starting with # skipped; FILE '-' is standard input), one
// JSON object a line on standard output, in order. A refused line prints
// {"line": N, "error": "..."} and the run goes on; the exit status is 2 if a
// line was refused, else 0.
struct BatchArg {
  std::string file;
  void declare(CLI::App& sub);
  bool given() const { return !file.empty(); }
  // Refuses positionals given together with --batch.
  void refuse_with(const std::vector<std::string>& positionals) const;
  int run(const std::function<nlohmann::json(const std::vector<std::string>&)>& query) const;
};

// Refuses a query line with the wrong number of words.
void expect_words(const std::vector<std::string>& words, std::size_t n, const char* usage);

// CLI11 takes every word starting with '-' and a letter or a dot (-inf, -.5)
// for an option; the words of the command line that are not options of the
// subcommand are marked here so that they reach the positionals as values,
// and unmarked by value_text (every option does it as a CLI11 transform).
std::vector<std::string> mark_values(int argc, char** argv);
std::string unmark(const std::string& text);

}  // namespace fineplan::cli
