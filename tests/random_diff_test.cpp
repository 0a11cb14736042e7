// Random differential testing (the reliability issue, item 2): small random
// tasks with deliberate degeneracies (tests/support/random_task.h), each
// checked exactly against the independent references of the test suite, and
// the float build's disagreements with the exact answer counted.
//
// Running:
//   build/release/tests/random_diff_test                     # the default run
//   FINEPLAN_RANDOM_TASKS=5000 build/release/tests/random_diff_test
//   FINEPLAN_RANDOM_SEED=123 FINEPLAN_RANDOM_TASKS=1 ...     # replay task seed 123
//   FINEPLAN_RANDOM_VERBOSE=1 ...                            # a line per task
// Task k of a run has seed FINEPLAN_RANDOM_SEED + k (default seed 20261218;
// default 100 tasks, about a second each, 6 under the sanitizer build). Every task file in
// tests/data/random_found/ (cases found earlier) is replayed first.
//
// Per task (parsed and validated as apps/main.cpp's load_model does; refused
// tasks are counted and skipped):
//   (a) classify<ExactPolicy> == the contact oracle (tests/support/
//       contact_oracle.h: class, contact set, order) at configurations in a box,
//       on random basic contacts (k = 0, 1: vertex on vertex), flush edge on
//       edge at the flush orientations, at the vertices and edge points of
//       exact slices, and 10^-8 to 10^-12 away from a contact;
//   (b) compute_slice<ExactPolicy> at t = 0, t = inf, up to three rational
//       flush orientations and one random rational passes the slice checks
//       (a)-(f) of slice_oracle_test (tests/support/slice_oracle.h);
//   (c) the C-vertices (dim-0, order-3 states) of topology(model) == the brute
//       force over triples (tests/support/c_vertex_brute.h): contact set,
//       exact orientation, exact coordinates;
//   (d) classify<FloatPolicy> at the configurations of (a), and
//       float_topology + compare_topologies: disagreements with the exact
//       answer are COUNTED and printed, never asserted (the float build is
//       expected to be wrong on degenerate inputs).
// An exact mismatch fails the test, prints the seed and the task text, and
// writes the task to random_task_SEED.yaml in the working directory (or in
// FINEPLAN_RANDOM_OUT).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cspace/classify.h"
#include "cspace/contact_model.h"
#include "cspace/primary_states.h"
#include "cspace/slice.h"
#include "cspace/sweep.h"
#include "cspace/topology_diff.h"
#include "cspace/validate.h"
#include "io/task_yaml.h"
#include "kernel/task.h"
#include "tests/support/answers.h"
#include "tests/support/c_vertex_brute.h"
#include "tests/support/contact_oracle.h"
#include "tests/support/files.h"
#include "tests/support/random_task.h"
#include "tests/support/rationals.h"
#include "tests/support/slice_oracle.h"

