#include "apps/cli/engine.h"

#include <iostream>

#include "apps/cli/args.h"
#include "apps/cli/output.h"
#include "states/complementary.h"

namespace fineplan::cli {

void warn_without_rho(const ContactModel& model) {
  if (model.task().rho_given) return;
  std::cerr << "fineplan: warning: " << model.task().file
            << " gives no rho; torques are divided by rho = 1 mm (add `rho: LENGTH` to the task, "
               "thesis 2.4.2)\n";
}

EnvelopeRun envelope_run(const ContactModel& model, const std::string& slack_text) {
  Rational slack = default_envelope_slack(model.task());
  if (!slack_text.empty()) {
    slack = number_arg(slack_text, "--slack");
    if (sign(slack) <= 0) throw UsageError("--slack must be positive, e.g. 1/100000");
  }
  EnvelopeRun run;
  {
    set_activity("computing the contact-space slices of " + model.task().file);
    Progress bar("fineplan: contact-space slices");
    run.topo = topology(model, [&](std::size_t d, std::size_t t) { bar(d, t); });
  }
  set_activity("computing the envelopes CU and CUr of " + model.task().file);
  run.cu = envelopes(model, run.topo, Variant::CU, slack);
  run.cur = envelopes(model, run.topo, Variant::CUr, slack);
  return run;
}

const Topology& Engine::topology() {
  if (!topo_) {
    set_activity("computing the topology of " + model_.task().file);
    topo_ = fineplan::topology(model_, [](std::size_t d, std::size_t t) { Progress::count(d, t); });
  }
  return *topo_;
}

const EnvelopeRun& Engine::envelopes() {
  if (!run_) run_ = envelope_run(model_, "");
  return *run_;
}

const StateModel& Engine::states() {
  if (!states_) {
    warn_without_rho(model_);
    const Topology& topo = topology();
    set_activity("computing the states' observation domains of " + model_.task().file);
    states_.emplace(model_, topo);
  }
  return *states_;
}

const StateModel& Engine::states_with_complementary() {
  states();
  if (!complementary_added_) {
    set_activity("computing the complementary states of " + model_.task().file);
    states_->add_complementary(complementary_states(*states_));
    complementary_added_ = true;
  }
  return *states_;
}

const OperatorModel& Engine::operators() {
  if (!operators_) {
    const StateModel& s = states();
    set_activity("computing the states' operator sets of " + model_.task().file);
    operators_.emplace(model_, s.topology(), s.cur());
  }
  return *operators_;
}

int contact_state(Engine& engine, const Configuration3& c) {
  const ContactModel& model = engine.model();
  check_in_window(model, c.phi, "PHI");
  const ConfigurationLocation loc = locate(model, engine.topology(), c.x, c.y, c.phi);
  if (loc.state < 0)
    throw UsageError(
        "X Y PHI: the configuration is not in contact (locate: " +
        std::string(loc.classification.kind == ConfigClass::Free ? "free" : "in the obstacle") +
        "); give one in a contact state");
  return loc.state;
}

}  // namespace fineplan::cli
