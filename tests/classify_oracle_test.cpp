// classify<ExactPolicy> against an independent oracle built from plane
// geometry only (INTERFACE §2), on every corpus fixture and the default task.
//
// The oracle (tests/support/contact_oracle.h) rotates the moving polygon
// exactly, calls the configuration obstacle iff the moved polygon's interior
// meets a static polygon's interior (kernel/polygon.h interiors_overlap),
// otherwise collects the basic contacts whose point lies on its closed edge
// (on_closed_segment) and ranks their C-surface gradients computed directly,
// by exact elimination. It shares no code with cspace/.
//
// 10^4 configurations per fixture (std::mt19937_64, fixed seed per fixture;
// FINEPLAN_ORACLE_SAMPLES / FINEPLAN_ORACLE_SEED in the environment change both):
// about a third uniform in a box around the objects, the rest ON C-surfaces
// (a random basic contact, a random rational orientation with small
// denominator or a flush orientation, k in [0, 1] with 0 and 1 frequent, the
// configuration where that contact occurs exactly), and the vertices and
// edge points of exact slices. Zero mismatches are allowed.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "cspace/classify.h"
#include "cspace/contact_model.h"
#include "cspace/slice.h"
#include "io/task_yaml.h"
#include "kernel/polygon.h"
#include "kernel/task.h"
#include "tests/support/answers.h"
#include "tests/support/contact_oracle.h"
#include "tests/support/fixtures.h"
#include "tests/support/rationals.h"

namespace fineplan {
namespace {

using namespace testing_support;

// classify, in the oracle's terms.
Answer library(const ContactModel& model, const Rational& x, const Rational& y,
               const Orientation& phi) {
  return answer(model, classify<ExactPolicy>(model, x, y, phi));
}

// ---------------------------------------------------------------------------
// Sampling.

class Sampler {
 public:
  Sampler(const Task& task, std::uint64_t seed)
      : task_(task), rng_(seed), flush_(flush_orientations(task)), box_(sampling_box(task)) {}

