// fineplan_bench: exact vs float arithmetic on the same cspace fixtures
// (DESIGN §9). Every benchmark is registered for both policies in one run,
// named KIND/POLICY/N, e.g. classify/exact/64 and classify/float/64:
//
//   classify/P/N        classify<P> on 64 generic configurations near the notch
//                        (seeded random rationals, orientations in degrees)
//   classify_degen/P/N  classify<P> on 64 configurations exactly on C-surfaces
//   slice_rational/P/N  compute_slice<P> at t = 1/7
//   slice_degrees/P/N   compute_slice<P> at 17 degrees
//
// N is the number of vertices of the moving part, a convex polygon with
// exact rational vertices on the circle of radius 20 mm (Pythagorean
// parametrization), against one static non-convex block with a rectangular
// notch in its top (8 vertices). Fixtures are generated in code as task text
// and read with parse_task.
//
// Counters (per classify call, or per slice):
//   filter_ok  interval-filter successes (kernel/filter.h)
//   fallback   exact fallbacks
//   fb_frac    fallback / (filter_ok + fallback)
//   wrong      float build only: configurations of the batch (classify) or
//              slice features (slice) where the float answer differs from
//              the exact one; 0 for the exact build
//   near_wrong classify_degen, float build only: the same configurations
//              moved by (1e-10, 1e-10) mm, off every C-surface they were on
//   vertices, edges   slice size
//
// FINEPLAN_BENCH_ITERATIONS=K (environment) fixes the iteration count; with
// `valgrind --tool=callgrind --collect-atstart=no` only the timed loops are
// collected, so Ir per call = collected Ir / (K x batch).
//
// After the normal output a markdown table pairs exact and float per
// benchmark (CPU time per call, median over repetitions when repetitions are
// asked for) with the exact/float ratio.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
// Only the timed loops are collected under
// `valgrind --tool=callgrind --collect-atstart=no` (no-ops otherwise).
#define FINEPLAN_CALLGRIND_TOGGLE() CALLGRIND_TOGGLE_COLLECT
#else
#define FINEPLAN_CALLGRIND_TOGGLE()
#endif

#include "cspace/classify.h"
#include "cspace/contact_model.h"
#include "cspace/policy.h"
#include "cspace/slice.h"
#include "kernel/filter.h"
#include "kernel/orientation.h"
#include "kernel/task.h"

namespace {

using namespace fineplan;

constexpr int kSizes[] = {4, 8, 16, 32, 64};
constexpr int kBatch = 64;  // configurations per classify iteration
constexpr std::uint64_t kGenericSeed = 0x5eed0001;
constexpr std::uint64_t kDegenerateSeed = 0x5eed0002;

// A seeded generator with a portable reduction (std::mt19937_64's output is
// fixed by the standard; the distributions of <random> are not).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  // Uniform-ish integer in [lo, hi] (modulo bias is irrelevant here).
  std::int64_t uniform(std::int64_t lo, std::int64_t hi) {
    return lo + static_cast<std::int64_t>(g_() % static_cast<std::uint64_t>(hi - lo + 1));
  }

 private:
  std::mt19937_64 g_;
};

std::string str(const Rational& q) {
  return fineplan::to_string(q);
}

// Concatenation through a stream (GCC 12 warns falsely, -Wrestrict, on
// chains of std::string operator+ with literals).
template <class... T>
std::string cat(const T&... parts) {
  std::ostringstream s;
  (s << ... << parts);
  return s.str();
}

// Vertices of the moving n-gon: rational points on the circle of radius 20,
// ((1 - s^2) / (1 + s^2), 2 s / (1 + s^2)) * 20 with s a rational near
// tan(theta_k / 2), theta_k = pi (2k + 1) / n (never pi for even n, so s is
// finite). The angles increase with k, so the polygon is convex and CCW.
Polygon moving_ngon(int n) {
  constexpr long D = 1000;
  Polygon out;
  for (int k = 0; k < n; ++k) {
    const double theta = std::numbers::pi * (2 * k + 1) / n;
    const Rational s(static_cast<long>(std::lround(std::tan(theta / 2) * D)), D);
    const Rational s2 = s * s;
    Rational x = 20 * (1 - s2) / (1 + s2), y = 40 * s / (1 + s2);
    x.canonicalize();
    y.canonicalize();
    out.push_back({x, y});
  }
  return out;
}

