// The Python extension module `fineplan._fineplan` (pybind11), wrapped by the
// package python/fineplan/__init__.py. It exposes one class, Task: a task
// read from a file or a text, and its results as the JSON texts of the
// command line (INTERFACE §4, exact numbers as strings). The package turns
// them into Python objects, with exact numbers as fractions.Fraction.
// Numbers come in as texts in the task file's syntax ("12.5", "-7/3"),
// orientations as degrees or "t=P/Q"; the package converts ints and
// Fractions to such texts. A refused input raises fineplan.TaskError with the
// one message the command line prints.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "cspace/classify.h"
#include "cspace/policy.h"
#include "cspace/slice.h"
#include "cspace/topology.h"
#include "io/envelope_output.h"
#include "io/json_output.h"
#include "io/plan_output.h"
#include "io/states_output.h"
#include "io/task_yaml.h"
#include "io/topology_output.h"
#include "planner/plan.h"
#include "planner/verify.h"
#include "states/complementary.h"
#include "states/confusable.h"
#include "states/contiguity.h"
#include "states/observation.h"
#include "states/operators.h"

namespace py = pybind11;

namespace fineplan {
namespace {

Rational number(const std::string& text, const char* what) {
  const std::optional<Rational> q = parse_input_number(text);
  if (!q) throw std::invalid_argument(std::string(what) + ": '" + text + "' is not a number");
  return *q;
}

Orientation orientation(const std::string& text) {
  const std::optional<Orientation> phi = parse_orientation(text);
  if (!phi)
    throw std::invalid_argument("phi: '" + text +
                                "' is not an orientation (degrees, or t=P/Q, or t=inf)");
  return *phi;
}

// A task and what has been computed for it, built on first use.
class PyTask {
 public:
  explicit PyTask(Task task) : model_(std::move(task)) {}

  const ContactModel& model() const { return model_; }
  const Topology& topo() {
    if (!topo_) topo_ = std::make_unique<Topology>(topology(model_));
    return *topo_;
  }
  const StateModel& states() {
    if (!states_) states_ = std::make_unique<StateModel>(model_, topo());
    return *states_;
  }
  const OperatorModel& ops() {
    if (!ops_) ops_ = std::make_unique<OperatorModel>(model_, topo(), states().cur());
    return *ops_;
  }
  const Confusable& confusable() {
    if (!confusable_) confusable_ = std::make_unique<Confusable>(confusable_states(states()));
    return *confusable_;
  }

  std::string classify_json(const std::string& x, const std::string& y, const std::string& phi) {
    const Orientation o = orientation(phi);
    const Classification c = classify<ExactPolicy>(model_, number(x, "x"), number(y, "y"), o);
    return classification_json(model_, c, o).dump();
  }
  std::string topology_text() { return topology_json(model_, topo()).dump(); }
  std::string slice_text(const std::string& phi) {
    return slice_json(model_, compute_slice<ExactPolicy>(model_, orientation(phi))).dump();
  }
  // `fineplan uncertainty --no-regions --json`: CU and CUr of every contact.
  std::string envelopes_text() {
    const Rational slack = default_envelope_slack(model_.task());
    const Envelopes cu = envelopes(model_, topo(), Variant::CU, slack);
    const Envelopes cur = envelopes(model_, topo(), Variant::CUr, slack);
    return nlohmann::json{{"CU", envelopes_json(model_, cu)}, {"CUr", envelopes_json(model_, cur)}}
        .dump();
  }
  // `fineplan states --json`.
  std::string states_text() {
    const auto reactions = nominal_reactions(model_, topo());
    const ComplementaryStates complementary = complementary_states(states());
    nlohmann::json j = states_json(model_, topo(), reactions, states(), &complementary);
    j["confusable"] = confusable_json(confusable());
    j["contiguity"] = contiguity_json(possible_contiguity(states()));
    return j.dump();
  }
  // `fineplan estimate`: with the complementary states as candidates, in a
  // StateModel of their own (the planner's keeps the primary states only).
  std::string estimate_text(const std::string& x, const std::string& y, const std::string& phi,
                            const std::string& fx, const std::string& fy, const std::string& tau) {
    const Orientation o = orientation(phi);
    if (const auto& w = model_.task().orientation_window; w && (o < (*w)[0] || (*w)[1] < o))
      throw std::invalid_argument("phi: the orientation is outside the task's orientation window");
    if (!estimator_) {
      estimator_ = std::make_unique<StateModel>(model_, topo());
      estimator_->add_complementary(complementary_states(*estimator_));
    }
    const Vec3 g{number(fx, "fx"), number(fy, "fy"), number(tau, "tau") / model_.task().rho};
    const StateModel::Estimate e = estimator_->estimate(number(x, "x"), number(y, "y"), o, g);
    return estimate_json(model_, *estimator_, e, o).dump();
  }
  std::string outcomes_text(const std::string& x, const std::string& y, const std::string& phi,
                            const std::string& tx, const std::string& ty, const std::string& tq) {
    const ConfigurationLocation loc =
        locate(model_, topo(), number(x, "x"), number(y, "y"), orientation(phi));
    if (loc.state < 0)
      throw std::invalid_argument(
          "the configuration is not in contact (locate: " +
          std::string(loc.classification.kind == ConfigClass::Free ? "free" : "in the obstacle") +
          "); give one in a contact state");
    const Vec3 t{number(tx, "tx"), number(ty, "ty"), number(tq, "tq")};
    if (sgn(t[0]) == 0 && sgn(t[1]) == 0 && sgn(t[2]) == 0)
      throw std::invalid_argument("the direction is zero");
    const PrimaryState& s = topo().states.states[static_cast<std::size_t>(loc.state)];
    const nlohmann::json out = {
        {"state", {{"id", s.id}, {"contacts", contacts_json(model_, s.contacts)}}},
        {"outcomes", outcomes_json(model_, topo(), ops().outcomes(s.id, t, Phase::Two))}};
    return out.dump();
  }
  std::string plan_text(int depth, int max_repeats) {
    if (depth < 0 || depth > 6) throw std::invalid_argument("depth: from 0 to 6");
    PlanOptions options;
    options.depth = depth;
    options.max_repeats = max_repeats;
    const TaskPlan plan = plan_task(states(), ops(), confusable(), options);
    last_table_ = plan_table(model_, plan);
    return plan_json(model_, topo(), plan).dump();
  }
  const std::string& plan_table_text() const { return last_table_; }
  std::string verify_text(const std::string& plan) {
    const PlanClaims claims = plan_claims(nlohmann::json::parse(plan));
    const Verdict v = verify_plan(states(), ops(), confusable(), claims);
    nlohmann::json out{{"valid", v.valid}, {"checked", v.checked}};
    out["first_false_claim"] = v.valid ? nlohmann::json(nullptr) : nlohmann::json(v.first_false);
    return out.dump();
  }

