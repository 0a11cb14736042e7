#include "cspace/validate.h"

#include "cspace/classify.h"

namespace fineplan {

void validate_task_geometry(const ContactModel& model) {
  const Task& task = model.task();
  if (!task.start) return;
  const Configuration& s = *task.start;
  Classification c = classify<ExactPolicy>(model, s.x, s.y, s.phi);
  if (c.kind == ConfigClass::Free) return;
  std::string problem = "the start configuration is ";
  problem += c.kind == ConfigClass::Obstacle ? "inside a static object (obstacle)"
                                             : "in contact with a static object";
  if (!c.contacts.empty()) {
    problem += " (";
    for (std::size_t i = 0; i < c.contacts.size(); ++i)
      problem += (i ? ", " : "") + model.contacts()[c.contacts[i]].name;
    problem += ")";
  }
  throw TaskError(task.file, task.start_where, "start.configuration", problem,
                  "move the start so that the moving part touches nothing");
}

}  // namespace fineplan
