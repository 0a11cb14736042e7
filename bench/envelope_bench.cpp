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
//   regions/NAME          the CGAL circle-segment region of every cell of
//                         every contact's CU (uncertainty/cell_region.h);
//   region_member/NAME    a point query of a cell's region (exact, CGAL), and
//   cell_exact/NAME       the exact predicate of the union over the cell
//   cell_float/NAME       and its float build, on the same 2048 points near
//                         64 cells;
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
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "cspace/classify.h"
#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "kernel/predicate.h"
#include "kernel/task.h"
#include "uncertainty/cell_region.h"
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

// A point near one cell's region.
struct CellQuery {
  std::size_t contact, cell, region;
  Point2 p;
  double x, y;
};

struct Case {
  std::string name;
  ContactModel model;
  Topology topo;
  Envelopes cu;
  std::vector<Query> queries;
  std::vector<std::shared_ptr<const CellRegion>> regions;  // the cells the cell queries are about
  std::vector<CellQuery> cell_queries;
};

// The float build of the cell's predicate: cut_contains_float over its rotations.
bool cell_contains_float(const ContactModel& model, const ContactEnvelope& e,
                         const EnvelopeCell& cell, double x, double y) {
  return cut_contains_float(model, e, x, y, cell.theta.from.radians(), cell.theta.to.radians(),
                            cell.theta.whole);
}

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
  Case c{name, ContactModel(std::move(task)), {}, {}, {}, {}, {}};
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
  // 64 cells spread over the contacts, 32 points near each: a quarter on
  // the segment's sweep (inside), the rest within a few r of it.
  std::vector<std::pair<std::size_t, std::size_t>> cells;
  for (std::size_t k = 0; k < c.cu.contacts.size(); ++k)
    for (std::size_t j = 0; j < c.cu.contacts[k].cells.size(); ++j) cells.emplace_back(k, j);
  for (std::size_t n = 0; n < 64 && !cells.empty(); ++n) {
    const auto [k, j] = cells[(n * cells.size()) / 64];
    const ContactEnvelope& e = c.cu.contacts[k];
    c.regions.push_back(std::make_shared<const CellRegion>(
        cell_region(c.model, e, e.cells[j], c.cu.requested_slack)));
    const SweptSegment s = contact_sweep(c.model, e, e.cells[j].theta);
    const double r = e.r.get_d();
    for (int q = 0; q < 32; ++q) {
      const double f = unit(rng);
      const Turn th = s.theta.whole ? Turn{} : s.theta.from;
      const Point2 p1{s.c1.x + th.apply(s.v1).x, s.c1.y + th.apply(s.v1).y},
          p2{s.c2.x + th.apply(s.v2).x, s.c2.y + th.apply(s.v2).y};
      double px = p1.x.get_d() + f * (p2.x.get_d() - p1.x.get_d()),
             py = p1.y.get_d() + f * (p2.y.get_d() - p1.y.get_d());
      if (q % 4 != 0) {
        px += (3 * r + 2) * off(rng);
        py += (3 * r + 2) * off(rng);
      }
      const Rational x = dyadic(px), y = dyadic(py);
      c.cell_queries.push_back({k, j, c.regions.size() - 1, {x, y}, x.get_d(), y.get_d()});
    }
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
  double regions_s = 0, region_member = 0, cell_exact = 0, cell_float = 0;
  std::size_t cells = 0, region_only = 0, cell_wrong = 0, cell_queries = 0;
  std::size_t wrong = 0, queries = 0, members = 0;
  std::uint64_t filter_ok = 0, fallback = 0;
};
std::map<std::string, Row>& rows() {
  static std::map<std::string, Row> r;
  return r;
}

