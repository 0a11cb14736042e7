// fineplan motion TASK X1 Y1 PHI1 X2 Y2 PHI2 | --batch FILE: is the straight
// path between two configurations fine or gross (definitions 4.1-4.2)?
#include <CLI/CLI.hpp>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/engine.h"
#include "apps/cli/output.h"
#include "apps/cli/query.h"
#include "io/json_output.h"
#include "uncertainty/partition.h"

namespace fineplan::cli {
namespace {

class Motion final : public Command {
 public:
  const char* name() const override { return "motion"; }
  const char* help() const override {
    return "fine or gross (definitions 4.1-4.2): the straight path between two configurations";
  }
  bool exact_only() const override { return true; }
  void declare(CLI::App& sub) override {
    task_.declare(sub);
    from_.declare(sub, "X1", "Y1", "PHI1", "start x (mm)", "start y (mm)", "start orientation");
    to_.declare(sub, "X2", "Y2", "PHI2", "end x (mm)", "end y (mm)", "end orientation");
    batch_.declare(sub);
    timeout_.declare(sub);
  }
  int run() override {
    timeout_.arm();
    std::vector<std::string> words = from_.words(), more = to_.words();
    words.insert(words.end(), more.begin(), more.end());
    return run_query(
        task_, batch_,
        {from_.x_name, from_.y_name, from_.phi_name, to_.x_name, to_.y_name, to_.phi_name}, words,
        [](const std::vector<std::string>& w) {
          return std::pair{configuration_arg(w[0], w[1], w[2], "X1", "Y1"),
                           configuration_arg(w[3], w[4], w[5], "X2", "Y2")};
        },
        [](Engine& engine, const std::pair<Configuration3, Configuration3>& q) {
          return answer(engine, q.first, q.second);
        });
  }

 private:
  static nlohmann::json answer(Engine& engine, const Configuration3& a, const Configuration3& b) {
    const ContactModel& model = engine.model();
    check_in_window(model, a.phi, "PHI1");
    check_in_window(model, b.phi, "PHI2");
    MotionResult m = motion(model, engine.envelopes().cu, a.x, a.y, a.phi, b.x, b.y, b.phi);
    if (!m.fine && m.nominal == ConfigClass::Obstacle)
      throw UsageError(
          "the path lies in CiI (certainly inside a static object) and meets no CU; "
          "choose configurations outside the obstacles");
    nlohmann::json out{{"kind", m.fine ? "fine" : "gross"},
                       {"certified", m.certified},
                       {"pieces", m.pieces},
                       {"from", {to_string(a.x), to_string(a.y), orientation_json(a.phi)}},
                       {"to", {to_string(b.x), to_string(b.y), orientation_json(b.phi)}}};
    if (m.contact >= 0) {
      out["contact"] = model.contacts()[static_cast<std::size_t>(m.contact)].name;
      if (a.phi != b.phi) out["at_s"] = to_string(m.at);
    }
    return out;
  }
  TaskArg task_;
  ConfigArg from_, to_;
  BatchArg batch_;
  TimeoutArg timeout_;
};

}  // namespace

std::unique_ptr<Command> make_motion() {
  return std::make_unique<Motion>();
}

}  // namespace fineplan::cli
