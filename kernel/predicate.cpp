#include "kernel/predicate.h"

#include <map>

namespace fineplan {
namespace {

std::vector<PredicateStats*>& registry() {
  thread_local std::vector<PredicateStats*> table;
  return table;
}

}  // namespace

PredicateStats::PredicateStats(const char* name) : name_(name) {
  registry().push_back(this);
}

std::vector<PredicateCount> predicate_counts() {
  std::map<std::string, PredicateCount> by_name;
  for (const PredicateStats* s : registry()) {
    if (s->calls() == 0) continue;
    PredicateCount& c = by_name[s->name()];
    c.name = s->name();
    c.calls += s->calls();
    c.filtered += s->filtered_calls();
    c.exact += s->exact_calls();
  }
  std::vector<PredicateCount> out;
  for (auto& [name, c] : by_name) out.push_back(c);
  return out;
}

PredicateCount predicate_totals() {
  PredicateCount all{"all"};
  for (const PredicateCount& c : predicate_counts()) {
    all.calls += c.calls;
    all.filtered += c.filtered;
    all.exact += c.exact;
  }
  return all;
}

void reset_predicate_counts() {
  for (PredicateStats* s : registry()) s->reset();
}

}  // namespace fineplan
