// The task's topology and envelopes, computed once for every query of a run
// (one command line, or every line of --batch).
#pragma once

#include <optional>
#include <string>

#include "apps/cli/args.h"
#include "cspace/topology.h"
#include "states/observation.h"
#include "states/operators.h"
#include "uncertainty/envelope.h"

namespace fineplan::cli {

// The topology and both envelopes of a task, with a progress bar; slack_text
// empty: the task's default slack.
struct EnvelopeRun {
  Topology topo;
  Envelopes cu, cur;
};
EnvelopeRun envelope_run(const ContactModel& model, const std::string& slack_text);

// The warning of INTERFACE §1 for the commands that use forces or motion
// directions: the task gives no rho (standard error).
void warn_without_rho(const ContactModel& model);

// Built on first use.
class Engine {
 public:
  explicit Engine(const ContactModel& model) : model_(model) {}
  const ContactModel& model() const { return model_; }
  const Topology& topology();  // without a progress bar
  const EnvelopeRun& envelopes();
  // The states' observation domains (chapter 5) on topology().
  const StateModel& states();
  // states() with the complementary candidates added (states/complementary.h),
  // for the estimator.
  const StateModel& states_with_complementary();
  // The states' operator sets (chapter 5.6) on states()'s CUr envelopes.
  const OperatorModel& operators();

 private:
  const ContactModel& model_;
  std::optional<Topology> topo_;
  std::optional<EnvelopeRun> run_;
  std::optional<StateModel> states_;
  bool complementary_added_ = false;
  std::optional<OperatorModel> operators_;
};

// The primary state at the nominal configuration c (as locate), which must be
// inside the window; UsageError (exit 2) when c is free or in an obstacle.
int contact_state(Engine& engine, const Configuration3& c);

}  // namespace fineplan::cli
