#include "apps/cli/command.h"

namespace fineplan::cli {

std::vector<std::unique_ptr<Command>> all_commands() {
  std::vector<std::unique_ptr<Command>> out;
  out.push_back(make_classify());
  out.push_back(make_slice());
  out.push_back(make_cspace());
  out.push_back(make_locate());
  out.push_back(make_range());
  out.push_back(make_curve());
  out.push_back(make_uncertainty());
  out.push_back(make_member());
  out.push_back(make_partition());
  out.push_back(make_motion());
  out.push_back(make_states());
  out.push_back(make_estimate());
  out.push_back(make_outcomes());
  out.push_back(make_operators());
  out.push_back(make_plan());
  out.push_back(make_verify());
  out.push_back(make_view());
  return out;
}

}  // namespace fineplan::cli
