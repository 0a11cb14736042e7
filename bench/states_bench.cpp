// fineplan_states_bench: the states of chapter 5 (issue 12, bench/RESULTS.md
// "States"): what `fineplan states` computes after the topology, and the
// estimator's query.
//
//   fineplan_states_bench [benchmark flags]
//
// Benchmarks, per fixture:
//   states/NAME    the nominal reaction cones DGr_n of every primary state,
//                  the envelopes CU and CUr, the reaction cones under
//                  deviation DGr and the force domains DG (StateModel), from
//                  the task's topology (issue 3's row);
//   estimate/NAME  one StateModel::estimate, over 512 observations: exact
//                  points of the nominal realization (slice vertices and edge
//                  midpoints at the cells' samples) with a reaction of each
//                  contact's friction cone scaled past the threshold (half of
//                  them), or with no force (a quarter), or pulled (a quarter).
//   estimate_float/NAME  the float build (StateModel::estimate_float) on the
//                  same observations, and how many of its 512 answers differ
//                  from the exact ones (counter float_wrong_of_512);
//   operators/NAME the operator sets of every state (OperatorModel) from the
//                  StateModel's CUr envelopes;
//   outcomes/NAME  one OperatorModel::outcomes in phase 2 (with velocity
//                  uncertainty), over 512 (state, direction) pairs: every
//                  state in turn, directions with integer components in
//                  [-3, 3];
//   outcomes_float/NAME  the float build (OperatorModel::outcomes_float) on
//                  the same pairs, and how many of its 512 answers differ.
// Fixtures: block_corner (its own tolerances) and every corpus task that is
// not a long one, with the default task's tolerances where it has none. The
// float build covers the queries (estimate, outcomes; their sets are built
// exactly). Queries from a
// std::mt19937_64 with seed 42.
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "states/observation.h"
#include "states/operators.h"
#include "states/reaction.h"

