// classify<ExactPolicy> against an independent oracle built from plane
// geometry only (INTERFACE §2), on every corpus fixture and the default task.
//
// The oracle rotates the moving polygon exactly (rational cos, sin from
// t = u/w), calls the configuration obstacle iff the moved polygon's interior
// meets a static polygon's interior (kernel/polygon.h interiors_overlap),
// otherwise collects the basic contacts whose point lies on its closed edge
// (on_closed_segment), and ranks their C-surface gradients computed directly:
//   type 1 (moving vertex b on static edge d, nu = (d_y, -d_x)):
//     (nu, nu . (J R b))
//   type 2 (moving edge g on static vertex a, mu = (g_y, -g_x)):
//     (-R mu, (J R mu) . (a - p))
// by exact elimination written here. It shares no code with cspace/.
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
#include <array>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cspace/classify.h"
#include "cspace/contact_model.h"
#include "cspace/slice.h"
#include "kernel/polygon.h"
#include "kernel/task.h"

namespace fineplan {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------
// The independent oracle.

// p / q in lowest terms (mpq_class(p, q) is not canonicalized, and GMP's
// arithmetic and comparisons require canonical operands).
Rational frac(long p, long q) {
  Rational r(p, q);
  r.canonicalize();
  return r;
}

struct Vec {
  Rational x, y;
};
Vec operator+(const Vec& a, const Vec& b) {
  return {a.x + b.x, a.y + b.y};
}
Vec operator-(const Vec& a, const Vec& b) {
  return {a.x - b.x, a.y - b.y};
}
Vec scale(const Rational& k, const Vec& a) {
  return {k * a.x, k * a.y};
}
Rational dot(const Vec& a, const Vec& b) {
  return a.x * b.x + a.y * b.y;
}
Vec perp(const Vec& a) {
  return {-a.y, a.x};
}  // J a
Vec vec(const Point2& p) {
  return {p.x, p.y};
}
Point2 point(const Vec& v) {
  return {v.x, v.y};
}

struct Rotation {
  Rational c, s;
  explicit Rotation(const Orientation& phi) {
    const Integer& u = phi.u();
    const Integer& w = phi.w();
    const Rational n = Rational(u * u + w * w);
    c = Rational(w * w - u * u) / n;
    s = Rational(2 * u * w) / n;
  }
  Vec operator()(const Vec& b) const { return {c * b.x - s * b.y, s * b.x + c * b.y}; }
};

// Rank of rows in Q^3 by Gaussian elimination with exact rationals.
int rank3(std::vector<std::array<Rational, 3>> m) {
  int r = 0;
  for (int col = 0; col < 3; ++col) {
    int piv = -1;
    for (int i = r; i < static_cast<int>(m.size()); ++i)
      if (sgn(m[i][col]) != 0) {
        piv = i;
        break;
      }
    if (piv < 0) continue;
    std::swap(m[r], m[piv]);
    for (int i = 0; i < static_cast<int>(m.size()); ++i) {
      if (i == r || sgn(m[i][col]) == 0) continue;
      const Rational f = m[i][col] / m[r][col];
      for (int k = 0; k < 3; ++k) m[i][k] -= f * m[r][k];
    }
    ++r;
  }
  return r;
}

// "vI/OBJ.eJ" or "eI/OBJ.vJ" (INTERFACE §2).
std::string contact_name(char moving, std::size_t i, const std::string& object, char fixed,
                         std::size_t j) {
  std::ostringstream out;
  out << moving << i << '/' << object << '.' << fixed << j;
  return out.str();
}

struct OracleAnswer {
  ConfigClass kind = ConfigClass::Free;
  std::vector<std::string> contacts;  // sorted
  int order = 0;
  friend bool operator==(const OracleAnswer&, const OracleAnswer&) = default;
};

std::string describe(const OracleAnswer& a) {
  std::ostringstream out;
  out << to_string(a.kind) << " [";
  for (std::size_t i = 0; i < a.contacts.size(); ++i) out << (i ? ", " : "") << a.contacts[i];
  out << "] order " << a.order;
  return out.str();
}

OracleAnswer oracle(const Task& task, const Rational& x, const Rational& y,
                    const Orientation& phi) {
  const Rotation R(phi);
  const Vec p{x, y};
  const Polygon& B = task.moving.vertices;
  const std::size_t nb = B.size();
  std::vector<Vec> rb(nb);  // R b
  Polygon moved(nb);
  for (std::size_t i = 0; i < nb; ++i) {
    rb[i] = R(vec(B[i]));
    moved[i] = point(p + rb[i]);
  }
  OracleAnswer out;
  for (const StaticObject& obj : task.statics)
    if (interiors_overlap(moved, obj.vertices)) {
      out.kind = ConfigClass::Obstacle;
      return out;
    }
  std::vector<std::pair<std::string, std::array<Rational, 3>>> found;
  for (const StaticObject& obj : task.statics) {
    const Polygon& A = obj.vertices;
    const std::size_t na = A.size();
    for (std::size_t i = 0; i < nb; ++i) {
      for (std::size_t j = 0; j < na; ++j) {
        const Point2 &a1 = A[j], &a2 = A[(j + 1) % na];
        // Type 1: moved vertex i on the closed static edge j.
        if (on_closed_segment(moved[i], a1, a2)) {
          const Vec d = vec(a2) - vec(a1);
          const Vec nu{d.y, -d.x};
          found.push_back(
              {contact_name('v', i, obj.name, 'e', j), {nu.x, nu.y, dot(nu, perp(rb[i]))}});
        }
        // Type 2: static vertex j on the closed moved edge i.
        if (on_closed_segment(A[j], moved[i], moved[(i + 1) % nb])) {
          const Vec g = vec(B[(i + 1) % nb]) - vec(B[i]);
          const Vec rmu = R(Vec{g.y, -g.x});
          found.push_back({contact_name('e', i, obj.name, 'v', j),
                           {-rmu.x, -rmu.y, dot(perp(rmu), vec(A[j]) - p)}});
        }
      }
    }
  }
  if (found.empty()) return out;
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  out.kind = ConfigClass::Contact;
  std::vector<std::array<Rational, 3>> rows;
  for (const auto& [name, grad] : found) {
    out.contacts.push_back(name);
    rows.push_back(grad);
  }
  out.order = rank3(rows);
  return out;
}

OracleAnswer library(const ContactModel& model, const Rational& x, const Rational& y,
                     const Orientation& phi) {
  const Classification c = classify<ExactPolicy>(model, x, y, phi);
  OracleAnswer a{c.kind, {}, c.order};
  for (int id : c.contacts) a.contacts.push_back(model.contacts()[id].name);
  return a;
}

// ---------------------------------------------------------------------------
// Fixtures and orientations.

struct Fixture {
  std::string name;
  fs::path task;
};
std::ostream& operator<<(std::ostream& out, const Fixture& f) {
  return out << f.name;
}

std::vector<Fixture> fixtures() {
  std::vector<Fixture> out;
  const fs::path dir = fs::path(FINEPLAN_TEST_DATA) / "corpus";
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string file = entry.path().filename().string();
    if (entry.path().extension() != ".yaml" || file.find(".expect.") != std::string::npos) continue;
    out.push_back({entry.path().stem().string(), entry.path()});
  }
  out.push_back({"block_corner", fs::path(FINEPLAN_EXAMPLES) / "block_corner.yaml"});
  std::sort(out.begin(), out.end(),
            [](const Fixture& a, const Fixture& b) { return a.name < b.name; });
  return out;
}