namespace fineplan {
namespace {

namespace fs = std::filesystem;
using namespace testing_support;
using Clock = std::chrono::steady_clock;

std::uint64_t env_u64(const char* name, std::uint64_t fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtoull(v, nullptr, 10) : fallback;
}

// Counters over the run.
struct Totals {
  std::size_t generated = 0, refused = 0, checked = 0;
  std::map<std::string, std::size_t> checks;      // per kind: (a), (b), (c)
  std::map<std::string, std::size_t> mismatches;  // exact, per kind
  std::map<std::string, std::size_t> float_diff;  // float vs exact, per kind
  std::map<std::string, std::size_t> info;        // counted, not asserted
  std::map<std::string, std::size_t> refusals;    // by first words of the message
};

// One task's run: failures are collected as text (printed with the task).
struct TaskRun {
  std::string name, yaml;
  std::vector<std::string> failures;
  std::vector<std::string> notes;  // printed, not failures
  void fail(const std::string& kind, const std::string& what, Totals& t) {
    ++t.mismatches[kind];
    if (failures.size() < 12) failures.push_back(kind + " " + what);
  }
  void note(const std::string& what) {
    if (notes.size() < 12) notes.push_back(what);
  }
};

std::string config_str(const Rational& x, const Rational& y, const Orientation& phi) {
  return "(" + to_string(x) + ", " + to_string(y) + ", t=" + phi.t_string() + ")";
}

// ---- (a) and (d): classification -------------------------------------------------

struct Config {
  Rational x, y;
  Orientation phi;
  std::string how;
};

class Sampler {
 public:
  Sampler(const Task& task, std::uint64_t seed)
      : task_(task), rng_(seed), flush_(flush_orientations(task)), box_(sampling_box(task)) {}
  int between(int lo, int hi) { return rng_.between(lo, hi); }
  Rational in_range(const Rational& lo, const Rational& hi) {
    const int steps = rng_.chance(1, 2) ? 8 : 1024;
    return lo + (hi - lo) * frac(between(0, steps), steps);
  }
  Orientation orientation() {
    const int pick = between(0, 99);
    if (pick < 5) return Orientation::infinity();
    if (pick < 15) return Orientation();
    if (pick < 55 && !flush_.empty()) return flush_[between(0, int(flush_.size()) - 1)];
    const int q = between(1, 8);
    return Orientation::from_t(frac(between(-4 * q, 4 * q), q));
  }
  Rational k() {
    const int pick = between(0, 9);
    if (pick < 3) return 0;
    if (pick < 6) return 1;
    const int m = between(2, 7);
    return frac(between(0, m), m);
  }
  Config box() {
    return {in_range(box_.xlo, box_.xhi), in_range(box_.ylo, box_.yhi), orientation(), "box"};
  }
  // One basic contact occurs exactly (k = 0, 1: a vertex on a vertex).
  Config on_surface() { return on_contact(orientation(), between(0, 1) == 0); }
  // A contact configuration moved by 10^-k (k = 8, 10 or 12) in x or y: the
  // exact answer is mostly free or obstacle, while the float build's
  // tolerance (FloatPolicy::eps = 1e-9) may still see a contact.
  Config near_contact() {
    Config c = on_surface();
    const Rational d =
        pow10_inv(std::vector<int>{8, 10, 12}[between(0, 2)]) * (between(0, 1) == 0 ? 1 : -1);
    (between(0, 1) == 0 ? c.x : c.y) += d;
    c.how += " moved by " + to_string(d);
    return c;
  }
  Config on_contact(const Orientation& phi, bool type1) {
    const int o = between(0, int(task_.statics.size()) - 1);
    const int i = between(0, int(task_.moving.vertices.size()) - 1);
    const int j = between(0, int(task_.statics[o].vertices.size()) - 1);
    const ContactPosition c = contact_position(task_, o, i, j, phi, k(), type1);
    return {c.p.x, c.p.y, phi, c.how};
  }
  // A flush edge-on-edge fit: at an orientation where moving edge i is
  // antiparallel to static edge j, one end of edge i on edge j (so the two
  // edges overlap along a segment, or touch end to end).
  std::optional<Config> flush_fit() {
    const Polygon& B = task_.moving.vertices;
    struct Pair {
      int o, i, j;
      Orientation phi;
    };
    std::vector<Pair> pairs;
    for (int o = 0; o < int(task_.statics.size()); ++o) {
      const Polygon& A = task_.statics[o].vertices;
      for (int i = 0; i < int(B.size()); ++i)
        for (int j = 0; j < int(A.size()); ++j)
          for (const Orientation& phi : flush_) {
            const Rotation R(phi);
            const Vec g = R(vec(B[(i + 1) % B.size()]) - vec(B[i]));
            const Vec d = vec(A[(j + 1) % A.size()]) - vec(A[j]);
            if (sgn(cross(g, d)) == 0 && sgn(dot(g, d)) < 0) pairs.push_back({o, i, j, phi});
          }
    }
    if (pairs.empty()) return std::nullopt;
    const Pair& pr = pairs[between(0, int(pairs.size()) - 1)];
    const Polygon& A = task_.statics[pr.o].vertices;
    const Rotation R(pr.phi);
    const int end = between(0, 1);
    const int v = (pr.i + end) % int(B.size());
    const Rational kk = k();
    const Vec p =
        vec(A[pr.j]) + scale(kk, vec(A[(pr.j + 1) % A.size()]) - vec(A[pr.j])) - R(vec(B[v]));
    return Config{p.x, p.y, pr.phi,
                  "flush e" + std::to_string(pr.i) + " on " + task_.statics[pr.o].name + ".e" +
                      std::to_string(pr.j) + " v" + std::to_string(v) + " k=" + to_string(kk)};
  }
  const std::vector<Orientation>& flush() const { return flush_; }

