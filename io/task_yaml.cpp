// Reading task files (INTERFACE §1) with yaml-cpp: the syntax, the keys, the
// types and the scalar values; the refusals of what the task says (polygons,
// names, tolerances against edges, goal contacts) are kernel/task_validate.h,
// which parse_task calls after reading.
//
// Every number is read from its scalar text with parse_rational or
// parse_orientation, never through double. Every refusal is a TaskError that
// names the file, the 1-based line and column, the key path (e.g.
// `static[0].vertices`, `uncertainty.moving_shape`) and what to change.
#include "io/task_yaml.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string_view>

#include "kernel/task_validate.h"

namespace fineplan {

namespace {

constexpr const char* kNumberFix =
    "write an integer (12), a decimal (12.5, 1.5e-3) or a fraction (-7/3)";
constexpr const char* kOrientationFix =
    "write degrees (-45, 12.5) or the exact t = tan(phi/2) as t=P/Q or t=inf";

std::string child(const std::string& parent, const std::string& name) {
  return SourceMap::child(parent, name);
}

std::string index(const std::string& parent, std::size_t i) {
  return SourceMap::index(parent, i);
}

std::string in_quotes(const std::string& text) {
  return "'" + text + "'";
}

// A short description of what a node is, for "expected X, found Y".
std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing (null)";
    case YAML::NodeType::Scalar:
      return in_quotes(node.Scalar());
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

bool valid_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

struct Field {
  std::string name;
  YAML::Node key;
  YAML::Node value;
};

// The entries of one map, in file order, each name checked against a list.
struct MapView {
  YAML::Node node;
  std::vector<Field> fields;
  const Field* find(std::string_view name) const {
    for (const Field& f : fields) {
      if (f.name == name) return &f;
    }
    return nullptr;
  }
};

// Where each document of a YAML stream starts (its root node's mark), without
// building the documents. Used instead of YAML::LoadAll, which in yaml-cpp 0.7
// loops forever, allocating a null document per turn, on a token that no rule
// consumes, e.g. a lone `,` (jbeder/yaml-cpp#1040, fixed upstream by #1319
// after 0.8): each such document starts where the previous one did.
class DocumentRoots : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> roots;

  void OnDocumentStart(const YAML::Mark& mark) override {
    roots.push_back(mark);
    pending_ = true;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnMapEnd() override {}

 private:
  // The document's first node is its root: its mark replaces the document's.
  void node(const YAML::Mark& mark) {
    if (pending_) roots.back() = mark;
    pending_ = false;
  }
  bool pending_ = false;
};

class Parser {
 public:
  explicit Parser(std::string file) : file_(std::move(file)) {}

  TaskSource run(const std::string& text);

 private:
  [[noreturn]] void fail(SourceLocation where, const std::string& key, const std::string& problem,
                         const std::string& fix) const {
    throw TaskError(file_, where, key, problem, fix);
  }

  SourceLocation at(const YAML::Node& node, SourceLocation fallback = {1, 1}) const {
    if (!node.IsDefined()) return fallback;
    const YAML::Mark mark = node.Mark();
    if (mark.line < 0 || mark.column < 0) return fallback;
    return {mark.line + 1, mark.column + 1};
  }

  MapView map(const YAML::Node& node, const std::string& key,
              std::initializer_list<const char*> allowed, const std::string& where_text);
  void require(const MapView& view, const std::string& key, const char* name,
               const std::string& fix) const;
  std::vector<YAML::Node> list(const YAML::Node& node, const std::string& key,
                               std::size_t expected_size, const std::string& what);
  Rational number(const YAML::Node& node, const std::string& key) const;
  Rational tolerance(const YAML::Node& node, const std::string& key) const;
  Orientation orientation(const YAML::Node& node, const std::string& key) const;
  std::string name(const YAML::Node& node, const std::string& key) const;
  Polygon polygon(const YAML::Node& node, const std::string& key);
  Configuration configuration(const YAML::Node& node, const std::string& key);

  void parse_uncertainty(const YAML::Node& node, Task& task);
  void parse_moving(const YAML::Node& node, Task& task);
  void parse_statics(const YAML::Node& node, Task& task);
  void parse_goal(const YAML::Node& node, Task& task);

