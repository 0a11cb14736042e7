// fineplan member TASK CONTACT X Y PHI | --batch FILE: is the configuration
// in the contact's CU and CUr?
#include <CLI/CLI.hpp>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/engine.h"
#include "apps/cli/output.h"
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
    if (batch_.given()) {
      std::vector<std::string> given = config_.words();
      given.insert(given.begin(), contact_);
      batch_.refuse_with(given);
      ContactModel model = load_model(task_.path);
      Engine engine(model);
      return batch_.run([&](const std::vector<std::string>& w) {
        expect_words(w, 4, "CONTACT X Y PHI");
        Configuration3 c = configuration_arg(w[1], w[2], w[3]);
        return answer(engine, w[0], c);
      });
    }
    require_positional(contact_, "CONTACT");
    require_positional(config_.x, "X");
    require_positional(config_.y, "Y");
    require_positional(config_.phi, "PHI");
    Configuration3 c = configuration_arg(config_.x, config_.y, config_.phi);
    ContactModel model = load_model(task_.path);
    Engine engine(model);
    print_result(answer(engine, contact_, c).dump() + "\n");
    return 0;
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