 private:
  const Task& task_;
  random_task_detail::Rng rng_;
  std::vector<Orientation> flush_;
  SampleBox box_;
};

// ---- The checks of one task ---------------------------------------------------------

struct Budget {
  int box = 40, surface = 100, flush = 40, slice_points = 60, near = 20;
};

void check_task(const Task& task, const ContactModel& model, std::uint64_t seed, TaskRun& run,
                Totals& T, const Budget& budget, bool verbose) {
  Sampler sampler(task, seed ^ 0x5DEECE66Dull);
  std::vector<Config> configs;
  for (int k = 0; k < budget.box; ++k) configs.push_back(sampler.box());
  for (int k = 0; k < budget.surface; ++k) configs.push_back(sampler.on_surface());
  for (int k = 0; k < budget.near; ++k) configs.push_back(sampler.near_contact());
  for (int k = 0; k < budget.flush; ++k)
    if (auto c = sampler.flush_fit()) configs.push_back(*c);

  // (b) slices; their vertices and edge points feed (a).
  // Three orientations per task (the CGAL references cost most): t = 0 or
  // t = inf, one flush orientation (when there is a rational one), one random.
  std::vector<Orientation> phis{sampler.between(0, 2) == 0 ? Orientation::infinity()
                                                           : Orientation()};
  auto add_phi = [&](const Orientation& o) {
    if (std::find(phis.begin(), phis.end(), o) == phis.end()) phis.push_back(o);
  };
  if (!sampler.flush().empty())
    add_phi(sampler.flush()[sampler.between(0, int(sampler.flush().size()) - 1)]);
  {
    const int q = sampler.between(2, 9);
    add_phi(Orientation::from_t(frac(sampler.between(-3 * q, 3 * q), q)));
  }
  std::vector<Config> slice_points;
  auto since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  auto tb = Clock::now();
  for (const Orientation& phi : phis) {
    try {
      const CObstacle cob = c_obstacle(task, phi);
      if (!cob.trusted) {
        ++T.info["(b) slices skipped: no two Minkowski strategies agree"];
        continue;
      }
      if (!cob.notes.empty()) ++T.info["(b) CGAL reduced convolution disagreed (CGAL bug)"];
      const Slice<ExactPolicy> slice = compute_slice<ExactPolicy>(model, phi);
      SliceCheck ck(model);
      int slits = 0;
      check_slice(task, phi, cob, slice, ck, slits);
      ++T.checks["(b) slice"];
      T.info["(b) slit edges"] += slits;
      if (ck.failures > 0)
        run.fail("(b)",
                 "slice at t=" + phi.t_string() + ": " + std::to_string(ck.failures) +
                     " failures\n" + ck.log.str(),
                 T);
      for (const auto& v : slice.vertices)
        slice_points.push_back({v.at.x, v.at.y, phi, "slice vertex"});
      for (const auto& e : slice.edges)
        slice_points.push_back(
            {(e.from.x + e.to.x) / 2, (e.from.y + e.to.y) / 2, phi, "slice edge midpoint"});
    } catch (const std::exception& ex) {
      run.fail("(b)", "slice at t=" + phi.t_string() + " threw: " + ex.what(), T);
    }
  }
  for (int k = 0; k < budget.slice_points && !slice_points.empty(); ++k)
    configs.push_back(slice_points[sampler.between(0, int(slice_points.size()) - 1)]);

  const double slice_s = since(tb);
  tb = Clock::now();
  // (a) and (d) classification.
  for (const Config& c : configs) {
    const Answer want = oracle(task, {c.x, c.y}, c.phi);
    Answer got;
    try {
      got = answer(model, classify<ExactPolicy>(model, c.x, c.y, c.phi));
    } catch (const std::exception& ex) {
      run.fail("(a)", config_str(c.x, c.y, c.phi) + " [" + c.how + "] classify threw: " + ex.what(),
               T);
      continue;
    }
    ++T.checks["(a) classify"];
    ++T.info[want.kind == ConfigClass::Contact
                 ? "(a) oracle contact/order " + std::to_string(want.order)
                 : std::string("(a) oracle ") + to_string(want.kind)];
    if (!(got == want))
      run.fail("(a)",
               config_str(c.x, c.y, c.phi) + " [" + c.how + "]\n    oracle:   " + describe(want) +
                   "\n    classify: " + describe(got),
               T);
    try {
      const Answer fl = answer(model, classify<FloatPolicy>(model, c.x, c.y, c.phi));
      ++T.checks["(d) float classify"];
      if (fl.kind != got.kind)
        ++T.float_diff["classify: class"];
      else if (fl.contacts != got.contacts)
        ++T.float_diff["classify: contact set"];
      else if (fl.order != got.order)
        ++T.float_diff["classify: order"];
    } catch (const std::exception&) {
      ++T.float_diff["classify: threw"];
    }
  }

  const double classify_s = since(tb);
  // (c) and (d) topology.
  try {
    const auto t0 = Clock::now();
    // sweep + primary_states (what topology(model) runs; cspace/topology.h
    // cannot be included beside kernel/polygon.h: both declare a `Location`).
    struct {
      Sweep sweep;
      PrimaryStates states;
    } topo;
    topo.sweep = sweep(model);
    topo.states = primary_states(model, topo.sweep);
    const double topo_s = std::chrono::duration<double>(Clock::now() - t0).count();
    brute::BruteStats st;
    const std::vector<brute::Found> found = brute::BruteForce(model).run(st);
    std::vector<brute::TopoVertex> cv;
    for (const PrimaryState& s : topo.states.states) {
      if (s.dim != 0) continue;
      if (s.order == 3) {
        cv.push_back(brute::topo_vertex(topo.sweep, s));
      } else if (holds_vertex_pair(model, s.contacts)) {
        // A vertex on a vertex (fig. 2.10), as in c_vertex_brute_test.
        ++T.info["(c) dim-0 states of order < 3, at a vertex pair"];
      } else {
        // Counted, not asserted: a tangency of C-surfaces (a multiple root)
        // also makes one. Described for a closer look.
        ++T.info["(c) dim-0 states of order < 3, elsewhere"];
        run.note("(c) dim-0 state of order " + std::to_string(s.order) + ": " +
                 brute::describe(model, brute::topo_vertex(topo.sweep, s)));
      }
    }
    ++T.checks["(c) topology"];
    T.info["(c) C-vertices"] += found.size();
    std::vector<int> matched(cv.size(), 0);
    for (const brute::Found& f : found) {
      std::vector<std::size_t> hits;
      for (std::size_t k = 0; k < cv.size(); ++k)
        if (brute::same_point(f, cv[k])) hits.push_back(k);
      if (hits.size() != 1) {
        run.fail("(c)",
                 "brute-force C-vertex with " + std::to_string(hits.size()) +
                     " topology states: " + brute::describe(model, f),
                 T);
      }
      for (std::size_t k : hits) {
        ++matched[k];
        if (f.contacts != cv[k].contacts)
          run.fail("(c)",
                   "contact sets differ: brute " + brute::describe(model, f) + "; topology " +
                       brute::describe(model, cv[k]),
                   T);
      }
      if (!f.at.infinite && !f.t) ++T.info["(c) C-vertices at an irrational t"];
    }
    for (std::size_t k = 0; k < cv.size(); ++k)
      if (matched[k] == 0)
        run.fail("(c)",
                 "C-vertex state not found by the brute force: " + brute::describe(model, cv[k]),
                 T);
    if (verbose)
      std::printf("  topology %.3f s, brute %.3f s, %zu C-vertices, %zu states\n", topo_s,
                  st.seconds, found.size(), topo.states.states.size());
    try {
      tb = Clock::now();
      const FloatTopology ft = float_topology(model);
      if (verbose)
        std::printf("  slices %.3f s, classify %.3f s, float topology %.3f s\n", slice_s,
                    classify_s, since(tb));
      const TopologyDiff d = compare_topologies(model, topo.sweep, topo.states, ft);
      ++T.checks["(d) float topology"];
      if (d.disagreements() > 0) ++T.float_diff["topology: tasks with a disagreement"];
      T.float_diff["topology: events missing"] += d.events_missing;
      T.float_diff["topology: events extra"] += d.events_extra;
      T.float_diff["topology: states missing"] += d.states_missing;
      T.float_diff["topology: states extra"] += d.states_extra;
      T.float_diff["topology: C-vertices missing"] += d.c_vertices_missing;
      T.float_diff["topology: C-vertices extra"] += d.c_vertices_extra;
      T.float_diff["topology: C-vertices moved"] += d.c_vertices_moved;
    } catch (const std::exception&) {
      ++T.float_diff["topology: threw"];
    }
  } catch (const std::exception& ex) {
    run.fail("(c)", std::string("topology threw: ") + ex.what(), T);
  }
}

// Parses, validates and checks one task text; false when refused.
bool run_one(const std::string& name, const std::string& yaml, std::uint64_t seed, Totals& T,
             const Budget& budget, bool verbose) {
  std::optional<ContactModel> model;
  try {
    model.emplace(parse_task(yaml, name + ".yaml"));
    validate_task_geometry(*model);
  } catch (const std::exception& ex) {
    ++T.refused;
    std::string msg = ex.what();
    const auto colon = msg.find(": ", msg.find(".yaml"));
    msg = colon == std::string::npos ? msg : msg.substr(colon + 2);
    ++T.refusals[msg.substr(0, std::min<std::size_t>(msg.size(), 48))];
    if (verbose) std::printf("%s refused: %s\n", name.c_str(), ex.what());
    return false;
  }
  ++T.checked;
  TaskRun run{name, yaml, {}, {}};
  const auto t0 = Clock::now();
  const std::size_t parts_before =
      ::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count();
  {
    SCOPED_TRACE(name + " (seed " + std::to_string(seed) + ")");
    check_task(model->task(), *model, seed, run, T, budget, verbose);
  }
  const std::size_t parts_after =
      ::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count();
  if (parts_after != parts_before && run.failures.empty())
    run.failures.push_back("a reference's self-check failed (see above)");
  if (verbose)
    std::printf("%s: %.3f s\n", name.c_str(),
                std::chrono::duration<double>(Clock::now() - t0).count());
  for (const std::string& n : run.notes)
    std::cout << "[ random   ] " << name << " (seed " << seed << "): " << n << "\n";
  if (!run.failures.empty()) {
    const char* dir = std::getenv("FINEPLAN_RANDOM_OUT");
    const fs::path file = fs::path(dir ? dir : ".") / ("random_task_" + name + ".yaml");
    std::ofstream(file) << yaml;
    std::ostringstream o;
    o << name << " (seed " << seed << "): exact mismatch; task written to " << file.string()
      << "\n";
    for (const std::string& f : run.failures) o << "  " << f << "\n";
    o << "--- task ---\n" << yaml << "------------\n";
    ADD_FAILURE() << o.str();
  }
  return true;
}

std::string summary(const Totals& T, double seconds) {
  std::ostringstream o;
  std::size_t mism = 0;
  for (const auto& [k, n] : T.mismatches) mism += n;
  o << "[ random   ] tasks generated " << T.generated << ", refused " << T.refused << ", checked "
    << T.checked << " in " << seconds << " s\n[ random   ] checks:";
  for (const auto& [k, n] : T.checks) o << " " << k << " " << n << ";";
  o << "\n[ random   ] exact mismatches: " << mism;
  for (const auto& [k, n] : T.mismatches) o << "; " << k << " " << n;
  o << "\n[ random   ] float disagreements:";
  for (const auto& [k, n] : T.float_diff) o << " " << k << " " << n << ";";
  o << "\n[ random   ] info:";
  for (const auto& [k, n] : T.info) o << " " << k << " " << n << ";";
  if (!T.refusals.empty()) {
    o << "\n[ random   ] refusals:";
    for (const auto& [k, n] : T.refusals) o << " \"" << k << "\" " << n << ";";
  }
  o << "\n";
  return o.str();
}

TEST(RandomDiff, FoundCasesThenRandomTasksAgreeWithTheReferences) {
#ifdef __SANITIZE_ADDRESS__
  // Under ASan + UBSan a task takes up to a minute: 20 of them passed the
  // 900 s test timeout on a clean clone (2026-12-20). The sanitizer run checks
  // memory and undefined behaviour; the release run checks the answers.
  const std::uint64_t default_tasks = 6;
#else
  const std::uint64_t default_tasks = 100;
#endif
  const std::uint64_t n = env_u64("FINEPLAN_RANDOM_TASKS", default_tasks);
  const std::uint64_t base = env_u64("FINEPLAN_RANDOM_SEED", 20261218);
  const bool verbose = std::getenv("FINEPLAN_RANDOM_VERBOSE") != nullptr;
  const Budget budget;
  Totals T;
  const auto t0 = Clock::now();

  // Cases found earlier, first.
  const fs::path found = fs::path(FINEPLAN_TEST_DATA) / "random_found";
  std::vector<fs::path> files;
  if (fs::exists(found))
    for (const auto& e : fs::directory_iterator(found))
      if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::size_t replayed = 0;
  for (const fs::path& f : files) {
    Totals local;
    EXPECT_TRUE(run_one(f.stem().string(), testing_support::read_text(f),
                        seed_of(f.stem().string()), local, budget, verbose))
        << f << " is refused";
    ++replayed;
  }
  if (replayed) std::cout << "[ random   ] replayed " << replayed << " found cases\n";

  for (std::uint64_t k = 0; k < n; ++k) {
    const std::uint64_t seed = base + k;
    const RandomTask t = generate(seed);
    ++T.generated;
    if (verbose) std::printf("seed %llu: %s\n", (unsigned long long)seed, t.description.c_str());
    run_one(std::to_string(seed), t.yaml, seed, T, budget, verbose);
    if (n >= 1000 && (k + 1) % 100 == 0)  // long runs: progress, in case they are cut short
      std::cout << "[ random   ] after " << (k + 1) << " tasks:\n"
                << summary(T, std::chrono::duration<double>(Clock::now() - t0).count())
                << std::flush;
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  std::cout << summary(T, seconds);
  std::size_t mism = 0;
  for (const auto& [k, v] : T.mismatches) mism += v;
  RecordProperty("exact_mismatches", static_cast<int>(mism));
  EXPECT_EQ(mism, 0u);
  // Not vacuous: most tasks are valid and every kind of check ran.
  EXPECT_GT(T.checked, T.generated / 2);
  if (n > 0) {
    EXPECT_GT(T.checks["(a) classify"], 0u);
    EXPECT_GT(T.checks["(b) slice"], 0u);
    EXPECT_GT(T.checks["(c) topology"], 0u);
  }
}

// The generator is reproducible and plants what it says.
TEST(RandomDiff, GeneratorIsDeterministic) {
  for (std::uint64_t s : {1ull, 2ull, 77ull}) {
    const RandomTask a = generate(s), b = generate(s);
    EXPECT_EQ(a.yaml, b.yaml);
    EXPECT_FALSE(a.description.empty());
    EXPECT_GE(a.moving_vertices, 3u);
    EXPECT_LE(a.moving_vertices, 5u);
  }
  EXPECT_NE(generate(1).yaml, generate(2).yaml);
}

}  // namespace
}  // namespace fineplan
