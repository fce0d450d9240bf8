// signed_area (sph/setup/polygon_geometry.hpp) against exact areas: a rectangle either way round, a
// regular polygon of many sides (n/2 r^2 sin(2 pi / n)), a sliver on one line and fewer than three
// vertices.
#include "sph/setup/polygon_geometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace coflume::sph {
namespace {

TEST(PolygonArea, ARectangleIsPositiveCounterClockwiseAndNegativeClockwise) {
  std::vector<Vec2> box{{0.5, 0.0}, {3.5, 0.0}, {3.5, 2.0}, {0.5, 2.0}};
  EXPECT_DOUBLE_EQ(signed_area(box), 6.0);
  std::reverse(box.begin(), box.end());
  EXPECT_DOUBLE_EQ(signed_area(box), -6.0);
}

TEST(PolygonArea, ARegularPolygonAwayFromTheOriginHasItsExactArea) {
  constexpr int n = 1000;
  constexpr double r = 0.7;
  std::vector<Vec2> p;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * std::numbers::pi * k / n;
    p.emplace_back(4.0 + r * std::cos(a), -2.0 + r * std::sin(a));
  }
  EXPECT_NEAR(signed_area(p), 0.5 * n * r * r * std::sin(2.0 * std::numbers::pi / n), 1e-12);
}

TEST(PolygonArea, ASliverOnOneLineAndFewerThanThreeVerticesHaveNone) {
  EXPECT_EQ(signed_area(std::vector<Vec2>{{1.0, 0.0}, {1.0, 0.3}, {1.0, 0.1}}), 0.0);
  EXPECT_EQ(signed_area(std::vector<Vec2>{{0.0, 0.0}, {1.0, 1.0}}), 0.0);
  EXPECT_EQ(signed_area(std::vector<Vec2>{}), 0.0);
}

}  // namespace
}  // namespace coflume::sph
