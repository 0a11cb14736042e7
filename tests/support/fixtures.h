// The corpus fixtures of tests/data/corpus/ (DESIGN §7 "tests/"): the task
// files, and the CASE.expect.yaml expectations beside them (header-only).
#pragma once

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace fineplan::testing_support {

inline const std::filesystem::path kCorpus = std::filesystem::path(FINEPLAN_TEST_DATA) / "corpus";
inline const std::string kExpectSuffix = ".expect.yaml";

inline bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Test parameter names: the `name` of the parameter (a fixture's name).
struct ParamName {
  template <class T>
  std::string operator()(const ::testing::TestParamInfo<T>& info) const {
    return info.param.name;
  }
};

// A task file: every corpus task and the default task (examples/block_corner).
struct Fixture {
  std::string name;
  std::filesystem::path task;
};
inline std::ostream& operator<<(std::ostream& out, const Fixture& f) {
  return out << f.name;
}

// The task file of a fixture by name: block_corner is the default task in
// examples/, every other name a corpus task.
inline std::filesystem::path fixture_path(const std::string& name) {
  if (name == "block_corner") return std::filesystem::path(FINEPLAN_EXAMPLES) / "block_corner.yaml";
  return kCorpus / (name + ".yaml");
}

// The independent checks that take tens of seconds on the largest fixtures
// (brute forces over triples, containment sampling) are instantiated for
// those fixtures under the prefix "Long/" (on_demand below). The default test
// presets, and so CI, leave "Long/" out; `ctest --preset long` runs it
// (README "Testing"). The same checks run in CI on every other fixture.
inline bool is_long_fixture(const std::string& name) {
  return name == "nonconvex_pair" || name == "pocket" || name.rfind("irregular", 0) == 0;
}
inline const std::string& fixture_name(const std::string& name) {
  return name;
}
template <class T>
const std::string& fixture_name(const T& fixture) {
  return fixture.name;
}
// The fixtures of `all` that are (on_demand = true) or are not long ones.
template <class T>
std::vector<T> split_long(std::vector<T> all, bool on_demand) {
  std::erase_if(all, [&](const T& f) { return is_long_fixture(fixture_name(f)) != on_demand; });
  return all;
}

// The fixtures of STATES.md S1 (thesis figs 5.1-5.4, tests/data/states/),
// each with its own uncertainty block; sorted by name. Not in fixtures():
// the suites of chapter 5 add them where they apply.
inline std::vector<Fixture> s1_fixtures() {
  std::vector<Fixture> out;
  const std::filesystem::path dir = std::filesystem::path(FINEPLAN_TEST_DATA) / "states";
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".yaml")
      out.push_back({entry.path().stem().string(), entry.path()});
  std::sort(out.begin(), out.end(),
            [](const Fixture& a, const Fixture& b) { return a.name < b.name; });
  return out;
}

// Sorted by name.
inline std::vector<Fixture> fixtures() {
  std::vector<Fixture> out;
  for (const auto& entry : std::filesystem::directory_iterator(kCorpus)) {
    const std::string file = entry.path().filename().string();
    if (entry.path().extension() != ".yaml" || file.find(".expect.") != std::string::npos) continue;
    out.push_back({entry.path().stem().string(), entry.path()});
  }
  out.push_back({"block_corner", std::filesystem::path(FINEPLAN_EXAMPLES) / "block_corner.yaml"});
  std::sort(out.begin(), out.end(),
            [](const Fixture& a, const Fixture& b) { return a.name < b.name; });
  return out;
}

// An expectation file and the task it is about.
struct CorpusCase {
  std::string name;
  std::filesystem::path expect, task;
};
inline std::ostream& operator<<(std::ostream& out, const CorpusCase& c) {
  return out << c.name;
}

// `task:` in an expectation file: "examples/NAME" is resolved in the
// project's examples folder, anything else relative to the corpus folder.
inline std::filesystem::path task_path(const std::string& name, const YAML::Node& expect) {
  if (!expect["task"]) return kCorpus / (name + ".yaml");
  const std::string t = expect["task"].as<std::string>();
  const std::string examples = "examples/";
  if (t.rfind(examples, 0) == 0)
    return std::filesystem::path(FINEPLAN_EXAMPLES) / t.substr(examples.size());
  return kCorpus / t;
}

// Every CASE.expect.yaml of the corpus, sorted by name.
inline std::vector<CorpusCase> corpus_cases() {
  std::vector<CorpusCase> cases;
  for (const auto& entry : std::filesystem::directory_iterator(kCorpus)) {
    const std::string file = entry.path().filename().string();
    if (!ends_with(file, kExpectSuffix)) continue;
    CorpusCase c;
    c.name = file.substr(0, file.size() - kExpectSuffix.size());
    c.expect = entry.path();
    c.task = task_path(c.name, YAML::LoadFile(c.expect.string()));
    cases.push_back(c);
  }
  std::sort(cases.begin(), cases.end(),
            [](const CorpusCase& a, const CorpusCase& b) { return a.name < b.name; });
  return cases;
}

}  // namespace fineplan::testing_support
