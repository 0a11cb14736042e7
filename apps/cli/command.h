// One subcommand of the fineplan command line: its name and help, the
// arguments it declares on its CLI11 sub-app, and what it does once they are
// parsed. main.cpp registers every command of all_commands() and runs the one
// given; the float build registers the exact-only ones as refusals.
#pragma once

#include <memory>
#include <vector>

namespace CLI {
class App;
}

namespace fineplan::cli {

class Command {
 public:
  virtual ~Command() = default;
  virtual const char* name() const = 0;
  virtual const char* help() const = 0;
  // Only the exact build answers it (the float build refuses it, exit 2).
  virtual bool exact_only() const { return false; }
  // Declares the arguments on `sub`, binding them to the command's members.
  virtual void declare(CLI::App& sub) = 0;
  // Runs with the parsed arguments: the exit status (throws UsageError,
  // TaskError or Timeout-free internal errors; main maps them).
  virtual int run() = 0;
};

// Every command of the command line, in the order of `fineplan --help`.
std::vector<std::unique_ptr<Command>> all_commands();

// The factories, one per apps/commands/*.cpp.
std::unique_ptr<Command> make_classify();
std::unique_ptr<Command> make_slice();
std::unique_ptr<Command> make_cspace();
std::unique_ptr<Command> make_locate();
std::unique_ptr<Command> make_range();
std::unique_ptr<Command> make_curve();
std::unique_ptr<Command> make_uncertainty();
std::unique_ptr<Command> make_member();
std::unique_ptr<Command> make_partition();
std::unique_ptr<Command> make_motion();
std::unique_ptr<Command> make_states();
std::unique_ptr<Command> make_estimate();
std::unique_ptr<Command> make_outcomes();
std::unique_ptr<Command> make_operators();
std::unique_ptr<Command> make_plan();
std::unique_ptr<Command> make_verify();
std::unique_ptr<Command> make_view();

}  // namespace fineplan::cli
