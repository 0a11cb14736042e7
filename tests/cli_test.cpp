// The command line as a user meets it: exit statuses, JSON, files written
// whole or not at all (INTERFACE §1, §4).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status;
  std::string out;
};

Outcome run(const std::string& binary, const std::string& args) {
  std::string cmd = std::string(FINEPLAN_BINARY_DIR) + "/apps/" + binary + " " + args + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe.get()))
    out.append(buf.data(), n);
  int status = pclose(pipe.release());
  return {WEXITSTATUS(status), out};
}

fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("fineplan_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

const char* kClockwise = R"(format: 1
static:
  - name: floor
    vertices: [[0, 0], [100, 0], [100, -10], [0, -10]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
)";

TEST(Cli, ClassifyGoalOfDefaultTask) {
  Outcome r = run("fineplan", "classify default 50 25 0");
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["class"], "contact");
  EXPECT_EQ(j["order"], 3);
  EXPECT_EQ(j["contacts"], nlohmann::json::parse(R"(["e0/corner.v3","e3/corner.v3",
    "v0/corner.e2","v0/corner.e3","v1/corner.e2","v3/corner.e3"])"));
  EXPECT_EQ(j["orientation"]["t"], "0");
}

TEST(Cli, NegativeNumbersArePositionalValues) {
  Outcome r = run("fineplan", "classify default -10 -20 -30");
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["class"], "obstacle");
  // -30 degrees became a rational t; the output names it.
  EXPECT_NE(j["orientation"]["t"].get<std::string>().find('/'), std::string::npos);
}

TEST(Cli, FloatBuildAnswersTheSameOnTheGoal) {
  Outcome r = run("fineplan-float", "classify default 50 25 0");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out)["class"], "contact");
}

TEST(Cli, BadNumbersAreRefusedWithStatus2) {
  EXPECT_EQ(run("fineplan", "classify default 1x 2 3").status, 2);
  EXPECT_EQ(run("fineplan", "classify default 1 2 t=1/0").status, 2);
  EXPECT_EQ(run("fineplan", "classify default 1 2").status, 2);
  EXPECT_EQ(run("fineplan", "frobnicate").status, 2);
}

TEST(Cli, MissingTaskFileIsRefused) {
  Outcome r = run("fineplan", "classify /nonexistent/task.yaml 1 2 3");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("/nonexistent/task.yaml"), std::string::npos) << r.out;
}

TEST(Cli, RefusedTaskWritesNothing) {
  fs::path d = temp_dir();
  write(d / "cw.yaml", kClockwise);
  fs::path json = d / "out.json", svg = d / "out.svg";
  Outcome r = run("fineplan", "slice " + (d / "cw.yaml").string() + " 0 --json " + json.string() +
                                  " --svg " + svg.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("cw.yaml:4:"), std::string::npos) << r.out;  // file:line of vertices
  EXPECT_FALSE(fs::exists(json));
  EXPECT_FALSE(fs::exists(svg));
  fs::remove_all(d);
}

TEST(Cli, StartThatIsNotFreeIsRefused) {
  fs::path d = temp_dir();
  write(d / "start.yaml", std::string(R"(format: 1
static:
  - name: floor
    vertices: [[0, -10], [100, -10], [100, 0], [0, 0]]
moving:
  name: block
  vertices: [[-5, -5], [5, -5], [5, 5], [-5, 5]]
start: {configuration: [50, 5, 0]}
)"));
  Outcome r = run("fineplan", "classify " + (d / "start.yaml").string() + " 50 20 0");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("start"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(":8:"), std::string::npos) << r.out;
  fs::remove_all(d);
}

TEST(Cli, SliceWritesJsonAndSvg) {
  fs::path d = temp_dir();
  fs::path json = d / "s.json", svg = d / "s.svg";
  Outcome r = run("fineplan", "slice default t=1/7 --json " + json.string() + " --svg " +
                                  svg.string() + " --at 60 40");
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(json);
  auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["orientation"]["t"], "1/7");
  EXPECT_GT(j["edges"].size(), 0u);
  EXPECT_GT(j["vertices"].size(), 0u);
  for (const auto& v : j["vertices"]) {
    EXPECT_EQ(v["at"].size(), 2u);
    EXPECT_GE(v["contacts"].size(), 2u);  // a point between edges has more contacts
  }
  std::ifstream s(svg);
  std::string text((std::istreambuf_iterator<char>(s)), {});
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  fs::remove_all(d);
}

TEST(Cli, SliceAtPhi180) {
  Outcome r = run("fineplan", "slice default t=inf");
  ASSERT_EQ(r.status, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["orientation"]["t"], "inf");
  EXPECT_EQ(j["orientation"]["deg"], "180");
}

}  // namespace
