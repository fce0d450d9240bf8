// Adami walls (sph/physics/adami_walls.hpp), and what mdbc_walls shares with them (LayeredWalls): the state the wall pass gives the boundary particles
// (oracle: hydrostatics, exact for a fluid at rest), the mirrored velocities, the builder's layers,
// the paddle's acceleration, and the properties every wall model keeps: the same state on any thread
// count, a checkpoint that continues bit-identically, a moving paddle, no particle through a wall.

#include "sph/core/fluid_state.hpp"
#include "sph/fluid.hpp"
#include "same_state.hpp"
#include "sph/physics/adami_walls.hpp"
#include "sph/physics/paddle_trajectory.hpp"
#include "sph/probes/point_pressure.hpp"
#include "sph/setup/boundary_particles.hpp"
#include "sph/setup/geometry.hpp"
#include "setup_test_scenes.hpp"
#include "tait_column.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace coflume::sph {
namespace {

constexpr double kD0_m = 0.01;
constexpr double kLevel_m = 0.145;

PhysicsConfig layered_physics(const std::string& walls, int threads, const std::string& slip = "free_slip") {
  PhysicsConfig p;
  p.walls.name = walls;
  p.walls.slip = slip;
  p.viscosity.name = "artificial_viscosity";
  p.viscosity.alpha = 0.02;
  p.density.name = "delta_sph";
  p.threads = threads;
  return p;
}
PhysicsConfig adami_physics(int threads, const std::string& slip = "free_slip") {
  return layered_physics("adami_walls", threads, slip);
}

FluidSetup paddle_tank_setup(const PhysicsConfig& physics) { return test::built_paddle_tank(physics, kD0_m, kLevel_m); }

using test::same_state;

TEST(AdamiWalls, BuilderLaysTheLayersThatFillTheKernelSupportHalfASpacingBehindTheWallLine) {
  PhysicsConfig p = adami_physics(1);
  p.kernel.h_coef = 0.92;   // support 2h = 2.60 d0: 3 layers reach 3 d0 behind the line
  EXPECT_EQ(boundary_layers(p, kD0_m), 3);
  p.kernel.h_coef = 1.3;    // 3.68 d0: 4 layers
  EXPECT_EQ(boundary_layers(p, kD0_m), 4);
  p.walls.layers = 5;       // more when asked
  EXPECT_EQ(boundary_layers(p, kD0_m), 5);
  p.walls.name = "dynamic_boundary";
  p.walls.layers = 2;
  EXPECT_EQ(boundary_layers(p, kD0_m), 2);
  EXPECT_EQ(first_layer_offset_m(p, kD0_m), 0.0);

  const FluidSetup s = paddle_tank_setup(adami_physics(1));
  std::vector<double> floor_z, paddle_x;
  for (const SeedParticle& sp : s.particles) {
    if (sp.role == ParticleRole::wall && sp.position.x() > 0.1 && sp.position.x() < 0.3) floor_z.push_back(sp.position.y());
    if (sp.role == ParticleRole::paddle && sp.position.y() > 0.045 && sp.position.y() < 0.055) paddle_x.push_back(sp.position.x());
  }
  std::sort(floor_z.begin(), floor_z.end());
  floor_z.erase(std::unique(floor_z.begin(), floor_z.end(), [](double a, double b) { return std::abs(a - b) < 1e-12; }),
                floor_z.end());
  ASSERT_EQ(floor_z.size(), 3u);
  EXPECT_NEAR(floor_z[2], -0.5 * kD0_m, 1e-12);
  EXPECT_NEAR(floor_z[1], -1.5 * kD0_m, 1e-12);
  EXPECT_NEAR(floor_z[0], -2.5 * kD0_m, 1e-12);
  std::sort(paddle_x.begin(), paddle_x.end());
  ASSERT_EQ(paddle_x.size(), 3u);
  EXPECT_NEAR(paddle_x[2], -0.5 * kD0_m, 1e-12);
  EXPECT_NEAR(paddle_x[0], -2.5 * kD0_m, 1e-12);
}

// A crest wall thinner than the layers (2 d0 between its faces, 3 layers a side): the layers of one
// face would come out on the other face's fluid side; none may lie in the open box behind the crest,
// and both faces keep their first layer.
TEST(AdamiWalls, BuilderDropsLayersThatPokeOutOfAThinWall) {
  FluidSetup s;
  s.d0_m = kD0_m;
  s.still_water_level_m = 0.2;
  s.physics = adami_physics(1);
  s.physics.eos.depth_ref_m = 0.2;
  Geometry g;
  g.domain = {-0.1, 1.0, -0.3, 0.6};
  g.walls.push_back({"tank", {Vec2(0, 0.5), Vec2(0, 0), Vec2(0.6, 0), Vec2(0.6, 0.05), Vec2(0.62, 0.05),
                              Vec2(0.62, -0.15), Vec2(0.9, -0.15), Vec2(0.9, 0.5)}});
  g.fills.push_back({"column", {Vec2(0, 0), Vec2(0.3, 0), Vec2(0.3, 0.2), Vec2(0, 0.2)}, 0.2});
  build_initial_state(g, s);
  int in_box = 0, front_face = 0, back_face = 0;
  for (const SeedParticle& sp : s.particles) {
    if (sp.role == ParticleRole::fluid) continue;
    const double x = sp.position.x(), z = sp.position.y();
    if (x > 0.62 + 1e-9 && x < 0.9 - 1e-9 && z > -0.15 + 1e-9) ++in_box;
    if (std::abs(x - 0.605) < 1e-9 && z > 0.0 && z < 0.05) ++front_face;
    if (std::abs(x - 0.615) < 1e-9 && z < -0.01 && z > -0.15) ++back_face;
  }
  EXPECT_EQ(in_box, 0);
  EXPECT_GT(front_face, 2);
  EXPECT_GT(back_face, 10);
}

// In the built hydrostatic state p_f = rho0 g (H - z_f) (to the equation of state's inverse), and
// the wall pass extrapolates p_f + rho_f g (z_f - z_w): exact for any weights up to
// (rho_f - rho0) g (z_f - z_w) <= (rho_max - rho0) g 2h, 1.8e-3 of rho0 g H here (the fluid is 1 %
// denser at the floor with c0 = 10 sqrt(gH)). Every floor particle within the fluid's reach must
// carry rho0 g (H - z_w) to that bound, and rho_w must be the equation of state's density for it.
TEST(AdamiWalls, BoundaryParticlesUnderWaterAtRestCarryTheHydrostaticPressureOfTheirDepth) {
  const Fluid fluid(paddle_tank_setup(adami_physics(1)));
  const ParticleView v = fluid.particles();
  const double rho0 = 1000.0, g = 9.81, scale = rho0 * g * kLevel_m;
  const double c0 = 10.0 * std::sqrt(g * kLevel_m), b = c0 * c0 * rho0 / 7.0;
  const test::TaitColumn column = test::tait_column_for(c0);
  int checked = 0, beyond = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < v.size; ++i) {
    if (v.role[i] != ParticleRole::wall || v.x[i] < 0.05 || v.x[i] > 0.35 || v.z[i] > 0.0) continue;
    if (v.z[i] < -2.0 * kD0_m) {
      // The third layer lies beyond the support of the first fluid row (2h = 2.6 d0): no fluid, so
      // p = 0, rho0 and the wall's velocity; it serves a particle that comes closer to the wall.
      EXPECT_EQ(v.p[i], 0.0);
      EXPECT_EQ(v.rho[i], rho0);
      ++beyond;
      continue;
    }
    // The Tait column's pressure at the particle's depth (sph/setup/hydrostatic_density.hpp: the
    // built fluid carries its own weight), 0.5 % of rho0 g H above rho0 g d at the floor.
    const double depth = kLevel_m - v.z[i];
    const double expected = column.pressure_pa(depth);
    worst = std::max(worst, std::abs(v.p[i] - expected) / scale);
    EXPECT_NEAR(v.rho[i], rho0 * std::pow(1.0 + v.p[i] / b, 1.0 / 7.0), 1e-9 * rho0);
    EXPECT_EQ(v.u[i], 0.0);
    EXPECT_EQ(v.w[i], 0.0);
    ++checked;
  }
  double rho_max = rho0;
  for (std::size_t i = 0; i < v.size; ++i)
    if (v.role[i] == ParticleRole::fluid) rho_max = std::max(rho_max, v.rho[i]);
  const double bound = (rho_max - rho0) * g * 2.0 * fluid.smoothing_length_m() / scale;
  std::printf("[adami walls at rest] %d floor particles, worst pressure error %.2e of rho0 g H (bound %.2e)\n",
              checked, worst, bound);
  EXPECT_GT(checked, 55);
  EXPECT_GT(beyond, 25);
  EXPECT_LT(worst, bound);
}

