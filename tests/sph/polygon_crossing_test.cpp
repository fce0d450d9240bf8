// first_self_crossing (sph/setup/polygon_geometry.hpp) against a brute-force oracle: every pair of
// non-neighbouring edges tested with an independent parametric intersection, on random polygons
// large enough to take the grid path; and the cases that need care: a bow tie, a vertex touching an
// edge, a fold back, a closed ring's last edge.
#include "sph/setup/polygon_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace coflume::sph {
namespace {

// Independent oracle: closed segments [a,b] and [c,d] share a point, by solving a + t r = c + u q in
// long double (and, for parallel ones, by overlap of their projections).
bool oracle_meet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const long double rx = b.x() - a.x(), ry = b.y() - a.y(), qx = d.x() - c.x(), qy = d.y() - c.y();
  const long double den = rx * qy - ry * qx;
  const long double wx = c.x() - a.x(), wy = c.y() - a.y();
  if (den != 0.0L) {
    const long double t = (wx * qy - wy * qx) / den, u = (wx * ry - wy * rx) / den;
    return t >= 0.0L && t <= 1.0L && u >= 0.0L && u <= 1.0L;
  }
  if (wx * ry - wy * rx != 0.0L) return false;  // parallel, not on one line
  const long double rr = rx * rx + ry * ry;
  const long double t0 = (wx * rx + wy * ry) / rr, t1 = ((d.x() - a.x()) * rx + (d.y() - a.y()) * ry) / rr;
  return std::max(std::min(t0, t1), 0.0L) <= std::min(std::max(t0, t1), 1.0L);
}

bool oracle_simple(const std::vector<Vec2>& p) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing vertex
      if (oracle_meet(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) return false;
    }
  return true;
}

// A star-shaped ring: angles in order, random radii. Simple by construction; swapping two vertices
// usually makes it cross.
std::vector<Vec2> star(std::size_t n, std::mt19937& rng) {
  std::uniform_real_distribution<double> radius(0.5, 1.0);
  std::vector<Vec2> p;
  for (std::size_t k = 0; k < n; ++k) {
    const double a = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
    const double r = radius(rng);
    p.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return p;
}

TEST(PolygonCrossing, AgreesWithTheBruteForceOracleOnRandomRings) {
  std::mt19937 rng(20261223);
  int crossing = 0, simple = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = trial % 2 ? 40 : 300;  // both the direct and the grid path
    std::vector<Vec2> p = star(n, rng);
    if (trial % 3 != 0) {
      std::uniform_int_distribution<std::size_t> pick(0, n - 1);
      std::swap(p[pick(rng)], p[pick(rng)]);
    }
    const bool want_simple = oracle_simple(p);
    const auto got = first_self_crossing(p, true);
    EXPECT_EQ(!got.has_value(), want_simple) << "trial " << trial;
    (want_simple ? simple : crossing) += 1;
    if (got) {
      // The pair it names does meet.
      const std::size_t i = got->first_edge, j = got->second_edge;
      EXPECT_TRUE(oracle_meet(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) << "trial " << trial;
    }
  }
  EXPECT_GT(crossing, 50);
  EXPECT_GT(simple, 50);
}

TEST(PolygonCrossing, ABowTieCrossesAtItsMiddle) {
  const std::vector<Vec2> bow{{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  const auto c = first_self_crossing(bow, true);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->first_edge, 0u);
  EXPECT_EQ(c->second_edge, 2u);
  EXPECT_NEAR(c->at_m.x(), 0.5, 1e-15);
  EXPECT_NEAR(c->at_m.y(), 0.5, 1e-15);
  EXPECT_FALSE(first_self_crossing(std::vector<Vec2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true));
}

TEST(PolygonCrossing, AVertexOnAnotherEdgeAndAFoldBackAreCrossings) {
  // Vertex 3 lies on edge 0.
  EXPECT_TRUE(first_self_crossing(std::vector<Vec2>{{0, 0}, {2, 0}, {2, 1}, {1, 0}, {0, 1}}, true));
  // A polyline running back along itself: 0 -> 2 -> 1 on one line.
  const auto fold = first_self_crossing(std::vector<Vec2>{{0, 0}, {2, 0}, {1, 0}}, false);
  ASSERT_TRUE(fold);
  EXPECT_EQ(fold->first_edge, 0u);
  EXPECT_EQ(fold->second_edge, 1u);
  // An open polyline with a real corner is simple; the same three points closed are a triangle.
  EXPECT_FALSE(first_self_crossing(std::vector<Vec2>{{0, 0}, {2, 0}, {2, 1}}, false));
  EXPECT_FALSE(first_self_crossing(std::vector<Vec2>{{0, 0}, {2, 0}, {2, 1}}, true));
}

TEST(PolygonCrossing, TheClosingEdgeOfARingIsChecked) {
  // Open, this zigzag is simple; closed, its last edge (3 -> 0) crosses edge 1.
  const std::vector<Vec2> z{{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  EXPECT_FALSE(first_self_crossing(z, false));
  const auto c = first_self_crossing(z, true);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->first_edge, 1u);
  EXPECT_EQ(c->second_edge, 3u);
}

}  // namespace
}  // namespace coflume::sph