// A 160 x 50 block whose top (y = 0) has a 44 mm wide, 30 mm deep
// rectangular notch, counter-clockwise.
Polygon notch_block() {
  const int v[8][2] = {{-80, -50}, {80, -50},  {80, 0},  {22, 0},
                       {22, -30},  {-22, -30}, {-22, 0}, {-80, 0}};
  Polygon out;
  for (const auto& p : v) out.push_back({Rational(p[0]), Rational(p[1])});
  return out;
}

std::string polygon_yaml(const Polygon& p) {
  std::string s = "[";
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (i) s += ", ";
    s += cat("[", str(p[i].x), ", ", str(p[i].y), "]");
  }
  return s + "]";
}

std::string task_yaml(int n) {
  std::ostringstream y;
  y << "# generated by bench/cspace_bench.cpp\n"
    << "format: 1\n"
    << "static:\n"
    << "  - name: notch\n"
    << "    vertices: " << polygon_yaml(notch_block()) << "\n"
    << "moving:\n"
    << "  name: gon" << n << "\n"
    << "  vertices: " << polygon_yaml(moving_ngon(n)) << "\n";
  return y.str();
}

struct Config {
  Rational x, y;
  Orientation phi;
};

bool same(const Classification& a, const Classification& b) {
  return a.kind == b.kind && a.contacts == b.contacts && a.order == b.order;
}

// The multiset difference of the (contact set) labels of two slices: how
// many vertices and edges of one have no partner of equal contact set in the
// other. (Coordinates are not compared: the float ones are rounded.)
template <class A, class B>
int label_mismatch(const A& a, const B& b) {
  std::map<std::vector<int>, int> count;
  for (const auto& v : a) ++count[v.contacts];
  for (const auto& v : b) --count[v.contacts];
  int d = 0;
  for (const auto& [k, c] : count) d += std::abs(c);
  return d;
}

struct Fixture {
  int n;
  ContactModel model;
  std::vector<Config> generic, degenerate;
  int generic_wrong = 0, degenerate_wrong = 0;  // float answers != exact
  // The degenerate configurations moved by (1e-10, 1e-10) mm: off the
  // C-surface for the exact build, within FloatPolicy::eps for the float one.
  int near_wrong = 0;
  Orientation phi_rational = Orientation::from_t(Rational(1, 7));
  Orientation phi_degrees = Orientation::from_degrees(Rational(17));
  int slice_wrong_rational = 0, slice_wrong_degrees = 0;

  explicit Fixture(int n_) : n(n_), model(parse_task(task_yaml(n_), cat("gon", n_))) {
    make_generic();
    make_degenerate();
    for (const Config& c : generic)
      generic_wrong += !same(classify<ExactPolicy>(model, c.x, c.y, c.phi),
                             classify<FloatPolicy>(model, c.x, c.y, c.phi));
    for (const Config& c : degenerate)
      degenerate_wrong += !same(classify<ExactPolicy>(model, c.x, c.y, c.phi),
                                classify<FloatPolicy>(model, c.x, c.y, c.phi));
    const Rational delta(1, 10000000000);
    for (const Config& c : degenerate) {
      const Rational x = c.x + delta, y = c.y + delta;
      near_wrong += !same(classify<ExactPolicy>(model, x, y, c.phi),
                          classify<FloatPolicy>(model, x, y, c.phi));
    }
    slice_wrong_rational = slice_mismatch(phi_rational);
    slice_wrong_degrees = slice_mismatch(phi_degrees);
    report();
  }

  int slice_mismatch(const Orientation& phi) const {
    auto e = compute_slice<ExactPolicy>(model, phi);
    auto f = compute_slice<FloatPolicy>(model, phi);
    return label_mismatch(e.vertices, f.vertices) + label_mismatch(e.edges, f.edges);
  }

  // Random configurations near the notch: the reference point in
  // [-45, 45] x [-25, 40] mm with three decimals, phi in [-180, 180) degrees
  // with three decimals, as a user would type them; t = tan(phi/2) is then
  // the simplest rational within 1e-30 (large numerators and denominators).
  void make_generic() {
    Rng rng(kGenericSeed);
    for (int i = 0; i < kBatch; ++i) {
      Rational x(rng.uniform(-45000, 45000), 1000), y(rng.uniform(-25000, 40000), 1000);
      Rational deg(rng.uniform(-180000, 179999), 1000);
      x.canonicalize();
      y.canonicalize();
      deg.canonicalize();
      generic.push_back({x, y, Orientation::from_degrees(deg)});
    }
  }