TEST(AdamiWalls, NoSlipMirrorsTheFluidVelocityAndFreeSlipOnlyItsNormalPart) {
  AdamiWalls w;
  double ux = 0.0, uz = 0.0;
  // Floor (n = +z) at rest under fluid moving at (0.3, -0.2).
  w.slip = WallSlip::no_slip;
  w.mirrored_velocity(0.3, -0.2, 0.0, 0.0, 0.0, 1.0, ux, uz);
  EXPECT_DOUBLE_EQ(ux, -0.3);
  EXPECT_DOUBLE_EQ(uz, 0.2);
  w.slip = WallSlip::free_slip;
  w.mirrored_velocity(0.3, -0.2, 0.0, 0.0, 0.0, 1.0, ux, uz);
  EXPECT_DOUBLE_EQ(ux, 0.3);
  EXPECT_DOUBLE_EQ(uz, 0.2);
  // A paddle (n = +x) moving at 0.5 m/s with the fluid beside it at (0.1, 0.4): the normal velocity
  // mirrors about the paddle's, 2 * 0.5 - 0.1; free slip keeps the tangential 0.4, no slip 0 - 0.4.
  w.mirrored_velocity(0.1, 0.4, 0.5, 0.0, 1.0, 0.0, ux, uz);
  EXPECT_DOUBLE_EQ(ux, 0.9);
  EXPECT_DOUBLE_EQ(uz, 0.4);
  w.slip = WallSlip::no_slip;
  w.mirrored_velocity(0.1, 0.4, 0.5, 0.0, 1.0, 0.0, ux, uz);
  EXPECT_DOUBLE_EQ(ux, 0.9);
  EXPECT_DOUBLE_EQ(uz, -0.4);
  EXPECT_THROW(AdamiWalls::parse_slip("sticky"), std::invalid_argument);
}

