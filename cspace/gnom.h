// G-Nom, the nominal graph of the primary states (thesis 5.3.1, DESIGN §4):
// an undirected simple graph whose vertex i is primary state i and whose
// edges join two states when the closure of one meets the other. A plain
// type in the header; Boost.Graph's algorithms run behind it (gnom.cpp).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace fineplan {

class GNom {
 public:
  GNom() = default;
  explicit GNom(int vertices) : neighbours_(static_cast<std::size_t>(vertices)) {}

  // Joins a and b (a != b); a repeated edge is kept once.
  void add_edge(int a, int b);

  int num_vertices() const { return static_cast<int>(neighbours_.size()); }
  std::size_t num_edges() const { return edges_.size(); }
  // Every edge once as (a, b) with a < b, sorted.
  const std::vector<std::array<int, 2>>& edges() const { return edges_; }
  // The states adjacent to v, sorted.
  const std::vector<int>& neighbours(int v) const {
    return neighbours_[static_cast<std::size_t>(v)];
  }
  // The number of connected components; component[v] names v's (0, 1, ...).
  int connected_components(std::vector<int>* component = nullptr) const;

 private:
  std::vector<std::vector<int>> neighbours_;
  std::vector<std::array<int, 2>> edges_;
};

}  // namespace fineplan
