// fineplan_envelope_bench: the position envelopes of chapter 4 (issue 4,
// DESIGN §9, bench/RESULTS.md "Envelopes"), exact against float in one run.
//
//   fineplan_envelope_bench [benchmark flags]
//
// Benchmarks, per fixture:
//   envelopes/NAME        CU and CUr of every basic contact from the task's
//                         topology (the topology itself is issue 3's row);
//   member_exact/NAME     one exact membership query (envelope_contains) of a
//   member_float/NAME     contact's CU, and its float build (doubles, no
//                         filter), over the same 4096 queries;
//   partition_exact/NAME  the partition query (4.56-4.58: every contact's CU,
//                         then the nominal class), over 512 queries;
// then a table: time per query, exact / float ratio, and the float build's
// wrong answers on the queries: a quarter exactly on the boundary of a CUl
// (on the cap of radius r at the arc's last rotation: in, exactly), a quarter
// within 3 r + 1 mm of the nominal C-surface, half spread over the scene.
//
// Fixtures: examples/block_corner.yaml (its own tolerances) and the corpus
// task u_shaped_part with the default task's tolerances put in. The queries
// come from a std::mt19937_64 with seed 42.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "cspace/classify.h"
#include "cspace/topology.h"
#include "kernel/task.h"
#include "uncertainty/envelope.h"
#include "uncertainty/partition.h"

