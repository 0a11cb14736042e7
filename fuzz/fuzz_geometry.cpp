// libFuzzer: bytes -> a small valid task (one or two static polygons and a
// moving polygon of 3-5 vertices with small rational coordinates, convex or
// not, and a small orientation window) -> classify, compute_slice and the
// topology over the window, with the properties that tie them together:
//   * every slice vertex and every slice edge's midpoint classifies as
//     contact with exactly the slice's contact set;
//   * locate (through the topology) agrees with classify, and a contact
//     configuration lies in a primary state of the same contact set.
// The task is written as YAML and read by parse_task, so inputs that the
// reader or validation refuse (TaskError: overlapping statics, ...) are
// skipped. Tasks with many basic contacts skip the topology so that one input
// stays well under a second.
#include <fuzzer/FuzzedDataProvider.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>
#include <typeinfo>

#include "cspace/classify.h"
#include "cspace/slice.h"
#include "cspace/topology.h"
#include "cspace/validate.h"
#include "io/task_yaml.h"
#include "kernel/task.h"

namespace {

using namespace fineplan;

// The topology's cost grows fast with the basic contacts (pairs and triples
// of them give the critical orientations); 24 keeps an input under ~1 s
// under the sanitizers.
constexpr std::size_t kMaxContactsForTopology = 24;
constexpr std::size_t kMaxSliceChecks = 8;

// FUZZ_GEOMETRY_TRACE=1 prints each valid task, its size and stage times (to
// tune the caps above and to read a finding).
const bool kTrace = std::getenv("FUZZ_GEOMETRY_TRACE") != nullptr;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

[[noreturn]] void fail(const std::string& what, const std::string& yaml) {
  std::fprintf(stderr, "property failed: %s\ntask:\n%s\n", what.c_str(), yaml.c_str());
  std::abort();
}

// Sixteen integer directions in strictly increasing angle: vertices along
// distinct ones, in this order, make a polygon that is star-shaped about its
// centre and counter-clockwise whenever no angular gap reaches 180 degrees
// (validation refuses the rest).
constexpr int kDirs[16][2] = {{1, 0},  {2, 1},  {1, 1},  {1, 2},   {0, 1},   {-1, 2},
                              {-1, 1}, {-2, 1}, {-1, 0}, {-2, -1}, {-1, -1}, {-1, -2},
                              {0, -1}, {1, -2}, {1, -1}, {2, -1}};

std::string number(long num, long den) {
  return den == 1 ? std::to_string(num) : std::to_string(num) + "/" + std::to_string(den);
}

// "[[x, y], ...]", or nullopt when fewer than three directions are chosen.
std::optional<std::string> polygon(FuzzedDataProvider& in, int cx, int cy, int max_radius,
                                   int max_vertices) {
  const auto mask = in.ConsumeIntegral<std::uint16_t>();
  const long den = in.ConsumeIntegralInRange(1, 3);
  std::string out = "[";
  int n = 0;
  for (int d = 0; d < 16 && n < max_vertices; ++d) {
    if (!(mask & (1u << d))) continue;
    const int r = in.ConsumeIntegralInRange(1, max_radius);
    out += (n ? ", [" : "[") + number(cx * den + r * kDirs[d][0], den) + ", " +
           number(cy * den + r * kDirs[d][1], den) + "]";
    ++n;
  }
  if (n < 3) return std::nullopt;
  return out + "]";
}

// An orientation as text: integer degrees or t=P/Q with small P, Q.
std::string orientation(FuzzedDataProvider& in) {
  if (in.ConsumeBool()) return std::to_string(in.ConsumeIntegralInRange(-180, 180));
  return "t=" + number(in.ConsumeIntegralInRange(-8, 8), in.ConsumeIntegralInRange(1, 6));
}

Rational coordinate(FuzzedDataProvider& in) {
  Rational q(in.ConsumeIntegralInRange(-16, 16), in.ConsumeIntegralInRange(1, 4));
  q.canonicalize();
  return q;
}

std::string names(const ContactModel& model, const std::vector<int>& ids) {
  std::string out = "{";
  for (int id : ids) out += model.contacts()[id].name + " ";
  return out + "}";
}

void check_point(const ContactModel& model, const Rational& x, const Rational& y,
                 const Orientation& phi, const std::vector<int>& expect, const char* what,
                 const std::string& yaml) {
  const Classification c = classify<ExactPolicy>(model, x, y, phi);
  if (c.kind != ConfigClass::Contact || c.contacts != expect)
    fail(std::string(what) + " at (" + to_string(x) + ", " + to_string(y) +
             ", t=" + phi.t_string() + "): slice says " + names(model, expect) +
             ", classify says " + to_string(c.kind) + " " + names(model, c.contacts),
         yaml);
}

void run(FuzzedDataProvider& in) {
  std::string yaml = "format: 1\nstatic:\n";
  // Half the inputs are small enough for the topology (one static polygon of
  // at most 4 vertices, a moving triangle: at most 24 basic contacts); left to
  // chance, only about one valid task in twenty would be.
  const bool small = in.ConsumeBool();
  const int statics = !small && in.ConsumeBool() ? 2 : 1;
  for (int s = 0; s < statics; ++s) {
    const int cx = s == 0 ? 0 : in.ConsumeIntegralInRange(-8, 8);
    const int cy = s == 0 ? 0 : in.ConsumeIntegralInRange(-8, 8);
    auto p = polygon(in, cx, cy, 4, small ? 4 : 5);
    if (!p) return;
    yaml += "  - name: s" + std::to_string(s) + "\n    vertices: " + *p + "\n";
  }
  auto m = polygon(in, 0, 0, 2, small ? 3 : 5);
  if (!m) return;
  yaml += "moving:\n  name: part\n  vertices: " + *m + "\n";
  // A window [lo, hi] of at most 20 degrees (or a t= window), never wrapping.
  std::string lo, hi;
  if (in.ConsumeBool()) {
    const int a = in.ConsumeIntegralInRange(-180, 179);
    lo = std::to_string(a);
    hi = std::to_string(std::min(180, a + in.ConsumeIntegralInRange(1, 20)));
  } else {
    const long den = in.ConsumeIntegralInRange(1, 8);
    const long a = in.ConsumeIntegralInRange(-3 * den, 3 * den);
    lo = "t=" + number(a, den);
    hi = "t=" + number(a + in.ConsumeIntegralInRange(1, 2), den);
  }
  yaml += "orientation_window: [" + lo + ", " + hi + "]\n";

  const Rational x = coordinate(in), y = coordinate(in);
  const auto phi = parse_orientation(orientation(in));
  if (!phi) fail("orientation text did not parse", yaml);

  std::optional<ContactModel> model;
  try {
    model.emplace(parse_task(yaml, "fuzz.yaml"));
    validate_task_geometry(*model);
  } catch (const TaskError&) {
    return;  // not a valid task: skipped
  }

  const auto t0 = std::chrono::steady_clock::now();
  const Classification c = classify<ExactPolicy>(*model, x, y, *phi);

  const Slice<ExactPolicy> slice = compute_slice<ExactPolicy>(*model, *phi);
  for (std::size_t i = 0; i < slice.vertices.size() && i < kMaxSliceChecks; ++i)
    check_point(*model, slice.vertices[i].at.x, slice.vertices[i].at.y, *phi,
                slice.vertices[i].contacts, "slice vertex", yaml);
  for (std::size_t i = 0; i < slice.edges.size() && i < kMaxSliceChecks; ++i) {
    const auto& e = slice.edges[i];
    check_point(*model, (e.from.x + e.to.x) / 2, (e.from.y + e.to.y) / 2, *phi, e.contacts,
                "slice edge midpoint", yaml);
  }

  const double slice_seconds = seconds_since(t0);
  const bool skip = model->contacts().size() > kMaxContactsForTopology;
  if (kTrace)
    std::fprintf(stderr, "trace: task\n%strace: at (%s, %s, t=%s)\n", yaml.c_str(),
                 to_string(x).c_str(), to_string(y).c_str(), phi->t_string().c_str());
  if (kTrace)
    std::fprintf(stderr, "trace: %zu contacts, classify+slice %.3f s%s\n", model->contacts().size(),
                 slice_seconds, skip ? ", topology skipped" : "");
  if (skip) return;
  const auto t1 = std::chrono::steady_clock::now();
  const Topology topo = topology(*model);
  if (kTrace)
    std::fprintf(stderr, "trace: topology %.3f s, %zu cells, %zu states\n", seconds_since(t1),
                 topo.sweep.cells.size(), topo.states.states.size());
  const auto& window = *model->task().orientation_window;
  if (*phi < window[0] || window[1] < *phi) return;
  const ConfigurationLocation loc = locate(*model, topo, x, y, *phi);
  if (loc.classification.kind != c.kind || loc.classification.contacts != c.contacts)
    fail("locate and classify disagree at (" + to_string(x) + ", " + to_string(y) +
             ", t=" + phi->t_string() + ")",
         yaml);
  if (c.kind == ConfigClass::Contact &&
      (loc.state < 0 || topo.states.states[loc.state].contacts != c.contacts))
    fail("no primary state with the contact set " + names(*model, c.contacts), yaml);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  try {
    run(in);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "uncaught %s: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
  return 0;
}
