// docs/commands.md against the command line: its synopsis holds every
// subcommand of `fineplan --help` and no other, each with exactly the options
// of `fineplan COMMAND --help`, and the page describes each command.
// docs/task-file.md against the parser (io/task_yaml.h):
//  - every key of its table is accepted, and every key the parser accepts is
//    in the table: the accepted keys are read from the parser's own refusal of
//    an unknown key at each map of the file ("allowed keys are: ...");
//  - its complete example parses and uses every key of the table but
//    goal.contacts, whose example (the inline goal) parses too;
//  - the example is the embedded default task with the static object's own
//    uncertainty block and a global `static_measurement: null` added.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "io/task_yaml.h"
#include "kernel/task.h"
#include "tests/support/files.h"
#include "tests/support/shell.h"

namespace fineplan {
namespace {

std::string read_doc(const std::string& name = "task-file.md") {
  return testing_support::read_text(testing_support::source_dir() + "/docs/" + name);
}

// The first cell of every table row that starts with a key in backquotes.
std::set<std::string> documented_keys(const std::string& doc) {
  std::set<std::string> out;
  std::istringstream in(doc);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::size_t end = line.find('`', 3);
    if (end != std::string::npos) out.insert(line.substr(3, end - 3));
  }
  return out;
}

// The first ```yaml block.
std::string example(const std::string& doc) {
  const std::string open = "```yaml\n";
  const std::size_t from = doc.find(open);
  if (from == std::string::npos) return {};
  const std::size_t to = doc.find("```", from + open.size());
  return doc.substr(from + open.size(), to - from - open.size());
}

// The key paths of a YAML document, `static[]` for the items of a list of
// maps; the lists of numbers and names below a key are its value.
void key_paths(const YAML::Node& node, const std::string& prefix, std::set<std::string>& out) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
      out.insert(key);
      key_paths(kv.second, key, out);
    }
  } else if (node.IsSequence()) {
    for (const YAML::Node& item : node)
      if (item.IsMap()) key_paths(item, prefix + "[]", out);
  }
}

// The keys the parser allows in the map at `path` of a valid task: it is
// given an unknown key there, and its message lists the allowed ones.
std::vector<std::string> allowed_at(const std::string& text, const std::string& path) {
  YAML::Node root = YAML::Load(text);
  std::function<YAML::Node(YAML::Node, const std::string&)> find = [&](YAML::Node n,
                                                                       const std::string& p) {
    if (p.empty()) return n;
    const std::size_t dot = p.find('.');
    std::string head = p.substr(0, dot);
    const std::string rest = dot == std::string::npos ? "" : p.substr(dot + 1);
    if (head.size() > 2 && head.substr(head.size() - 2) == "[]")
      return find(n[head.substr(0, head.size() - 2)][0], rest);
    return find(n[head], rest);
  };
  YAML::Node at = find(root, path);
  at["zz_not_a_key"] = 1;
  try {
    parse_task(YAML::Dump(root), "probe.yaml");
  } catch (const TaskError& e) {
    const std::string msg = e.fix();
    const std::string mark = "allowed keys are: ";
    const std::size_t from = msg.find(mark);
    if (from == std::string::npos) {
      ADD_FAILURE() << path << ": the refusal lists no allowed keys: " << msg;
      return {};
    }
    std::vector<std::string> keys;
    std::istringstream list(msg.substr(from + mark.size()));
    for (std::string k; std::getline(list, k, ',');) {
      while (!k.empty() && k.front() == ' ') k.erase(0, 1);
      while (!k.empty() && (k.back() == ' ' || k.back() == '\n' || k.back() == ')')) k.pop_back();
      keys.push_back(path.empty() ? k : path + "." + k);
    }
    return keys;
  }
  ADD_FAILURE() << path << ": an unknown key was accepted";
  return {};
}

TEST(TaskFileDoc, EveryDocumentedKeyIsAcceptedAndEveryAcceptedKeyDocumented) {
  const std::string doc = read_doc();
  const std::set<std::string> documented = documented_keys(doc);
  ASSERT_GT(documented.size(), 20U);
  const std::string text = example(doc);
  ASSERT_FALSE(text.empty()) << "docs/task-file.md has no ```yaml example";
  EXPECT_NO_THROW(parse_task(text, "docs/task-file.md"));

  std::set<std::string> accepted;
  for (const char* map :
       {"", "static[]", "static[].uncertainty", "moving", "uncertainty", "start", "goal"})
    for (const std::string& k : allowed_at(text, map)) accepted.insert(k);
  for (const std::string& k : accepted)
    EXPECT_TRUE(documented.count(k)) << "accepted but not documented: " << k;
  for (const std::string& k : documented)
    EXPECT_TRUE(accepted.count(k)) << "documented but not accepted: " << k;

  std::set<std::string> used;
  key_paths(YAML::Load(text), "", used);
  for (const std::string& k : documented) {
    if (k == "goal.contacts") continue;
    EXPECT_TRUE(used.count(k)) << "the example does not use " << k;
  }
  for (const std::string& k : used)
    EXPECT_TRUE(documented.count(k)) << "the example uses an undocumented key " << k;
}

