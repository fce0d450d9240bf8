#pragma once
// Small scenes shared by the initial-state builder tests.

#include "sph/setup/geometry.hpp"

namespace coflume::sph::test {

// A rectangular tank [0, 2] x [0, 1] m drawn as one polyline down the left wall, along the floor and up
// the right wall (fluid on the left of travel = inside), filled to 0.3 m; d0 = 0.01 m.
inline Geometry box_tank(double fill_level_m = 0.3) {
  Geometry g;
  g.domain = Domain{0.0, 2.0, 0.0, 1.0};
  g.walls.push_back(WallPolyline{"tank", {Vec2(0.0, 1.0), Vec2(0.0, 0.0), Vec2(2.0, 0.0), Vec2(2.0, 1.0)}});
  g.fills.push_back(FillRegion{"water", {Vec2(0.0, 0.0), Vec2(2.0, 0.0), Vec2(2.0, 1.0), Vec2(0.0, 1.0)}, fill_level_m});
  return g;
}

// The builder's tests need a valid setup, not a particular speed of sound: depth_ref_m (which has
// no default in sph/fluid_setup.hpp) is the seed flume's 0.325 m.
inline FluidSetup setup_with_d0(double d0_m) {
  FluidSetup s;
  s.d0_m = d0_m;
  s.physics.eos.depth_ref_m = 0.325;
  return s;
}

// A tank of the given length with a paddle line at x = 0 (the paddle's rest), a floor and an end
// wall of the given height, filled to level_m (the still-water tests' tank).
inline Geometry paddle_tank(double length_m, double height_m, double level_m) {
  Geometry g;
  g.domain = {-0.1, length_m + 0.1, -0.1, height_m + 0.2};
  g.walls.push_back({"floor", {Vec2(0.0, 0.0), Vec2(length_m, 0.0)}});
  g.walls.push_back({"end_wall", {Vec2(length_m, 0.0), Vec2(length_m, height_m)}});
  g.paddle = {true, 0.0, 0.0, height_m};
  g.fills.push_back({"water", {Vec2(0, 0), Vec2(length_m, 0), Vec2(length_m, height_m), Vec2(0, height_m)}, level_m});
  return g;
}

// The still-water tests' tank (0.4 m long, 0.3 m high, paddle line at x = 0, floor, end wall) with
// these physics, built as a scene builds it.
inline FluidSetup built_paddle_tank(const PhysicsConfig& physics, double d0_m, double level_m) {
  FluidSetup s;
  s.d0_m = d0_m;
  s.still_water_level_m = level_m;
  s.physics = physics;
  s.physics.eos.depth_ref_m = level_m;
  Geometry g = paddle_tank(0.4, 0.3, level_m);
  g.lattice_origin_m = Vec2(0.0, 0.0);
  build_initial_state(g, s);
  return s;
}

// A flume with a flat floor, a 1:2 ramp and a flat crest, a paddle at x = 0.2 and an end wall; the
// fill is the trapezoid above the floor and ramp up to 0.3 m.
inline Geometry ramp_flume() {
  Geometry g;
  g.domain = Domain{0.0, 3.0, -0.05, 1.0};
  g.walls.push_back(WallPolyline{"floor_and_ramp", {Vec2(0.0, 0.0), Vec2(1.0, 0.0), Vec2(2.0, 0.5), Vec2(3.0, 0.5)}});
  g.paddle = PaddleSpec{true, 0.2, 0.0, 0.6};
  g.fills.push_back(FillRegion{"water", {Vec2(0.2, 0.0), Vec2(1.0, 0.0), Vec2(2.0, 0.5), Vec2(0.2, 0.5)}, 0.3});
  return g;
}

}  // namespace coflume::sph::test