 private:
  ContactModel model_;
  std::unique_ptr<Topology> topo_;
  std::unique_ptr<StateModel> states_;
  std::unique_ptr<OperatorModel> ops_;
  std::unique_ptr<Confusable> confusable_;
  std::unique_ptr<StateModel> estimator_;
  std::string last_table_;
};

}  // namespace
}  // namespace fineplan

PYBIND11_MODULE(_fineplan, m) {
  using fineplan::PyTask;
  m.doc() = "fineplan's C++ core (exact arithmetic); use the package `fineplan`";
  static py::exception<fineplan::TaskError> task_error(m, "TaskError", PyExc_ValueError);
  // By value: pybind11's ExceptionTranslator is void (*)(std::exception_ptr).
  // NOLINTNEXTLINE(performance-unnecessary-value-param)
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const fineplan::TaskError& e) {
      task_error(e.what());
    } catch (const fineplan::GoalRefused& e) {
      task_error(e.what());
    } catch (const nlohmann::json::exception& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  py::class_<PyTask>(m, "Task")
      .def_static(
          "load", [](const std::string& path) { return PyTask(fineplan::load_task(path)); },
          py::arg("path"), "Reads a task file (INTERFACE §1).")
      .def_static(
          "parse",
          [](const std::string& text, const std::string& name) {
            return PyTask(fineplan::parse_task(text, name));
          },
          py::arg("text"), py::arg("name") = "text", "Reads a task from its text.")
      .def_static(
          "default_task",
          [] { return PyTask(fineplan::parse_task(fineplan::default_task_text(), "default")); },
          "The embedded default task (examples/block_corner.yaml).")
      .def("classify_json", &PyTask::classify_json, py::arg("x"), py::arg("y"), py::arg("phi"))
      .def("topology_json", &PyTask::topology_text)
      .def("slice_json", &PyTask::slice_text, py::arg("phi"))
      .def("envelopes_json", &PyTask::envelopes_text)
      .def("states_json", &PyTask::states_text)
      .def("estimate_json", &PyTask::estimate_text, py::arg("x"), py::arg("y"), py::arg("phi"),
           py::arg("fx"), py::arg("fy"), py::arg("tau"))
      .def("outcomes_json", &PyTask::outcomes_text, py::arg("x"), py::arg("y"), py::arg("phi"),
           py::arg("tx"), py::arg("ty"), py::arg("tq"))
      .def("plan_json", &PyTask::plan_text, py::arg("depth") = 3, py::arg("max_repeats") = 3)
      .def("plan_table", &PyTask::plan_table_text)
      .def("verify_json", &PyTask::verify_text, py::arg("plan"));
}