// A benchmark of one family of queries on a fixture: query(c, k) answers the
// k-th query (k counts up; the query wraps it).
void register_queries(const std::string& family, std::size_t i,
                      std::function<bool(Case&, std::size_t)> query) {
  benchmark::RegisterBenchmark((family + "/" + cases()[i].name).c_str(),
                               [i, query](benchmark::State& st) {
                                 Case& c = cases()[i];
                                 std::size_t k = 0, in = 0;
                                 for (auto _ : st) in += query(c, k++);
                                 benchmark::DoNotOptimize(in);
                               })
      ->Unit(benchmark::kMicrosecond)
      ->MeasureProcessCPUTime();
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
          reset_predicate_counts();
          for (auto _ : st) {
            const Query& q = c.queries[k++ % c.queries.size()];
            in += envelope_contains(c.model, c.cu.contacts[static_cast<std::size_t>(q.contact)],
                                    q.x, q.y, q.phi);
          }
          rows()[name].members = in;
          rows()[name].filter_ok = predicate_totals().filtered;
          rows()[name].fallback = predicate_totals().exact;
        })
        ->Unit(benchmark::kMicrosecond)
        ->MeasureProcessCPUTime();
    register_queries("member_float", i, [](Case& c, std::size_t k) {
      const Query& q = c.queries[k % c.queries.size()];
      return envelope_contains_float(c.model, c.cu.contacts[static_cast<std::size_t>(q.contact)],
                                     q.xd, q.yd, q.phid);
    });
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
    benchmark::RegisterBenchmark(
        ("regions/" + name).c_str(),
        [i, name](benchmark::State& st) {
          Case& c = cases()[i];
          std::size_t n = 0;
          for (auto _ : st) {
            n = 0;
            for (const ContactEnvelope& e : c.cu.contacts)
              for (const EnvelopeCell& cell : e.cells) {
                benchmark::DoNotOptimize(
                    cell_region(c.model, e, cell, c.cu.requested_slack).stats().arcs);
                ++n;
              }
          }
          rows()[name].cells = n;
        })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(2)
        ->MeasureProcessCPUTime();
    register_queries("region_member", i, [](Case& c, std::size_t k) {
      const CellQuery& q = c.cell_queries[k % c.cell_queries.size()];
      return c.regions[q.region]->contains(q.p);
    });
    register_queries("cell_exact", i, [](Case& c, std::size_t k) {
      const CellQuery& q = c.cell_queries[k % c.cell_queries.size()];
      const ContactEnvelope& e = c.cu.contacts[q.contact];
      return cut_contains(c.model, e, q.p, e.cells[q.cell].theta);
    });
    register_queries("cell_float", i, [](Case& c, std::size_t k) {
      const CellQuery& q = c.cell_queries[k % c.cell_queries.size()];
      const ContactEnvelope& e = c.cu.contacts[q.contact];
      return cell_contains_float(c.model, e, e.cells[q.cell], q.x, q.y);
    });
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
        if (family == "regions") row.regions_s = per / 1e3;
        if (family == "region_member") row.region_member = per;
        if (family == "cell_exact") row.cell_exact = per;
        if (family == "cell_float") row.cell_float = per;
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
    // The cell queries: the region against the exact union (it may only be
    // larger, by at most its slack), the float build against the exact one.
    for (const CellQuery& q : c.cell_queries) {
      const ContactEnvelope& e = c.cu.contacts[q.contact];
      const bool exact = cut_contains(c.model, e, q.p, e.cells[q.cell].theta);
      const bool region = c.regions[q.region]->contains(q.p);
      if (exact && !region) std::printf("%s: REGION MISSES A POINT OF THE UNION\n", c.name.c_str());
      row.region_only += region && !exact;
      row.cell_wrong += exact != cell_contains_float(c.model, e, e.cells[q.cell], q.x, q.y);
    }
    row.cell_queries = c.cell_queries.size();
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
  std::printf(
      "\n| fixture | cells | regions, all cells (s) | per cell (ms) | region query (us) | cell "
      "predicate exact (us) | float (us) | exact/float | region-only points / queries | float "
      "wrong |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (auto& [name, r] : rows()) {
    std::printf("| %s | %zu | %.3f | %.2f | %.2f | %.2f | %.3f | %.0fx | %zu / %zu | %zu |\n",
                name.c_str(), r.cells, r.regions_s, r.cells ? 1e3 * r.regions_s / r.cells : 0.0,
                r.region_member, r.cell_exact, r.cell_float,
                r.cell_float > 0 ? r.cell_exact / r.cell_float : 0.0, r.region_only, r.cell_queries,
                r.cell_wrong);
  }
  return 0;
}