// The wall-acceleration term takes dU/dt of the paddle's cubic within the step: it must be the
// derivative of the trajectory's own velocity (central difference, exact to O(dt^2) for a cubic).
TEST(AdamiWalls, PaddleAccelerationIsTheDerivativeOfTheTrajectorysVelocity) {
  const PaddleTrajectory t{1.0, 0.01, {0.02, 0.3}, {0.0233, 0.36}};
  for (double s : {0.0, 0.25, 0.5, 0.9, 1.0}) {
    const double time = 1.0 + s * 0.01, e = 1e-6;
    const double numeric = (t.at(time + e).velocity_m_s - t.at(time - e).velocity_m_s) / (2 * e);
    EXPECT_NEAR(t.acceleration_at(time), numeric, 1e-5 * std::abs(numeric) + 1e-6) << s;
  }
}

// A paddle stroke into still water: the same state on one and three threads, and a checkpoint taken
// half-way continues bit-identically (the paddle's acceleration is part of the saved state).
void drive(Fluid& f, int from, int to) {
  for (int s = from; s < to; ++s) {
    const double t0 = f.time_s(), dt = f.stable_time_step();
    const auto motion = [](double t) { return PaddleMotion{0.01 * std::sin(6.0 * t), 0.06 * std::cos(6.0 * t)}; };
    f.set_paddle_motion(motion(t0), motion(t0 + dt));
    f.step(dt);
  }
}

constexpr int kSteps = 200;

