#include "planner/maximal_cliques.h"

#include <algorithm>
#include <cstddef>
#include <functional>

namespace fineplan {

std::vector<std::vector<int>> maximal_cliques(const std::vector<std::vector<char>>& adj,
                                              const std::vector<int>& vertices) {
  auto edge = [&](int u, int v) {
    return u != v && adj[static_cast<std::size_t>(u)][static_cast<std::size_t>(v)] != 0;
  };
  std::vector<std::vector<int>> out;
  std::vector<int> r;
  std::function<void(std::vector<int>, std::vector<int>)> extend = [&](std::vector<int> p,
                                                                       std::vector<int> x) {
    if (p.empty() && x.empty()) {
      std::vector<int> c = r;
      std::sort(c.begin(), c.end());
      out.push_back(std::move(c));
      return;
    }
    int pivot = -1;
    long most = -1;
    for (const std::vector<int>* set : {&p, &x})
      for (int u : *set) {
        const long k = std::count_if(p.begin(), p.end(), [&](int v) { return edge(u, v); });
        if (k > most) {
          most = k;
          pivot = u;
        }
      }
    std::vector<int> todo;
    for (int v : p)
      if (pivot < 0 || !edge(pivot, v)) todo.push_back(v);
    for (int v : todo) {
      std::vector<int> p2, x2;
      for (int u : p)
        if (edge(v, u)) p2.push_back(u);
      for (int u : x)
        if (edge(v, u)) x2.push_back(u);
      r.push_back(v);
      extend(std::move(p2), std::move(x2));
      r.pop_back();
      p.erase(std::find(p.begin(), p.end(), v));
      x.push_back(v);
    }
  };
  if (!vertices.empty()) extend(vertices, {});
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace fineplan
