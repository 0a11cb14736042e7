// Complementary states (states/complementary.h, thesis Def 5.2, STATES.md S2,
// A12, A30), checked without the enumeration:
// * in deviated worlds (tests/support/deviated_world.h: a drawn deviation,
//   the deviated task with the nominal numbering, its topology), every contact
//   set of a primary state of the deviated topology is the contact set of a
//   nominal primary state or a complementary candidate: zero misses;
// * every candidate is no primary contact set, has at most three constraints
//   (1 to 3 contacts, or a vertex-on-vertex group of four and at most one
//   more, found here from the contacts' names), is a
//   clique (each pair of its contacts is a nominal pair or a candidate
//   itself), and its witness is in every contact's CUr (envelope_contains,
//   recomputed here from envelopes()) at an orientation of one of its pieces,
//   and in every contact's cell region (cell_region) of its cell;
// * StateModel::estimate lists a candidate at its witness, without a force
//   and with a significant one along its DGr.
// The small fixtures with the tolerances of deviated_world.h; under the
// sanitizers block_corner only.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstddef>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cspace/contact_model.h"
#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "kernel/task_validate.h"
#include "states/complementary.h"
#include "states/observation.h"
#include "tests/support/deviated_world.h"
#include "tests/support/fixtures.h"
#include "tests/support/names.h"
#include "tests/support/sanitized.h"
#include "uncertainty/cell_region.h"
#include "uncertainty/envelope.h"

