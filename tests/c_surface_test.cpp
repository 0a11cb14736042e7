// Each C-surface function against direct geometry (DESIGN §3): at 10^4 random
// exact configurations per fixture, the polynomial forms F, "along" and the
// gradient in (x, y, phi) equal what the rotated polygons give directly.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "cspace/classify.h"
#include "cspace/contact_model.h"
#include "io/task_yaml.h"
#include "kernel/algebraic.h"

namespace fineplan {
namespace {

namespace fs = std::filesystem;

struct V {
  Rational x, y;
};
V rot(const Rational& c, const Rational& s, const Point2& b) {
  return {c * b.x - s * b.y, s * b.x + c * b.y};
}
Rational dot(const V& a, const V& b) {
  return a.x * b.x + a.y * b.y;
}

std::vector<fs::path> fixtures() {
  std::vector<fs::path> out{fs::path(FINEPLAN_EXAMPLES) / "block_corner.yaml"};
  fs::path corpus = fs::path(FINEPLAN_TEST_DATA) / "corpus";
  if (fs::exists(corpus))
    for (const auto& e : fs::directory_iterator(corpus))
      if (e.path().extension() == ".yaml" && e.path().string().find(".expect") == std::string::npos)
        out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

class CSurface : public ::testing::TestWithParam<fs::path> {};

TEST_P(CSurface, FormsEqualDirectGeometry) {
  ContactModel model(load_task(GetParam().string()));
  const Task& task = model.task();
  std::mt19937_64 rng(0xC5u + std::hash<std::string>{}(GetParam().filename().string()));
  std::uniform_int_distribution<int> coord(-4000, 4000), num(-40, 40), den(1, 40);
  const auto& B = task.moving.vertices;
  int checked = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    Rational x(coord(rng), 10), y(coord(rng), 10);
    x.canonicalize();
    y.canonicalize();
    Orientation phi = trial % 97 == 0 ? Orientation::infinity()
                                      : Orientation::from_t(Rational(num(rng), den(rng)));
    const Rational c = phi.cos(), s = phi.sin();
    ASSERT_EQ(c * c + s * s, 1);
    // Direct: the moved vertices and the rotated edge normals.
    const BasicContact& k = model.contacts()[trial % model.contacts().size()];
    const Polygon& A = task.statics[k.object].vertices;
    const int na = static_cast<int>(A.size()), nb = static_cast<int>(B.size());
    Rational F, along, gx, gy, gphi;
    if (k.type == ContactType::VertexOnEdge) {
      V rb = rot(c, s, B[k.moving]);
      V P{x + rb.x, y + rb.y};
      const Point2 &a1 = A[k.fixed], &a2 = A[(k.fixed + 1) % na];
      V d{a2.x - a1.x, a2.y - a1.y}, nu{d.y, -d.x};
      V rel{P.x - a1.x, P.y - a1.y};
      F = dot(nu, rel);
      along = dot(d, rel);
      gx = nu.x;
      gy = nu.y;
      gphi = dot(nu, V{-rb.y, rb.x});  // d(R b)/dphi = J R b
    } else {
      V r1 = rot(c, s, B[k.moving]), r2 = rot(c, s, B[(k.moving + 1) % nb]);
      V g{r2.x - r1.x, r2.y - r1.y}, mu{g.y, -g.x};  // R g and R mu
      const Point2& a = A[k.fixed];
      V rel{a.x - x - r1.x, a.y - y - r1.y};
      F = dot(mu, rel);
      along = dot(g, rel);
      gx = -mu.x;
      gy = -mu.y;
      // d/dphi of (R mu).(a - p - R b1) = (J R mu).(a - p - R b1) - (R mu).(J R b1)
      gphi = dot(V{-mu.y, mu.x}, rel) - dot(mu, V{-r1.y, r1.x});
    }
    EXPECT_EQ(evaluate(k.surface.exact, x, y, c, s), F) << k.name;
    EXPECT_EQ(evaluate(k.along.exact, x, y, c, s), along) << k.name;
    Line<Rational> l = at_orientation(k.surface.exact, c, s);
    EXPECT_EQ(l.a, gx) << k.name;
    EXPECT_EQ(l.b, gy) << k.name;
    EXPECT_EQ(phi_derivative(k.surface.exact, c, s).at(x, y), gphi) << k.name;
    // The doubles of the form evaluate within the stated bound of
    // classify's semi-static filter, 24 u M (u = 2^-53).
    ASSERT_TRUE(k.surface.filterable) << k.name;
    const auto& a = k.surface.approx;
    const double cd = c.get_d(), sd = s.get_d(), xd = x.get_d(), yd = y.get_d();
    const double v = (a.ax[0] + cd * a.ax[1] + sd * a.ax[2]) * xd +
                     (a.ay[0] + cd * a.ay[1] + sd * a.ay[2]) * yd +
                     (a.b[0] + cd * a.b[1] + sd * a.b[2]);
    const double m =
        k.surface.mag_x * std::fabs(xd) + k.surface.mag_y * std::fabs(yd) + k.surface.mag_b;
    EXPECT_LE(abs(Rational(v) - F), Rational(24 * 0x1p-53 * m)) << k.name;
    ++checked;
  }
  EXPECT_EQ(checked, 10000);
}

// At an algebraic orientation that happens to be rational, the polynomial
// signs must give exactly what the rational evaluation gives.
TEST_P(CSurface, AlgebraicAndRationalClassificationAgree) {
  ContactModel model(load_task(GetParam().string()));
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> coord(-2000, 2000), num(-9, 9), den(1, 9);
  const auto& B = model.task().moving.vertices;
  for (int trial = 0; trial < 60; ++trial) {
    Rational t(num(rng), den(rng));
    t.canonicalize();
    Orientation phi = Orientation::from_t(t);
    // Half of the probes exactly on a C-surface, where signs are zero.
    Rational x(coord(rng), 10), y(coord(rng), 10);
    if (trial % 2 == 0) {
      const BasicContact& k = model.contacts()[trial % model.contacts().size()];
      if (k.type == ContactType::VertexOnEdge) {
        const Polygon& A = model.task().statics[k.object].vertices;
        V rb = rot(phi.cos(), phi.sin(), B[k.moving]);
        x = A[k.fixed].x - rb.x;
        y = A[k.fixed].y - rb.y;
      }
    }
    // (t - q)(t^2 + 1): its only real root is q.
    std::vector<Rational> poly{-t, 1, -t, 1};
    auto roots = AlgebraicReal::real_roots(poly);
    ASSERT_EQ(roots.size(), 1u);
    Classification a = classify<ExactPolicy>(model, x, y, phi);
    Classification b = classify_at_root(model, x, y, roots[0]);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.contacts, b.contacts);
    EXPECT_EQ(a.order, b.order);
  }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, CSurface, ::testing::ValuesIn(fixtures()), [](const auto& info) {
  std::string n = info.param.stem().string();
  for (char& ch : n)
    if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
});

}  // namespace
}  // namespace fineplan