  // Configurations exactly on a C-surface at a rational t = p/q (q <= 24):
  //   type 1, vertex b_i on edge a_j a_{j+1}:  p = a_j + k (a_{j+1} - a_j) - R b_i
  //   type 2, edge b_i b_{i+1} on vertex a_j:  p = a_j - R (b_i + k (b_{i+1} - b_i))
  // with k in {0, 1/2, 1} or a random fraction. Only configurations that are
  // contact (on the C-obstacle boundary, not inside) are kept, up to a cap
  // on attempts; the intended basic contact must be among the reported ones.
  void make_degenerate() {
    Rng rng(kDegenerateSeed + static_cast<std::uint64_t>(n));
    const Polygon& A = model.task().statics[0].vertices;
    const Polygon& B = model.task().moving.vertices;
    const int na = static_cast<int>(A.size()), nb = static_cast<int>(B.size());
    std::vector<Config> inside;
    int attempts = 0, sanity_failures = 0;
    while (static_cast<int>(degenerate.size()) < kBatch && attempts < 200 * kBatch) {
      ++attempts;
      const bool type1 = rng.uniform(0, 1) == 0;
      const int i = static_cast<int>(rng.uniform(0, nb - 1));
      const int j = static_cast<int>(rng.uniform(0, na - 1));
      Rational k;
      switch (rng.uniform(0, 7)) {
        case 0:
          k = 0;
          break;
        case 1:
          k = 1;
          break;
        case 2:
        case 3:
          k = Rational(1, 2);
          break;
        default: {
          const std::int64_t q = rng.uniform(2, 20);
          k = Rational(rng.uniform(1, q - 1), q);
          k.canonicalize();
        }
      }
      const std::int64_t tq = rng.uniform(1, 24);
      Rational t(rng.uniform(-3 * tq, 3 * tq), tq);
      t.canonicalize();
      const Orientation phi = Orientation::from_t(t);
      const Rational c = phi.cos(), s = phi.sin();
      auto rot = [&](const Point2& b) -> Point2 { return {c * b.x - s * b.y, s * b.x + c * b.y}; };
      Point2 p;
      std::string name;
      if (type1) {
        const Point2 &a1 = A[j], &a2 = A[(j + 1) % na];
        const Point2 rb = rot(B[i]);
        p = {a1.x + k * (a2.x - a1.x) - rb.x, a1.y + k * (a2.y - a1.y) - rb.y};
        name = cat("v", i, "/notch.e", j);
      } else {
        const Point2 &b1 = B[i], &b2 = B[(i + 1) % nb];
        const Point2 rb = rot({b1.x + k * (b2.x - b1.x), b1.y + k * (b2.y - b1.y)});
        p = {A[j].x - rb.x, A[j].y - rb.y};
        name = cat("e", i, "/notch.v", j);
      }
      p.x.canonicalize();
      p.y.canonicalize();
      const Classification r = classify<ExactPolicy>(model, p.x, p.y, phi);
      if (r.kind == ConfigClass::Obstacle) {
        if (inside.size() < static_cast<std::size_t>(kBatch)) inside.push_back({p.x, p.y, phi});
        continue;
      }
      const int id = *model.find(name);
      if (r.kind != ConfigClass::Contact ||
          std::find(r.contacts.begin(), r.contacts.end(), id) == r.contacts.end()) {
        ++sanity_failures;
        continue;
      }
      degenerate.push_back({p.x, p.y, phi});
    }
    degen_attempts = attempts;
    degen_sanity_failures = sanity_failures;
    // Too few boundary configurations: fill up with ones inside the C-obstacle
    // (still exactly on a C-surface).
    for (std::size_t q = 0;
         degenerate.size() < static_cast<std::size_t>(kBatch) && q < inside.size(); ++q)
      degenerate.push_back(inside[q]);
  }

  int degen_attempts = 0, degen_sanity_failures = 0;