namespace fineplan {
namespace {

using testing_support::deviated_task;
using testing_support::Deviation;
using testing_support::deviation_bounds;
using testing_support::deviation_string;
using testing_support::DeviationBounds;
using testing_support::draw_deviation;
using testing_support::Fixture;
using testing_support::ParamName;
using testing_support::Sampler;

#ifdef FINEPLAN_SANITIZED
constexpr int kWorlds = 1;
#else
constexpr int kWorlds = 5;
#endif

unsigned long seed_of(const std::string& name, unsigned long salt) {
  unsigned long h = 20261221 + salt;
  for (char ch : name) h = h * 31 + static_cast<unsigned char>(ch);
  return h;
}

std::vector<int> sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// At most three constraints (STATES.md A30): 1 to 3 basic contacts, or the
// four of one part vertex on one static vertex (two constraints), alone or
// with one more. The groups are found here from the contacts' names.
bool generic(const ContactModel& model, const std::vector<int>& set) {
  if (set.size() <= 3) return true;
  if (set.size() > 5) return false;
  // Names vI/OBJ.eJ (vertex I, edge J) and eI/OBJ.vJ (edge I, vertex J).
  const Task& task = model.task();
  std::map<std::string, int> sizes;
  for (const StaticObject& o : task.statics) sizes[o.name] = static_cast<int>(o.vertices.size());
  const int nb = static_cast<int>(task.moving.vertices.size());
  std::map<std::string, int> members;  // "i/obj/j" -> contacts of the group in set
  for (int h : set) {
    const std::string& name = model.contacts()[static_cast<std::size_t>(h)].name;
    const std::size_t slash = name.find('/'), dot = name.rfind('.');
    const int i = std::stoi(name.substr(1, slash - 1)), j = std::stoi(name.substr(dot + 2));
    const std::string obj = name.substr(slash + 1, dot - slash - 1);
    const int na = sizes.at(obj);
    auto add = [&](int vi, int vj) {
      ++members[std::to_string(vi) + "/" + obj + "/" + std::to_string(vj)];
    };
    if (name[0] == 'v') {  // vertex i on edge j: the static vertices j and j + 1
      add(i, j);
      add(i, (j + 1) % na);
    } else {  // edge i on vertex j: the part vertices i and i + 1
      add(i, j);
      add((i + 1) % nb, j);
    }
  }
  for (const auto& [key, n] : members)
    if (n == 4) return true;
  return false;
}

struct World {
  Task task;
  ContactModel model;
  Topology topo;
  Envelopes cur;
  ComplementaryStates comp;
  double seconds = 0;
  explicit World(const Fixture& f)
      : task(testing_support::with_tolerances(load_task(f.task.string()))),
        model(task),
        topo(topology(model)),
        cur(envelopes(model, topo, Variant::CUr, default_envelope_slack(model.task()))) {
    const auto t0 = std::chrono::steady_clock::now();
    comp = complementary_states(model, topo, cur, static_cast<int>(topo.states.states.size()));
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
};

const World& world(const Fixture& f) {
  static std::map<std::string, std::unique_ptr<World>> cache;
  auto& w = cache[f.name];
  if (!w) w = std::make_unique<World>(f);
  return *w;
}

class Complementary : public ::testing::TestWithParam<Fixture> {};

TEST_P(Complementary, CandidatesAreCliquesWithCertifiedWitnesses) {
  const World& w = world(GetParam());
  std::set<std::vector<int>> primary, candidates;
  std::set<std::vector<int>> nominal_pairs;
  for (const PrimaryState& s : w.topo.states.states) {
    const std::vector<int> c = sorted(s.contacts);
    primary.insert(c);
    for (std::size_t p = 0; p < c.size(); ++p)
      for (std::size_t q = p + 1; q < c.size(); ++q) nominal_pairs.insert({c[p], c[q]});
  }
  for (const ComplementaryState& s : w.comp.states) candidates.insert(sorted(s.contacts));
  EXPECT_EQ(candidates.size(), w.comp.states.size()) << "a contact set listed twice";
  int id = static_cast<int>(w.topo.states.states.size());
  long witnessed = 0, by_size[5] = {};
  std::map<std::array<int, 2>, CellRegion> regions;  // [contact, cell]
  for (const ComplementaryState& s : w.comp.states) {
    const std::vector<int> c = sorted(s.contacts);
    const std::string names =
        testing::PrintToString(testing_support::contact_names(w.model, s.contacts));
    EXPECT_EQ(s.id, id++);
    ASSERT_GE(c.size(), 1u);
    ASSERT_LE(c.size(), 5u);
    EXPECT_TRUE(generic(w.model, c)) << names << ": more than three constraints";
    ++by_size[std::min<std::size_t>(c.size(), 4)];
    EXPECT_FALSE(primary.count(c)) << names;
    EXPECT_FALSE(s.pieces.empty()) << names;
    EXPECT_EQ(s.pieces.size(), s.touching.size());
    EXPECT_GE(s.dim, 0);
    EXPECT_LE(s.dim, 2);
    for (std::size_t p = 0; p < c.size(); ++p)
      for (std::size_t q = p + 1; q < c.size(); ++q) {
        const std::vector<int> pair{c[p], c[q]};
        EXPECT_TRUE(nominal_pairs.count(pair) || candidates.count(pair))
            << names << ": not a clique of the co-occurrence graph";
      }
    if (!s.witness) continue;
    ++witnessed;
    const ComplementaryWitness& x = *s.witness;
    for (int h : c)
      EXPECT_TRUE(
          envelope_contains(w.model, w.cur.contacts[static_cast<std::size_t>(h)], x.x, x.y, x.phi))
          << names << ": the witness is outside CUr of "
          << w.model.contacts()[static_cast<std::size_t>(h)].name;
    // The witness's cell region of every contact holds it (the region is a
    // superset of the union of the cuts over the cell).
    for (int h : c) {
      const ContactEnvelope& env = w.cur.contacts[static_cast<std::size_t>(h)];
      const auto e = std::find_if(env.cells.begin(), env.cells.end(), [&](const EnvelopeCell& ec) {
        return ec.topology_cell == x.cell;
      });
      ASSERT_TRUE(e != env.cells.end()) << names << ": no envelope cell on the witness's cell";
      const std::array<int, 2> key{h, x.cell};
      auto r = regions.find(key);
      if (r == regions.end())
        r = regions.emplace(key, cell_region(w.model, env, *e, w.cur.requested_slack)).first;
      EXPECT_TRUE(r->second.contains({x.x, x.y}))
          << names << ": the witness is outside the cell region of " << env.name;
    }
    bool on_piece = false;
    for (const StatePiece& p : s.pieces)
      on_piece = on_piece || (p.cell == x.cell && turn_in(p.range, Turn::of(x.phi)));
    EXPECT_TRUE(on_piece) << names << ": the witness's orientation is on no piece";
    EXPECT_GE(s.order, 1);
    EXPECT_LE(s.order, std::min<int>(3, static_cast<int>(c.size())));
  }
  const ComplementaryStats& st = w.comp.stats;
  RecordProperty("candidates", static_cast<int>(w.comp.states.size()));
  RecordProperty("witnessed", static_cast<int>(witnessed));
  std::cout << "[ complem. ] " << GetParam().name << ": " << w.topo.states.states.size()
            << " primary states (" << st.primary_sets << " contact sets), " << st.contacts
            << " contacts with CUr, " << st.edges << " co-occurrence edges; sets tested "
            << st.cliques[1] << " / " << st.cliques[2] << " / " << st.cliques[3]
            << ", vertex groups " << st.vertex_groups << " (+1: " << st.vertex_group_sets << ")"
            << "; candidates " << w.comp.states.size() << " (" << by_size[1] << " / " << by_size[2]
            << " / " << by_size[3] << " / " << by_size[4] << " of 1, 2, 3, 4-5 contacts), "
            << witnessed << " witnessed; cells " << st.cells_tested << " / " << st.cells_after_bbox
            << " / " << st.cells_nonempty << ", " << st.regions << " regions; " << w.seconds
            << " s (sets " << st.seconds_sets << " s, witnesses " << st.seconds_witnesses
            << " s)\n";
}

TEST_P(Complementary, DeviatedContactSetsArePrimaryOrCandidates) {
  const Fixture& f = GetParam();
  const World& w = world(f);
  std::set<std::vector<int>> nominal, known;  // known: the candidates
  for (const PrimaryState& s : w.topo.states.states) nominal.insert(sorted(s.contacts));
  for (const ComplementaryState& s : w.comp.states) known.insert(sorted(s.contacts));
  const DeviationBounds b = deviation_bounds(w.task);
  Sampler s(seed_of(f.name, 1));
  long draws = 0, worlds = 0, states = 0, hits_primary = 0, hits_candidate = 0, misses = 0,
       misses_nongeneric = 0, grasp_on_bound = 0, offsets = 0, offsets_on_bound = 0;
  std::set<std::vector<int>> candidates_seen;
  const auto t0 = std::chrono::steady_clock::now();
  // Fewer worlds where the deviated topologies keep the nominal contact sets
  // (convex squares, flush faces: no candidate is ever hit there).
  const int n_worlds =
      (f.name == "flush_rational" || f.name == "vertex_on_vertex") ? std::min(kWorlds, 2) : kWorlds;
  for (int attempt = 0; worlds < n_worlds && attempt < 20 * n_worlds; ++attempt) {
    const Deviation d = draw_deviation(w.task, b, s, s.chance(2) ? 0 : (s.chance(2) ? 1 : -1));
    ++draws;
    const Task real = deviated_task(w.task, d);
    try {
      validate(real, SourceMap{});
    } catch (const TaskError&) {
      continue;  // e.g. deviated static objects that overlap
    }
    ++worlds;
    if (d.grasp_turn != 0) ++grasp_on_bound;
    for (std::size_t o = 0; o < d.static_offsets.size(); ++o)
      for (const Point2& v : d.static_offsets[o]) {
        ++offsets;
        if (v.x * v.x + v.y * v.y == b.eps_a[o] * b.eps_a[o]) ++offsets_on_bound;
      }
    for (const Point2& v : d.moving_offsets) {
      ++offsets;
      if (v.x * v.x + v.y * v.y == b.eps_v * b.eps_v) ++offsets_on_bound;
    }
    const ContactModel model(real);
    const Topology topo = topology(model);
    for (const PrimaryState& ps : topo.states.states) {
      ++states;
      const std::vector<int> c = sorted(ps.contacts);
      if (nominal.count(c)) {
        ++hits_primary;
        continue;
      }
      if (known.count(c)) {
        ++hits_candidate;
        candidates_seen.insert(c);
        continue;
      }
      ++misses;
      if (!generic(w.model, c)) ++misses_nongeneric;
      ADD_FAILURE() << f.name << ": the deviated state "
                    << testing::PrintToString(testing_support::contact_names(model, ps.contacts))
                    << " (dim " << ps.dim << ") is neither primary nor a candidate\n"
                    << deviation_string(w.task, d);
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(misses, 0);
  EXPECT_GT(worlds, 0);
  RecordProperty("draws", static_cast<int>(draws));
  RecordProperty("worlds", static_cast<int>(worlds));
  RecordProperty("deviated_states", static_cast<int>(states));
  RecordProperty("hits_primary", static_cast<int>(hits_primary));
  RecordProperty("hits_candidate", static_cast<int>(hits_candidate));
  RecordProperty("misses", static_cast<int>(misses));
  RecordProperty("grasp_on_bound", static_cast<int>(grasp_on_bound));
  RecordProperty("offsets_on_bound", static_cast<int>(offsets_on_bound));
  std::cout << "[ deviated ] " << f.name << ": " << draws << " draws, " << worlds
            << " valid worlds (grasp rotation on the bound in " << grasp_on_bound << ", offsets on "
            << "the bound " << offsets_on_bound << " / " << offsets << "), " << states
            << " deviated primary states: " << hits_primary << " nominal sets, " << hits_candidate
            << " candidates (" << candidates_seen.size() << " distinct of " << known.size() << "), "
            << misses << " misses (" << misses_nongeneric << " not generic); " << seconds << " s\n";
}

// StateModel::estimate with the candidates added (add_complementary): at a
// candidate's witness (in D(CB) = ∩ CUr, so in DC = ∩ CU) the state is a
// candidate without a significant force (a light contact), and with a
// significant force along a generator of its DGr on the witness's piece.
TEST_P(Complementary, EstimateListsCandidatesAtTheirWitnesses) {
  // Two fixtures (the StateModel's reaction cones of several thousand
  // candidates take seconds on the others).
  if (GetParam().name != "block_corner" && GetParam().name != "flush_rational")
    GTEST_SKIP() << "the estimator is checked on block_corner and flush_rational";
  const World& w = world(GetParam());
  StateModel states(w.model, w.topo);
  states.add_complementary(w.comp);
  ASSERT_EQ(states.complementary().size(), w.comp.states.size());
  long light = 0, forced = 0, checked = 0;
  for (const ComplementaryState& s : w.comp.states) {
    if (!s.witness || checked >= 100) continue;
    ++checked;
    const ComplementaryWitness& x = *s.witness;
    const std::string names =
        testing::PrintToString(testing_support::contact_names(w.model, s.contacts));
    EXPECT_TRUE(states.state(s.id).complementary);
    EXPECT_TRUE(states.config_observable(s.id, x.x, x.y, x.phi)) << names;
    auto listed = [&](const Vec3& g) {
      const auto e = states.estimate(x.x, x.y, x.phi, g);
      return std::find(e.candidates.begin(), e.candidates.end(), s.id) != e.candidates.end();
    };
    if (box_inside_threshold(w.task)) {
      ++light;
      EXPECT_TRUE(listed(Vec3{0, 0, 0})) << names << ": not listed without a force";
    }
    const ObservableState& o = states.state(s.id);
    for (std::size_t i = 0; i < o.reaction.size(); ++i) {
      if (o.reaction[i].piece.cell != x.cell || o.reaction[i].cone.is_zero() ||
          o.reaction[i].cone.is_whole_space())
        continue;
      Vec3 g = o.reaction[i].cone.generators().front();
      while (!significant(w.task, g))
        for (Rational& c : g) c *= 2;
      ++forced;
      EXPECT_TRUE(listed(g)) << names << ": not listed with the force " << to_string(g);
      break;
    }
  }
  RecordProperty("estimates_light", static_cast<int>(light));
  RecordProperty("estimates_forced", static_cast<int>(forced));
  std::cout << "[ estimate ] " << GetParam().name << ": " << checked << " witnessed candidates, "
            << light << " estimates without a force, " << forced << " with one\n";
}

std::vector<Fixture> small_fixtures() {
  std::vector<Fixture> out;
  for (const Fixture& f : testing_support::split_long(testing_support::fixtures(), false))
    if (f.name == "block_corner" || f.name == "flush_rational" || f.name == "phi_180" ||
        f.name == "vertex_on_vertex")
      out.push_back(f);
#ifdef FINEPLAN_SANITIZED
  std::erase_if(out, [](const Fixture& f) { return f.name != "block_corner"; });
#endif
  return out;
}
INSTANTIATE_TEST_SUITE_P(Corpus, Complementary, ::testing::ValuesIn(small_fixtures()), ParamName());

}  // namespace
}  // namespace fineplan