// The properties every layered wall model keeps, for adami_walls and mdbc_walls alike.
class LayeredWalls : public ::testing::TestWithParam<const char*> {};
INSTANTIATE_TEST_SUITE_P(Models, LayeredWalls, ::testing::Values("adami_walls", "mdbc_walls"));

TEST_P(LayeredWalls, OneAndThreeThreadsGiveTheSameStateWithAMovingPaddle) {
  for (const char* slip : {"free_slip", "no_slip"}) {
    PhysicsConfig p1 = layered_physics(GetParam(), 1, slip), p3 = layered_physics(GetParam(), 3, slip);
    p1.kernel.gradient_correction = p3.kernel.gradient_correction = true;
    Fluid a(paddle_tank_setup(p1)), b(paddle_tank_setup(p3));
    drive(a, 0, kSteps);
    drive(b, 0, kSteps);
    EXPECT_TRUE(same_state(a, b)) << slip;
  }
}

TEST_P(LayeredWalls, SaveAndRestoreContinueBitIdenticallyWithAMovingPaddle) {
  const PhysicsConfig p = layered_physics(GetParam(), 2);
  Fluid straight(paddle_tank_setup(p));
  drive(straight, 0, kSteps);
  Fluid first(paddle_tank_setup(p));
  drive(first, 0, kSteps / 2);
  const std::vector<std::uint8_t> state = first.save_state();
  Fluid resumed(paddle_tank_setup(p));
  resumed.restore_state(state);
  drive(resumed, kSteps / 2, kSteps);
  EXPECT_TRUE(same_state(straight, resumed));
}

// The float pair arithmetic and the symplectic scheme with Shepard filtering run the layered walls too:
// deterministic on one and two threads, and the float run follows the double one.
TEST_P(LayeredWalls, FloatPairsShepardAndSymplecticRunDeterministically) {
  const std::string walls = GetParam();
  const auto physics = [&walls](int threads, const char* arithmetic) {
    PhysicsConfig p = layered_physics(walls, threads);
    p.pair_arithmetic = arithmetic;
    p.time.name = "symplectic";
    p.density.name = "shepard_filter";
    p.density.every_n_steps = 7;
    return p;
  };
  Fluid a(paddle_tank_setup(physics(1, "float"))), b(paddle_tank_setup(physics(2, "float")));
  Fluid d(paddle_tank_setup(physics(1, "double")));
  drive(a, 0, kSteps);
  drive(b, 0, kSteps);
  drive(d, 0, kSteps);
  EXPECT_TRUE(same_state(a, b));
  EXPECT_FALSE(same_state(a, d)) << "the float lanes did not run";
  EXPECT_EQ(a.diagnostics().particles_in_walls, 0);
  EXPECT_NEAR(a.diagnostics().kinetic_energy_J_m, d.diagnostics().kinetic_energy_J_m,
              0.02 * d.diagnostics().kinetic_energy_J_m);
}

// The pressure probe with Adami walls reads what the wall imposes: on the floor line of water at rest,
// the column's pressure at the floor to within the built state's rounding (a fluid-only Shepard average there reads about
// rho0 g (H - 0.7 d0), sph/probes/point_pressure.hpp).
TEST(AdamiWalls, PressureSensorOnTheFloorLineReadsTheHydrostaticPressureAtTheWall) {
  const Fluid fluid(paddle_tank_setup(adami_physics(1)));
  ProbeContext c{fluid.particles(),
                 [&](const Vec2& p, double r, const std::function<void(std::size_t, double)>& visit) {
                   fluid.neighbours_of_point(p, r, visit);
                 },
                 [&](double r) { return fluid.kernel_w(r); },
                 fluid.smoothing_length_m(), 2.0 * fluid.smoothing_length_m(), fluid.d0_m(), 1000.0,
                 fluid.time_s(), fluid.paddle(), 0.0, true, 9.81};
  const double scale = 1000.0 * 9.81 * kLevel_m;
  // The Tait column's pressure at the floor (the built fluid carries its own weight), 0.5 % above
  // rho0 g H at c0 = 10 sqrt(g H).
  const double column = test::tait_column_for(10.0 * std::sqrt(9.81 * kLevel_m)).pressure_pa(kLevel_m);
  EXPECT_GT(column / scale - 1.0, 0.004);
  for (double x : {0.1, 0.2, 0.3}) {
    const double p = evaluate(PointPressureSpec{"floor", x, 0.0}, c);
    EXPECT_NEAR(p / column, 1.0, 1e-3) << x;
  }
  EXPECT_TRUE(std::isnan(evaluate(PointPressureSpec{"dry", 0.2, 0.25}, c)));
}


