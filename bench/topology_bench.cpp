// fineplan_topology_bench: the contact-space topology over the orientation
// window, exact (critical_orientations + sweep + primary_states) against float
// (float_topology: the same code over FloatArithmetic), in one run, on fixtures of growing size
// (issue 3, DESIGN §9, bench/RESULTS.md "Topology over orientation").
//
//   fineplan_topology_bench [--all] [--repeat K] [--only NAME] [benchmark flags]
//       Google Benchmark: topology_exact/NAME (one iteration) and
//       topology_float/NAME (K iterations, default 3) per fixture, process CPU
//       time, with the event counts as counters; then one markdown table row
//       per fixture (--all adds the corpus fixtures whose exact topology takes
//       more than 30 s here);
//   fineplan_topology_bench --once NAME exact|float
//       runs that one pipeline once, for
//       `valgrind --tool=callgrind --collect-atstart=no`: only the pipeline is
//       collected (CALLGRIND_TOGGLE_COLLECT around it);
//   fineplan_topology_bench --growth MAX_EXACT_S
//       the topology's CPU time against the number of contacts: a static
//       rational n-gon of radius 100 (n = 8 ... 256) against the 20 x 10 part of
//       ../shared/repro/g1_200gon.yaml, the whole circle, exact and float in the
//       same run (exact skipped after the first n that takes over MAX_EXACT_S).
//
// Fixtures: examples/block_corner.yaml; corpus tasks (tests/data/corpus);
// generated tasks gonN: the moving part a convex N-gon with exact rational
// vertices on the circle of radius 20 mm, against cspace_bench's notch block
// (160 x 50 mm with a 44 x 30 mm rectangular notch), orientation window
// [-20, 20] deg. Everything is deterministic (no random input).
//
// Columns: exact and float CPU time of the process (exact once, float the best of K runs,
// default 3), their ratio, EventStats of the exact search (candidates =
// parallel_candidates + triple_candidates, pruned by applicability / box /
// enclosure, root isolations, real events, isolations per real event), the
// interval filter's successes and exact fallbacks during the exact run
// (kernel/filter.h, reset before it), the float search's root isolations, states
// of both, and compare_topologies' disagreements.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define FINEPLAN_CALLGRIND_TOGGLE() CALLGRIND_TOGGLE_COLLECT
#else
#define FINEPLAN_CALLGRIND_TOGGLE()
#endif

#include "backend/interval.h"
#include "bench/ngon_task.h"
#include "cspace/contact_model.h"
#include "cspace/critical_orientations.h"
#include "cspace/primary_states.h"
#include "cspace/sweep.h"
#include "cspace/topology_diff.h"
#include "io/task_yaml.h"
#include "kernel/predicate.h"
#include "kernel/task.h"