  std::string file_;
  // Where each entry was written: every map entry and list item read.
  SourceMap source_;
};

MapView Parser::map(const YAML::Node& node, const std::string& key,
                    std::initializer_list<const char*> allowed, const std::string& where_text) {
  const std::string shown = key.empty() ? "(top level)" : key;
  if (!node.IsMap()) {
    fail(at(node), shown, "expected a map of keys, found " + describe(node),
         "write the entries as `key: value` lines or as {key: value, ...}");
  }
  MapView view{node, {}};
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node k = it->first;  // a copy: `it->` yields a temporary
    if (!k.IsScalar()) {
      fail(at(k, at(node)), shown, "a key must be a plain name, found " + describe(k),
           "use one of the keys allowed " + where_text);
    }
    // NOLINTNEXTLINE(performance-unnecessary-copy-initialization): outlives k
    const std::string name = k.Scalar();
    const std::string path = child(key, name);
    if (view.find(name)) {
      fail(at(k, at(node)), path, "the key appears twice in the same map",
           "keep one `" + name + ":` entry");
    }
    bool known = false;
    for (const char* a : allowed) known = known || name == a;
    if (!known) {
      std::string names;
      for (const char* a : allowed) names += std::string(names.empty() ? "" : ", ") + a;
      fail(at(k, at(node)), path, "unknown key " + in_quotes(name) + " " + where_text,
           "remove it or correct its spelling; allowed keys are: " + names);
    }
    view.fields.push_back({name, k, it->second});
    source_.set(path, at(it->second));
  }
  return view;
}

void Parser::require(const MapView& view, const std::string& key, const char* name,
                     const std::string& fix) const {
  if (view.find(name)) return;
  fail(at(view.node), child(key, name), "missing required key " + in_quotes(name), fix);
}

std::vector<YAML::Node> Parser::list(const YAML::Node& node, const std::string& key,
                                     std::size_t expected_size, const std::string& what) {
  if (!node.IsSequence() || (expected_size != 0 && node.size() != expected_size)) {
    std::string found = describe(node);
    if (node.IsSequence()) found = "a list of " + std::to_string(node.size());
    fail(at(node), key, "expected " + what + ", found " + found, "write it as " + what);
  }
  std::vector<YAML::Node> items;
  for (auto it = node.begin(); it != node.end(); ++it) {
    source_.set(index(key, items.size()), at(*it));
    items.push_back(*it);
  }
  return items;
}

Rational Parser::number(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar())
    fail(at(node), key, "expected a number, found " + describe(node), kNumberFix);
  bool too_large = false;
  auto value = parse_input_number(node.Scalar(), &too_large);
  if (too_large) {
    fail(at(node), key,
         in_quotes(node.Scalar()) + " has more than " + std::to_string(kMaxInputDigits) +
             " digits in its numerator or denominator",
         "fineplan reads numbers of up to " + std::to_string(kMaxInputDigits) +
             " digits; scale the task to smaller numbers");
  }
  if (!value) fail(at(node), key, in_quotes(node.Scalar()) + " is not a number", kNumberFix);
  return *value;
}

Rational Parser::tolerance(const YAML::Node& node, const std::string& key) const {
  Rational value = number(node, key);
  if (value < 0) {
    fail(at(node), key, "the tolerance " + node.Scalar() + " is negative",
         "give a tolerance >= 0 (0 means exact)");
  }
  return value;
}

Orientation Parser::orientation(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) {
    fail(at(node), key, "expected an orientation, found " + describe(node), kOrientationFix);
  }
  auto value = parse_orientation(node.Scalar());
  if (!value) {
    std::string_view text = node.Scalar();
    if (text.substr(0, 2) == "t=") text.remove_prefix(2);
    bool too_large = false;
    parse_input_number(text, &too_large);
    if (too_large) {
      fail(at(node), key,
           in_quotes(node.Scalar()) + " has more than " + std::to_string(kMaxInputDigits) +
               " digits in its numerator or denominator",
           "fineplan reads numbers of up to " + std::to_string(kMaxInputDigits) + " digits");
    }
    fail(at(node), key, in_quotes(node.Scalar()) + " is not an orientation", kOrientationFix);
  }
  return *value;
}

std::string Parser::name(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar() || !valid_name(node.Scalar())) {
    fail(at(node), key,
         (node.IsScalar() ? in_quotes(node.Scalar()) : describe(node)) + " is not a valid name",
         "use letters, digits, '_' and '-' only (at least one character)");
  }
  return node.Scalar();
}