// Delta-SPH across Adami walls (walls.delta_sph_across_wall, the default) exchanges density with
// boundary particles whose state the wall imposes, so what it takes from the fluid is not given back:
// a net density loss the fluid makes up by compressing, its level falling. At rest only the
// diffusion moves density (u = 0 everywhere, the mirrored wall velocities too), so drho is its term
// alone, and the volume it moves is dV/dt = -sum_f m_f drho_f / rho_f^2. The brute-force oracle
// beside it sums the same pairs with the constant-slope correction rho_b - rho_a - (rho0 g / c0^2)
// (z_a - z_b): the Tait curvature makes that a leak of 0.47 mm (quadratic) and 0.75 mm (Wendland C2
// at h_coef 1.6) of level per 10 s in this tank, the rate the 60 s still-water runs lost level at
// (docs/physics.md, "Level and pressure in long still water"). In the built Tait column (the rest
// state) the pressure form of DeltaSph::difference must take it below 3 % of that: what is left is
// the wall's hydrostatic extrapolation with the fluid particle's own density rather than the mean
// over the gap, an error of (1/2) |rho'| g dz^2 per pair, about 3 % of the curvature's (measured
// 1.2 % and 1.8 %). Without the wall's extrapolated pressure in ps.p (with the p >= 0 it pushes
// with) the walls above the surface fed density into the surface particles beside them: -4 % and
// -12 % of the leak, a source.
TEST(AdamiWalls, DeltaSphAcrossTheWallMovesNoVolumeOutOfTheColumnAtRest) {
  for (const char* kernel : {"quadratic", "wendland_c2"}) {
    PhysicsConfig physics = adami_physics(1);
    physics.kernel.name = kernel;
    physics.kernel.h_coef = std::string(kernel) == "quadratic" ? 0.92 : 1.6;
    physics.density.delta = 0.1;
    physics.density.hydrostatic_correction = true;
    FluidState s(paddle_tank_setup(physics));
    s.evaluate_rates_now();
    const ParticleStore& ps = s.particles;
    const DeltaSph& d = *s.model.delta_sph;
    const std::size_t nf = ps.fluid_count, n = ps.size;
    const double support = 2.0 * s.model.h_m, rho0 = 1000.0, g = 9.81;
    const double c0 = 10.0 * std::sqrt(g * kLevel_m), slope = rho0 * g / (c0 * c0);
    double x_lo = 1e9, x_hi = -1e9, solver_rate = 0.0, constant_slope_rate = 0.0, largest_drho = 0.0;
    for (std::size_t a = 0; a < nf; ++a) {
      x_lo = std::min(x_lo, ps.x[a]);
      x_hi = std::max(x_hi, ps.x[a]);
      double drho = 0.0;
      for (std::size_t b = 0; b < n; ++b) {
        if (b == a) continue;
        const double dx = ps.x[a] - ps.x[b], dz = ps.z[a] - ps.z[b], r2 = dx * dx + dz * dz;
        if (!(r2 < support * support)) continue;
        const double f = std::visit([&](const auto& k) { return k.grad_factor(r2); }, s.model.kernel);
        const double diff = ps.rho[b] - ps.rho[a] - slope * dz;
        drho += -2.0 * d.coefficient_m2_s * diff * r2 * f / (r2 + d.eta2_m2) * ps.mass[b] / ps.rho[b];
      }
      solver_rate -= ps.mass[a] * ps.drho[a] / (ps.rho[a] * ps.rho[a]);
      constant_slope_rate -= ps.mass[a] * drho / (ps.rho[a] * ps.rho[a]);
      largest_drho = std::max(largest_drho, std::abs(static_cast<double>(ps.drho[a])));
    }
    // Level rate in mm per 10 s over the tank's length.
    const double length = x_hi - x_lo + kD0_m, to_mm_per_10s = 1e4 / length;
    std::printf("[adami walls, %s] delta-SPH's level rate at rest %+.2e mm/10 s (constant-slope correction "
                "%+.3f mm/10 s); largest |drho| %.2e kg/m^3/s\n",
                kernel, solver_rate * to_mm_per_10s, constant_slope_rate * to_mm_per_10s, largest_drho);
    EXPECT_GT(constant_slope_rate * to_mm_per_10s, 0.1);   // the oracle sees the leak: the check can fail
    EXPECT_LT(std::abs(solver_rate), 3e-2 * constant_slope_rate);
  }
}

