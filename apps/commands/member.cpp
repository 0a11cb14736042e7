// fineplan member TASK CONTACT X Y PHI | --batch FILE: is the configuration
// in the contact's CU and CUr?
#include <CLI/CLI.hpp>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/engine.h"
#include "apps/cli/output.h"
#include "apps/cli/query.h"
#include "io/json_output.h"

namespace fineplan::cli {
namespace {

class Member final : public Command {
 public:
  const char* name() const override { return "member"; }
  const char* help() const override { return "is a configuration in a contact's CU and CUr?"; }
  bool exact_only() const override { return true; }
  void declare(CLI::App& sub) override {
    task_.declare(sub);
    sub.add_option("CONTACT", contact_, "a basic contact, e.g. v0/corner.e2");
    config_.declare(sub);
    batch_.declare(sub);
    timeout_.declare(sub);
  }
  int run() override {
    timeout_.arm();
    std::vector<std::string> words = config_.words();
    words.insert(words.begin(), contact_);
    return run_query(
        task_, batch_, {"CONTACT", "X", "Y", "PHI"}, words,
        [](const std::vector<std::string>& w) {
          return std::pair{w[0], configuration_arg(w[1], w[2], w[3])};
        },
        [](Engine& engine, const std::pair<std::string, Configuration3>& q) {
          return answer(engine, q.first, q.second);
        });
  }

 private:
  static nlohmann::json answer(Engine& engine, const std::string& contact,
                               const Configuration3& c) {
    const ContactModel& model = engine.model();
    const auto k = static_cast<std::size_t>(contact_arg(model, contact));
    check_in_window(model, c.phi, "PHI");
    const EnvelopeRun& run = engine.envelopes();
    return {{"CU", envelope_contains(model, run.cu.contacts[k], c.x, c.y, c.phi)},
            {"CUr", envelope_contains(model, run.cur.contacts[k], c.x, c.y, c.phi)},
            {"orientation", orientation_json(c.phi)}};
  }
  TaskArg task_;
  std::string contact_;
  ConfigArg config_;
  BatchArg batch_;
  TimeoutArg timeout_;
};

}  // namespace

std::unique_ptr<Command> make_member() {
  return std::make_unique<Member>();
}

}  // namespace fineplan::cli
