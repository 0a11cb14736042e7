#include "cspace/gnom.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>

#include <algorithm>
#include <stdexcept>

namespace fineplan {

void GNom::add_edge(int a, int b) {
  if (a == b || a < 0 || b < 0 || a >= num_vertices() || b >= num_vertices())
    throw std::logic_error("GNom::add_edge: not an edge between two states");
  const std::array<int, 2> e{std::min(a, b), std::max(a, b)};
  auto at = std::lower_bound(edges_.begin(), edges_.end(), e);
  if (at != edges_.end() && *at == e) return;
  edges_.insert(at, e);
  for (auto [u, v] : {std::pair{a, b}, std::pair{b, a}}) {
    auto& n = neighbours_[static_cast<std::size_t>(u)];
    n.insert(std::lower_bound(n.begin(), n.end(), v), v);
  }
}

int GNom::connected_components(std::vector<int>* component) const {
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
  Graph g(neighbours_.size());
  for (auto [a, b] : edges_) boost::add_edge(a, b, g);
  std::vector<int> c(neighbours_.size());
  const int n = c.empty() ? 0 : boost::connected_components(g, c.data());
  if (component) *component = std::move(c);
  return n;
}

}  // namespace fineplan