  int uniform_int(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool chance(int num, int den) { return uniform_int(1, den) <= num; }

  // Random rational in [lo, hi] with denominator steps (a coarse grid often,
  // so that coincidences with the geometry occur).
  Rational in_range(const Rational& lo, const Rational& hi) {
    const int steps = chance(1, 2) ? 16 : 4096;
    return lo + (hi - lo) * frac(uniform_int(0, steps), steps);
  }

  Orientation orientation() {
    const int pick = uniform_int(0, 99);
    if (pick < 5) return Orientation::infinity();
    if (pick < 15) return Orientation();
    if (pick < 40 && !flush_.empty()) return flush_[uniform_int(0, int(flush_.size()) - 1)];
    const int q = uniform_int(1, 8);
    const int p = uniform_int(-4 * q, 4 * q);
    return Orientation::from_t(frac(p, q));
  }

  Rational k() {
    const int pick = uniform_int(0, 9);
    if (pick < 3) return 0;
    if (pick < 6) return 1;
    const int m = uniform_int(2, 7);
    return frac(uniform_int(0, m), m);
  }

  struct Config {
    Rational x, y;
    Orientation phi;
    std::string how;
  };

  Config uniform() {
    return {in_range(box_.xlo, box_.xhi), in_range(box_.ylo, box_.yhi), orientation(), "box"};
  }

  // A configuration where one basic contact occurs exactly:
  //   type 1: p = a_j + k (a_{j+1} - a_j) - R b_i
  //   type 2: p = a_j - R b_i - k R (b_{i+1} - b_i)
  Config on_surface() {
    const int o = uniform_int(0, int(task_.statics.size()) - 1);
    const int i = uniform_int(0, int(task_.moving.vertices.size()) - 1);
    const int j = uniform_int(0, int(task_.statics[o].vertices.size()) - 1);
    const Orientation phi = orientation();
    const Rational kk = k();
    const bool type1 = chance(1, 2);
    const ContactPosition c = contact_position(task_, o, i, j, phi, kk, type1);
    return {c.p.x, c.p.y, phi, c.how};
  }

  const std::vector<Orientation>& flush() const { return flush_; }
  std::mt19937_64& rng() { return rng_; }

 private:
  const Task& task_;
  std::mt19937_64 rng_;
  std::vector<Orientation> flush_;
  SampleBox box_;
};

// ---------------------------------------------------------------------------

class ClassifyOracleTest : public ::testing::TestWithParam<Fixture> {};

TEST_P(ClassifyOracleTest, TenThousandConfigurationsAgree) {
  const Fixture& f = GetParam();
  const Task task = load_task(f.task.string());
  const ContactModel model(task);
  // FINEPLAN_ORACLE_SAMPLES and FINEPLAN_ORACLE_SEED (environment) run a
  // deeper or different search; the defaults are the reproducible suite.
  const char* samples = std::getenv("FINEPLAN_ORACLE_SAMPLES");
  const char* salt = std::getenv("FINEPLAN_ORACLE_SEED");
  const int kTotal = samples ? std::max(100, std::atoi(samples)) : 10000;
  Sampler sampler(task, seed_of(f.name) + (salt ? std::strtoull(salt, nullptr, 10) : 0));

  std::vector<Sampler::Config> configs;
  // Slice vertices and edge points at a few orientations.
  {
    std::vector<Orientation> phis{Orientation(), Orientation::infinity(),
                                  Orientation::from_t(Rational(1, 5)),
                                  Orientation::from_t(Rational(-2, 3))};
    for (std::size_t i = 0; i < sampler.flush().size() && i < 4; ++i)
      phis.push_back(sampler.flush()[i]);
    std::vector<Sampler::Config> slice_points;
    for (const Orientation& phi : phis) {
      const Slice<ExactPolicy> s = compute_slice<ExactPolicy>(model, phi);
      for (const auto& v : s.vertices)
        slice_points.push_back({v.at.x, v.at.y, phi, "slice vertex"});
      for (const auto& e : s.edges)
        for (const Rational& k : {Rational(1, 2), Rational(1, 3)})
          slice_points.push_back({e.from.x + k * (e.to.x - e.from.x),
                                  e.from.y + k * (e.to.y - e.from.y), phi, "slice edge point"});
    }
    std::shuffle(slice_points.begin(), slice_points.end(), sampler.rng());
    if (slice_points.size() > 1500) slice_points.resize(1500);
    configs = std::move(slice_points);
  }
  const int n_slice = static_cast<int>(configs.size());
  while (static_cast<int>(configs.size()) < n_slice + kTotal / 3)
    configs.push_back(sampler.uniform());
  while (static_cast<int>(configs.size()) < kTotal) configs.push_back(sampler.on_surface());

  int mismatches = 0;
  std::map<std::string, int> seen;  // class/order histogram
  for (const auto& c : configs) {
    const Answer want = oracle(task, {c.x, c.y}, c.phi);
    const Answer got = library(model, c.x, c.y, c.phi);
    ++seen[want.kind == ConfigClass::Contact ? "contact/order " + std::to_string(want.order)
                                             : to_string(want.kind)];
    if (got == want) continue;
    if (++mismatches <= 10)
      ADD_FAILURE() << f.name << " (" << to_string(c.x) << ", " << to_string(c.y)
                    << ", t=" << c.phi.t_string() << ") [" << c.how
                    << "]\n  oracle:   " << describe(want) << "\n  classify: " << describe(got);
  }
  std::cout << "[ oracle   ] " << f.name << ": " << configs.size() << " configurations (" << n_slice
            << " from slices), " << mismatches << " mismatches;";
  for (const auto& [k, n] : seen) std::cout << " " << k << ": " << n << ";";
  std::cout << "\n";
  RecordProperty("mismatches", mismatches);
  EXPECT_EQ(mismatches, 0);
  // Not vacuous: a fair share are contacts (an on-surface sample is obstacle
  // where another part of the boundary cuts in), and every class occurs.
  EXPECT_GT(seen["contact/order 1"] + seen["contact/order 2"] + seen["contact/order 3"],
            kTotal / 5);
  EXPECT_GT(seen["free"], 0);
  EXPECT_GT(seen["obstacle"], 0);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, ClassifyOracleTest, ::testing::ValuesIn(fixtures()),
                         ParamName());

// The oracle itself against the hand-derived corpus expectations (every
// probe at a rational orientation), so that oracle and library are each
// checked against a third, independent source.
TEST(ClassifyOracle, AgreesWithHandDerivedCorpus) {
  int checked = 0;
  for (const CorpusCase& c : corpus_cases()) {
    const std::string file = c.expect.filename().string();
    const YAML::Node expect = YAML::LoadFile(c.expect.string());
    const Task task = load_task(c.task.string());
    for (const auto& probe : expect["probes"]) {
      const YAML::Node conf = probe["configuration"];
      if (conf[2].IsMap()) continue;  // irrational: corpus_test's classify_at_root
      const auto phi = parse_orientation(conf[2].Scalar());
      const auto x = parse_rational(conf[0].Scalar()), y = parse_rational(conf[1].Scalar());
      ASSERT_TRUE(phi && x && y) << file << " line " << probe.Mark().line + 1;
      const Answer want = expected_answer(probe);
      const Answer got = oracle(task, {*x, *y}, *phi);
      EXPECT_EQ(got, want) << file << " line " << probe.Mark().line + 1 << "\n  expected "
                           << describe(want) << "\n  oracle   " << describe(got);
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

}  // namespace
}  // namespace fineplan