std::optional<Rational> rational_sqrt(const Rational& q) {
  if (sgn(q) < 0) return std::nullopt;
  Rational c = q;
  c.canonicalize();
  if (!mpz_perfect_square_p(c.get_num_mpz_t()) || !mpz_perfect_square_p(c.get_den_mpz_t()))
    return std::nullopt;
  Integer n, d;
  mpz_sqrt(n.get_mpz_t(), c.get_num_mpz_t());
  mpz_sqrt(d.get_mpz_t(), c.get_den_mpz_t());
  return Rational(n, d);
}

// The rational orientations at which a moving edge is parallel to a static
// edge (flush contacts live there): R(theta) g parallel to +-d, t =
// tan(theta/2) = (g x d) / (|g||d| + g . d), rational iff |g||d| is.
std::vector<Orientation> flush_orientations(const Task& task) {
  std::set<std::pair<int, Rational>> seen;  // (is_inf, t)
  std::vector<Orientation> out;
  auto add = [&](const Orientation& o) {
    const std::pair<int, Rational> key{o.is_infinite(), o.is_infinite() ? Rational(0) : o.t()};
    if (seen.insert(key).second) out.push_back(o);
  };
  const Polygon& B = task.moving.vertices;
  for (std::size_t i = 0; i < B.size(); ++i) {
    const Vec g = vec(B[(i + 1) % B.size()]) - vec(B[i]);
    for (const StaticObject& obj : task.statics) {
      const Polygon& A = obj.vertices;
      for (std::size_t j = 0; j < A.size(); ++j) {
        const Vec d = vec(A[(j + 1) % A.size()]) - vec(A[j]);
        for (int sign : {1, -1}) {
          const Vec dd = scale(Rational(sign), d);
          auto len = rational_sqrt(dot(g, g) * dot(dd, dd));
          if (!len) continue;
          const Rational cross = g.x * dd.y - g.y * dd.x;
          const Rational den = *len + dot(g, dd);
          if (sgn(den) == 0)
            add(Orientation::infinity());
          else
            add(Orientation::from_t(cross / den));
        }
      }
    }
  }
  return out;
}

// ---------------------------------------------------------------------------
// Sampling.

