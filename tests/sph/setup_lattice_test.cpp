// Fluid lattice of the initial-state builder: counts against the exact lattice count, the clearance
// rule against brute force, hydrostatic Tait density, ordering and determinism.

#include "sph/setup/geometry.hpp"
#include "sph/setup/hydrostatic_density.hpp"
#include "sph/setup/polygon_geometry.hpp"
#include "setup_test_scenes.hpp"
#include "tait_column.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace coflume::sph {
namespace {

std::size_t count_role(const FluidSetup& s, ParticleRole role) {
  std::size_t n = 0;
  for (const auto& p : s.particles) n += p.role == role ? 1 : 0;
  return n;
}

TEST(SetupLattice, BoxTankCountEqualsExactLatticeCount) {
  // Lattice at (i + 1/2) d0: 2.0 / 0.01 = 200 columns, 0.3 / 0.01 = 30 rows; every point is exactly
  // d0/2 or more from the walls, so all are kept.
  FluidSetup s = test::setup_with_d0(0.01);
  build_initial_state(test::box_tank(), s);
  EXPECT_EQ(count_role(s, ParticleRole::fluid), 200u * 30u);
}

TEST(SetupLattice, WiderClearanceDropsTheOuterColumnsAndFirstRow) {
  // Clearance d0: the columns at x = 0.005 and 1.995 and the row at z = 0.005 go: 198 x 29.
  Geometry g = test::box_tank();
  g.wall_clearance_coef = 1.0;
  FluidSetup s = test::setup_with_d0(0.01);
  build_initial_state(g, s);
  EXPECT_EQ(count_role(s, ParticleRole::fluid), 198u * 29u);
}

TEST(SetupLattice, LatticeOriginDecouplesTheLatticeFromTheDomain) {
  // A domain reaching 0.013 m below the floor (not a multiple of d0) and 0.2 m behind the left wall:
  // anchored at the domain origin the rows are at -0.013 + (j + 1/2) 0.01 = ..., 0.002, 0.012, ...;
  // 0.002 m is within d0/2 of the floor and dropped, so the rows run 0.012 ... 0.292: 29 of them.
  // Anchored at (0, 0) the tank gets its exact 200 x 30 again.
  Geometry g = test::box_tank();
  g.domain = Domain{-0.2, 2.0, -0.013, 1.0};
  FluidSetup by_domain = test::setup_with_d0(0.01);
  build_initial_state(g, by_domain);
  EXPECT_EQ(count_role(by_domain, ParticleRole::fluid), 200u * 29u);
  g.lattice_origin_m = Vec2(0.0, 0.0);
  FluidSetup anchored = test::setup_with_d0(0.01);
  build_initial_state(g, anchored);
  EXPECT_EQ(count_role(anchored, ParticleRole::fluid), 200u * 30u);
  EXPECT_NEAR(anchored.particles.front().position.y(), 0.005, 1e-15);
}

TEST(SetupLattice, FluidPositionsAreOnTheHalfOffsetLattice) {
  FluidSetup s = test::setup_with_d0(0.01);
  build_initial_state(test::box_tank(), s);
  for (const auto& p : s.particles) {
    if (p.role != ParticleRole::fluid) continue;
    // (x / d0 - 1/2) is an integer up to round-off of a few ulps of the coordinate.
    const double i = p.position.x() / 0.01 - 0.5, j = p.position.y() / 0.01 - 0.5;
    ASSERT_NEAR(i, std::round(i), 1e-9);
    ASSERT_NEAR(j, std::round(j), 1e-9);
    ASSERT_LT(p.position.y(), 0.3);
  }
}

TEST(SetupLattice, HydrostaticDensityIsTheTaitColumnAtRest) {
  FluidSetup s = test::setup_with_d0(0.01);
  build_initial_state(test::box_tank(0.3), s);
  const auto& eos = s.physics.eos;
  const double g = s.physics.gravity_m_s2;
  // Independent evaluation: c0 = 10 sqrt(g 0.325), B = c0^2 rho0 / 7, and the column at rest
  // integrated numerically, dp/dd = rho(p) g with rho(p) = rho0 (1 + p/B)^(1/7) (RK4, 1 mm steps).
  const test::TaitColumn column = test::tait_column_for(10.0 * std::sqrt(9.81 * 0.325));
  const auto rho_of = [&](double pp) { return column.density_kg_m3(pp); };
  const auto column_pressure = [&](double depth) { return column.pressure_by_rk4_pa(depth, 1e-3); };
  bool checked_bottom = false;
  for (const auto& p : s.particles) {
    if (p.role != ParticleRole::fluid) continue;
    const double depth = 0.3 - p.position.y();
    const double p_column = column_pressure(depth);
    const double expected = rho_of(p_column);
    ASSERT_NEAR(p.density_kg_m3, expected, 1e-12 * expected);
    // The Tait pressure of that density carries the column's weight, above rho0 g d by the water's
    // own compression.
    const double p_tait = tait_stiffness_pa(eos, g) * (std::pow(p.density_kg_m3 / 1000.0, 7.0) - 1.0);
    ASSERT_NEAR(p_tait, p_column, 1e-9 * 1000.0 * 9.81 * 0.3);
    if (std::abs(p.position.y() - 0.005) < 1e-12) {
      // Bottom row, depth 0.295 m: rho = 1000 (1 + (6/7) 2893.95 / 45546.43)^(1/6) = 1008.87755 kg/m^3,
      // its pressure 0.45 % above rho0 g d = 2893.95 Pa.
      EXPECT_NEAR(p.density_kg_m3, 1008.87755, 1e-5);
      EXPECT_NEAR(p_tait / 2893.95 - 1.0, 0.0045, 0.0002);
      checked_bottom = true;
    }
  }
  EXPECT_TRUE(checked_bottom);
  for (const auto& p : s.particles) {
    if (p.role != ParticleRole::fluid) {
      EXPECT_EQ(p.density_kg_m3, 1000.0);
    }
  }
}

TEST(SetupLattice, ClearanceRuleMatchesBruteForceOnRamp) {
  // Oracle: every half-offset lattice point of the domain, kept iff inside the fill polygon, below the
  // fill level and at least d0/2 (less 1e-9 d0) from every wall segment and the paddle line.
  const Geometry g = test::ramp_flume();
  FluidSetup s = test::setup_with_d0(0.01);
  build_initial_state(g, s);
  std::vector<Vec2> expected;
  const double d0 = 0.01;
  const auto clear = [&](const Vec2& q) {
    const auto& w = g.walls[0].points;
    double dmin = distance_to_segment(q, Vec2(0.2, 0.0), Vec2(0.2, 0.6));
    for (std::size_t k = 0; k + 1 < w.size(); ++k) dmin = std::min(dmin, distance_to_segment(q, w[k], w[k + 1]));
    return dmin >= 0.5 * d0 - 1e-9 * d0;
  };
  for (int j = 0; j < 105; ++j) {
    for (int i = 0; i < 300; ++i) {
      const Vec2 q(0.0 + (i + 0.5) * d0, -0.05 + (j + 0.5) * d0);
      if (q.y() < 0.3 && point_in_polygon(q, g.fills[0].polygon) && clear(q)) expected.push_back(q);
    }
  }
  std::vector<Vec2> fluid;
  for (const auto& p : s.particles) {
    if (p.role == ParticleRole::fluid) fluid.push_back(p.position);
  }
  ASSERT_EQ(fluid.size(), expected.size());
  for (std::size_t k = 0; k < fluid.size(); ++k) {
    // 1e-12 m: the library may contract origin + (i + 1/2) d0 into one fused multiply-add (-march).
    ASSERT_NEAR((fluid[k] - expected[k]).norm(), 0.0, 1e-12) << k;
  }
  // And no fluid particle is closer than the rule to the ramp (direct check of the property).
  for (const Vec2& q : fluid) ASSERT_TRUE(clear(q));
  ASSERT_GT(fluid.size(), 1000u);
}

TEST(SetupLattice, OrderIsFluidRowMajorThenWallsThenPaddleAndDeterministic) {
  FluidSetup a = test::setup_with_d0(0.01), b = test::setup_with_d0(0.01);
  build_initial_state(test::ramp_flume(), a);
  build_initial_state(test::ramp_flume(), b);
  ASSERT_EQ(a.particles.size(), b.particles.size());
  for (std::size_t k = 0; k < a.particles.size(); ++k) {
    ASSERT_EQ(a.particles[k].position, b.particles[k].position);
    ASSERT_EQ(a.particles[k].normal, b.particles[k].normal);
    ASSERT_EQ(a.particles[k].role, b.particles[k].role);
    ASSERT_EQ(a.particles[k].density_kg_m3, b.particles[k].density_kg_m3);
  }
  // Roles come in blocks fluid, wall, paddle; fluid rows go up, and left to right within a row.
  int block = 0;
  for (std::size_t k = 0; k < a.particles.size(); ++k) {
    const int role = static_cast<int>(a.particles[k].role);
    ASSERT_GE(role, block) << k;
    block = role;
    if (k > 0 && a.particles[k].role == ParticleRole::fluid) {
      const Vec2& prev = a.particles[k - 1].position;
      const Vec2& cur = a.particles[k].position;
      ASSERT_TRUE(cur.y() > prev.y() || (cur.y() == prev.y() && cur.x() > prev.x())) << k;
    }
  }
  EXPECT_EQ(block, static_cast<int>(ParticleRole::paddle));
}

TEST(SetupLattice, OverlappingFillsCreateEachPointOnce) {
  // A second fill covering the right half of the first adds nothing new -> it gives no particle;
  // a second fill over the empty right part of the tank adds exactly its own lattice points.
  Geometry g = test::box_tank(0.3);
  g.fills[0].polygon = {Vec2(0.0, 0.0), Vec2(1.0, 0.0), Vec2(1.0, 1.0), Vec2(0.0, 1.0)};
  g.fills.push_back(FillRegion{"overlap", {Vec2(0.5, 0.0), Vec2(2.0, 0.0), Vec2(2.0, 1.0), Vec2(0.5, 1.0)}, 0.3});
  FluidSetup s = test::setup_with_d0(0.01);
  build_initial_state(g, s);
  EXPECT_EQ(count_role(s, ParticleRole::fluid), 200u * 30u);  // 100 + 100 columns, 30 rows, no duplicate
}

TEST(SetupLattice, EachFillUsesItsOwnLevelForDensity) {
  // Dam break: a reservoir filled to 0.6 m beside a shallow layer at 0.1 m.
  Geometry g = test::box_tank(0.6);
  g.fills[0].polygon = {Vec2(0.0, 0.0), Vec2(0.5, 0.0), Vec2(0.5, 1.0), Vec2(0.0, 1.0)};
  g.fills.push_back(FillRegion{"shallow", {Vec2(0.5, 0.0), Vec2(2.0, 0.0), Vec2(2.0, 1.0), Vec2(0.5, 1.0)}, 0.1});
  FluidSetup s = test::setup_with_d0(0.01);
  build_initial_state(g, s);
  EXPECT_EQ(count_role(s, ParticleRole::fluid), 50u * 60u + 150u * 10u);
  for (const auto& p : s.particles) {
    if (p.role != ParticleRole::fluid) continue;
    const double level = p.position.x() < 0.5 ? 0.6 : 0.1;
    ASSERT_DOUBLE_EQ(p.density_kg_m3, hydrostatic_density_kg_m3(level - p.position.y(), s.physics.eos, 9.81));
  }
}

}  // namespace
}  // namespace coflume::sph
