// The run of every query command (classify, locate, member, partition,
// motion) written once: its positional words after TASK, or --batch FILE with
// one such line a query; the task's model (and, through the Engine, its
// topology or envelopes) built once for all of them.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/engine.h"
#include "apps/cli/output.h"

namespace fineplan::cli {

// `names` are the positional words' names ("X", "Y", "PHI"), `words` their
// values from the command line. `parse(words)` reads one query (refusing bad
// numbers before the task is loaded, as a single run always did) and
// `answer(engine, query)` gives its JSON line.
template <class Parse, class Answer>
int run_query(const TaskArg& task, const BatchArg& batch, const std::vector<const char*>& names,
              const std::vector<std::string>& words, Parse parse, Answer answer) {
  if (batch.given()) {
    batch.refuse_with(words);
    std::string usage;
    for (const char* n : names) {
      if (!usage.empty()) usage += ' ';
      usage += n;
    }
    ContactModel model = load_model(task.path);
    Engine engine(model);
    return batch.run([&](const std::vector<std::string>& w) {
      expect_words(w, names.size(), usage.c_str());
      return nlohmann::json(answer(engine, parse(w)));
    });
  }
  for (std::size_t k = 0; k < names.size(); ++k) require_positional(words[k], names[k]);
  const auto query = parse(words);
  ContactModel model = load_model(task.path);
  Engine engine(model);
  print_result(nlohmann::json(answer(engine, query)).dump() + "\n");
  return 0;
}

// An exact query of one configuration, TASK X Y PHI | --batch FILE, with
// --timeout S: the arguments and the run written once; a command gives its
// name, help and the answer to one configuration (inside the window).
class ConfigurationQuery : public Command {
 public:
  bool exact_only() const override { return true; }
  void declare(CLI::App& sub) override {
    task_.declare(sub);
    config_.declare(sub);
    batch_.declare(sub);
    timeout_.declare(sub);
  }
  int run() override {
    timeout_.arm();
    return run_query(
        task_, batch_, {"X", "Y", "PHI"}, config_.words(),
        [](const std::vector<std::string>& w) { return configuration_arg(w[0], w[1], w[2]); },
        [this](Engine& engine, const Configuration3& c) {
          check_in_window(engine.model(), c.phi, "PHI");
          return answer(engine, c);
        });
  }

 protected:
  virtual nlohmann::json answer(Engine& engine, const Configuration3& c) const = 0;

 private:
  TaskArg task_;
  ConfigArg config_;
  BatchArg batch_;
  TimeoutArg timeout_;
};

}  // namespace fineplan::cli
