// The only translation unit that instantiates CGAL's Partition_2.
#include "cspace/convex_pieces.h"

#include <CGAL/Partition_traits_2.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/gmpxx.h>
#include <CGAL/partition_2.h>

#include <list>
#include <map>
#include <stdexcept>

namespace fineplan {
namespace {

using K = CGAL::Simple_cartesian<mpq_class>;
using Traits = CGAL::Partition_traits_2<K>;

int turn(const Point2& a, const Point2& b, const Point2& c) {
  return sgn((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

}  // namespace

std::vector<std::vector<int>> convex_pieces(const Polygon& polygon) {
  const int n = static_cast<int>(polygon.size());
  // Corners: the vertices that are not straight.
  std::vector<int> corners;
  bool convex = true;
  for (int i = 0; i < n; ++i) {
    int t = turn(polygon[(i + n - 1) % n], polygon[i], polygon[(i + 1) % n]);
    if (t != 0) corners.push_back(i);
    if (t < 0) convex = false;
  }
  if (convex) {
    std::vector<int> all(n);
    for (int i = 0; i < n; ++i) all[i] = i;
    return {all};
  }
  std::map<std::pair<mpq_class, mpq_class>, int> index_of;
  Traits::Polygon_2 simplified;
  for (int i : corners) {
    simplified.push_back(K::Point_2(polygon[i].x, polygon[i].y));
    index_of[{polygon[i].x, polygon[i].y}] = i;
  }
  std::list<Traits::Polygon_2> parts;
  CGAL::approx_convex_partition_2(simplified.vertices_begin(), simplified.vertices_end(),
                                  std::back_inserter(parts), Traits());
  std::vector<std::vector<int>> pieces;
  for (const auto& part : parts) {
    std::vector<int> ids;
    for (auto v = part.vertices_begin(); v != part.vertices_end(); ++v) {
      auto it = index_of.find({v->x(), v->y()});
      if (it == index_of.end())
        throw std::logic_error("convex_pieces: partition made a new vertex");
      ids.push_back(it->second);
    }
    // Put back the straight vertices along piece edges that are polygon
    // edges (a run i -> j of the original boundary between two corners).
    std::vector<int> full;
    const int m = static_cast<int>(ids.size());
    for (int k = 0; k < m; ++k) {
      int i = ids[k], j = ids[(k + 1) % m];
      full.push_back(i);
      // Is i -> j a boundary run? Walk forward from i over straight vertices.
      std::vector<int> run;
      int s = (i + 1) % n;
      while (s != j && turn(polygon[(s + n - 1) % n], polygon[s], polygon[(s + 1) % n]) == 0) {
        run.push_back(s);
        s = (s + 1) % n;
      }
      if (s == j) full.insert(full.end(), run.begin(), run.end());
    }
    pieces.push_back(std::move(full));
  }
  return pieces;
}

}  // namespace fineplan
