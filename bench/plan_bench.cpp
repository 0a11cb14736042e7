// fineplan_plan_bench: the planner of chapter 6 (issue 13, bench/RESULTS.md
// "Planner"): what `fineplan plan` computes, stage by stage, and the size of
// what it finds.
//
//   fineplan_plan_bench [benchmark flags]
//
// Benchmarks (one iteration each: the whole pipeline takes seconds):
//   plan/NAME/D    topology, states (StateModel), operator sets, confusable
//                  pairs and the plan at depth D, with the approach when the
//                  task has a start; counters: the seconds of each stage,
//                  the nodes with a direction, the uncovered ones, the first
//                  states of the approach, the sphere's triangles;
//   approach/NAME  best_approach alone, after the topology and CU.
// Fixtures: block_corner at depths 2 and 3 (3 is what `fineplan plan default`
// uses) and block_corner with a narrow window ([-4, 4] degrees, start
// (90, 60, -2)). There is no float build of the planner yet, so no exact /
// float ratio (the float builds of its queries are in fineplan_states_bench).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "planner/approach.h"
#include "planner/plan.h"
#include "states/confusable.h"
#include "states/observation.h"
#include "states/operators.h"

namespace fineplan {
namespace {

struct Fixture {
  std::string name;
  Task task;
};

std::vector<Fixture> fixtures() {
  const Task def = parse_task(default_task_text(), "default");
  Task narrow = def;
  narrow.orientation_window = std::array<Orientation, 2>{Orientation::from_degrees(Rational(-4)),
                                                         Orientation::from_degrees(Rational(4))};
  narrow.start = Configuration{Rational(90), Rational(60), Orientation::from_degrees(Rational(-2))};
  return {{"block_corner", def}, {"block_corner_narrow", narrow}};
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void plan_bench(benchmark::State& st, const Task& task, int depth) {
  for (auto _ : st) {
    auto t0 = std::chrono::steady_clock::now();
    const ContactModel model{task};
    const Topology topo = topology(model);
    st.counters["topology_s"] = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const StateModel states{model, topo};
    st.counters["states_s"] = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const OperatorModel ops{model, topo, states.cur()};
    ops.stats();
    st.counters["operators_s"] = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const Confusable confusable = confusable_states(states);
    st.counters["confusable_s"] = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    PlanOptions options;
    options.depth = depth;
    const TaskPlan plan = plan_task(states, ops, confusable, options);
    st.counters["plan_s"] = seconds_since(t0);
    st.counters["states"] = static_cast<double>(ops.size());
    st.counters["nodes"] = static_cast<double>(plan.nodes.size());
    st.counters["uncovered"] = static_cast<double>(plan.uncovered.size());
    st.counters["first_states"] =
        plan.approach ? static_cast<double>(plan.approach->states.size()) : 0.0;
    st.counters["triangles"] = static_cast<double>(plan.sphere.size());
    benchmark::DoNotOptimize(plan.nodes.data());
  }
}

void approach_bench(benchmark::State& st, const Task& task) {
  const ContactModel model{task};
  const Topology topo = topology(model);
  const Envelopes cu = envelopes(model, topo, Variant::CU, default_envelope_slack(task));
  for (auto _ : st) {
    const auto a = best_approach(model, topo, cu, *task.start,
                                 task.goal ? task.goal->configuration : std::nullopt);
    st.counters["first_states"] = a ? static_cast<double>(a->states.size()) : -1.0;
    st.counters["contacts"] = a ? static_cast<double>(a->contacts.size()) : -1.0;
    benchmark::DoNotOptimize(a);
  }
}

// Every state's triangle labels at `depth` (the planner's DG-Nom), exact
// (triangle_outcomes) or in the float build (triangle_outcomes_float), on one
// operator model built (and warmed, float copies included) before timing.
void labels_bench(benchmark::State& st, const Task& task, int depth, bool float_labels) {
  const ContactModel model{task};
  const Topology topo = topology(model);
  const StateModel states{model, topo};
  const OperatorModel ops{model, topo, states.cur()};
  const auto tris = sphere_triangles(depth);
  for (int s = 0; s < ops.size(); ++s) (void)ops.triangle_outcomes_float(s, tris.front());
  for (auto _ : st) {
    long states_listed = 0;
    for (int s = 0; s < ops.size(); ++s)
      for (const auto& tri : tris)
        states_listed += static_cast<long>(
            (float_labels ? ops.triangle_outcomes_float(s, tri) : triangle_outcomes(ops, s, tri))
                .states.size());
    benchmark::DoNotOptimize(states_listed);
  }
  st.counters["labels"] = static_cast<double>(ops.size()) * static_cast<double>(tris.size());
}

}  // namespace
}  // namespace fineplan

int main(int argc, char** argv) {
  using namespace fineplan;
  static const std::vector<Fixture> all = fixtures();
  for (const Fixture& f : all) {
    for (int depth : {2, 3}) {
      if (f.name != "block_corner" && depth == 2) continue;
      benchmark::RegisterBenchmark(
          ("plan/" + f.name + "/" + std::to_string(depth)).c_str(),
          [&f, depth](benchmark::State& st) { plan_bench(st, f.task, depth); })
          ->Iterations(1)
          ->Unit(benchmark::kSecond);
    }
    benchmark::RegisterBenchmark(("approach/" + f.name).c_str(), [&f](benchmark::State& st) {
      approach_bench(st, f.task);
    })->Unit(benchmark::kMillisecond);
  }
  const auto corner = std::find_if(all.begin(), all.end(),
                                   [](const Fixture& f) { return f.name == "block_corner"; });
  for (bool fl : {false, true}) {
    if (corner == all.end()) break;
    const Fixture* f = &*corner;
    benchmark::RegisterBenchmark(
        (std::string("labels/block_corner/3/") + (fl ? "float" : "exact")).c_str(),
        [f, fl](benchmark::State& st) { labels_bench(st, f->task, 3, fl); })
        ->Iterations(1)
        ->Unit(benchmark::kSecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