Polygon Parser::polygon(const YAML::Node& node, const std::string& key) {
  const std::vector<YAML::Node> items = list(node, key, 0, "a list of vertices [[x, y], ...]");
  Polygon polygon;
  for (std::size_t k = 0; k < items.size(); ++k) {
    const std::string vkey = index(key, k);
    const std::vector<YAML::Node> xy = list(items[k], vkey, 2, "a pair [x, y]");
    polygon.push_back({number(xy[0], index(vkey, 0)), number(xy[1], index(vkey, 1))});
  }
  return polygon;
}

Configuration Parser::configuration(const YAML::Node& node, const std::string& key) {
  const std::vector<YAML::Node> items = list(node, key, 3, "a configuration [x, y, phi]");
  return {number(items[0], index(key, 0)), number(items[1], index(key, 1)),
          orientation(items[2], index(key, 2))};
}

void Parser::parse_uncertainty(const YAML::Node& node, Task& task) {
  const std::string key = "uncertainty";
  if (node.IsNull()) return;  // `uncertainty:` with no entries: all defaults
  const MapView view =
      map(node, key,
          {"moving_shape", "moving_feeder", "grasp_slip", "grasp_slip_angle", "robot_position",
           "robot_orientation", "static_shape", "static_placement", "static_measurement", "force",
           "force_threshold", "velocity"},
          "in the uncertainty block");
  Uncertainty& u = task.uncertainty;
  for (const Field& f : view.fields) {
    const std::string path = child(key, f.name);
    auto scalar = [&](Rational& out) { out = tolerance(f.value, path); };
    auto triple = [&](auto& out, const std::string& what) {
      const std::vector<YAML::Node> items = list(f.value, path, out.size(), what);
      for (std::size_t i = 0; i < out.size(); ++i) out[i] = tolerance(items[i], index(path, i));
    };
    if (f.name == "moving_shape") {
      scalar(u.moving_shape);
    } else if (f.name == "moving_feeder") {
      scalar(u.moving_feeder);
    } else if (f.name == "grasp_slip") {
      scalar(u.grasp_slip);
    } else if (f.name == "grasp_slip_angle") {
      scalar(u.grasp_slip_angle);
    } else if (f.name == "robot_position") {
      scalar(u.robot_position);
    } else if (f.name == "robot_orientation") {
      scalar(u.robot_orientation);
    } else if (f.name == "static_shape") {
      scalar(u.static_shape);
    } else if (f.name == "static_placement") {
      scalar(u.static_placement);
    } else if (f.name == "static_measurement") {
      if (f.value.IsNull()) {
        u.static_measurement.reset();
      } else {
        u.static_measurement = tolerance(f.value, path);
      }
    } else if (f.name == "force") {
      triple(u.force, "a list [eps_fx, eps_fy, eps_tau] of 3 numbers");
    } else if (f.name == "force_threshold") {
      triple(u.force_threshold, "a list [H_f, H_tau] of 2 numbers");
    } else if (f.name == "velocity") {
      triple(u.velocity, "a list [p_x, p_y, p_q] of 3 numbers");
    }
  }
}

void Parser::parse_moving(const YAML::Node& node, Task& task) {
  const std::string key = "moving";
  const MapView view = map(node, key, {"name", "vertices"}, "in the moving part");
  require(view, key, "name", "give the moving part a name: `name: block`");
  require(view, key, "vertices", "list the moving part's vertices counter-clockwise");
  task.moving.where = at(node);
  task.moving.name = name(view.find("name")->value, "moving.name");
  task.moving.vertices = polygon(view.find("vertices")->value, "moving.vertices");
}

