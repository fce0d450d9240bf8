// Boundary particles of the initial-state builder: counts, spacing, layers, unit normals pointing into
// the fluid (box and ramp), structure indices, the paddle.

#include "sph/setup/geometry.hpp"
#include "sph/setup/polygon_geometry.hpp"
#include "setup_test_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace coflume::sph {
namespace {

std::vector<SeedParticle> with_role(const FluidSetup& s, ParticleRole role) {
  std::vector<SeedParticle> out;
  for (const auto& p : s.particles) {
    if (p.role == role) out.push_back(p);
  }
  return out;
}

// Each boundary particle's normal is unit, and for those within 3 d0 of the fluid (the ones that
// touch it) the nearest fluid particle lies on the normal's side: the normal points into the fluid.
void expect_normals_unit_and_into_fluid(const FluidSetup& s, ParticleRole role) {
  const auto fluid = with_role(s, ParticleRole::fluid);
  const double touching_m = 3.0 * s.d0_m;
  std::size_t checked = 0;
  for (const auto& b : with_role(s, role)) {
    ASSERT_NEAR(b.normal.norm(), 1.0, 1e-14);
    double best = std::numeric_limits<double>::infinity();
    Vec2 nearest = Vec2::Zero();
    for (const auto& f : fluid) {
      const double d = (f.position - b.position).squaredNorm();
      if (d < best) best = d, nearest = f.position;
    }
    if (std::sqrt(best) > touching_m) continue;
    ++checked;
    ASSERT_GT((nearest - b.position).dot(b.normal), 0.0) << b.position.transpose();
  }
  EXPECT_GT(checked, 50u);
}

TEST(SetupBoundary, BoxWallCountSpacingAndNormals) {
  // Segments of 1, 2 and 1 m at spacing d0 = 0.01: 100 + 200 + 100 intervals, 401 particles.
  FluidSetup s = test::setup_with_d0(0.01);
  build_initial_state(test::box_tank(), s);
  const auto wall = with_role(s, ParticleRole::wall);
  ASSERT_EQ(wall.size(), 401u);
  for (std::size_t k = 1; k < wall.size(); ++k) {
    ASSERT_NEAR((wall[k].position - wall[k - 1].position).norm(), 0.01, 1e-12);
  }
  EXPECT_EQ(wall.front().position, Vec2(0.0, 1.0));
  EXPECT_EQ(wall.back().position, Vec2(2.0, 1.0));
  // Left wall +x, floor +z, right wall -x; the corners carry the averaged normal (+-1, 1)/sqrt 2.
  EXPECT_NEAR((wall[50].normal - Vec2(1.0, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((wall[200].normal - Vec2(0.0, 1.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((wall[350].normal - Vec2(-1.0, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((wall[100].normal - Vec2(1.0, 1.0).normalized()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((wall[300].normal - Vec2(-1.0, 1.0).normalized()).norm(), 0.0, 1e-15);
  for (const auto& p : wall) EXPECT_EQ(p.structure, 0);
  ASSERT_EQ(s.structure_names, std::vector<std::string>{"tank"});
  expect_normals_unit_and_into_fluid(s, ParticleRole::wall);
}

TEST(SetupBoundary, ExtraLayersSitOneD0BehindTheWall) {
  // Layer 1 is the tank polyline offset 0.01 m outwards, mitred: (-0.01, 1) (-0.01, -0.01)
  // (2.01, -0.01) (2.01, 1): segments 1.01, 2.02, 1.01 m -> 101 + 202 + 101 intervals, 405 particles.
  Geometry g = test::box_tank();
  g.domain = Domain{-0.02, 2.02, -0.02, 1.0};  // a multiple of d0 wider: same lattice
  FluidSetup s = test::setup_with_d0(0.01);
  s.physics.walls.layers = 2;
  build_initial_state(g, s);
  const auto wall = with_role(s, ParticleRole::wall);
  ASSERT_EQ(wall.size(), 401u + 405u);
  EXPECT_NEAR((wall[401].position - Vec2(-0.01, 1.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((wall[401 + 101].position - Vec2(-0.01, -0.01)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((wall.back().position - Vec2(2.01, 1.0)).norm(), 0.0, 1e-12);
  int mitred_corners = 0;
  for (std::size_t k = 401; k < wall.size(); ++k) {
    const Vec2& q = wall[k].position;
    // Distance to the tank outline is d0, except at the two mitred corners, d0 sqrt 2 from the corner
    // point (and d0 from both adjacent sides' lines).
    const auto& outline = g.walls[0].points;
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t v = 0; v + 1 < outline.size(); ++v) d = std::min(d, distance_to_segment(q, outline[v], outline[v + 1]));
    if (std::abs(d - 0.01) > 1e-12) {
      ASSERT_NEAR(d, 0.01 * std::sqrt(2.0), 1e-12) << q.transpose();
      ++mitred_corners;
    }
    ASSERT_TRUE(q.x() < 0.0 || q.x() > 2.0 || q.y() < 0.0) << "layer 1 must be behind the wall";
  }
  EXPECT_EQ(mitred_corners, 2);
  EXPECT_EQ(with_role(s, ParticleRole::fluid).size(), 6000u);
  expect_normals_unit_and_into_fluid(s, ParticleRole::wall);
}

TEST(SetupBoundary, RampNormalsAndVertexAverage) {
  FluidSetup s = test::setup_with_d0(0.01);
  build_initial_state(test::ramp_flume(), s);
  const auto wall = with_role(s, ParticleRole::wall);
  // Floor 1 m (100 intervals), ramp sqrt(1.25) m = 1.118 m (112 intervals), crest 1 m (100) + 1.
  ASSERT_EQ(wall.size(), 100u + 112u + 100u + 1u);
  const Vec2 slope_normal = Vec2(-0.5, 1.0).normalized();  // left normal of (1, 0.5)
  EXPECT_NEAR((wall[150].normal - slope_normal).norm(), 0.0, 1e-15);
  EXPECT_NEAR((wall[100].normal - (Vec2(0.0, 1.0) + slope_normal).normalized()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((wall[100].position - Vec2(1.0, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((wall[212].normal - (Vec2(0.0, 1.0) + slope_normal).normalized()).norm(), 0.0, 1e-15);
  // Spacing on the ramp: 1.118 / 112.
  EXPECT_NEAR((wall[151].position - wall[150].position).norm(), std::sqrt(1.25) / 112.0, 1e-12);
  expect_normals_unit_and_into_fluid(s, ParticleRole::wall);
}

// The wall line each boundary particle stands for (the repulsive walls' pressure term integrates
// along the wall with it): an interval inside a segment, half of one at an open end, and at a vertex
// the length of the sum of the two half intervals along their normals (d0/sqrt 2 at a right angle).
// Oracle: sum_w l_w n_w is the integral of the normal along the polyline, exactly, since every half
// interval is counted once: (0, 2) m for the box (left wall (1, 0) 1 m, floor (0, 1) 2 m, right
// wall (-1, 0) 1 m).
TEST(SetupBoundary, WallLengthsTileTheWallLine) {
  FluidSetup s = test::setup_with_d0(0.01);
  build_initial_state(test::box_tank(), s);
  const auto wall = with_role(s, ParticleRole::wall);
  ASSERT_EQ(wall.size(), 401u);
  EXPECT_NEAR(wall.front().wall_length_m, 0.005, 1e-15);
  EXPECT_NEAR(wall.back().wall_length_m, 0.005, 1e-15);
  EXPECT_NEAR(wall[50].wall_length_m, 0.01, 1e-15);
  EXPECT_NEAR(wall[100].wall_length_m, 0.01 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(wall[300].wall_length_m, 0.01 / std::sqrt(2.0), 1e-15);
  Vec2 sum = Vec2::Zero();
  for (const auto& p : wall) sum += p.wall_length_m * p.normal;
  EXPECT_NEAR(sum.x(), 0.0, 1e-12);
  EXPECT_NEAR(sum.y(), 2.0, 1e-12);
  // The paddle line, 0.6 m at d0: its ends stand for half an interval, the lengths sum to 0.6 m.
  FluidSetup f = test::setup_with_d0(0.01);
  build_initial_state(test::ramp_flume(), f);
  const auto paddle = with_role(f, ParticleRole::paddle);
  ASSERT_EQ(paddle.size(), 61u);
  double length = 0.0;
  for (const auto& p : paddle) length += p.wall_length_m;
  EXPECT_NEAR(length, 0.6, 1e-12);
  EXPECT_NEAR(paddle.front().wall_length_m, 0.005, 1e-15);
}

TEST(SetupBoundary, PaddleLineLayersNormalAndName) {
  FluidSetup s = test::setup_with_d0(0.01);
  s.physics.walls.layers = 2;
  Geometry g = test::ramp_flume();
  g.domain.z_min_m = -0.02;
  g.walls[0].points.front().x() = 0.19;  // the floor reaches under the paddle's second layer
  build_initial_state(g, s);
  const auto paddle = with_role(s, ParticleRole::paddle);
  ASSERT_EQ(paddle.size(), 2u * 61u);  // 0.6 m / 0.01 = 60 intervals, both ends, two layers
  for (std::size_t k = 0; k < paddle.size(); ++k) {
    const double x = k < 61 ? 0.2 : 0.19;
    ASSERT_NEAR(paddle[k].position.x(), x, 1e-15);
    ASSERT_NEAR(paddle[k].position.y(), 0.01 * static_cast<double>(k % 61), 1e-12);
    ASSERT_EQ(paddle[k].normal, Vec2(1.0, 0.0));
    ASSERT_EQ(paddle[k].structure, 1);
  }
  ASSERT_EQ(s.structure_names, (std::vector<std::string>{"floor_and_ramp", "paddle"}));
  expect_normals_unit_and_into_fluid(s, ParticleRole::paddle);
  // Spacing coefficient: boundary spacing 0.5 d0 doubles the intervals.
  FluidSetup half = test::setup_with_d0(0.01);
  half.physics.walls.spacing_coef = 0.5;
  build_initial_state(test::ramp_flume(), half);
  EXPECT_EQ(with_role(half, ParticleRole::paddle).size(), 121u);
}

TEST(SetupBoundary, ClosedPolylineDoesNotRepeatItsFirstPoint) {
  // A square obstacle drawn clockwise (fluid outside, on the left of travel), closed on itself.
  Geometry g = test::box_tank(0.8);
  g.walls.push_back(
      WallPolyline{"block", {Vec2(0.9, 0.2), Vec2(0.9, 0.4), Vec2(1.1, 0.4), Vec2(1.1, 0.2), Vec2(0.9, 0.2)}});
  FluidSetup s = test::setup_with_d0(0.01);
  build_initial_state(g, s);
  std::vector<SeedParticle> block;
  for (const auto& p : s.particles) {
    if (p.role == ParticleRole::wall && p.structure == 1) block.push_back(p);
  }
  ASSERT_EQ(block.size(), 80u);  // 4 sides x 20 intervals, no repeated start point
  EXPECT_NEAR((block[0].normal - Vec2(-1.0, -1.0).normalized()).norm(), 0.0, 1e-15);  // join averaged
  EXPECT_NEAR((block[10].normal - Vec2(-1.0, 0.0)).norm(), 0.0, 1e-15);
  // Points inside the block are fluid too (fills are the user's to draw around solids), so check the
  // outward normal against a point known to be outside the block.
  for (const auto& b : block) {
    ASSERT_NEAR(b.normal.norm(), 1.0, 1e-14);
    ASSERT_GT((b.position - Vec2(1.0, 0.3)).dot(b.normal), 0.0);
  }
}

}  // namespace
}  // namespace coflume::sph

namespace coflume::sph {
namespace {

bool same_particles(const std::vector<SeedParticle>& a, const std::vector<SeedParticle>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].position != b[k].position || a[k].normal != b[k].normal || a[k].role != b[k].role ||
        a[k].wall_length_m != b[k].wall_length_m || a[k].density_kg_m3 != b[k].density_kg_m3)
      return false;
  return true;
}

// The box tank's floor drawn with a vertex every 0.1 d0 (200 times the vertices) builds exactly the
// state of the floor drawn with its two corners: the straight-on vertices are dropped, the close
// ones merged, for every wall model's layers.
TEST(WallResampling, ADenselyDrawnStraightWallLaysTheParticlesOfTheSparseOne) {
  for (const char* walls : {"repulsive_walls", "dynamic_boundary", "adami_walls"}) {
    SCOPED_TRACE(walls);
    Geometry sparse = test::box_tank();
    sparse.domain = Domain{-0.1, 2.1, -0.1, 1.1};  // room for the layers behind the walls
    Geometry dense = sparse;
    std::vector<Vec2> p{Vec2(0.0, 1.0), Vec2(0.0, 0.0)};
    for (int k = 1; k < 2000; ++k) p.emplace_back(0.001 * k, 0.0);
    p.emplace_back(2.0, 0.0);
    p.emplace_back(2.0, 1.0);
    dense.walls[0].points = p;
    FluidSetup a = test::setup_with_d0(0.01), b = test::setup_with_d0(0.01);
    a.physics.walls.name = b.physics.walls.name = walls;
    if (std::string(walls) == "dynamic_boundary") a.physics.walls.layers = b.physics.walls.layers = 3;
    build_initial_state(sparse, a);
    build_initial_state(dense, b);
    EXPECT_TRUE(same_particles(a.particles, b.particles));
    EXPECT_EQ(a.particles.size(), b.particles.size());
  }
}

// A quarter circle of radius 0.5 m drawn with 3000 points (0.026 spacings apart) lays particles
// about one spacing apart along it, not one at every vertex: the arc length over the spacing within
// 3, and no two neighbours closer than half a spacing.
TEST(WallResampling, ADenselyDrawnCurveIsLaidAtTheBoundarySpacing) {
  const auto arc = [](int points) {
    std::vector<Vec2> p;
    for (int k = 0; k < points; ++k) {
      const double a = 0.5 * std::numbers::pi * k / (points - 1);
      p.emplace_back(1.0 + 0.5 * std::sin(a), 0.5 - 0.5 * std::cos(a));
    }
    return p;
  };
  const auto boundary_of = [&](int points) {
    Geometry g = test::box_tank(0.2);
    g.walls.push_back(WallPolyline{"bowl", arc(points)});
    FluidSetup s = test::setup_with_d0(0.01);
    build_initial_state(g, s);
    std::vector<Vec2> out;
    for (const auto& q : s.particles)
      if (q.role == ParticleRole::wall && q.structure == 1) out.push_back(q.position);
    return out;
  };
  const auto dense = boundary_of(3000);
  EXPECT_NEAR(static_cast<double>(dense.size()), 0.25 * std::numbers::pi / 0.01 + 1.0, 3.0);  // arc / spacing
  for (std::size_t k = 1; k < dense.size(); ++k) EXPECT_GT((dense[k] - dense[k - 1]).norm(), 0.5 * 0.01) << k;
}

}  // namespace
}  // namespace coflume::sph
