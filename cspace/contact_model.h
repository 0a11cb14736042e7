// The basic contacts of a task and the C-surface functions that decide, at any
// configuration, what touches what (thesis 2.3.1-2.3.4; INTERFACE §2).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cspace/c_surface.h"
#include "kernel/task.h"

namespace fineplan {

enum class ContactType { VertexOnEdge = 1, EdgeOnVertex = 2 };

// `vI/OBJ.eJ` (type 1: moving vertex I on static edge J) or `eI/OBJ.vJ`
// (type 2: moving edge I on static vertex J).
struct BasicContact {
  ContactType type;
  int moving;  // vertex (type 1) or edge (type 2) of the moving part
  int object;  // static object
  int fixed;   // edge (type 1) or vertex (type 2) of that object
  std::string name;
  CForm surface;     // F: zero on the C-surface, > 0 outside (DESIGN §3)
  CForm along;       // where the contact point lies along its edge
  Rational length2;  // the closed edge is along in [0, length2]
};

// Two convex pieces, one of a static object and one of the moving part, and
// the separating-axis functions of their pair: the configuration puts their
// interiors apart iff, for some edge, every function of that edge is >= 0.
struct PiecePair {
  int object = 0, static_piece = 0, moving_piece = 0;
  // [edge of the static piece][vertex of the moving piece]: type-1 functions.
  std::vector<std::vector<CForm>> static_edges;
  // [edge of the moving piece][vertex of the static piece]: type-2 functions.
  std::vector<std::vector<CForm>> moving_edges;
};

class ContactModel {
 public:
  explicit ContactModel(Task task);

  const Task& task() const { return task_; }
  const std::vector<BasicContact>& contacts() const { return contacts_; }
  // Contact indices ordered by name (the order of every output list).
  const std::vector<int>& by_name() const { return by_name_; }
  std::optional<int> find(std::string_view name) const;

  // Convex pieces (vertex indices, counter-clockwise) of each static object
  // and of the moving part.
  const std::vector<std::vector<std::vector<int>>>& static_pieces() const { return static_pieces_; }
  const std::vector<std::vector<int>>& moving_pieces() const { return moving_pieces_; }
  const std::vector<PiecePair>& pairs() const { return pairs_; }

  // Sorts contact indices by name, in place.
  void sort_by_name(std::vector<int>& ids) const;

 private:
  Task task_;
  std::vector<BasicContact> contacts_;
  std::vector<int> by_name_, rank_of_;
  std::vector<std::vector<std::vector<int>>> static_pieces_;
  std::vector<std::vector<int>> moving_pieces_;
  std::vector<PiecePair> pairs_;
};

}  // namespace fineplan
