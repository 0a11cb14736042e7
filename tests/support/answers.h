// A classification answer by contact names (INTERFACE §2): the form in which
// the corpus expectations, the direct-geometry oracle and classify are
// compared (header-only).
#pragma once

#include <yaml-cpp/yaml.h>

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cspace/classify.h"
#include "cspace/contact_model.h"

namespace fineplan::testing_support {

struct Answer {
  ConfigClass kind = ConfigClass::Free;
  std::vector<std::string> contacts;  // sorted
  int order = 0;
  friend bool operator==(const Answer&, const Answer&) = default;
};

// "contact [v0/table.e1, e2/table.v0]" (the order left out).
inline std::string describe_contacts(const Answer& a) {
  std::ostringstream out;
  out << to_string(a.kind) << " [";
  for (std::size_t i = 0; i < a.contacts.size(); ++i) out << (i ? ", " : "") << a.contacts[i];
  out << "]";
  return out.str();
}

// "contact [v0/table.e1, e2/table.v0] order 2".
inline std::string describe(const Answer& a) {
  return describe_contacts(a) + " order " + std::to_string(a.order);
}

// A Classification of `model` by contact names.
inline Answer answer(const ContactModel& model, const Classification& c) {
  Answer a{c.kind, {}, c.order};
  for (int id : c.contacts) a.contacts.push_back(model.contacts()[id].name);
  return a;
}

inline ConfigClass config_class(const std::string& s) {
  if (s == "free") return ConfigClass::Free;
  if (s == "contact") return ConfigClass::Contact;
  if (s == "obstacle") return ConfigClass::Obstacle;
  throw std::runtime_error("unknown class: " + s);
}

// The expected answer of a corpus probe: `class`, `contacts` and `order`.
inline Answer expected_answer(const YAML::Node& probe) {
  Answer a;
  a.kind = config_class(probe["class"].as<std::string>());
  if (probe["contacts"])
    for (const auto& n : probe["contacts"]) a.contacts.push_back(n.as<std::string>());
  if (probe["order"]) a.order = probe["order"].as<int>();
  return a;
}

}  // namespace fineplan::testing_support
