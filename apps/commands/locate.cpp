// fineplan locate TASK X Y PHI | --batch FILE: the classification and the
// primary state holding the configuration (null when free or in the obstacle).
#include "apps/cli/args.h"
#include "apps/cli/query.h"
#include "io/json_output.h"
#include "io/topology_output.h"

namespace fineplan::cli {
namespace {

class Locate final : public ConfigurationQuery {
 public:
  const char* name() const override { return "locate"; }
  const char* help() const override {
    return "the primary state (or free / obstacle) of a configuration";
  }

 private:
  nlohmann::json answer(Engine& engine, const Configuration3& c) const override {
    const ContactModel& model = engine.model();
    const Topology& topo = engine.topology();
    ConfigurationLocation loc = locate(model, topo, c.x, c.y, c.phi);
    nlohmann::json out = classification_json(model, loc.classification, c.phi);
    out["state"] = loc.state >= 0 ? state_json(model, topo, loc.state) : nlohmann::json();
    return out;
  }
};

}  // namespace

std::unique_ptr<Command> make_locate() {
  return std::make_unique<Locate>();
}

}  // namespace fineplan::cli