namespace fineplan {
namespace {

struct Query {
  int contact;
  Rational x, y;
  Orientation phi;
  double xd, yd, phid;
};

struct Case {
  std::string name;
  ContactModel model;
  Topology topo;
  Envelopes cu;
  std::vector<Query> queries;
};

Rational dyadic(double v, int bits = 30) {
  Rational q(static_cast<long>(std::llround(std::ldexp(v, bits))), 1L << bits);
  q.canonicalize();
  return q;
}

Task with_default_tolerances(Task t) {
  Task d = parse_task(default_task_text(), "default");
  t.uncertainty = d.uncertainty;
  for (StaticObject& o : t.statics)
    o.uncertainty =
        StaticUncertainty{d.uncertainty.static_shape, d.uncertainty.static_placement, std::nullopt};
  return t;
}

Case make_case(const std::string& name, Task task) {
  Case c{name, ContactModel(std::move(task)), {}, {}, {}};
  c.topo = topology(c.model);
  c.cu = envelopes(c.model, c.topo, Variant::CU, default_envelope_slack(c.model.task()));
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(0, 1), off(-1, 1);
  const auto& contacts = c.model.contacts();
  const Task& t = c.model.task();
  double lo = -std::numbers::pi, hi = std::numbers::pi;
  if (t.orientation_window) {
    auto rad = [](const Orientation& o) {
      return o.is_infinite() ? std::numbers::pi : 2 * std::atan(Rational(o.u(), o.w()).get_d());
    };
    lo = rad((*t.orientation_window)[0]);
    hi = rad((*t.orientation_window)[1]);
  }
  while (c.queries.size() < 4096) {
    const int k = static_cast<int>(rng() % contacts.size());
    const BasicContact& bc = contacts[static_cast<std::size_t>(k)];
    Rational tq = dyadic(std::tan((lo + (hi - lo) * unit(rng)) / 2), 20);
    Orientation phi = Orientation::from_t(tq);
    const double ph = 2 * std::atan(tq.get_d());
    const Polygon& A = t.statics[static_cast<std::size_t>(bc.object)].vertices;
    const Polygon& B = t.moving.vertices;
    auto at = [](const Polygon& p, int i) {
      return p[static_cast<std::size_t>(i % static_cast<int>(p.size()))];
    };
    double px, py;
    const double cs = std::cos(ph), sn = std::sin(ph), kk = unit(rng);
    if (bc.type == ContactType::VertexOnEdge) {
      Point2 a1 = at(A, bc.fixed), a2 = at(A, bc.fixed + 1), b = at(B, bc.moving);
      double bx = b.x.get_d(), by = b.y.get_d();
      px = a1.x.get_d() + kk * (a2.x.get_d() - a1.x.get_d()) - (cs * bx - sn * by);
      py = a1.y.get_d() + kk * (a2.y.get_d() - a1.y.get_d()) - (sn * bx + cs * by);
    } else {
      Point2 a = at(A, bc.fixed), b1 = at(B, bc.moving), b2 = at(B, bc.moving + 1);
      double bx = b1.x.get_d() + kk * (b2.x.get_d() - b1.x.get_d());
      double by = b1.y.get_d() + kk * (b2.y.get_d() - b1.y.get_d());
      px = a.x.get_d() - (cs * bx - sn * by);
      py = a.y.get_d() - (sn * bx + cs * by);
    }
    // Half near the nominal C-surface (within a few r), half over the scene.
    const double reach = 3 * c.cu.contacts[static_cast<std::size_t>(k)].r.get_d() + 1;
    if (c.queries.size() % 2 == 1) {
      px += 40 * off(rng);
      py += 40 * off(rng);
    } else {
      px += reach * off(rng);
      py += reach * off(rng);
    }
    Rational x = dyadic(px), y = dyadic(py);
    if (c.queries.size() % 4 == 2) {
      // On the boundary: the cap of radius r about the patch's end at the
      // arc's last rotation, in the direction w (a rational unit vector)
      // pointing away from the segment.
      const ContactEnvelope& e = c.cu.contacts[static_cast<std::size_t>(k)];
      Turn th = arc_at(e, Turn::of(phi)).to;
      Rational s = dyadic(unit(rng), 8);
      Point2 w{(1 - s * s) / (1 + s * s), 2 * s / (1 + s * s)};
      if (bc.type == ContactType::VertexOnEdge) {
        Point2 a1 = at(A, bc.fixed), a2 = at(A, bc.fixed + 1), rb = th.apply(at(B, bc.moving));
        if (w.x * (a1.x - a2.x) + w.y * (a1.y - a2.y) < 0) w = {-w.x, -w.y};
        x = a1.x + e.r * w.x - rb.x;
        y = a1.y + e.r * w.y - rb.y;
      } else {
        Point2 a = at(A, bc.fixed), b1 = at(B, bc.moving), b2 = at(B, bc.moving + 1);
        if (w.x * (b1.x - b2.x) + w.y * (b1.y - b2.y) < 0) w = {-w.x, -w.y};
        Point2 q = th.apply(Point2{b1.x + e.r * w.x, b1.y + e.r * w.y});
        x = a.x - q.x;
        y = a.y - q.y;
      }
    }
    c.queries.push_back({k, x, y, phi, x.get_d(), y.get_d(), ph});
  }
  return c;
}

std::vector<Case>& cases() {
  static std::vector<Case> all = [] {
    std::vector<Case> v;
    v.push_back(make_case("block_corner",
                          load_task(std::string(FINEPLAN_EXAMPLES) + "/block_corner.yaml")));
    v.push_back(make_case("u_shaped_part",
                          with_default_tolerances(load_task(std::string(FINEPLAN_TEST_DATA) +
                                                            "/corpus/u_shaped_part.yaml"))));
    return v;
  }();
  return all;
}

struct Row {
  double envelopes_s = 0, member_exact = 0, member_float = 0, partition_exact = 0;
  std::size_t wrong = 0, queries = 0, members = 0;
  std::uint64_t filter_ok = 0, fallback = 0;
};
std::map<std::string, Row>& rows() {
  static std::map<std::string, Row> r;
  return r;
}

}  // namespace
}  // namespace fineplan

