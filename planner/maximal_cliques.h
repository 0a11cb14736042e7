// The maximal cliques of an undirected graph (Bron-Kerbosch with a pivot of
// most neighbours among the candidates; Tomita, Tanaka, Takahashi 2006).
// The plan's nodes are maximal cliques of a confusability graph: of primary
// states (planner/plan.h) or of observation items (planner/
// observation_items.h).
#pragma once

#include <vector>

namespace fineplan {

// The maximal cliques of the graph `adj` (n x n, symmetric, adj[i][i]
// ignored) restricted to `vertices`, each ascending, in lexicographic order.
std::vector<std::vector<int>> maximal_cliques(const std::vector<std::vector<char>>& adj,
                                              const std::vector<int>& vertices);

}  // namespace fineplan