// walls.continuity_velocity (sph/physics/adami_walls.hpp, "Continuity at the wall"): with `wall` the
// continuity sum is the exact rate of the kernel sum of the positions, d/dt sum_b m_b W_ab =
// sum_b m_b (v_a - v_b) . grad_a W_ab with every particle at its true velocity (the boundary
// particles at the wall's: 0 on the fixed walls, the paddle's on the paddle). Oracle: that sum by
// brute force over all pairs, for a flow with velocity normal and tangential to every wall and the
// paddle moving. Its drho is stored as float: agreement to 1e-6 of the largest |drho|. With the
// default `mirrored` the particles within reach of a wall differ from it by the mirrored velocity's
// share (the check must be able to fail: at least 10 % of the largest |drho| somewhere).
TEST(AdamiWalls, WallVelocityContinuityIsTheRateOfTheKernelSumOfPositions) {
  for (const char* choice : {"wall", "mirrored"}) {
    PhysicsConfig physics = adami_physics(1);
    physics.density.name = "continuity";   // no delta-SPH: drho is the continuity sum alone
    physics.walls.continuity_velocity = choice;
    FluidState s(paddle_tank_setup(physics));
    ParticleStore& ps = s.particles;
    const std::size_t nf = ps.fluid_count, n = ps.size;
    for (std::size_t i = 0; i < nf; ++i) {
      ps.u[i] = 0.3 * std::sin(7.0 * ps.x[i]) + 0.1;
      ps.w[i] = -0.2 * std::cos(5.0 * ps.x[i]) * (1.0 + ps.z[i]);
    }
    const double paddle_u = 0.15;
    s.place_paddle(PaddleMotion{0.0, paddle_u}, 0.0);
    s.evaluate_rates_now();
    const double support = 2.0 * s.model.h_m;
    double largest = 0.0, worst = 0.0;
    std::vector<double> oracle(nf, 0.0);
    for (std::size_t a = 0; a < nf; ++a) {
      for (std::size_t b = 0; b < n; ++b) {
        if (b == a) continue;
        const double dx = ps.x[a] - ps.x[b], dz = ps.z[a] - ps.z[b], r2 = dx * dx + dz * dz;
        if (!(r2 < support * support)) continue;
        const double f = std::visit([&](const auto& k) { return k.grad_factor(r2); }, s.model.kernel);
        const double ub = b < nf ? ps.u[b] : (ps.role[b] == ParticleRole::paddle ? paddle_u : 0.0);
        const double wb = b < nf ? ps.w[b] : 0.0;
        oracle[a] += ps.mass[b] * f * ((ps.u[a] - ub) * dx + (ps.w[a] - wb) * dz);
      }
      largest = std::max(largest, std::abs(oracle[a]));
    }
    for (std::size_t a = 0; a < nf; ++a) worst = std::max(worst, std::abs(ps.drho[a] - oracle[a]));
    std::printf("[continuity_velocity %s] largest |drho - kernel-sum rate| = %.2e of the largest |drho| %.3f\n",
                choice, worst / largest, largest);
    ASSERT_GT(largest, 1.0);
    if (std::string(choice) == "wall") EXPECT_LT(worst, 1e-6 * largest);
    else EXPECT_GT(worst, 0.1 * largest);
  }
}

}  // namespace
}  // namespace coflume::sph
