// The fineplan command line (INTERFACE §4): the commands of apps/commands/,
// registered on one CLI11 App. Exit 0 on success, 2 on refused input (one
// message naming file, line, column, key and the fix; nothing written), 1 on
// an internal error, 4 when --timeout passed, 128 + N on signal N.
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/output.h"
#include "kernel/task.h"

int main(int argc, char** argv) {
  using namespace fineplan;
  cli::install_signal_handling();
  try {
    CLI::App app{"fineplan: exact fine-motion planning under uncertainty (Suarez 1993)",
                 "fineplan"};
    app.require_subcommand(1);
    app.set_version_flag("--version",
                         std::string("fineplan 0.1.0 (") + cli::Policy::name + " arithmetic)");
    std::vector<std::unique_ptr<cli::Command>> commands = cli::all_commands();
    std::vector<std::pair<CLI::App*, cli::Command*>> subs;
    for (auto& c : commands) {
      CLI::App* sub = app.add_subcommand(c->name(), c->help());
      c->declare(*sub);
      sub->positionals_at_end(false);
      for (CLI::Option* o : sub->get_options())
        if (o->get_items_expected_max() > 0) o->transform(cli::unmark);
      subs.push_back({sub, c.get()});
    }
    std::vector<std::string> args = cli::mark_values(argc, argv);
    std::vector<std::string> reversed(args.rbegin(), args.rend() - 1);
    try {
      app.parse(reversed);
      for (auto [sub, c] : subs)
        if (*sub) {
          if (c->exact_only() && !cli::Policy::exact)
            throw cli::UsageError(std::string(c->name()) +
                                  " is a query of the exact build; use 'fineplan'");
          return c->run();
        }
    } catch (const CLI::CallForHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
      return app.exit(e);
    } catch (const CLI::ParseError& e) {
      std::cerr << "fineplan: " << cli::unmark(e.what()) << " (see fineplan --help)\n";
      return 2;
    }
    return 2;
  } catch (const TaskError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const cli::UsageError& e) {
    std::cerr << "fineplan: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "fineplan: internal error: " << e.what() << "\n";
    return 1;
  }
}