void Parser::parse_statics(const YAML::Node& node, Task& task) {
  const std::string key = "static";
  const std::vector<YAML::Node> items = list(node, key, 0, "a list of static objects");
  if (items.empty()) {
    fail(at(node), key, "the list of static objects is empty",
         "list at least one static object with a name and vertices");
  }
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string okey = index(key, i);
    const MapView view =
        map(items[i], okey, {"name", "vertices", "uncertainty"}, "in a static object");
    require(view, okey, "name", "give the object a name: `name: table`");
    require(view, okey, "vertices", "list the object's vertices counter-clockwise");
    StaticObject object;
    object.where = at(items[i]);
    object.name = name(view.find("name")->value, child(okey, "name"));
    object.vertices = polygon(view.find("vertices")->value, child(okey, "vertices"));

    // The static_* entries that apply here: the object's own, else the global.
    StaticUncertainty& u = object.uncertainty;
    u.shape = task.uncertainty.static_shape;
    u.placement = task.uncertainty.static_placement;
    u.measurement = task.uncertainty.static_measurement;
    if (const Field* f = view.find("uncertainty"); f && !f->value.IsNull()) {
      const std::string ukey = child(okey, "uncertainty");
      const MapView own =
          map(f->value, ukey, {"static_shape", "static_placement", "static_measurement"},
              "in a static object's uncertainty (it may override static_* entries only)");
      for (const Field& g : own.fields) {
        const std::string path = child(ukey, g.name);
        if (g.name == "static_measurement" && g.value.IsNull()) {
          u.measurement.reset();
          continue;
        }
        const Rational value = tolerance(g.value, path);
        if (g.name == "static_shape") u.shape = value;
        if (g.name == "static_placement") u.placement = value;
        if (g.name == "static_measurement") u.measurement = value;
      }
    }
    task.statics.push_back(std::move(object));
  }
}

void Parser::parse_goal(const YAML::Node& node, Task& task) {
  const std::string key = "goal";
  const MapView view = map(node, key, {"configuration", "contacts"}, "in the goal");
  const Field* conf = view.find("configuration");
  const Field* contacts = view.find("contacts");
  if ((conf == nullptr) == (contacts == nullptr)) {
    fail(at(node), key,
         conf ? "the goal gives both a configuration and contacts" : "the goal is empty",
         "write either {configuration: [x, y, phi]} or {contacts: [vI/OBJ.eJ, ...]}");
  }
  Goal goal;
  goal.where = at(node);
  if (conf) {
    goal.configuration = configuration(conf->value, "goal.configuration");
  } else {
    const std::string ckey = "goal.contacts";
    const std::vector<YAML::Node> items =
        list(contacts->value, ckey, 0, "a list of contact names [vI/OBJ.eJ, ...]");
    if (items.empty()) {
      fail(at(contacts->value), ckey, "the list of goal contacts is empty",
           "name at least one basic contact, e.g. v0/OBJ.e1");
    }
    // The names themselves are checked by validate (kernel/task_validate.h).
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (!items[i].IsScalar()) {
        fail(at(items[i]), index(ckey, i), "expected a contact name, found " + describe(items[i]),
             kContactNameFix);
      }
      goal.contacts.push_back(items[i].Scalar());
    }
  }
  task.goal = std::move(goal);
}