using namespace fineplan;

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  for (std::size_t i = 0; i < cases().size(); ++i) {
    const std::string name = cases()[i].name;
    benchmark::RegisterBenchmark(
        ("envelopes/" + name).c_str(),
        [i](benchmark::State& st) {
          Case& c = cases()[i];
          for (auto _ : st) {
            Envelopes cu =
                envelopes(c.model, c.topo, Variant::CU, default_envelope_slack(c.model.task()));
            Envelopes cur =
                envelopes(c.model, c.topo, Variant::CUr, default_envelope_slack(c.model.task()));
            benchmark::DoNotOptimize(cu.contacts.size() + cur.contacts.size());
          }
        })
        ->Unit(benchmark::kMillisecond)
        ->MeasureProcessCPUTime();
    benchmark::RegisterBenchmark(
        ("member_exact/" + name).c_str(),
        [i, name](benchmark::State& st) {
          Case& c = cases()[i];
          std::size_t k = 0, in = 0;
          filter_counters().reset();
          for (auto _ : st) {
            const Query& q = c.queries[k++ % c.queries.size()];
            in += envelope_contains(c.model, c.cu.contacts[static_cast<std::size_t>(q.contact)],
                                    q.x, q.y, q.phi);
          }
          rows()[name].members = in;
          rows()[name].filter_ok = filter_counters().filter_success;
          rows()[name].fallback = filter_counters().exact_fallback;
        })
        ->Unit(benchmark::kMicrosecond)
        ->MeasureProcessCPUTime();
    benchmark::RegisterBenchmark(
        ("member_float/" + name).c_str(),
        [i](benchmark::State& st) {
          Case& c = cases()[i];
          std::size_t k = 0, in = 0;
          for (auto _ : st) {
            const Query& q = c.queries[k++ % c.queries.size()];
            in += envelope_contains_float(
                c.model, c.cu.contacts[static_cast<std::size_t>(q.contact)], q.xd, q.yd, q.phid);
          }
          benchmark::DoNotOptimize(in);
        })
        ->Unit(benchmark::kMicrosecond)
        ->MeasureProcessCPUTime();
    benchmark::RegisterBenchmark(
        ("partition_exact/" + name).c_str(),
        [i](benchmark::State& st) {
          Case& c = cases()[i];
          std::size_t k = 0;
          for (auto _ : st) {
            const Query& q = c.queries[k++ % 512];
            benchmark::DoNotOptimize(partition(c.model, c.cu, q.x, q.y, q.phi).part);
          }
        })
        ->Unit(benchmark::kMicrosecond)
        ->MeasureProcessCPUTime();
  }
  // Timings for the table come from a reporter that keeps them.
  struct Keep : benchmark::ConsoleReporter {
    void ReportRuns(const std::vector<Run>& runs) override {
      ConsoleReporter::ReportRuns(runs);
      for (const Run& r : runs) {
        const std::string n = r.benchmark_name();
        const auto slash = n.find('/');
        const std::string family = n.substr(0, slash), fixture = n.substr(slash + 1);
        const double per = r.GetAdjustedCPUTime();  // in the benchmark's unit
        Row& row = rows()[fixture.substr(0, fixture.find('/'))];
        if (family == "envelopes") row.envelopes_s = per / 1e3;
        if (family == "member_exact") row.member_exact = per;
        if (family == "member_float") row.member_float = per;
        if (family == "partition_exact") row.partition_exact = per;
      }
    }
  } reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  // Wrong answers of the float build on every query.
  for (Case& c : cases()) {
    Row& row = rows()[c.name];
    row.queries = c.queries.size();
    std::size_t on_boundary = 0;
    for (std::size_t i = 0; i < c.queries.size(); ++i) {
      const Query& q = c.queries[i];
      const ContactEnvelope& e = c.cu.contacts[static_cast<std::size_t>(q.contact)];
      const bool wrong = envelope_contains(c.model, e, q.x, q.y, q.phi) !=
                         envelope_contains_float(c.model, e, q.xd, q.yd, q.phid);
      row.wrong += wrong;
      on_boundary += wrong && i % 4 == 2;
    }
    std::printf("%s: %zu of the float build's %zu wrong answers are on a boundary\n",
                c.name.c_str(), on_boundary, row.wrong);
  }
  std::printf(
      "\n| fixture | envelopes CU+CUr (s) | member exact (us) | member float (us) | exact/float | "
      "partition exact (us) | float wrong / queries | filter ok / exact fallbacks |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (auto& [name, r] : rows()) {
    std::printf("| %s | %.4f | %.2f | %.3f | %.0fx | %.1f | %zu / %zu | %llu / %llu |\n",
                name.c_str(), r.envelopes_s, r.member_exact, r.member_float,
                r.member_float > 0 ? r.member_exact / r.member_float : 0.0, r.partition_exact,
                r.wrong, r.queries, static_cast<unsigned long long>(r.filter_ok),
                static_cast<unsigned long long>(r.fallback));
  }
  return 0;
}
