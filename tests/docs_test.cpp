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

#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "io/task_yaml.h"
#include "kernel/task.h"

namespace fineplan {
namespace {

std::string read_doc() {
  const std::string path = testing_support::source_dir() + "/docs/task-file.md";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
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

}  // namespace
}  // namespace fineplan