class Sampler {
 public:
  Sampler(const Task& task, std::uint64_t seed) : task_(task), rng_(seed) {
    flush_ = flush_orientations(task);
    // A box around the objects: the statics' bounding box grown by a bound
    // on |b| (|b_x| + |b_y| >= |b|) and a margin.
    Rational r = 0;
    for (const Point2& b : task.moving.vertices) r = std::max(r, Rational(abs(b.x) + abs(b.y)));
    bool first = true;
    for (const StaticObject& o : task.statics)
      for (const Point2& a : o.vertices) {
        if (first || a.x < xlo_) xlo_ = a.x;
        if (first || a.x > xhi_) xhi_ = a.x;
        if (first || a.y < ylo_) ylo_ = a.y;
        if (first || a.y > yhi_) yhi_ = a.y;
        first = false;
      }
    const Rational m = r + 1;
    xlo_ -= m;
    xhi_ += m;
    ylo_ -= m;
    yhi_ += m;
  }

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

  Config uniform() { return {in_range(xlo_, xhi_), in_range(ylo_, yhi_), orientation(), "box"}; }

  // A configuration where one basic contact occurs exactly:
  //   type 1: p = a_j + k (a_{j+1} - a_j) - R b_i
  //   type 2: p = a_j - R b_i - k R (b_{i+1} - b_i)
  Config on_surface() {
    const Polygon& B = task_.moving.vertices;
    const int o = uniform_int(0, int(task_.statics.size()) - 1);
    const Polygon& A = task_.statics[o].vertices;
    const int i = uniform_int(0, int(B.size()) - 1);
    const int j = uniform_int(0, int(A.size()) - 1);
    const Orientation phi = orientation();
    const Rotation R(phi);
    const Rational kk = k();
    Vec p;
    std::string how;
    if (chance(1, 2)) {
      p = vec(A[j]) + scale(kk, vec(A[(j + 1) % A.size()]) - vec(A[j])) - R(vec(B[i]));
      how = contact_name('v', i, task_.statics[o].name, 'e', j);
    } else {
      p = vec(A[j]) - R(vec(B[i])) - scale(kk, R(vec(B[(i + 1) % B.size()]) - vec(B[i])));
      how = contact_name('e', i, task_.statics[o].name, 'v', j);
    }
    return {p.x, p.y, phi, how + " k=" + to_string(kk)};
  }

  const std::vector<Orientation>& flush() const { return flush_; }
  std::mt19937_64& rng() { return rng_; }

 private:
  const Task& task_;
  std::mt19937_64 rng_;
  std::vector<Orientation> flush_;
  Rational xlo_, xhi_, ylo_, yhi_;
};

std::uint64_t seed_of(const std::string& name) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a: fixed per fixture, any platform
  for (unsigned char ch : name) h = (h ^ ch) * 1099511628211ull;
  return h;
}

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
    const OracleAnswer want = oracle(task, c.x, c.y, c.phi);
    const OracleAnswer got = library(model, c.x, c.y, c.phi);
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
                         [](const ::testing::TestParamInfo<Fixture>& info) {
                           return info.param.name;
                         });

// The oracle itself against the hand-derived corpus expectations (every
// probe at a rational orientation), so that oracle and library are each
// checked against a third, independent source.
TEST(ClassifyOracle, AgreesWithHandDerivedCorpus) {
  const fs::path dir = fs::path(FINEPLAN_TEST_DATA) / "corpus";
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string file = entry.path().filename().string();
    const std::string suffix = ".expect.yaml";
    if (file.size() <= suffix.size() || file.substr(file.size() - suffix.size()) != suffix)
      continue;
    const YAML::Node expect = YAML::LoadFile(entry.path().string());
    const std::string name = file.substr(0, file.size() - suffix.size());
    fs::path task_file = dir / (name + ".yaml");
    if (expect["task"]) {
      const std::string t = expect["task"].as<std::string>();
      task_file =
          t.rfind("examples/", 0) == 0 ? fs::path(FINEPLAN_EXAMPLES) / t.substr(9) : dir / t;
    }
    const Task task = load_task(task_file.string());
    for (const auto& probe : expect["probes"]) {
      const YAML::Node conf = probe["configuration"];
      if (conf[2].IsMap()) continue;  // irrational: corpus_test's classify_at_root
      const auto phi = parse_orientation(conf[2].Scalar());
      const auto x = parse_rational(conf[0].Scalar()), y = parse_rational(conf[1].Scalar());
      ASSERT_TRUE(phi && x && y) << file << " line " << probe.Mark().line + 1;
      OracleAnswer want;
      const std::string kind = probe["class"].as<std::string>();
      want.kind = kind == "free"      ? ConfigClass::Free
                  : kind == "contact" ? ConfigClass::Contact
                                      : ConfigClass::Obstacle;
      if (probe["contacts"])
        for (const auto& n : probe["contacts"]) want.contacts.push_back(n.as<std::string>());
      if (probe["order"]) want.order = probe["order"].as<int>();
      const OracleAnswer got = oracle(task, *x, *y, *phi);
      EXPECT_EQ(got, want) << file << " line " << probe.Mark().line + 1 << "\n  expected "
                           << describe(want) << "\n  oracle   " << describe(got);
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

}  // namespace
}  // namespace fineplan
