#include "cspace/contact_model.h"

#include <algorithm>
#include <numeric>

#include "cspace/convex_pieces.h"

namespace fineplan {
namespace {

Rational length2(const Point2& a, const Point2& b) {
  Rational dx = b.x - a.x, dy = b.y - a.y;
  return dx * dx + dy * dy;
}

}  // namespace

ContactModel::ContactModel(Task task) : task_(std::move(task)) {
  const Polygon& B = task_.moving.vertices;
  const int nb = static_cast<int>(B.size());
  for (int o = 0; o < static_cast<int>(task_.statics.size()); ++o) {
    const StaticObject& obj = task_.statics[o];
    const Polygon& A = obj.vertices;
    const int na = static_cast<int>(A.size());
    // Type 1: every moving vertex against every static edge.
    for (int i = 0; i < nb; ++i) {
      for (int j = 0; j < na; ++j) {
        const Point2 &a1 = A[j], &a2 = A[(j + 1) % na];
        contacts_.push_back({ContactType::VertexOnEdge, i, o, j,
                             "v" + std::to_string(i) + "/" + obj.name + ".e" + std::to_string(j),
                             CForm::from_exact(type1_surface(B[i], a1, a2)),
                             CForm::from_exact(type1_along(B[i], a1, a2)), length2(a1, a2)});
      }
    }
    // Type 2: every moving edge against every static vertex.
    for (int i = 0; i < nb; ++i) {
      const Point2 &b1 = B[i], &b2 = B[(i + 1) % nb];
      for (int j = 0; j < na; ++j) {
        contacts_.push_back({ContactType::EdgeOnVertex, i, o, j,
                             "e" + std::to_string(i) + "/" + obj.name + ".v" + std::to_string(j),
                             CForm::from_exact(type2_surface(b1, b2, A[j])),
                             CForm::from_exact(type2_along(b1, b2, A[j])), length2(b1, b2)});
      }
    }
  }
  by_name_.resize(contacts_.size());
  std::iota(by_name_.begin(), by_name_.end(), 0);
  std::sort(by_name_.begin(), by_name_.end(),
            [&](int a, int b) { return contacts_[a].name < contacts_[b].name; });
  rank_of_.resize(contacts_.size());
  for (int r = 0; r < static_cast<int>(by_name_.size()); ++r) rank_of_[by_name_[r]] = r;

  // Convex pieces and the separating-axis functions of every piece pair.
  moving_pieces_ = convex_pieces(B);
  for (int o = 0; o < static_cast<int>(task_.statics.size()); ++o) {
    const Polygon& A = task_.statics[o].vertices;
    static_pieces_.push_back(convex_pieces(A));
    for (int k = 0; k < static_cast<int>(static_pieces_[o].size()); ++k) {
      const std::vector<int>& P = static_pieces_[o][k];
      for (int l = 0; l < static_cast<int>(moving_pieces_.size()); ++l) {
        const std::vector<int>& Q = moving_pieces_[l];
        PiecePair pair;
        pair.object = o;
        pair.static_piece = k;
        pair.moving_piece = l;
        for (std::size_t e = 0; e < P.size(); ++e) {
          const Point2 &a1 = A[P[e]], &a2 = A[P[(e + 1) % P.size()]];
          std::vector<CForm> forms;
          for (int q : Q) forms.push_back(CForm::from_exact(type1_surface(B[q], a1, a2)));
          pair.static_edges.push_back(std::move(forms));
        }
        for (std::size_t e = 0; e < Q.size(); ++e) {
          const Point2 &b1 = B[Q[e]], &b2 = B[Q[(e + 1) % Q.size()]];
          std::vector<CForm> forms;
          for (int p : P) forms.push_back(CForm::from_exact(type2_surface(b1, b2, A[p])));
          pair.moving_edges.push_back(std::move(forms));
        }
        pairs_.push_back(std::move(pair));
      }
    }
  }
}

std::optional<int> ContactModel::find(std::string_view name) const {
  auto it = std::lower_bound(by_name_.begin(), by_name_.end(), name,
                             [&](int id, std::string_view n) { return contacts_[id].name < n; });
  if (it != by_name_.end() && contacts_[*it].name == name) return *it;
  return std::nullopt;
}

void ContactModel::sort_by_name(std::vector<int>& ids) const {
  std::sort(ids.begin(), ids.end(), [&](int a, int b) { return rank_of_[a] < rank_of_[b]; });
}

}  // namespace fineplan
