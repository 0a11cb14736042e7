// Slices at algebraic orientations (event slices, DESIGN §4): computed in
// Q(t*) and checked (1) against the rational slice when t* is rational (the
// same construction over an independent number type) and (2) at the
// irrational flush orientation t* = sqrt5 - 2 against classification at each
// vertex and at points inside each edge, decided in Q(t*) by the C-surface
// functions of the piece pairs (not by the slice).
#include <gtest/gtest.h>

#include <filesystem>

#include "cspace/classify.h"
#include "cspace/slice.h"
#include "io/json_output.h"
#include "io/task_yaml.h"
#include "support/fixtures.h"
#include "support/names.h"

namespace fineplan {
namespace {

ContactModel load(const std::string& name) {
  return ContactModel(load_task(testing_support::fixture_path(name).string()));
}

std::vector<std::string> names(const ContactModel& m, const std::vector<int>& ids) {
  return testing_support::contact_names(m, ids);
}

class EventSliceRational : public ::testing::TestWithParam<std::string> {};

TEST_P(EventSliceRational, EqualsTheRationalSlice) {
  ContactModel model = load(GetParam());
  for (Rational t : {Rational(0), Rational(1, 3), Rational(-2, 7), Rational(5, 4)}) {
    // (t - q)(t^2 + 2): q is its only real root, found by root isolation.
    auto roots =
        AlgebraicReal::real_roots(std::vector<Rational>{-2 * t, 2, Rational(-t), Rational(1)});
    ASSERT_EQ(roots.size(), 1u);
    auto root = std::make_shared<const AlgebraicReal>(roots[0]);
    Slice<RootPolicy> a = compute_slice_at_root(model, root);
    Slice<ExactPolicy> b = compute_slice<ExactPolicy>(model, Orientation::from_t(t));
    ASSERT_EQ(a.vertices.size(), b.vertices.size()) << GetParam() << " t=" << t;
    ASSERT_EQ(a.edges.size(), b.edges.size()) << GetParam() << " t=" << t;
    for (std::size_t i = 0; i < a.vertices.size(); ++i) {
      EXPECT_EQ(a.vertices[i].at.x.rational_value(), b.vertices[i].at.x);
      EXPECT_EQ(a.vertices[i].at.y.rational_value(), b.vertices[i].at.y);
      EXPECT_EQ(a.vertices[i].contacts, b.vertices[i].contacts);
    }
    for (std::size_t i = 0; i < a.edges.size(); ++i) {
      EXPECT_EQ(a.edges[i].from.x.rational_value(), b.edges[i].from.x);
      EXPECT_EQ(a.edges[i].to.y.rational_value(), b.edges[i].to.y);
      EXPECT_EQ(a.edges[i].contacts, b.edges[i].contacts);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, EventSliceRational,
                         ::testing::Values("block_corner", "flush_rational", "vertex_on_vertex",
                                           "two_static_objects", "u_shaped_part"));

TEST(EventSlice, IrrationalFlushCorner) {
  ContactModel model = load("flush_irrational");
  auto roots = AlgebraicReal::real_roots_in(std::vector<Integer>{-1, 4, 1}, 0, 1);
  ASSERT_EQ(roots.size(), 1u);
  auto t = std::make_shared<const AlgebraicReal>(roots[0]);
  Slice<RootPolicy> s = compute_slice_at_root(model, t);
  ASSERT_FALSE(s.vertices.empty());
  ASSERT_FALSE(s.edges.empty());

  // The corner configuration (0, 0) is a vertex with the six contacts.
  bool corner = false;
  for (const auto& v : s.vertices)
    if (v.at.x.sign() == 0 && v.at.y.sign() == 0) {
      corner = true;
      EXPECT_EQ(names(model, v.contacts),
                (std::vector<std::string>{"e0/vee.v3", "e3/vee.v3", "v0/vee.e2", "v0/vee.e3",
                                          "v1/vee.e2", "v3/vee.e3"}));
    }
  EXPECT_TRUE(corner);

  // Every vertex and every edge (at 1/3 and 2/3 of it) is a contact
  // configuration with exactly the listed contact set.
  for (const auto& v : s.vertices) {
    Classification c = classify_at_root(model, v.at.x, v.at.y, t);
    EXPECT_EQ(c.kind, ConfigClass::Contact);
    EXPECT_EQ(c.contacts, v.contacts);
  }
  int flush_edges = 0;
  for (const auto& e : s.edges) {
    for (int k : {1, 2}) {
      RootNumber x = e.from.x + (e.to.x - e.from.x) * Rational(k, 3);
      RootNumber y = e.from.y + (e.to.y - e.from.y) * Rational(k, 3);
      Classification c = classify_at_root(model, x, y, t);
      EXPECT_EQ(c.kind, ConfigClass::Contact);
      EXPECT_EQ(c.contacts, e.contacts);
    }
    if (e.contacts.size() >= 2) ++flush_edges;
  }
  // Flush on the floor and flush on the wall: edges with two contacts exist
  // only at this orientation (the square's edges are parallel to the walls).
  EXPECT_GE(flush_edges, 2);
  // JSON: the orientation is the root in the {poly, interval} form.
  auto j = slice_json(model, s);
  EXPECT_TRUE(j["orientation"]["t"].is_object());
  EXPECT_EQ(j["orientation"]["deg"].get<std::string>().substr(0, 12), "26.565051177");
}

}  // namespace
}  // namespace fineplan