namespace {

using namespace fineplan;

using bench::moving_ngon;
using bench::notch_block;
using bench::polygon_yaml;
std::string ngon_task(int n) {
  std::ostringstream y;
  y << "format: 1\nstatic:\n  - name: notch\n    vertices: " << polygon_yaml(notch_block())
    << "\nmoving:\n  name: gon" << n << "\n  vertices: " << polygon_yaml(moving_ngon(n))
    << "\norientation_window: [-20, 20]\n";
  return y.str();
}

struct Fixture {
  std::string name;
  std::function<Task()> load;
};

std::vector<Fixture> fixtures(bool all) {
  const std::string corpus = std::string(FINEPLAN_TEST_DATA) + "/corpus/";
  std::vector<Fixture> out;
  out.push_back({"block_corner",
                 [] { return load_task(std::string(FINEPLAN_EXAMPLES) + "/block_corner.yaml"); }});
  std::vector<std::string> names{
      "phi_180",          "flush_rational",   "vertex_on_vertex",   "collinear_edges",
      "flush_irrational", "touching_statics", "two_static_objects", "u_shaped_part"};
  if (all) {
    names.emplace_back("pocket");
    names.emplace_back("nonconvex_pair");
  }
  for (const std::string& n : names)
    out.push_back({n, [corpus, n] { return load_task(corpus + n + ".yaml"); }});
  for (int n : {3, 4, 6, 8}) {
    out.push_back({"gon" + std::to_string(n),
                   [n] { return parse_task(ngon_task(n), "gon" + std::to_string(n)); }});
  }
  return out;
}

// Process CPU time (the machine is shared: wall time counts other jobs).
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

int once(const std::vector<Fixture>& all, const std::string& name, const std::string& mode) {
  for (const Fixture& f : all) {
    if (f.name != name) continue;
    const ContactModel model(f.load());
    std::size_t states = 0;
    FINEPLAN_CALLGRIND_TOGGLE();
    if (mode == "exact") {
      const Sweep s = sweep(model);
      states = primary_states(model, s).states.size();
    } else {
      states = float_topology(model).states.size();
    }
    FINEPLAN_CALLGRIND_TOGGLE();
    std::printf("%s %s: %zu states\n", name.c_str(), mode.c_str(), states);
    return 0;
  }
  std::fprintf(stderr, "no fixture %s\n", name.c_str());
  return 1;
}

// The static disc n-gon (radius 100, rational vertices) against the 20 x 10
// part of ../shared/repro/g1_200gon.yaml, the whole circle of orientations.
std::string disc_task(int n) {
  std::ostringstream y;
  y << "format: 1\nstatic:\n  - name: disc\n    vertices: "
    << polygon_yaml(bench::rational_ngon(n, 100))
    << "\nmoving:\n  name: part\n  vertices: [[-10, -5], [10, -5], [10, 5], [-10, 5]]\n"
    << "friction: 0\n";
  return y.str();
}

// --growth: the topology's CPU time against the number of contacts, exact and
// float in the same run, for the disc n-gons n = 8 ... 256; the exact build is
// not run beyond the first n whose exact time exceeds max_exact_s.
int growth(double max_exact_s) {
  std::printf(
      "| n | contacts | events ex./fl. | states ex./fl. | exact s | float s | exact/float |\n");
  std::printf("|---:|---:|---|---|---:|---:|---:|\n");
  bool exact_on = true;
  for (int n : {8, 16, 32, 64, 128, 256}) {
    const ContactModel model(parse_task(disc_task(n), "disc" + std::to_string(n)));
    double t0 = cpu_seconds();
    const FloatTopology f = float_topology(model);
    const double float_s = cpu_seconds() - t0;
    if (!exact_on) {
      std::printf("| %d | %zu | – / %zu | – / %zu | not run | %.3f | – |\n", n,
                  model.contacts().size(), f.events.size(), f.states.size(), float_s);
      std::fflush(stdout);
      continue;
    }
    t0 = cpu_seconds();
    const Sweep s = sweep(model);
    const PrimaryStates ps = primary_states(model, s);
    const double exact_s = cpu_seconds() - t0;
    std::printf("| %d | %zu | %zu / %zu | %zu / %zu | %.3f | %.3f | %.0f |\n", n,
                model.contacts().size(), s.events.size(), f.events.size(), ps.states.size(),
                f.states.size(), exact_s, float_s, exact_s / float_s);
    std::fflush(stdout);
    exact_on = exact_s <= max_exact_s;
  }
  return 0;
}

}  // namespace

// One row of the table: filled by the two benchmarks of a fixture.
struct Row {
  std::size_t contacts = 0;
  double exact_s = 0, float_s = 1e300;
  EventStats stats;
  PredicateCount filter;
  std::vector<PredicateCount> predicates;
  std::unique_ptr<Sweep> exact;
  std::unique_ptr<PrimaryStates> states;
  FloatTopology topo;
};

void bench_exact(benchmark::State& state, const ContactModel* model, Row* row) {
  for (auto _ : state) {
    reset_predicate_counts();
    const double t0 = cpu_seconds();
    auto s = std::make_unique<Sweep>(sweep(*model));
    auto ps = std::make_unique<PrimaryStates>(primary_states(*model, *s));
    row->exact_s = cpu_seconds() - t0;
    row->filter = predicate_totals();
    row->predicates = predicate_counts();
    row->stats = s->stats;
    row->exact = std::move(s);
    row->states = std::move(ps);
  }
  const EventStats& st = row->stats;
  state.counters["candidates"] = static_cast<double>(st.parallel_candidates + st.triple_candidates);
  state.counters["isolations"] = static_cast<double>(st.root_isolations);
  state.counters["real_events"] = static_cast<double>(st.real_events);
  state.counters["filter_ok"] = static_cast<double>(row->filter.filtered);
  state.counters["fallbacks"] = static_cast<double>(row->filter.exact);
  state.counters["states"] = static_cast<double>(row->states->states.size());
}

