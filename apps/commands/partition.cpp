// fineplan partition TASK X Y PHI | --batch FILE: CcI / CiI / ClI of a
// configuration (4.56-4.58) and the contacts whose CU holds it.
#include "uncertainty/partition.h"
#include "apps/cli/args.h"
#include "apps/cli/query.h"
#include "io/json_output.h"

namespace fineplan::cli {
namespace {

class Partition final : public ConfigurationQuery {
 public:
  const char* name() const override { return "partition"; }
  const char* help() const override { return "CcI / CiI / ClI of a configuration (4.56-4.58)"; }

 private:
  nlohmann::json answer(Engine& engine, const Configuration3& c) const override {
    const ContactModel& model = engine.model();
    PartitionResult p = partition(model, engine.envelopes().cu, c.x, c.y, c.phi);
    nlohmann::json names = nlohmann::json::array();
    for (int k : p.contacts) names.push_back(model.contacts()[static_cast<std::size_t>(k)].name);
    return {{"part", to_string(p.part)},
            {"contacts", names},
            {"nominal", to_string(p.nominal)},
            {"orientation", orientation_json(c.phi)}};
  }
};

}  // namespace

std::unique_ptr<Command> make_partition() {
  return std::make_unique<Partition>();
}

}  // namespace fineplan::cli
