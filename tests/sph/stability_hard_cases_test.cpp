// The hard cases of the stability suite (cases/stability/, docs/stability.md) in short coarse
// versions built with sph::build_initial_state, as the scene loader builds them: a dam break hitting
// a wall through the second impact, an overtopping jet falling into a box, a plunging breaker on a
// 1:10 beach and steep waves against a vertical wall (the paddle driven here by a ramped sine, the
// controller is not part of coflume_sph). With the default monitors on, each run must finish with
// no trip (finite, density in [0.8, 1.25] rho0, no particle lost or in a wall, dt not collapsed,
// no energy created), the fluid mass equal to the initial one bit for bit, and for the flows without
// a paddle the final energy below the initial one (walls do no work; viscosity only dissipates).

#include "sph/fluid.hpp"
#include "sph/setup/geometry.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

namespace coflume::sph {
namespace {

constexpr double kGravity_m_s2 = 9.81;

using PhysicsTweak = std::function<void(PhysicsConfig&)>;

FluidSetup setup_from(const Geometry& g, double d0_m, double level_m, double depth_ref_m,
                      double c0_coef, double alpha, const PhysicsTweak& tweak) {
  FluidSetup setup;
  setup.d0_m = d0_m;
  setup.still_water_level_m = level_m;
  setup.physics.eos.depth_ref_m = depth_ref_m;
  setup.physics.eos.c0_coef = c0_coef;
  setup.physics.viscosity.name = "artificial_viscosity";
  setup.physics.viscosity.alpha = alpha;
  setup.physics.threads = 1;          // deterministic and fair on a loaded 2-core machine
  if (tweak) tweak(setup.physics);    // before the builder: the wall model sets the layers
  build_initial_state(g, setup);
  return setup;
}

// Dam break hitting a wall, the Zhou et al. (1999) tank scaled by 1/3: H = 0.2 m column 0.4 m
// wide in a 1.073 m tank (d0 = 0.02 m, H/d0 = 10). The first impact is at t ~ 0.35 s, the jet up the
// wall falls back onto the returning flow (second impact) by t ~ 1.1 s.
FluidSetup dam_break_wall(const PhysicsTweak& tweak = {}) {
  const double scale = 1.0 / 3.0, h = 0.6 * scale, tank = 3.22 * scale, top = 1.5 * scale;
  Geometry g;
  g.domain = {-0.1, tank + 0.1, -0.1, top + 0.1};
  g.walls.push_back({"tank", {Vec2(0, top), Vec2(0, 0), Vec2(tank, 0), Vec2(tank, top)}});
  g.fills.push_back({"column", {Vec2(0, 0), Vec2(2 * h, 0), Vec2(2 * h, h), Vec2(0, h)}, h});
  return setup_from(g, 0.02, h, h, 10.0, 0.05, tweak);
}

// Overtopping jet: a 0.25 m column runs over a 0.05 m crest at x = 0.6 m and falls 0.15 m into a
// dry box behind it.
FluidSetup overtopping_jet(const PhysicsTweak& tweak = {}) {
  const double h = 0.25;
  Geometry g;
  g.domain = {-0.1, 1.35, -0.3, 0.6};
  g.walls.push_back({"tank", {Vec2(0, 0.5), Vec2(0, 0), Vec2(0.6, 0), Vec2(0.6, 0.05),
                              Vec2(0.65, 0.05), Vec2(0.65, -0.15), Vec2(1.25, -0.15),
                              Vec2(1.25, 0.5)}});
  g.fills.push_back({"column", {Vec2(0, 0), Vec2(0.4, 0), Vec2(0.4, h), Vec2(0, h)}, h});
  return setup_from(g, 0.02, h, h, 10.0, 0.05, tweak);
}

// A piston flume of still depth 0.16 m; `beach`: a 1:10 slope from x = 0.6 m, else a vertical wall
// at x = 1.6 m.
FluidSetup piston_flume(bool beach, const PhysicsTweak& tweak = {}) {
  const double depth = 0.16, top = 0.45;
  Geometry g;
  if (beach) {
    const double x_toe = 0.6, x_end = 2.4, z_end = (x_end - x_toe) / 10.0;
    g.domain = {-0.2, x_end + 0.1, -0.1, top + 0.15};
    g.walls.push_back({"flume", {Vec2(-0.15, 0), Vec2(x_toe, 0), Vec2(x_end, z_end),
                                 Vec2(x_end, top)}});
    g.fills.push_back({"water", {Vec2(0, 0), Vec2(x_toe, 0), Vec2(x_end, z_end),
                                 Vec2(x_end, top), Vec2(0, top)}, depth});
  } else {
    const double x_wall = 1.6;
    g.domain = {-0.2, x_wall + 0.1, -0.1, top + 0.15};
    g.walls.push_back({"flume", {Vec2(-0.15, 0), Vec2(x_wall, 0), Vec2(x_wall, top)}});
    g.fills.push_back({"water", {Vec2(0, 0), Vec2(x_wall, 0), Vec2(x_wall, top), Vec2(0, top)},
                       depth});
  }
  g.paddle = {true, 0.0, 0.0, top};
  g.lattice_origin_m = Vec2(0.0, 0.0);
  return setup_from(g, 0.02, depth, depth, 10.0, 0.02, tweak);
}

// Piston stroke S for a linear wave of height H (Biesel transfer function, Dean & Dalrymple 1991
// eq. 6.27): H/S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh), k from the dispersion relation.
double piston_stroke_m(double height_m, double period_s, double depth_m) {
  const double omega = 2.0 * std::numbers::pi / period_s;
  double k = omega * omega / kGravity_m_s2;
  for (int it = 0; it < 50; ++it) k = omega * omega / (kGravity_m_s2 * std::tanh(k * depth_m));
  const double kh2 = 2.0 * k * depth_m;
  return height_m * (std::sinh(kh2) + kh2) / (2.0 * (std::cosh(kh2) - 1.0));
}

// X(t) = r(t) S/2 sin(omega t), r = (1 - cos(pi t / t_ramp)) / 2 up to t_ramp, then 1.
PaddleMotion paddle_at(double t, double stroke_m, double period_s, double ramp_s) {
  const double omega = 2.0 * std::numbers::pi / period_s;
  const double a = 0.5 * stroke_m;
  double r = 1.0, dr = 0.0;
  if (t < ramp_s) {
    r = 0.5 * (1.0 - std::cos(std::numbers::pi * t / ramp_s));
    dr = 0.5 * std::numbers::pi / ramp_s * std::sin(std::numbers::pi * t / ramp_s);
  }
  return {r * a * std::sin(omega * t), dr * a * std::sin(omega * t) + r * a * omega * std::cos(omega * t)};
}

struct Wave {
  double height_m = 0.0, period_s = 1.0, ramp_s = 1.0;
};

struct RunSummary {
  Diagnostics start, end;
  double rho_min_kg_m3 = 1e300, rho_max_kg_m3 = 0.0;
  double excess_max_J_m = -1e300;   // max over steps of E - E(0) - W_paddle
  std::string trip;
  std::string trip_monitor;
  double wall_s = 0.0;
};

RunSummary run(const FluidSetup& setup, double t_end_s, const Wave* wave) {
  const auto t0 = std::chrono::steady_clock::now();
  Fluid fluid(setup);
  RunSummary s;
  s.start = fluid.diagnostics();
  const double stroke = wave ? piston_stroke_m(wave->height_m, wave->period_s,
                                               setup.still_water_level_m)
                             : 0.0;
  try {
    while (fluid.time_s() < t_end_s) {
      const double dt = fluid.stable_time_step();
      if (wave) {
        fluid.set_paddle_motion(fluid.paddle(),
                                paddle_at(fluid.time_s() + dt, stroke, wave->period_s, wave->ramp_s));
      }
      fluid.step(dt);
      s.excess_max_J_m = std::max(s.excess_max_J_m, fluid.energy_budget_excess_J_m());
      if (fluid.steps() % 20 == 0) {
        const Diagnostics d = fluid.diagnostics();
        s.rho_min_kg_m3 = std::min(s.rho_min_kg_m3, d.rho_min_kg_m3);
        s.rho_max_kg_m3 = std::max(s.rho_max_kg_m3, d.rho_max_kg_m3);
      }
    }
  } catch (const MonitorTrip& trip) {
    s.trip = trip.what();
    s.trip_monitor = trip.report().monitor;
  }
  s.end = fluid.diagnostics();
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[stability] t %.3f s, %lld steps: E %.4f -> %.4f J/m, max excess %.3g J/m, paddle "
              "work %.4f J/m, rho %.1f..%.1f, lost %lld, in walls %lld\n",
              s.end.time_s, static_cast<long long>(s.end.steps),
              s.start.kinetic_energy_J_m + s.start.potential_energy_J_m,
              s.end.kinetic_energy_J_m + s.end.potential_energy_J_m, s.excess_max_J_m,
              fluid.paddle_work_J_m(), s.rho_min_kg_m3, s.rho_max_kg_m3,
              static_cast<long long>(s.end.particles_lost),
              static_cast<long long>(s.end.particles_in_walls));
  return s;
}

void expect_stable(const RunSummary& s, double t_end_s) {
  EXPECT_EQ(s.trip, "");
  EXPECT_GE(s.end.time_s, t_end_s);
  // Masses are constant per particle and lost particles still count: the sum is the same bits.
  EXPECT_EQ(s.end.fluid_mass_kg_m, s.start.fluid_mass_kg_m);
  EXPECT_EQ(s.end.particles_lost, 0);
  EXPECT_EQ(s.end.particles_in_walls, 0);
  // The default monitor bounds (MonitorConfig): 0.8 and 1.25 rho0.
  EXPECT_GT(s.rho_min_kg_m3, 800.0);
  EXPECT_LT(s.rho_max_kg_m3, 1250.0);
}

double energy(const Diagnostics& d) { return d.kinetic_energy_J_m + d.potential_energy_J_m; }

// The stabilised physics each case needs at this coarse resolution (measured, docs/stability.md):
// with plain continuity a fluid particle crosses the repulsive wall at the impact (dam break,
// t = 0.48 s) and behind the paddle (plunging breaker, t = 1.13 s); delta-SPH density diffusion
// keeps both out of the walls.
void use_delta_sph(PhysicsConfig& p) { p.density.name = "delta_sph"; }

TEST(StabilityHardCases, DamBreakHitsTheWallTwiceWithoutTrip) {
  const double t_end = 1.2;
  const RunSummary s = run(dam_break_wall(use_delta_sph), t_end, nullptr);
  expect_stable(s, t_end);
  EXPECT_LT(energy(s.end), energy(s.start));
}

// The overtopping jet needs more (measured, docs/stability.md): with repulsive walls, whatever the
// density treatment, viscosity or kernel, a particle of the column's bottom-left corner goes under
// the floor at t ~ 0.18 s; dynamic boundaries alone let the density leave [0.8, 1.25] rho0 at the
// jet's impact (t ~ 0.58 s); dynamic boundaries (3 layers) with delta-SPH run through.
void use_dynamic_boundary_and_delta_sph(PhysicsConfig& p) {
  p.walls.name = "dynamic_boundary";
  p.walls.layers = 3;
  p.density.name = "delta_sph";
}

TEST(StabilityHardCases, OvertoppingJetFallsIntoTheBoxWithoutTrip) {
  const double t_end = 0.9;
  const RunSummary s = run(overtopping_jet(use_dynamic_boundary_and_delta_sph), t_end, nullptr);
  expect_stable(s, t_end);
  EXPECT_LT(energy(s.end), energy(s.start));
}

// Adami walls (free slip, sph/physics/adami_walls.hpp) with delta-SPH hold both dam-break flows:
// the impact, the jet up the wall, the thin sheet over the crest and the jet's fall into the box.
// The sound speed is the weakly compressible rule's, c0 >= 10 max|u| with the front's 2 sqrt(gH)
// (as the shipped dam-break scenes): at c0 = 10 sqrt(gH) a splash in the box (2.4 m/s, p < 0) reached
// the box floor's first layer at t = 0.69 s, faster than the walls' guard, scaled by c0, holds.
void use_adami_walls_and_delta_sph(PhysicsConfig& p) {
  p.walls.name = "adami_walls";
  p.density.name = "delta_sph";
  p.eos.c0_coef = 20.0;
}

TEST(StabilityHardCases, AdamiWallsHoldTheDamBreakAndTheOvertoppingJetWithoutTrip) {
  const RunSummary dam = run(dam_break_wall(use_adami_walls_and_delta_sph), 1.2, nullptr);
  expect_stable(dam, 1.2);
  EXPECT_LT(energy(dam.end), energy(dam.start));
  const RunSummary jet = run(overtopping_jet(use_adami_walls_and_delta_sph), 0.9, nullptr);
  expect_stable(jet, 0.9);
  EXPECT_LT(energy(jet.end), energy(jet.start));
}

// mdbc_walls (sph/physics/mdbc_walls.hpp) on the same layers, with the same physics, hold both flows.
// Without the pressure cap on the boundary particles (MdbcWalls::pressure_cap) the jet tripped the
// density monitor at t = 0.60 s in the sanitized build: a particle in the box shot up at 9.9 m/s,
// rho = 0.79 rho0, thrown by a boundary particle whose ghost's support was a splash.
void use_mdbc_walls_and_delta_sph(PhysicsConfig& p) {
  use_adami_walls_and_delta_sph(p);
  p.walls.name = "mdbc_walls";
}

TEST(StabilityHardCases, MdbcWallsHoldTheDamBreakAndTheOvertoppingJetWithoutTrip) {
  const RunSummary dam = run(dam_break_wall(use_mdbc_walls_and_delta_sph), 1.2, nullptr);
  expect_stable(dam, 1.2);
  EXPECT_LT(energy(dam.end), energy(dam.start));
  const RunSummary jet = run(overtopping_jet(use_mdbc_walls_and_delta_sph), 0.9, nullptr);
  expect_stable(jet, 0.9);
  EXPECT_LT(energy(jet.end), energy(jet.start));
}

// The LNEC breakwater's overtopping in small: a 0.14 m layer on a crest 0.42 m high runs off its
// 0.1 m wide top and falls into a dry tank (0.4 m long) at 3.1 m/s, with the LNEC scenes' physics
// (quadratic kernel with the gradient correction, SPS, delta-SPH with its hydrostatic correction,
// predictor-corrector, c0 = 10 sqrt(g 0.325 m) = 17.9 m/s, so the fall is at 0.17 c0) and their
// monitor bounds (density 0.6-1.5 rho0, at most 5 particles in a wall: the impact at that sound
// speed compresses the water by u/c0, beyond the default 1.25). Adami walls with the guard at its
// default stopping speed 0.25 c0 (walls.guard_speed_coef) hold it; at 0.14 c0 (the guard's earlier
// strength) particles of the impact went 1.5 d0 under the tank floor at t = 0.55 s (in_walls trip),
// as the LNEC case at H/d0 = 30 did at 5.98 s.
FluidSetup sheet_into_dry_tank(const PhysicsTweak& tweak) {
  Geometry g;
  g.domain = {-0.05, 0.95, -0.05, 1.2};
  g.walls.push_back({"reservoir", {Vec2(0, 1.1), Vec2(0, 0.42), Vec2(0.4, 0.42), Vec2(0.5, 0.42),
                                   Vec2(0.5, 0), Vec2(0.9, 0), Vec2(0.9, 1.1)}});
  g.fills.push_back({"water", {Vec2(0, 0.42), Vec2(0.4, 0.42), Vec2(0.4, 0.56), Vec2(0, 0.56)}, 0.56});
  return setup_from(g, 0.01, 0.56, 0.325, 10.0, 0.0, [&](PhysicsConfig& p) {
    p.kernel.name = "quadratic";
    p.kernel.h_coef = 0.92;
    p.kernel.gradient_correction = true;
    p.viscosity.name = "sps_viscosity";
    p.density.name = "delta_sph";
    p.density.hydrostatic_correction = true;
    p.time.name = "predictor_corrector";
    p.monitors.max_particles_in_walls = 5;
    p.monitors.density_ratio_min = 0.6;
    p.monitors.density_ratio_max = 1.5;
    tweak(p);
  });
}

TEST(StabilityHardCases, AdamiWallsHoldASheetFallingIntoADryTankAtTheFlumesSoundSpeed) {
  const double t_end = 1.0;
  const RunSummary s = run(sheet_into_dry_tank([](PhysicsConfig& p) { p.walls.name = "adami_walls"; }), t_end, nullptr);
  EXPECT_EQ(s.trip, "");
  EXPECT_GE(s.end.time_s, t_end);
  EXPECT_EQ(s.end.fluid_mass_kg_m, s.start.fluid_mass_kg_m);
  EXPECT_EQ(s.end.particles_lost, 0);
  EXPECT_LE(s.end.particles_in_walls, 5);
  EXPECT_LT(energy(s.end), energy(s.start));
}

TEST(StabilityHardCases, SteepWavePlungesOnTheBeachWithoutTrip) {
  // T = 1 s, H = 0.08 m on 0.16 m depth (H/h = 0.5): breaks on the 1:10 slope.
  const Wave wave{0.08, 1.0, 1.0};
  const double t_end = 2.5;
  const RunSummary s = run(piston_flume(true, use_delta_sph), t_end, &wave);
  expect_stable(s, t_end);
}

TEST(StabilityHardCases, SteepWaveHitsTheVerticalWallWithoutTrip) {
  // T = 0.8 s, H = 0.05 m on 0.16 m depth (H/L ~ 0.05): a standing wave twice as high at the wall.
  const Wave wave{0.05, 0.8, 0.8};
  const double t_end = 2.0;
  const RunSummary s = run(piston_flume(false), t_end, &wave);
  expect_stable(s, t_end);
}

// The repulsive walls' pressure term with the corrections that make still water hydrostatic
// (walls.pressure_term, kernel gradient correction, delta-SPH with its hydrostatic correction;
// StillWater.RepulsiveWallsWithPressureTermAndCorrectionsPressureWithin2Percent) on the hard cases:
// the term must not make an impact or a breaking wave unstable. The overtopping jet is left out: no
// repulsive-wall variant runs it (above); with the term a particle of the falling column crosses the
// crest's convex corner at t = 0.30 s (0.18 s without it).
void use_wall_pressure_term(PhysicsConfig& p) {
  p.walls.pressure_term = true;
  p.kernel.gradient_correction = true;
  p.density.name = "delta_sph";
  p.density.hydrostatic_correction = true;
}

TEST(StabilityHardCases, WallPressureTermRunsTheHardCasesWithoutTrip) {
  const RunSummary dam = run(dam_break_wall(use_wall_pressure_term), 1.2, nullptr);
  expect_stable(dam, 1.2);
  EXPECT_LT(energy(dam.end), energy(dam.start));
  const Wave plunging{0.08, 1.0, 1.0}, standing{0.05, 0.8, 0.8};
  expect_stable(run(piston_flume(true, use_wall_pressure_term), 2.5, &plunging), 2.5);
  expect_stable(run(piston_flume(false, use_wall_pressure_term), 2.0, &standing), 2.0);
}

// Not a CI test (minutes): the stabilising options on the four cases, a line each (docs/stability.md).
// Run: sph_tests --gtest_also_run_disabled_tests --gtest_filter='*OptionSweep*'
TEST(StabilityHardCases, DISABLED_OptionSweep) {
  struct Variant {
    const char* name;
    PhysicsTweak apply;
  };
  const std::vector<Variant> variants{
      {"base (repulsive walls, artificial alpha, continuity)", [](PhysicsConfig&) {}},
      {"density=delta_sph (0.1)", [](PhysicsConfig& p) { p.density.name = "delta_sph"; }},
      {"density=shepard_filter (every 30)", [](PhysicsConfig& p) { p.density.name = "shepard_filter"; }},
      {"walls=dynamic_boundary (3 layers)", [](PhysicsConfig& p) {
         p.walls.name = "dynamic_boundary";
         p.walls.layers = 3;
       }},
      {"viscosity alpha x2", [](PhysicsConfig& p) { p.viscosity.alpha *= 2.0; }},
      {"viscosity=sps_viscosity", [](PhysicsConfig& p) { p.viscosity.name = "sps_viscosity"; }},
      {"kernel=wendland_c2", [](PhysicsConfig& p) { p.kernel.name = "wendland_c2"; }},
      {"time=symplectic", [](PhysicsConfig& p) { p.time.name = "symplectic"; }},
      {"dynamic_boundary (3 layers) + delta_sph", [](PhysicsConfig& p) {
         p.walls.name = "dynamic_boundary";
         p.walls.layers = 3;
         p.density.name = "delta_sph";
       }},
      {"delta_sph + alpha x2", [](PhysicsConfig& p) {
         p.density.name = "delta_sph";
         p.viscosity.alpha *= 2.0;
       }},
      {"walls.pressure_term + delta_sph", [](PhysicsConfig& p) {
         p.walls.pressure_term = true;
         p.density.name = "delta_sph";
       }},
      {"walls.pressure_term + gradient correction + hydrostatic delta_sph", use_wall_pressure_term},
  };
  const Wave plunging{0.08, 1.0, 1.0}, standing{0.05, 0.8, 0.8};
  std::printf("case | variant | reached t [s] / end | first trip | rho/rho0 range | max E excess "
              "[J/m] | wall [s]\n");
  for (const Variant& v : variants) {
    const auto report = [&](const char* name, const RunSummary& s, double t_end) {
      std::printf("%s | %s | %.3f / %.2f | %s | %.3f..%.3f | %.3g | %.1f\n", name, v.name,
                  s.end.time_s, t_end, s.trip_monitor.empty() ? "none" : s.trip_monitor.c_str(),
                  s.rho_min_kg_m3 / 1000.0, s.rho_max_kg_m3 / 1000.0, s.excess_max_J_m, s.wall_s);
      std::fflush(stdout);
    };
    report("dam_break_wall", run(dam_break_wall(v.apply), 1.2, nullptr), 1.2);
    report("overtopping_jet", run(overtopping_jet(v.apply), 0.9, nullptr), 0.9);
    report("plunging_breaker", run(piston_flume(true, v.apply), 2.5, &plunging), 2.5);
    report("steep_wave_wall", run(piston_flume(false, v.apply), 2.0, &standing), 2.0);
  }
}

}  // namespace
}  // namespace coflume::sph
