#include "states/contiguity.h"

#include <algorithm>
#include <cstddef>

namespace fineplan {

std::vector<Contiguity> possible_contiguity(const StateModel& states) {
  const PrimaryStates& ps = states.topology().states;
  const std::vector<ObservableState>& all = states.states();
  // Contact sets sorted by id for the inclusion test (a state's contacts are
  // ordered by name).
  std::vector<std::vector<int>> sets;
  for (const ObservableState& s : all) {
    std::vector<int> c = s.contacts;
    std::sort(c.begin(), c.end());
    sets.push_back(std::move(c));
  }
  auto pieces_meet = [&](const ObservableState& a, const ObservableState& b) {
    for (const ReactionPiece& p : a.reaction)
      for (const ReactionPiece& q : b.reaction)
        if (ranges_overlap(p.piece.range, q.piece.range)) return true;
    return false;
  };
  std::vector<Contiguity> out;
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = 0; j < all.size(); ++j) {
      if (sets[i].size() >= sets[j].size() ||
          !std::includes(sets[j].begin(), sets[j].end(), sets[i].begin(), sets[i].end()))
        continue;
      if (!pieces_meet(all[i], all[j])) continue;
      const auto& nb = ps.graph.neighbours(static_cast<int>(i));
      out.push_back({static_cast<int>(i), static_cast<int>(j),
                     std::find(nb.begin(), nb.end(), static_cast<int>(j)) != nb.end()});
    }
  return out;
}

}  // namespace fineplan
