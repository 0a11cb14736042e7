// The consumer of the installed package: reads the embedded default task,
// classifies the goal configuration, computes the contact space and the
// final states, and checks what it gets against the task itself. Exit 0 when
// every check holds.
#include <iostream>

#include "cspace/classify.h"
#include "cspace/policy.h"
#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "planner/final_states.h"

int main() {
  using namespace fineplan;
  const ContactModel model{parse_task(default_task_text(), "default")};
  const Task& task = model.task();
  if (!task.goal || !task.goal->configuration) {
    std::cerr << "consumer: the default task has no goal configuration\n";
    return 1;
  }
  const Configuration& g = *task.goal->configuration;
  const Classification c = classify<ExactPolicy>(model, g.x, g.y, g.phi);
  const Topology topo = topology(model);
  const FinalStates finals = final_states(model, topo);
  std::cout << "consumer: the goal is "
            << (c.kind == ConfigClass::Contact ? "a contact" : "not a contact") << " with "
            << c.contacts.size() << " contacts; " << topo.states.states.size()
            << " primary states; final states " << finals.states.size() << "\n";
  const bool ok = c.kind == ConfigClass::Contact && !topo.states.states.empty() &&
                  finals.goal_state >= 0 &&
                  topo.states.states[static_cast<std::size_t>(finals.goal_state)].contacts.size() ==
                      c.contacts.size();
  return ok ? 0 : 1;
}