TEST(TaskFileDoc, TheGoalByContactsParses) {
  const std::string doc = read_doc();
  const std::string mark = "`{contacts: ";
  const std::size_t from = doc.find(mark);
  ASSERT_NE(from, std::string::npos);
  const std::string goal = doc.substr(from + 1, doc.find('`', from + 1) - from - 1);
  YAML::Node root = YAML::Load(example(doc));
  root["goal"] = YAML::Load(goal);
  const Task task = parse_task(YAML::Dump(root), "goal.yaml");
  ASSERT_TRUE(task.goal.has_value());
  EXPECT_EQ(task.goal->contacts.size(), 2U);
}

TEST(TaskFileDoc, TheExampleIsTheDefaultTask) {
  YAML::Node doc = YAML::Load(example(read_doc()));
  doc["static"][0].remove("uncertainty");
  ASSERT_TRUE(doc["uncertainty"]["static_measurement"].IsNull());
  doc["uncertainty"].remove("static_measurement");
  const YAML::Node embedded = YAML::Load(default_task_text());
  EXPECT_EQ(YAML::Dump(doc), YAML::Dump(embedded));
}

// The standard output of `fineplan ARGS` (the release build beside the tests).
std::string help_of(const std::string& args) {
  return testing_support::shell(FINEPLAN_BINARY_DIR + "/apps/fineplan " + args + " 2>&1").out;
}

// The words of a line that start with "--".
std::set<std::string> options_in(const std::string& text) {
  std::set<std::string> out;
  std::istringstream in(text);
  for (std::string w; in >> w;) {
    const std::size_t at = w.find("--");
    if (at == std::string::npos) continue;
    std::string name = w.substr(at);
    while (!name.empty() && !(std::isalnum(static_cast<unsigned char>(name.back())) != 0))
      name.pop_back();
    const std::size_t cut = name.find_first_of("=[],");
    out.insert(name.substr(0, cut));
  }
  return out;
}

TEST(CommandsDoc, TheSynopsisListsEverySubcommandWithItsOptions) {
  const std::string doc = read_doc("commands.md");
  const std::size_t from = doc.find("## Synopsis");
  ASSERT_NE(from, std::string::npos);
  const std::size_t open = doc.find("```sh\n", from);
  const std::size_t close = doc.find("```", open + 6);
  std::map<std::string, std::set<std::string>> documented;
  std::istringstream lines(doc.substr(open + 6, close - open - 6));
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string prog, name;
    words >> prog >> name;
    if (prog != "fineplan") continue;
    documented[name] = options_in(line);
  }
  // The subcommands: the lines under "Subcommands:" of `fineplan --help`.
  const std::string top = help_of("--help");
  const std::size_t sub = top.find("Subcommands:");
  ASSERT_NE(sub, std::string::npos) << top;
  std::set<std::string> commands;
  std::istringstream in(top.substr(sub));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string name;
    if (words >> name) commands.insert(name);
  }
  ASSERT_GT(commands.size(), 10U);
  for (const std::string& c : commands) {
    ASSERT_TRUE(documented.count(c)) << "fineplan " << c << " is not in docs/commands.md";
    std::set<std::string> real;
    const std::string help = help_of(c + " --help");
    const std::size_t opts = help.find("Options:");
    ASSERT_NE(opts, std::string::npos) << help;
    std::istringstream ol(help.substr(opts));
    for (std::string l; std::getline(ol, l);) {
      // An option's line starts with its names: "  -h,--help", "  --json TEXT".
      std::istringstream w(l);
      std::string first;
      if (!(w >> first) || first.find("--") == std::string::npos) continue;
      for (const std::string& o : options_in(first))
        if (o != "--help") real.insert(o);
    }
    EXPECT_EQ(documented[c], real) << "the options of fineplan " << c;
    EXPECT_NE(doc.find("`" + c + "`"), std::string::npos)
        << "docs/commands.md does not describe `" << c << "`";
  }
  for (const auto& [c, options] : documented)
    EXPECT_TRUE(commands.count(c)) << "docs/commands.md lists fineplan " << c << ", which is none";
}

}  // namespace
}  // namespace fineplan
