#include "planner/final_states.h"

#include <algorithm>
#include <stdexcept>

#include "cspace/contact_names.h"

namespace fineplan {

FinalStates final_states(const ContactModel& model, const Topology& topo) {
  const Task& task = model.task();
  if (!task.goal) throw GoalRefused("the task has no goal: add goal: {configuration: [X, Y, PHI]}");
  FinalStates out;
  const PrimaryStates& ps = topo.states;
  if (task.goal->configuration) {
    const Configuration& g = *task.goal->configuration;
    ConfigurationLocation loc;
    try {
      loc = locate(model, topo, g.x, g.y, g.phi);
    } catch (const std::out_of_range&) {
      throw GoalRefused("goal.configuration: the orientation is outside the orientation window");
    }
    if (loc.state < 0)
      throw GoalRefused(
          std::string("goal.configuration: the configuration is ") +
          (loc.classification.kind == ConfigClass::Free ? "free" : "in the obstacle") +
          ", not in contact; give one in the goal contact state");
    out.goal_state = loc.state;
    out.goal_contacts = ps.states[static_cast<std::size_t>(loc.state)].contacts;
  } else {
    for (const std::string& name : task.goal->contacts)
      if (const std::optional<int> id = model.find(name)) out.goal_contacts.push_back(*id);
    model.sort_by_name(out.goal_contacts);
  }
  std::vector<int> want = out.goal_contacts;
  std::sort(want.begin(), want.end());
  for (const auto& s : ps.states) {
    std::vector<int> have = s.contacts;
    std::sort(have.begin(), have.end());
    if (std::includes(have.begin(), have.end(), want.begin(), want.end()))
      out.states.push_back(s.id);
  }
  if (out.states.empty())
    throw GoalRefused("goal.contacts: no state of the task has the contacts " +
                      contact_names(model, out.goal_contacts));
  for (int id : out.states) {
    const auto& s = ps.states[static_cast<std::size_t>(id)];
    if (s.dim > 0)
      throw GoalRefused("the goal does not determine the configuration: its state s" +
                        std::to_string(id) + " (" + contact_names(model, s.contacts) +
                        ") has dimension " + std::to_string(s.dim) +
                        " (thesis fig. 6.4); give a goal whose contacts pin the part (a C-vertex)");
  }
  return out;
}

}  // namespace fineplan
