// The degenerate-geometry corpus (DESIGN §7 "tests/", STYLE "replay oracle
// files of degenerate cases named after the case"): one task file per named
// case in tests/data/corpus/, and beside it CASE.expect.yaml with probes
//   {configuration: [x, y, phi], class: free|contact|obstacle,
//    contacts: [sorted names], order: N}
// whose answers were derived by hand from the geometry. Each probe is
// replayed through classify<ExactPolicy> (or classify_at_root when phi is
// given as {poly, interval}); every answer must agree exactly.
//
// The float build (classify<FloatPolicy>) is replayed on the same probes and
// its disagreements are counted and printed, not failed: they are the
// evidence of where floating point goes wrong (DESIGN §9). For an irrational
// probe the float build gets the rational nearest to the double of t.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cspace/classify.h"
#include "cspace/contact_model.h"
#include "cspace/slice.h"
#include "io/task_yaml.h"
#include "kernel/algebraic.h"
#include "kernel/task.h"
#include "tests/support/answers.h"
#include "tests/support/fixtures.h"

namespace fineplan {
namespace {

namespace fs = std::filesystem;

using namespace testing_support;

Rational number(const YAML::Node& node) {
  auto q = parse_rational(node.Scalar());
  if (!q) throw std::runtime_error("not a number: " + node.Scalar());
  return *q;
}

// An orientation of a probe: rational (task-file syntax) or the root of an
// integer polynomial in an isolating interval.
struct ProbeOrientation {
  std::optional<Orientation> rational;
  std::optional<AlgebraicReal> root;
  std::string text;
};

ProbeOrientation orientation(const YAML::Node& node) {
  ProbeOrientation o;
  if (node.IsMap()) {
    std::vector<Integer> poly;
    std::ostringstream text;
    text << "root of [";
    for (const auto& c : node["poly"]) {
      poly.emplace_back(c.Scalar());
      text << (poly.size() > 1 ? ", " : "") << c.Scalar();
    }
    const Rational lo = number(node["interval"][0]), hi = number(node["interval"][1]);
    text << "] in (" << to_string(lo) << ", " << to_string(hi) << ")";
    o.root = AlgebraicReal::from_isolating_interval(poly, lo, hi);
    o.text = text.str();
    return o;
  }
  o.rational = parse_orientation(node.Scalar());
  if (!o.rational) throw std::runtime_error("not an orientation: " + node.Scalar());
  o.text = node.Scalar();
  return o;
}

struct Probe {
  int line = 0;
  Rational x, y;
  ProbeOrientation phi;
  Answer expected;
  std::string where() const {
    std::ostringstream out;
    out << "line " << line << ": (" << to_string(x) << ", " << to_string(y) << ", " << phi.text
        << ")";
    return out.str();
  }
};

Probe probe(const YAML::Node& node) {
  Probe p;
  p.line = node.Mark().line + 1;
  const YAML::Node conf = node["configuration"];
  if (!conf || !conf.IsSequence() || conf.size() != 3)
    throw std::runtime_error("probe without configuration [x, y, phi]");
  p.x = number(conf[0]);
  p.y = number(conf[1]);
  p.phi = orientation(conf[2]);
  p.expected = expected_answer(node);
  return p;
}

// Totals over all fixtures, printed once at the end.
struct FloatTally {
  int probes = 0, disagreements = 0;
  std::vector<std::string> lines;
};
FloatTally& float_tally() {
  static FloatTally t;
  return t;
}

class CorpusTest : public ::testing::TestWithParam<CorpusCase> {};

TEST_P(CorpusTest, ProbesAgreeExactly) {
  const CorpusCase& c = GetParam();
  const YAML::Node expect = YAML::LoadFile(c.expect.string());
  ContactModel model(load_task(c.task.string()));
  ASSERT_TRUE(expect["probes"] && expect["probes"].size() > 0) << c.expect << ": no probes";

  int n = 0, float_wrong = 0;
  bool has_free = false, has_obstacle = false, has_contact = false;
  for (const auto& node : expect["probes"]) {
    const Probe p = probe(node);
    ++n;
    SCOPED_TRACE(c.name + " " + p.where());
    has_free |= p.expected.kind == ConfigClass::Free;
    has_obstacle |= p.expected.kind == ConfigClass::Obstacle;
    has_contact |= p.expected.kind == ConfigClass::Contact;

    // The expectation itself: names exist, sorted, consistent with the class.
    for (const std::string& name : p.expected.contacts)
      EXPECT_TRUE(model.find(name).has_value()) << "no basic contact named " << name;
    EXPECT_TRUE(std::is_sorted(p.expected.contacts.begin(), p.expected.contacts.end()))
        << "expected contacts are not sorted by name";
    EXPECT_EQ(p.expected.kind == ConfigClass::Contact, !p.expected.contacts.empty());

    // Exact.
    Answer got;
    if (p.phi.root)
      got = answer(model, classify_at_root(model, p.x, p.y, *p.phi.root));
    else
      got = answer(model, classify<ExactPolicy>(model, p.x, p.y, *p.phi.rational));
    EXPECT_EQ(got, p.expected) << "expected " << describe(p.expected) << "\n     got "
                               << describe(got);

    // Float: counted, not failed.
    Orientation fphi;
    if (p.phi.root) {
      const auto [lo, hi] = p.phi.root->bounds(Rational(1, 1000000) * Rational(1, 1000000));
      fphi = Orientation::from_t(Rational(Rational((lo + hi) / 2).get_d()));
    } else {
      fphi = *p.phi.rational;
    }
    const Answer fgot = answer(model, classify<FloatPolicy>(model, p.x, p.y, fphi));
    if (!(fgot == p.expected)) {
      ++float_wrong;
      float_tally().lines.push_back(c.name + " " + p.where() + ": float says " + describe(fgot) +
                                    ", exact answer " + describe(p.expected));
    }
  }
  EXPECT_TRUE(has_contact && has_free && has_obstacle)
      << c.name << ": every fixture needs contact, free and obstacle probes";
  float_tally().probes += n;
  float_tally().disagreements += float_wrong;
  RecordProperty("probes", n);
  RecordProperty("float_disagreements", float_wrong);
  std::cout << "[ float    ] " << c.name << ": " << float_wrong << " of " << n
            << " probes disagree with the exact answer\n";
}

// Slice expectations: edges that must be present exactly, and the number of
// maximal edges that carry one contact set (to show it is disconnected).
class CorpusSliceTest : public ::testing::TestWithParam<CorpusCase> {};

std::vector<CorpusCase> cases_with_slices() {
  std::vector<CorpusCase> out;
  for (const CorpusCase& c : corpus_cases())
    if (YAML::LoadFile(c.expect.string())["slices"]) out.push_back(c);
  return out;
}

TEST_P(CorpusSliceTest, SliceExpectations) {
  const CorpusCase& c = GetParam();
  const YAML::Node expect = YAML::LoadFile(c.expect.string());
  ContactModel model(load_task(c.task.string()));
  auto names = [&](const std::vector<int>& ids) {
    std::vector<std::string> out;
    for (int id : ids) out.push_back(model.contacts()[id].name);
    return out;
  };
  for (const auto& s : expect["slices"]) {
    const auto phi = parse_orientation(s["orientation"].Scalar());
    ASSERT_TRUE(phi.has_value());
    const Slice<ExactPolicy> slice = compute_slice<ExactPolicy>(model, *phi);
    SCOPED_TRACE(c.name + " slice at " + s["orientation"].Scalar());
    for (const auto& e : s["edges"]) {
      const Rational fx = number(e["from"][0]), fy = number(e["from"][1]);
      const Rational tx = number(e["to"][0]), ty = number(e["to"][1]);
      std::vector<std::string> want;
      for (const auto& n : e["contacts"]) want.push_back(n.as<std::string>());
      bool found = false;
      for (const auto& edge : slice.edges) {
        if (edge.from.x == fx && edge.from.y == fy && edge.to.x == tx && edge.to.y == ty &&
            names(edge.contacts) == want)
          found = true;
      }
      EXPECT_TRUE(found) << "missing edge (" << to_string(fx) << ", " << to_string(fy) << ")-("
                         << to_string(tx) << ", " << to_string(ty) << ")";
    }
    if (const auto& count = s["count_edges_with"]) {
      std::vector<std::string> want;
      for (const auto& n : count["contacts"]) want.push_back(n.as<std::string>());
      int k = 0;
      for (const auto& edge : slice.edges) k += names(edge.contacts) == want;
      EXPECT_EQ(k, count["count"].as<int>());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, CorpusTest, ::testing::ValuesIn(corpus_cases()), ParamName());
INSTANTIATE_TEST_SUITE_P(Corpus, CorpusSliceTest, ::testing::ValuesIn(cases_with_slices()),
                         ParamName());

// Every task file of the corpus has its expectations, loads, and every
// required case is present.
TEST(CorpusFiles, EveryTaskHasExpectationsAndLoads) {
  for (const auto& entry : fs::directory_iterator(kCorpus)) {
    const std::string file = entry.path().filename().string();
    if (!ends_with(file, ".yaml") || ends_with(file, kExpectSuffix)) continue;
    const std::string name = file.substr(0, file.size() - 5);
    EXPECT_TRUE(fs::exists(kCorpus / (name + kExpectSuffix))) << file << " has no expectations";
    EXPECT_NO_THROW(load_task(entry.path().string())) << file;
  }
  for (const char* required :
       {"flush_rational", "flush_irrational", "vertex_on_vertex", "collinear_edges",
        "two_static_objects", "u_shaped_part", "phi_180", "block_corner"})
    EXPECT_TRUE(fs::exists(kCorpus / (std::string(required) + kExpectSuffix))) << required;
}

class FloatReport : public ::testing::Environment {
 public:
  void TearDown() override {
    const FloatTally& t = float_tally();
    std::cout << "[ float    ] corpus total: " << t.disagreements << " of " << t.probes
              << " probes answered differently by classify<FloatPolicy>\n";
    for (const std::string& line : t.lines) std::cout << "[ float    ]   " << line << "\n";
  }
};
const auto* const kFloatReport = ::testing::AddGlobalTestEnvironment(new FloatReport);

}  // namespace
}  // namespace fineplan