void bench_float(benchmark::State& state, const ContactModel* model, Row* row) {
  for (auto _ : state) {
    const double t0 = cpu_seconds();
    row->topo = float_topology(*model);
    row->float_s = std::min(row->float_s, cpu_seconds() - t0);
  }
  state.counters["float_isolations"] = static_cast<double>(row->topo.stats.root_isolations);
  state.counters["states"] = static_cast<double>(row->topo.states.size());
}

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);  // takes --benchmark_* flags out of argv
  bool all = false;
  int repeat = 3;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--all") {
      all = true;
    } else if (a == "--repeat" && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--only" && i + 1 < argc) {
      only = argv[++i];
    } else if (a == "--once" && i + 2 < argc) {
      return once(fixtures(true), argv[i + 1], argv[i + 2]);
    } else if (a == "--growth" && i + 1 < argc) {
      return growth(std::atof(argv[i + 1]));
    } else {
      std::fprintf(stderr,
                   "usage: %s [--all] [--repeat K] [--only NAME] | --once NAME exact|float | "
                   "--growth MAX_EXACT_S\n",
                   argv[0]);
      return 2;
    }
  }
  std::vector<std::unique_ptr<ContactModel>> models;
  std::vector<std::pair<std::string, std::unique_ptr<Row>>> rows;
  for (const Fixture& f : fixtures(all)) {
    if (!only.empty() && f.name != only) continue;
    models.push_back(std::make_unique<ContactModel>(f.load()));
    rows.emplace_back(f.name, std::make_unique<Row>());
    rows.back().second->contacts = models.back()->contacts().size();
    // Registered in this order, so the exact run precedes the float one.
    benchmark::RegisterBenchmark(("topology_exact/" + f.name).c_str(), bench_exact,
                                 models.back().get(), rows.back().second.get())
        ->Iterations(1)
        ->MeasureProcessCPUTime()
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("topology_float/" + f.name).c_str(), bench_float,
                                 models.back().get(), rows.back().second.get())
        ->Iterations(repeat)
        ->MeasureProcessCPUTime()
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf(
      "\n| fixture | contacts | exact s | float s | exact/float | candidates | pruned appl. / box "
      "/ "
      "encl. | root isolations | real events | isol./real | filter ok / fallbacks | float "
      "isolations | events ex./fl. | states ex./fl. | float disagreements (ev. mis/ext, st. "
      "mis/ext, "
      "CV mis/ext/moved) |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---|---:|---:|---:|---|---:|---|---|---|\n");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string& name = rows[i].first;
    const Row& r = *rows[i].second;
    if (!r.exact || r.float_s > 1e299) continue;  // filtered out by --benchmark_filter
    const TopologyDiff d = compare_topologies(*models[i], *r.exact, *r.states, r.topo);
    const EventStats& st = r.stats;
    const std::size_t candidates = st.parallel_candidates + st.triple_candidates;
    std::printf(
        "| %s | %zu | %.3f | %.4f | %.0f | %zu | %zu / %zu / %zu | %zu | %zu | %.2f | %llu / %llu "
        "| %zu | %zu / %zu | %zu / %zu | %zu/%zu, %zu/%zu, %zu/%zu/%zu |\n",
        name.c_str(), r.contacts, r.exact_s, r.float_s, r.exact_s / r.float_s, candidates,
        st.pruned_by_applicability, st.pruned_by_box, st.pruned_by_enclosure, st.root_isolations,
        st.real_events,
        st.real_events
            ? static_cast<double>(st.root_isolations) / static_cast<double>(st.real_events)
            : 0.0,
        static_cast<unsigned long long>(r.filter.filtered),
        static_cast<unsigned long long>(r.filter.exact), r.topo.stats.root_isolations,
        d.exact_events, d.float_events, d.exact_states, d.float_states, d.events_missing,
        d.events_extra, d.states_missing, d.states_extra, d.c_vertices_missing, d.c_vertices_extra,
        d.c_vertices_moved);
    for (const std::string& line : d.details)
      std::fprintf(stderr, "  [%s] %s\n", name.c_str(), line.c_str());
  }
  // The exact topology's predicates (kernel/predicate.h): per fixture, every
  // named predicate's calls, how many the filter decided and how many fell
  // back to exact arithmetic.
  std::printf("\n| fixture | predicate | calls | filtered | exact | exact share |\n");
  std::printf("|---|---|---:|---:|---:|---:|\n");
  for (const auto& [name, row] : rows) {
    for (const PredicateCount& c : row->predicates)
      std::printf(
          "| %s | %s | %llu | %llu | %llu | %.2f %% |\n", name.c_str(), c.name.c_str(),
          static_cast<unsigned long long>(c.calls), static_cast<unsigned long long>(c.filtered),
          static_cast<unsigned long long>(c.exact),
          c.calls ? 100.0 * static_cast<double>(c.exact) / static_cast<double>(c.calls) : 0.0);
  }
  return 0;
}
