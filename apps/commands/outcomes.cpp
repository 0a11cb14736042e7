// fineplan outcomes TASK X Y PHI TX TY TQ | --batch FILE: what a commanded
// direction t = (TX, TY, TQ) (world frame, in (x, y, q = rho phi)) can do
// from the state at the nominal configuration (X, Y, PHI) (as locate), with
// the velocity uncertainty (thesis 5.6, phase 2; STATES.md S17-S21): stay
// ("self", t in TS(E; E)), lose contact ("free", TS(E; empty)) or move to a
// contiguous state (TS(E; E')). Every listed outcome is possible; an outcome
// that is not listed cannot happen in any world the tolerances allow.
#include <CLI/CLI.hpp>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/engine.h"
#include "apps/cli/output.h"
#include "apps/cli/query.h"
#include "io/json_output.h"

namespace fineplan::cli {
namespace {

struct Command3 {
  Configuration3 c;
  Vec3 t;
};

class Outcomes final : public Command {
 public:
  const char* name() const override { return "outcomes"; }
  const char* help() const override {
    return "what a commanded direction can do from the state of a configuration";
  }
  // fineplan-float answers with OperatorModel::outcomes_float (the sets built
  // exactly, every test in double) and says so: "arithmetic": "float".
  bool exact_only() const override { return false; }
  void declare(CLI::App& sub) override {
    task_.declare(sub);
    config_.declare(sub, "X", "Y", "PHI", "nominal x (mm), exact: 12.5, -7/3", "nominal y (mm)",
                    "nominal orientation: degrees, or t=P/Q, t=inf");
    sub.add_option("TX", tx_, "commanded direction, x (world frame)");
    sub.add_option("TY", ty_, "commanded direction, y (world frame)");
    sub.add_option("TQ", tq_, "commanded direction, q = rho phi (rho dphi/dt, mm)");
    batch_.declare(sub);
    timeout_.declare(sub);
  }
  int run() override {
    timeout_.arm();
    std::vector<std::string> words = config_.words();
    words.insert(words.end(), {tx_, ty_, tq_});
    return run_query(
        task_, batch_, {"X", "Y", "PHI", "TX", "TY", "TQ"}, words,
        [](const std::vector<std::string>& w) {
          Command3 q{configuration_arg(w[0], w[1], w[2]),
                     {number_arg(w[3], "TX"), number_arg(w[4], "TY"), number_arg(w[5], "TQ")}};
          if (sgn(q.t[0]) == 0 && sgn(q.t[1]) == 0 && sgn(q.t[2]) == 0)
            throw UsageError("TX TY TQ: the commanded direction is zero; give a nonzero one");
          return q;
        },
        [](Engine& engine, const Command3& q) { return answer(engine, q); });
  }

 private:
  static nlohmann::json answer(Engine& engine, const Command3& q) {
    const ContactModel& model = engine.model();
    const int state = contact_state(engine, q.c);
    const Topology& topo = engine.topology();
    const OperatorModel& ops = engine.operators();
    const fineplan::Outcomes o = Policy::exact ? ops.outcomes(state, q.t, Phase::Two)
                                               : ops.outcomes_float(state, q.t, Phase::Two);
    nlohmann::json list = outcomes_json(model, topo, o);
    nlohmann::json out = {
        {"state",
         {{"id", state},
          {"contacts",
           contacts_json(model, topo.states.states[static_cast<std::size_t>(state)].contacts)}}},
        {"outcomes", std::move(list)}};
    if (!Policy::exact) out["arithmetic"] = "float";
    return out;
  }

  TaskArg task_;
  ConfigArg config_;
  std::string tx_, ty_, tq_;
  BatchArg batch_;
  TimeoutArg timeout_;
};

}  // namespace

std::unique_ptr<Command> make_outcomes() {
  return std::make_unique<Outcomes>();
}

}  // namespace fineplan::cli
