// fineplan curve TASK CONTACT1 CONTACT2: the C-edge curve of two basic
// contacts as a rational function of t = tan(phi/2) (thesis 2.62-2.97).
#include <CLI/CLI.hpp>

#include "apps/cli/args.h"
#include "apps/cli/command.h"
#include "apps/cli/output.h"
#include "cspace/c_edge_curve.h"
#include "cspace/critical_orientations.h"
#include "io/json_output.h"
#include "io/topology_output.h"

namespace fineplan::cli {
namespace {

nlohmann::json poly_json(const QPoly& p) {
  nlohmann::json out = nlohmann::json::array();
  for (const Rational& c : p) out.push_back(to_string(c));
  return out;
}

class Curve final : public Command {
 public:
  const char* name() const override { return "curve"; }
  const char* help() const override {
    return "the C-edge curve of two basic contacts as a rational function of t = tan(phi/2)";
  }
  void declare(CLI::App& sub) override {
    task_.declare(sub);
    sub.add_option("CONTACT1", c1_, "a basic contact, e.g. v0/corner.e2")->required();
    sub.add_option("CONTACT2", c2_, "another one")->required();
  }
  int run() override {
    ContactModel model = load_model(task_.path);
    const int a = contact_arg(model, c1_), b = contact_arg(model, c2_);
    if (a == b)
      throw UsageError("CONTACT1 and CONTACT2 are the same contact; name two different ones");
    auto cv = c_edge_curve(model.contacts()[a], model.contacts()[b]);
    if (!cv)
      throw UsageError("the C-surfaces of " + c1_ + " and " + c2_ +
                       " are parallel at every orientation: they have no C-edge curve");
    nlohmann::json parallel = nlohmann::json::array();
    for (const AlgebraicReal& r : AlgebraicReal::real_roots(cv->d))
      parallel.push_back(orientation_json(OrientationValue{false, r}));
    print_result(nlohmann::json{{"contacts", {c1_, c2_}},
                                {"variable", "t = tan(phi/2)"},
                                {"x", {{"num", poly_json(cv->nx)}, {"den", poly_json(cv->d)}}},
                                {"y", {{"num", poly_json(cv->ny)}, {"den", poly_json(cv->d)}}},
                                // the finite t where d = 0: the lines are parallel
                                {"parallel_at", parallel}}
                     .dump(1) +
                 "\n");
    return 0;
  }

 private:
  TaskArg task_;
  std::string c1_, c2_;
};

}  // namespace

std::unique_ptr<Command> make_curve() {
  return std::make_unique<Curve>();
}

}  // namespace fineplan::cli