  void report() const {
    auto mix = [&](const std::vector<Config>& cs) {
      int f = 0, c = 0, o = 0;
      for (const Config& x : cs) {
        switch (classify<ExactPolicy>(model, x.x, x.y, x.phi).kind) {
          case ConfigClass::Free:
            ++f;
            break;
          case ConfigClass::Contact:
            ++c;
            break;
          case ConfigClass::Obstacle:
            ++o;
            break;
        }
      }
      return cat(f, " free, ", c, " contact, ", o, " obstacle");
    };
    double bits = 0;
    for (const Config& c : generic) bits += mpz_sizeinbase(c.phi.u().get_mpz_t(), 2);
    std::fprintf(
        stderr,
        "[fixture n=%d] %zu basic contacts, %zu piece pairs; generic: %s, mean |u| of "
        "t=u/w %.1f bits, float wrong %d/%zu; degenerate (%d attempts, %d sanity "
        "failures): %s, float wrong %d/%zu, moved by (1e-10, 1e-10) mm: float wrong %d/%zu; "
        "slice float label mismatches: t=1/7 %d, 17deg %d\n",
        n, model.contacts().size(), model.pairs().size(), mix(generic).c_str(),
        bits / generic.size(), generic_wrong, generic.size(), degen_attempts, degen_sanity_failures,
        mix(degenerate).c_str(), degenerate_wrong, degenerate.size(), near_wrong, degenerate.size(),
        slice_wrong_rational, slice_wrong_degrees);
  }
};

const Fixture& fixture(int n) {
  static std::map<int, std::unique_ptr<Fixture>> cache;
  auto& f = cache[n];
  if (!f) f = std::make_unique<Fixture>(n);
  return *f;
}

void set_filter_counters(benchmark::State& state, double calls) {
  const FilterCounters fc = filter_counters();
  const double ok = static_cast<double>(fc.filter_success) / calls;
  const double fb = static_cast<double>(fc.exact_fallback) / calls;
  state.counters["filter_ok"] = ok;
  state.counters["fallback"] = fb;
  state.counters["fb_frac"] = ok + fb > 0 ? fb / (ok + fb) : 0.0;
}

template <class P>
void BM_classify(benchmark::State& state, int n, bool degenerate) {
  const Fixture& f = fixture(n);
  const std::vector<Config>& batch = degenerate ? f.degenerate : f.generic;
  filter_counters().reset();
  FINEPLAN_CALLGRIND_TOGGLE();
  for (auto _ : state) {
    for (const Config& c : batch) {
      Classification r = classify<P>(f.model, c.x, c.y, c.phi);
      benchmark::DoNotOptimize(r);
    }
  }
  FINEPLAN_CALLGRIND_TOGGLE();
  const double calls = static_cast<double>(state.iterations()) * static_cast<double>(batch.size());
  set_filter_counters(state, calls);
  state.counters["wrong"] = P::exact ? 0 : (degenerate ? f.degenerate_wrong : f.generic_wrong);
  if (degenerate) state.counters["near_wrong"] = P::exact ? 0 : f.near_wrong;
  state.SetItemsProcessed(static_cast<std::int64_t>(calls));
}

template <class P>
void BM_slice(benchmark::State& state, int n, bool degrees) {
  const Fixture& f = fixture(n);
  const Orientation& phi = degrees ? f.phi_degrees : f.phi_rational;
  filter_counters().reset();
  std::size_t vertices = 0, edges = 0;
  FINEPLAN_CALLGRIND_TOGGLE();
  for (auto _ : state) {
    Slice<P> s = compute_slice<P>(f.model, phi);
    vertices = s.vertices.size();
    edges = s.edges.size();
    benchmark::DoNotOptimize(s);
  }
  FINEPLAN_CALLGRIND_TOGGLE();
  set_filter_counters(state, static_cast<double>(state.iterations()));
  state.counters["vertices"] = static_cast<double>(vertices);
  state.counters["edges"] = static_cast<double>(edges);
  state.counters["wrong"] =
      P::exact ? 0 : (degrees ? f.slice_wrong_degrees : f.slice_wrong_rational);
}

// ---------------------------------------------------------------------------
// The exact/float table printed after the run.

