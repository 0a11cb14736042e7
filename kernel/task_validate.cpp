// The task's refusals that need only its polygons, names and tolerances; the
// messages are those the reader gave when it checked these while reading.
#include "kernel/task_validate.h"

#include <algorithm>
#include <optional>
#include <regex>

#include "kernel/polygon.h"

namespace fineplan {

std::string SourceMap::child(const std::string& parent, const std::string& name) {
  return parent.empty() ? name : parent + "." + name;
}

std::string SourceMap::index(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

SourceLocation SourceMap::at(const std::string& key) const {
  const auto it = where_.find(key);
  return it == where_.end() ? SourceLocation{} : it->second;
}

namespace {

std::string child(const std::string& parent, const std::string& name) {
  return SourceMap::child(parent, name);
}

std::string index(const std::string& parent, std::size_t i) {
  return SourceMap::index(parent, i);
}

std::string in_quotes(const std::string& text) {
  return "'" + text + "'";
}

// A human-readable length for messages: exact when |ab| is rational.
std::string describe_length(const Rational& squared) {
  Integer num = squared.get_num(), den = squared.get_den();
  if (mpz_perfect_square_p(num.get_mpz_t()) && mpz_perfect_square_p(den.get_mpz_t())) {
    Integer rn, rd;
    mpz_sqrt(rn.get_mpz_t(), num.get_mpz_t());
    mpz_sqrt(rd.get_mpz_t(), den.get_mpz_t());
    Rational length(rn, rd);
    length.canonicalize();
    return "is " + to_decimal(length, 12) + " mm long";
  }
  return "has squared length " + to_decimal(squared, 12) + " mm^2";
}

// A tolerance together with where it was written, for messages.
struct Sourced {
  Rational value;
  std::string key;
  SourceLocation where;
};

class Validator {
 public:
  Validator(const Task& task, const SourceMap& source) : task_(task), source_(source) {}

  void run() const;

 private:
  [[noreturn]] void fail(SourceLocation where, const std::string& key, const std::string& problem,
                         const std::string& fix) const {
    throw TaskError(task_.file, where, key, problem, fix);
  }
  Sourced sourced(const Rational& value, const std::string& key) const {
    return {value, key, source_.at(key)};
  }

  void polygon(const Polygon& polygon, const std::string& key, const std::string& owner) const;
  void check_edges(const Polygon& polygon, const Sourced& eps, const std::string& owner) const;
  void moving() const;
  void static_object(std::size_t i) const;
  void contact(std::size_t i) const;

  const Task& task_;
  const SourceMap& source_;
};

void Validator::polygon(const Polygon& polygon, const std::string& key,
                        const std::string& owner) const {
  const std::size_t n = polygon.size();
  if (n < 3) {
    fail(source_.at(key), key, owner + " has " + std::to_string(n) + " vertices",
         "give at least 3 vertices, counter-clockwise");
  }
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t next = (k + 1) % n;
    if (!(polygon[k] == polygon[next])) continue;
    if (next == 0) {
      fail(source_.at(index(key, k)), index(key, k),
           "the last vertex repeats the first (a zero-length edge " + std::to_string(k) + ")",
           "remove the last vertex: the polygon closes by itself");
    }
    fail(source_.at(index(key, next)), index(key, next),
         "vertex " + std::to_string(next) + " repeats vertex " + std::to_string(k) +
             " (a zero-length edge " + std::to_string(k) + ")",
         "remove one of the two");
  }
  EdgeConflict conflict;
  if (!is_simple(polygon, &conflict)) {
    auto edge = [n](std::size_t e) {
      return "edge " + std::to_string(e) + " (vertex " + std::to_string(e) + " to " +
             std::to_string((e + 1) % n) + ")";
    };
    fail(source_.at(key), key,
         owner + " is not simple: " + edge(conflict.first) + " and " + edge(conflict.second) +
             " intersect",
         "list the vertices of a polygon whose edges meet only at their shared endpoints");
  }
  if (twice_signed_area(polygon) < 0) {
    fail(source_.at(key), key, owner + " is clockwise", "list its vertices counter-clockwise");
  }
}

// (3.9): the normal bound arcsin(2 eps / l) exists only for 2 eps < l.
void Validator::check_edges(const Polygon& polygon, const Sourced& eps,
                            const std::string& owner) const {
  if (eps.value <= 0) return;
  const Rational four_eps2 = 4 * eps.value * eps.value;
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Rational length2 = squared_distance(polygon[k], polygon[(k + 1) % n]);
    if (four_eps2 < length2) continue;
    fail(eps.where, eps.key,
         "2 * " + to_decimal(eps.value, 12) + " mm is not shorter than edge " + std::to_string(k) +
             " of " + owner + ", which " + describe_length(length2) +
             " (the normal bound arcsin(2 eps / l) does not exist)",
         "make the tolerance smaller than half the shortest edge it applies to");
  }
}

void Validator::moving() const {
  const MovingPart& part = task_.moving;
  const std::string owner = "the moving part " + in_quotes(part.name);
  polygon(part.vertices, "moving.vertices", owner);
  check_edges(part.vertices, sourced(task_.uncertainty.moving_shape, "uncertainty.moving_shape"),
              owner);
  // (3.15) the feeder's orientation deviation arcsin(2 eps_pp / d_M), d_M the
  // largest distance between two vertices of the part.
  const Sourced feeder = sourced(task_.uncertainty.moving_feeder, "uncertainty.moving_feeder");
  if (feeder.value > 0) {
    Rational d2(0);
    for (const Point2& a : part.vertices)
      for (const Point2& b : part.vertices) d2 = std::max(d2, squared_distance(a, b));
    if (4 * feeder.value * feeder.value >= d2)
      fail(feeder.where, feeder.key,
           "2 * " + to_decimal(feeder.value, 12) +
               " mm is not shorter than the largest distance between two vertices of the moving "
               "part, which " +
               describe_length(d2) +
               " (the orientation bound arcsin(2 eps_pp / d_M) of 3.15 does not exist)",
           "make the feeder tolerance smaller than half the part's largest vertex distance");
  }
}

void Validator::static_object(std::size_t i) const {
  const StaticObject& object = task_.statics[i];
  const std::string okey = index("static", i);
  const std::string name_key = child(okey, "name");
  if (object.name == task_.moving.name) {
    fail(source_.at(name_key), name_key,
         "the name " + in_quotes(object.name) + " is already the moving part's name",
         "give every object a different name");
  }
  for (std::size_t j = 0; j < i; ++j) {
    if (task_.statics[j].name == object.name) {
      fail(source_.at(name_key), name_key,
           "the name " + in_quotes(object.name) + " is already used by static[" +
               std::to_string(j) + "]",
           "give every object a different name");
    }
  }
  const std::string owner = "static object " + in_quotes(object.name);
  polygon(object.vertices, child(okey, "vertices"), owner);

  // Each static_* entry is the object's own when it gives one, else the global.
  auto entry = [&](const Rational& value, const char* name) {
    const std::string own = child(child(okey, "uncertainty"), name);
    return sourced(value, source_.contains(own) ? own : child("uncertainty", name));
  };
  const StaticUncertainty& u = object.uncertainty;
  const Sourced shape = entry(u.shape, "static_shape");
  const Sourced placement = entry(u.placement, "static_placement");
  std::optional<Sourced> measurement;
  if (u.measurement) measurement = entry(*u.measurement, "static_measurement");
  check_edges(object.vertices, shape, owner);
  if (measurement) check_edges(object.vertices, *measurement, owner);
  // Without a measurement the edges move by eps_a = shape + placement (3.24),
  // and their normal bound arcsin(2 eps_a / l) (4.27, 4.40) needs 2 eps_a < l.
  if (!measurement && shape.value > 0 && placement.value > 0) {
    const Sourced& later = placement.where.line > shape.where.line ? placement : shape;
    check_edges(object.vertices, Sourced{shape.value + placement.value, later.key, later.where},
                owner + " (eps_a = static_shape + static_placement, 3.24)");
  }

  for (std::size_t j = 0; j < i; ++j) {
    if (interiors_overlap(task_.statics[j].vertices, object.vertices)) {
      fail(object.where, okey,
           owner + " overlaps static object " + in_quotes(task_.statics[j].name) + " (static[" +
               std::to_string(j) + "]): their interiors intersect",
           "move or reshape one of them so that they at most touch");
    }
  }
}

// Goal contact i: a basic-contact name (INTERFACE §2) of an existing object,
// with indices in range, listed once.
void Validator::contact(std::size_t i) const {
  static const std::regex pattern(
      "(v|e)(0|[1-9][0-9]{0,8})/([A-Za-z0-9_-]+)\\.(v|e)(0|[1-9][0-9]{0,8})");
  const std::vector<std::string>& contacts = task_.goal->contacts;
  const std::string key = index("goal.contacts", i);
  const SourceLocation where = source_.at(key);
  const std::string& text = contacts[i];
  std::smatch m;
  if (!std::regex_match(text, m, pattern) || m[1] == m[4]) {
    fail(where, key, in_quotes(text) + " is not a basic-contact name", kContactNameFix);
  }
  const std::size_t moving_index = std::stoul(m[2]);
  const std::string object = m[3];
  const std::size_t static_index = std::stoul(m[5]);
  const StaticObject* target = nullptr;
  for (const StaticObject& s : task_.statics) {
    if (s.name == object) target = &s;
  }
  if (!target) {
    fail(where, key, "there is no static object " + in_quotes(object),
         "use the name of one of the static objects");
  }
  const bool vertex_first = m[1] == "v";
  const std::size_t nm = task_.moving.vertices.size(), ns = target->vertices.size();
  if (moving_index >= nm) {
    fail(where, key,
         std::string("the moving part has no ") + (vertex_first ? "vertex " : "edge ") +
             std::to_string(moving_index),
         "use an index from 0 to " + std::to_string(nm - 1));
  }
  if (static_index >= ns) {
    fail(where, key,
         "static object " + in_quotes(object) + " has no " + (vertex_first ? "edge " : "vertex ") +
             std::to_string(static_index),
         "use an index from 0 to " + std::to_string(ns - 1));
  }
  if (std::find(contacts.begin(), contacts.begin() + static_cast<std::ptrdiff_t>(i), text) !=
      contacts.begin() + static_cast<std::ptrdiff_t>(i)) {
    fail(where, key, "the contact " + text + " is listed twice", "list each contact once");
  }
}

void Validator::run() const {
  moving();
  for (std::size_t i = 0; i < task_.statics.size(); ++i) static_object(i);
  if (task_.goal) {
    for (std::size_t i = 0; i < task_.goal->contacts.size(); ++i) contact(i);
  }
}

}  // namespace

void validate(const Task& task, const SourceMap& source) {
  Validator(task, source).run();
}

}  // namespace fineplan