TaskSource Parser::run(const std::string& text) {
  YAML::Node root;
  DocumentRoots documents;
  try {
    // Three documents at most: two are refused below, and a third tells a
    // stuck token (its document starts where the second did) from a second
    // document.
    std::istringstream in(text);
    YAML::Parser parser(in);
    while (documents.roots.size() < 3 && parser.HandleNextDocument(documents)) {
      const std::vector<YAML::Mark>& r = documents.roots;
      if (r.size() >= 2 && r[r.size() - 1].pos == r[r.size() - 2].pos) {
        fail({r.back().line + 1, r.back().column + 1}, "yaml",
             "invalid YAML: a token that belongs to no node here (e.g. a `,` outside [...])",
             "correct the syntax at this position");
      }
    }
    if (documents.roots.size() == 1) root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    SourceLocation where{1, 1};
    if (e.mark.line >= 0) where = {e.mark.line + 1, e.mark.column + 1};
    fail(where, "yaml", "invalid YAML: " + e.msg, "correct the syntax at this position");
  }
  if (documents.roots.size() > 1) {
    const YAML::Mark& second = documents.roots[1];
    fail({second.line + 1, second.column + 1}, "yaml", "the file holds more than one YAML document",
         "keep a single document (remove the `---` separator)");
  }
  if (documents.roots.empty() || root.IsNull()) {
    fail({1, 1}, "format", "the task file is empty",
         "start it with `format: 1` and give `static` and `moving`");
  }
  const MapView view = map(root, "",
                           {"format", "static", "moving", "orientation_window", "friction", "rho",
                            "uncertainty", "start", "goal"},
                           "at the top level");
  require(view, "", "format", "add `format: 1` as the first line");
  require(view, "", "static", "add `static:` with the list of fixed objects");
  require(view, "", "moving", "add `moving:` with the name and vertices of the part");

  Task task;
  task.file = file_;
  {
    const YAML::Node& node = view.find("format")->value;
    const Rational version = number(node, "format");
    if (version != 1) {
      fail(at(node), "format", "format " + node.Scalar() + " is not supported",
           "write `format: 1` (the only format this fineplan reads)");
    }
  }
  if (const Field* f = view.find("uncertainty")) parse_uncertainty(f->value, task);
  parse_moving(view.find("moving")->value, task);
  parse_statics(view.find("static")->value, task);
  if (const Field* f = view.find("orientation_window")) {
    const std::string key = "orientation_window";
    const std::vector<YAML::Node> items = list(f->value, key, 2, "a list [lower, upper]");
    const Orientation lower = orientation(items[0], index(key, 0));
    const Orientation upper = orientation(items[1], index(key, 1));
    // Bounds written in degrees 360 or more apart are the whole circle (taken
    // modulo 360, [-180, 180] would be the single orientation 180).
    const auto lower_deg = parse_rational(items[0].Scalar());
    const auto upper_deg = parse_rational(items[1].Scalar());
    const bool whole = lower_deg && upper_deg && *upper_deg - *lower_deg >= 360;
    if (!whole && lower > upper && sgn(lower.w()) == 0) {
      fail(at(items[0]), index(key, 0),
           "a window cannot start at " + items[0].Scalar() +
               " degrees: that is 180 modulo 360, the top of the circle",
           "start it just above (e.g. -179.999), or write [-180, 180] for the whole circle");
    }
    if (!whole && lower > upper) {
      fail(at(f->value), key,
           "the lower bound " + items[0].Scalar() + " lies above the upper bound " +
               items[1].Scalar() + " (angles are taken modulo 360 into (-180, 180])",
           "list the lower bound first; a window cannot wrap across 180 degrees (omit the "
           "window, or write [-180, 180], for the whole circle)");
    }
    if (!whole) task.orientation_window = std::array<Orientation, 2>{lower, upper};
  }
  if (const Field* f = view.find("friction")) {
    task.friction = number(f->value, "friction");
    if (task.friction < 0) {
      fail(at(f->value), "friction",
           "the friction coefficient " + f->value.Scalar() + " is negative",
           "give a Coulomb coefficient mu >= 0");
    }
  }
  if (const Field* f = view.find("rho")) {
    task.rho = number(f->value, "rho");
    if (task.rho <= 0) {
      fail(at(f->value), "rho", "rho " + f->value.Scalar() + " is not positive",
           "give the metric length rho > 0 in mm");
    }
    task.rho_given = true;
  }
  if (const Field* f = view.find("start")) {
    const MapView start = map(f->value, "start", {"configuration"}, "in the start");
    require(start, "start", "configuration", "write start: {configuration: [x, y, phi]}");
    task.start = configuration(start.find("configuration")->value, "start.configuration");
    task.start_where = at(f->value);
  }
  if (const Field* f = view.find("goal")) parse_goal(f->value, task);
  return {std::move(task), std::move(source_)};
}

}  // namespace

TaskSource read_task_yaml(const std::string& text, const std::string& file_name) {
  return Parser(file_name).run(text);
}

Task parse_task(const std::string& text, const std::string& file_name) {
  TaskSource read = read_task_yaml(text, file_name);
  validate(read.task, read.source);
  return std::move(read.task);
}

Task load_task(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw TaskError(path, {}, "", "cannot read the task file: it is a directory",
                    "give the path of a task file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw TaskError(path, {}, "", std::string("cannot read the task file: ") + std::strerror(errno),
                    "check the path and the permissions");
  }
  // A task of fineplan's scale is kilobytes (a 20 000-vertex polygon is about
  // 1 MB); tens of megabytes cost minutes and gigabytes in the YAML parser
  // before any check could refuse them, so the size is checked first.
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxTaskFileBytes) {
    throw TaskError(path, {}, "",
                    "the task file has " + std::to_string(size) + " bytes, more than the " +
                        std::to_string(kMaxTaskFileBytes) + " fineplan reads",
                    "split or simplify the task (task files are at most 16 MiB)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    throw TaskError(path, {}, "", "cannot read the task file: read error",
                    "check the file and the permissions");
  }
  return parse_task(text.str(), path);
}

}  // namespace fineplan