struct Entry {
  double cpu_per_call = -1;  // microseconds
  double fallback = 0, wrong = 0, near_wrong = -1;
};

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  explicit RatioReporter(OutputOptions options) : ConsoleReporter(options) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      const bool aggregate = r.run_type == Run::RT_Aggregate;
      if (aggregate && r.aggregate_name != "median") continue;
      const std::string name = r.run_name.function_name;  // KIND/POLICY/N
      const auto a = name.find('/'), b = name.rfind('/');
      if (a == std::string::npos || a == b) continue;
      Key key{name.substr(0, a), std::stoi(name.substr(b + 1))};
      const std::string policy = name.substr(a + 1, b - a - 1);
      const double batch = key.kind.rfind("classify", 0) == 0 ? kBatch : 1;
      const double us = r.GetAdjustedCPUTime() * multiplier(r.time_unit) * 1e6 / batch;
      auto counter = [&](const char* c) {
        auto it = r.counters.find(c);
        return it == r.counters.end() ? 0.0 : static_cast<double>(it->second);
      };
      Sample& s = samples_[key][policy];
      const double near = r.counters.count("near_wrong") ? counter("near_wrong") : -1;
      const Entry e{us, counter("fallback"), counter("wrong"), near};
      if (aggregate)
        s.median = e;
      else {
        s.sum += us;
        ++s.count;
        s.last = e;
      }
    }
  }

  void print_table(std::ostream& out) const {
    out << "\n| benchmark | n | exact (us/call) | float (us/call) | exact/float | "
           "exact fallbacks/call | float wrong | float wrong, moved 1e-10 |\n"
        << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& [key, by_policy] : samples_) {
      auto get = [&](const char* p) {
        auto it = by_policy.find(p);
        return it == by_policy.end() ? Entry{} : it->second.value();
      };
      const Entry e = get("exact"), f = get("float");
      char line[256];
      const std::string near = f.near_wrong < 0 ? "-" : cat(static_cast<int>(f.near_wrong));
      std::snprintf(line, sizeof line, "| %s | %d | %.3f | %.3f | %.1f | %.2f | %.0f | %s |\n",
                    key.kind.c_str(), key.n, e.cpu_per_call, f.cpu_per_call,
                    f.cpu_per_call > 0 ? e.cpu_per_call / f.cpu_per_call : 0.0, e.fallback, f.wrong,
                    near.c_str());
      out << line;
    }
    out << "(CPU time per call; classify: per configuration (batches of " << kBatch
        << "), slice: per slice; median of repetitions when repeated. float wrong: of the "
        << kBatch
        << " configurations (classify) or slice vertices+edges whose contact set differs "
           "(slice))\n";
  }

 private:
  struct Key {
    std::string kind;
    int n;
    bool operator<(const Key& o) const { return kind != o.kind ? kind < o.kind : n < o.n; }
  };
  struct Sample {
    std::optional<Entry> median;
    double sum = 0;
    int count = 0;
    Entry last;
    Entry value() const {
      if (median) return *median;
      Entry e = last;
      if (count) e.cpu_per_call = sum / count;
      return e;
    }
  };
  static double multiplier(benchmark::TimeUnit u) {
    switch (u) {
      case benchmark::kNanosecond:
        return 1e-9;
      case benchmark::kMicrosecond:
        return 1e-6;
      case benchmark::kMillisecond:
        return 1e-3;
      case benchmark::kSecond:
        return 1;
    }
    return 1;
  }
  std::map<Key, std::map<std::string, Sample>> samples_;
};

// FINEPLAN_BENCH_ITERATIONS=K fixes every benchmark at K iterations (for
// callgrind: instructions per call = collected Ir / (K x batch)).
template <class Fn>
void add(const std::string& name, Fn fn, int n, bool flag, benchmark::TimeUnit unit) {
  auto* b = benchmark::RegisterBenchmark(name.c_str(), fn, n, flag);
  b->Unit(unit);
  if (const char* k = std::getenv("FINEPLAN_BENCH_ITERATIONS")) b->Iterations(std::atoll(k));
}

void register_all() {
  using benchmark::kMicrosecond, benchmark::kMillisecond;
  for (bool degenerate : {false, true}) {
    const char* kind = degenerate ? "classify_degen/" : "classify/";
    for (int n : kSizes) {
      add(cat(kind, "exact/", n), BM_classify<ExactPolicy>, n, degenerate, kMicrosecond);
      add(cat(kind, "float/", n), BM_classify<FloatPolicy>, n, degenerate, kMicrosecond);
    }
  }
  for (bool degrees : {false, true}) {
    const char* kind = degrees ? "slice_degrees/" : "slice_rational/";
    for (int n : kSizes) {
      add(cat(kind, "exact/", n), BM_slice<ExactPolicy>, n, degrees, kMillisecond);
      add(cat(kind, "float/", n), BM_slice<FloatPolicy>, n, degrees, kMillisecond);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  // A display reporter passed in bypasses --benchmark_color: colour only on a
  // terminal and unless asked not to.
  bool color = isatty(STDOUT_FILENO);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--benchmark_color=false" || a == "--benchmark_color=no") color = false;
    if (a == "--benchmark_color=true" || a == "--benchmark_color=yes") color = true;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  register_all();
  RatioReporter reporter(color ? benchmark::ConsoleReporter::OO_ColorTabular
                               : benchmark::ConsoleReporter::OO_Tabular);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_table(std::cout);
  benchmark::Shutdown();
  return 0;
}