namespace fineplan {
namespace {

struct Fixture {
  std::string name;
  Task task;
};

std::vector<Fixture> fixtures() {
  const Task def = parse_task(default_task_text(), "default");
  std::vector<Fixture> out{{"block_corner", def}};
  for (const char* name :
       {"collinear_edges", "flush_irrational", "flush_rational", "phi_180", "touching_statics",
        "two_static_objects", "u_shaped_part", "vertex_on_vertex"}) {
    Task t = load_task(std::string(FINEPLAN_TEST_DATA) + "/corpus/" + name + ".yaml");
    t.uncertainty = def.uncertainty;
    if (sgn(t.friction) == 0) t.friction = def.friction;
    if (!t.rho_given) t.rho = def.rho;
    out.push_back({name, std::move(t)});
  }
  return out;
}

struct Query {
  Rational x, y;
  Orientation phi;
  Vec3 g;
};

std::vector<Query> queries(const ContactModel& model, const Topology& topo) {
  std::mt19937_64 rng(42);
  std::vector<Query> out;
  const Task& task = model.task();
  while (out.size() < 512) {
    const auto& cell = topo.sweep.cells[rng() % topo.sweep.cells.size()];
    const auto& sl = cell.slice;
    if (sl.vertices.empty()) continue;
    const auto& v = sl.vertices[rng() % sl.vertices.size()];
    Query q{v.at.x, v.at.y, cell.sample, {0, 0, 0}};
    const int kind = static_cast<int>(rng() % 4);
    if (kind < 2) {
      const BasicContact& c = model.contacts()[static_cast<std::size_t>(v.contacts.front())];
      q.g = gripper_friction_edges(model, c, q.x, q.y, q.phi, task.friction, task.rho)[kind];
      for (Rational& gi : q.g) gi *= 100;
    } else if (kind == 3) {
      q.g = {0, -100, 0};
    }
    out.push_back(std::move(q));
  }
  return out;
}

void register_all() {
  for (const Fixture& f : fixtures()) {
    auto model = std::make_shared<ContactModel>(f.task);
    auto topo = std::make_shared<Topology>(topology(*model));
    benchmark::RegisterBenchmark(("states/" + f.name).c_str(), [model, topo](benchmark::State& st) {
      for (auto _ : st) {
        auto nominal = nominal_reactions(*model, *topo);
        StateModel sm(*model, *topo);
        benchmark::DoNotOptimize(nominal);
        benchmark::DoNotOptimize(sm);
      }
    })->Unit(benchmark::kMillisecond);
    auto sm = std::make_shared<StateModel>(*model, *topo);
    auto qs = std::make_shared<std::vector<Query>>(queries(*model, *topo));
    benchmark::RegisterBenchmark(("estimate/" + f.name).c_str(), [sm, qs](benchmark::State& st) {
      std::size_t i = 0, candidates = 0;
      for (auto _ : st) {
        const Query& q = (*qs)[i++ % qs->size()];
        candidates += sm->estimate(q.x, q.y, q.phi, q.g).candidates.size();
      }
      st.counters["candidates"] =
          static_cast<double>(candidates) / static_cast<double>(st.iterations());
    })->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("estimate_float/" + f.name).c_str(), [sm,
                                                                        qs](benchmark::State& st) {
      std::size_t i = 0, candidates = 0;
      for (auto _ : st) {
        const Query& q = (*qs)[i++ % qs->size()];
        candidates += sm->estimate_float(q.x, q.y, q.phi, q.g).candidates.size();
      }
      st.counters["candidates"] =
          static_cast<double>(candidates) / static_cast<double>(st.iterations());
      // The float build's answers that differ from the exact ones, over
      // the 512 observations (outside the clock's loop).
      long wrong = 0;
      for (const Query& q : *qs) {
        const auto e = sm->estimate(q.x, q.y, q.phi, q.g);
        const auto f = sm->estimate_float(q.x, q.y, q.phi, q.g);
        wrong += e.candidates != f.candidates || e.significant != f.significant ||
                         e.free_possible != f.free_possible
                     ? 1
                     : 0;
      }
      st.counters["float_wrong_of_512"] = static_cast<double>(wrong);
    })->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("operators/" + f.name).c_str(),
                                 [model, topo, sm](benchmark::State& st) {
                                   for (auto _ : st) {
                                     OperatorModel ops(*model, *topo, sm->cur());
                                     benchmark::DoNotOptimize(ops.stats());
                                   }
                                 })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
    auto ops = std::make_shared<OperatorModel>(*model, *topo, sm->cur());  // built lazily
    // The same 512 (state, direction) pairs for outcomes and its float build.
    auto oq = std::make_shared<std::vector<std::pair<int, Vec3>>>();
    {
      std::mt19937_64 rng(42);
      std::uniform_int_distribution<long> d(-3, 3);
      const int n = ops->size();
      while (oq->size() < 512) {
        const Vec3 t{Rational(d(rng)), Rational(d(rng)), Rational(d(rng))};
        if (sgn(t[0]) == 0 && sgn(t[1]) == 0 && sgn(t[2]) == 0) continue;
        oq->emplace_back(static_cast<int>(oq->size()) % n, t);
      }
    }
    for (const bool exact : {true, false}) {
      const std::string family = exact ? "outcomes/" : "outcomes_float/";
      benchmark::RegisterBenchmark((family + f.name).c_str(), [ops, oq,
                                                               exact](benchmark::State& st) {
        ops->stats();  // every state's sets built before the clock runs
        for (const auto& q : *oq) ops->outcomes_float(q.first, q.second, Phase::Two);
        std::size_t i = 0, listed = 0;
        for (auto _ : st) {
          const auto& q = (*oq)[i++ % oq->size()];
          const Outcomes o = exact ? ops->outcomes(q.first, q.second, Phase::Two)
                                   : ops->outcomes_float(q.first, q.second, Phase::Two);
          listed += o.states.size() + (o.self ? 1 : 0) + (o.free ? 1 : 0);
        }
        st.counters["outcomes"] =
            static_cast<double>(listed) / static_cast<double>(st.iterations());
        if (exact) return;
        long wrong = 0;  // of the 512, outside the clock's loop
        for (const auto& q : *oq) {
          const Outcomes e = ops->outcomes(q.first, q.second, Phase::Two);
          const Outcomes o = ops->outcomes_float(q.first, q.second, Phase::Two);
          wrong += e.self != o.self || e.free != o.free || e.states != o.states ? 1 : 0;
        }
        st.counters["float_wrong_of_512"] = static_cast<double>(wrong);
      })->Unit(benchmark::kMicrosecond);
    }
  }
}

}  // namespace
}  // namespace fineplan

int main(int argc, char** argv) {
  fineplan::register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
