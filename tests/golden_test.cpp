// Golden outputs: `fineplan cspace` and `fineplan uncertainty` on every corpus
// fixture and the default task must print the same JSON, byte for byte, and
// draw the same pictures, as when the golden files were last written
// (tests/data/golden/FIXTURE.golden). The safety net of the refactors: a
// change of output must be intended, and then the golden files are rewritten
// with `tools/golden.sh --update`, which says which sections changed.
//
// A golden file holds one line per section: `KEY HASH` (FNV-1a 64 of the
// section's JSON text, nlohmann's dump, whose objects are sorted by key), and
// `KEY.svg_files COUNT` / `KEY.svg_names HASH` for the pictures. Sections:
// every top-level key of the cspace JSON, each state of it by contact set,
// and every contact's envelope of CU and CUr — so a mismatch names the state
// or the envelope that changed, not only the file.
//
// Also checked: a second run of `cspace` prints the same bytes (deterministic
// output, issue 11).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include "tests/support/files.h"
#include "tests/support/fixtures.h"

namespace {

namespace fs = std::filesystem;
using fineplan::testing_support::Fixture;
using fineplan::testing_support::fixtures;
using fineplan::testing_support::ParamName;

const fs::path kGolden = fs::path(FINEPLAN_TEST_DATA) / "golden";

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

std::string hex(std::uint64_t h) {
  std::array<char, 17> buf{};
  std::snprintf(buf.data(), buf.size(), "%016llx", static_cast<unsigned long long>(h));
  return buf.data();
}

int run(const std::string& args) {
  std::string cmd =
      std::string(FINEPLAN_BINARY_DIR) + "/apps/fineplan " + args + " >/dev/null 2>&1";
  int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

using fineplan::testing_support::read_text;

using Sections = std::map<std::string, std::string>;

void add_pictures(Sections& out, const std::string& key, const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  std::string joined;
  for (const auto& n : names) joined += n + "\n";
  out[key + ".svg_files"] = std::to_string(names.size());
  out[key + ".svg_names"] = hex(fnv1a(joined));
}

std::string contact_names(const nlohmann::json& contacts) {
  std::string s;
  for (const auto& c : contacts) {
    if (!s.empty()) s += ',';
    s += c.get<std::string>();
  }
  return s.empty() ? "-" : s;
}

Sections cspace_sections(const std::string& text) {
  Sections out;
  out["cspace"] = hex(fnv1a(text));
  const auto j = nlohmann::json::parse(text);
  for (const auto& [key, value] : j.items()) out["cspace." + key] = hex(fnv1a(value.dump()));
  // States by contact set and span (a set may have several components).
  std::map<std::string, std::string> by_set;
  for (const auto& s : j.at("states")) {
    nlohmann::json body = s;
    body.erase("id");
    std::string key = "cspace.state." + contact_names(s.at("contacts"));
    std::string h = hex(fnv1a(body.dump()));
    by_set[key] += by_set[key].empty() ? h : "+" + h;
  }
  for (const auto& [k, v] : by_set) out[k] = hex(fnv1a(v));
  return out;
}

Sections uncertainty_sections(const std::string& text) {
  Sections out;
  out["uncertainty"] = hex(fnv1a(text));
  const auto j = nlohmann::json::parse(text);
  for (const auto& [variant, body] : j.items()) {
    for (const auto& [key, value] : body.items())
      if (key != "contacts") out["uncertainty." + variant + "." + key] = hex(fnv1a(value.dump()));
    for (const auto& c : body.at("contacts"))
      out["uncertainty." + variant + "." + c.at("name").get<std::string>()] = hex(fnv1a(c.dump()));
  }
  return out;
}

Sections read_golden(const fs::path& p) {
  Sections out;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string key, value;
    if (fields >> key >> value) out[key] = value;
  }
  return out;
}

void write_golden(const fs::path& p, const Sections& s) {
  fs::create_directories(p.parent_path());
  std::ofstream out(p);
  out << "# fineplan golden outputs (tests/golden_test.cpp); rewrite with tools/golden.sh "
         "--update\n";
  for (const auto& [k, v] : s) out << k << " " << v << "\n";
}

// Sections that differ, are missing or are new, one a line.
std::string differences(const Sections& want, const Sections& got) {
  std::string out;
  for (const auto& [k, v] : want) {
    auto it = got.find(k);
    if (it == got.end())
      out += "  missing: " + k + "\n";
    else if (it->second != v)
      out += "  changed: " + k + " (" + v + " -> " + it->second + ")\n";
  }
  for (const auto& [k, v] : got)
    if (!want.count(k)) out += "  new:     " + k + " " + v + "\n";
  return out;
}

class Golden : public ::testing::TestWithParam<Fixture> {};

TEST_P(Golden, CspaceAndUncertaintyOutputsAreUnchanged) {
  const Fixture& f = GetParam();
  const fs::path dir =
      fs::temp_directory_path() / ("fineplan_golden_" + f.name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string task = f.task.string();
  ASSERT_EQ(run("cspace " + task + " --json " + (dir / "cspace.json").string() + " --svg " +
                (dir / "cspace").string()),
            0);
  ASSERT_EQ(run("uncertainty " + task + " --json " + (dir / "uncertainty.json").string() +
                " --svg " + (dir / "uncertainty").string() + " --at 0 0 0"),
            0);
  const std::string cspace = read_text(dir / "cspace.json");
  Sections got = cspace_sections(cspace);
  add_pictures(got, "cspace", dir / "cspace");
  for (auto& [k, v] : uncertainty_sections(read_text(dir / "uncertainty.json"))) got[k] = v;
  add_pictures(got, "uncertainty", dir / "uncertainty");

  // Deterministic: the same command again prints the same bytes.
  ASSERT_EQ(run("cspace " + task + " --json " + (dir / "again.json").string()), 0);
  EXPECT_EQ(read_text(dir / "again.json"), cspace) << "cspace output differs between two runs";
  fs::remove_all(dir);

  const fs::path golden = kGolden / (f.name + ".golden");
  if (std::getenv("FINEPLAN_UPDATE_GOLDEN")) {
    const Sections old = fs::exists(golden) ? read_golden(golden) : Sections{};
    const std::string diff = differences(old, got);
    if (!diff.empty()) std::printf("%s: rewritten golden file\n%s", f.name.c_str(), diff.c_str());
    write_golden(golden, got);
    return;
  }
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing: run tools/golden.sh --update";
  const std::string diff = differences(read_golden(golden), got);
  EXPECT_TRUE(diff.empty()) << f.name << ": outputs differ from " << golden << "\n"
                            << diff << "If the change is intended, run tools/golden.sh --update";
}

INSTANTIATE_TEST_SUITE_P(Fixtures, Golden, ::testing::ValuesIn(fixtures()), ParamName());

}  // namespace
