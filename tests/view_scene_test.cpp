// The viewer's scene (io/view_scene.h) against direct geometry:
//   - every slice the orientation slider shows is the slice that
//     compute_slice builds at the same rational orientation (a different
//     construction: the line arrangement at one t, not the cells' C-edge
//     curves), edge for edge, with the same contacts;
//   - every vertex of every surface lies on a C-surface of its state's
//     contacts (the point satisfies one of their line equations at its
//     orientation, up to the display rounding);
//   - the nominal goal configuration lies inside the goal state's DR and DC
//     drawn at phi = 0 (the real configurations include the nominal one);
//   - the scene draws every primary state and writes a page with no mark left.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "cspace/c_edge_curve.h"
#include "cspace/slice.h"
#include "cspace/topology.h"
#include "io/task_yaml.h"
#include "io/view_html.h"
#include "io/view_scene.h"
#include "uncertainty/envelope.h"

namespace fineplan {
namespace {

struct Fixture {
  ContactModel model{parse_task(default_task_text(), "default")};
  Topology topo = topology(model);
  Envelopes cu = envelopes(model, topo, Variant::CU, default_envelope_slack(model.task()));
  Envelopes cur = envelopes(model, topo, Variant::CUr, default_envelope_slack(model.task()));
  nlohmann::json scene;
  Fixture() {
    ViewOptions o;
    o.focus_state = goal_state_or_none(model, topo);
    o.cu = &cu;
    o.cur = &cur;
    scene = view_scene(model, topo, o);
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

Rational t_of(double phi_deg) {
  return Rational(std::tan(phi_deg * std::numbers::pi / 360));
}

TEST(ViewScene, SliderSlicesAreTheSlicesOfComputeSlice) {
  const Fixture& f = fixture();
  const auto& slices = f.scene["slices"];
  ASSERT_EQ(slices.size(), 121U);  // -60 to 60 degrees by 1
  std::size_t edges = 0;
  for (const auto& sl : slices) {
    const double phi = sl["at_deg"].get<double>();  // off an event: a cell's slice
    const Slice<ExactPolicy> direct =
        compute_slice<ExactPolicy>(f.model, Orientation::from_t(t_of(phi)));
    ASSERT_EQ(sl["segments"].size(), direct.edges.size()) << "phi " << phi;
    for (const auto& seg : sl["segments"]) {
      const double x1 = seg[0], y1 = seg[1], x2 = seg[2], y2 = seg[3];
      const int s = seg[4];
      const auto& contacts = f.topo.states.states[static_cast<std::size_t>(s)].contacts;
      bool found = false;
      for (const auto& e : direct.edges) {
        const double ax = e.from.x.get_d(), ay = e.from.y.get_d(), bx = e.to.x.get_d(),
                     by = e.to.y.get_d();
        const bool same =
            (std::hypot(ax - x1, ay - y1) < 1e-5 && std::hypot(bx - x2, by - y2) < 1e-5) ||
            (std::hypot(ax - x2, ay - y2) < 1e-5 && std::hypot(bx - x1, by - y1) < 1e-5);
        if (same && e.contacts == contacts) found = true;
      }
      EXPECT_TRUE(found) << "phi " << phi << ": (" << x1 << ", " << y1 << ") - (" << x2 << ", "
                         << y2 << ") of s" << s;
      ++edges;
    }
  }
  EXPECT_GT(edges, 121U);
}

TEST(ViewScene, SurfaceVerticesLieOnTheirStatesCSurfaces) {
  const Fixture& f = fixture();
  const double rho = f.scene["rho"];
  long checked = 0;
  for (const auto& surface : f.scene["surfaces"]) {
    const int s = surface["state"];
    const auto& contacts = f.topo.states.states[static_cast<std::size_t>(s)].contacts;
    const auto& pos = surface["positions"];
    for (std::size_t i = 0; i + 2 < pos.size(); i += 3 * 7) {  // every 7th vertex
      const double x = pos[i], y = pos[i + 1], q = pos[i + 2];
      const double t = std::tan(q / rho / 2);
      double best = 1e300;
      for (int h : contacts) {
        const LinePolys l = line_polys(f.model.contacts()[static_cast<std::size_t>(h)]);
        const Rational rt(t);
        const double a = qpoly::eval(l.a, rt).get_d(), b = qpoly::eval(l.b, rt).get_d(),
                     c = qpoly::eval(l.c, rt).get_d();
        best = std::min(best, std::fabs(a * x + b * y + c) / std::hypot(a, b));
      }
      // The display rounds q to 1e-6 mm, x and y to 1e-6 mm: within 1e-4 mm.
      EXPECT_LT(best, 1e-4) << "s" << s << " at (" << x << ", " << y << ", " << q << ")";
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

// Winding number of a flat [x0, y0, ...] loop around (px, py).
int winding(const nlohmann::json& loop, double px, double py) {
  int w = 0;
  const std::size_t n = loop.size() / 2;
  for (std::size_t i = 0; i < n; ++i) {
    const double ax = loop[2 * i], ay = loop[2 * i + 1];
    const double bx = loop[2 * ((i + 1) % n)], by = loop[2 * ((i + 1) % n) + 1];
    const double cross = (bx - ax) * (py - ay) - (px - ax) * (by - ay);
    if (ay <= py && by > py && cross > 0) ++w;
    if (ay > py && by <= py && cross < 0) --w;
  }
  return w;
}

TEST(ViewScene, TheGoalLiesInsideItsStatesDrAndDcAtZero) {
  const Fixture& f = fixture();
  const auto& focus = f.scene["focus"];
  ASSERT_FALSE(focus.is_null());
  const auto& goal = *f.model.task().goal->configuration;
  const double gx = goal.x.get_d(), gy = goal.y.get_d();
  for (const char* which : {"dr", "dc"}) {
    bool at_zero = false;
    for (const auto& cut : focus[which]) {
      if (std::fabs(cut["phi_deg"].get<double>()) > 1e-12) continue;
      at_zero = true;
      int w = 0;
      for (const auto& loop : cut["loops"]) w += std::abs(winding(loop, gx, gy));
      EXPECT_GT(w, 0) << which << " at phi = 0 misses the goal";
    }
    EXPECT_TRUE(at_zero) << which;
  }
}

TEST(ViewScene, EveryStateIsDrawnAndThePageIsWhole) {
  const Fixture& f = fixture();
  std::set<int> drawn;
  for (const char* part : {"surfaces", "curves", "points", "event_segments"})
    for (const auto& e : f.scene[part]) drawn.insert(e["state"].get<int>());
  EXPECT_EQ(drawn.size(), f.topo.states.states.size());
  std::string page;
  try {
    page = view_html(f.scene, viewer_assets(three_directory()));
  } catch (const ViewerAssetsMissing& e) {
    FAIL() << e.what();
  }
  EXPECT_EQ(page.find("/*FINEPLAN_"), std::string::npos);
  EXPECT_NE(page.find("OrbitControls"), std::string::npos);
  // No script element is closed early by the inlined text.
  std::size_t scripts = 0;
  for (std::size_t at = page.find("</script>"); at != std::string::npos;
       at = page.find("</script>", at + 1))
    ++scripts;
  EXPECT_EQ(scripts, 5U);
  EXPECT_THROW((void)viewer_assets("/nonexistent"), ViewerAssetsMissing);
}

}  // namespace
}  // namespace fineplan
