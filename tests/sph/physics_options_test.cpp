// Every physics option is selected by name, runs, and an unknown name is an error listing the known
// names. Each combination below is stepped briefly on a small dam break: it must stay finite, keep
// its mass, lose no particle and keep particles out of the walls.

#include "sph/fluid.hpp"
#include "sph/physics/registry.hpp"
#include "test_tank.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace coflume::sph {
namespace {

FluidSetup small_column(const PhysicsConfig& physics_in) {
  PhysicsConfig physics = physics_in;
  physics.threads = 1;
  if (physics.walls.name == "dynamic_boundary") physics.walls.layers = 3;
  test::TankSpec tank;
  tank.length_m = 0.2;
  tank.height_m = 0.15;
  tank.fill_length_m = 0.06;
  tank.depth_m = 0.1;
  tank.d0_m = 0.005;
  return test::make_tank(tank, physics);
}

void expect_runs(const PhysicsConfig& physics, int steps = 300) {
  Fluid fluid(small_column(physics));
  const double mass0 = fluid.diagnostics().fluid_mass_kg_m;
  for (int s = 0; s < steps; ++s) fluid.step(fluid.stable_time_step());
  const Diagnostics d = fluid.diagnostics();
  EXPECT_TRUE(std::isfinite(d.kinetic_energy_J_m));
  EXPECT_EQ(d.fluid_mass_kg_m, mass0);
  EXPECT_EQ(d.particles_lost, 0);
  EXPECT_EQ(d.particles_in_walls, 0);
  EXPECT_GT(d.rho_min_kg_m3, 950.0);    // weakly compressible: a few per cent at most
  EXPECT_LT(d.rho_max_kg_m3, 1050.0);
  EXPECT_GT(d.kinetic_energy_J_m, 0.0);  // the column does collapse
}

TEST(PhysicsOptions, EveryKernelRuns) {
  for (const auto name : known_kernels()) {
    PhysicsConfig p;
    p.kernel.name = std::string(name);
    SCOPED_TRACE(p.kernel.name);
    expect_runs(p);
  }
}

TEST(PhysicsOptions, EveryViscosityRuns) {
  for (const auto name : known_viscosities()) {
    PhysicsConfig p;
    p.viscosity.name = std::string(name);
    SCOPED_TRACE(p.viscosity.name);
    expect_runs(p);
  }
}

TEST(PhysicsOptions, EveryDensityTreatmentAndIntegratorAndWallModelRuns) {
  for (const auto density : known_density_treatments()) {
    for (const auto time : known_time_integrators()) {
      for (const auto walls : known_wall_models()) {
        PhysicsConfig p;
        p.density.name = std::string(density);
        p.density.every_n_steps = 10;
        p.time.name = std::string(time);
        p.walls.name = std::string(walls);
        SCOPED_TRACE(p.density.name + " " + p.time.name + " " + p.walls.name);
        expect_runs(p, 150);
      }
    }
  }
}

// The combination that meets the still-water target (docs/physics.md): both corrections, with each
// wall model, through a collapse (free surface, impact).
TEST(PhysicsOptions, GradientAndHydrostaticCorrectionsRunWithEveryWallModel) {
  for (const auto walls : known_wall_models()) {
    PhysicsConfig p;
    p.kernel.gradient_correction = true;
    p.density.name = "delta_sph";
    p.density.hydrostatic_correction = true;
    p.walls.name = std::string(walls);
    SCOPED_TRACE(p.walls.name);
    expect_runs(p, 150);
    const Fluid fluid(small_column(p));
    const auto active = fluid.active_physics();
    EXPECT_NE(std::find(active.begin(), active.end(), "hydrostatic_correction=on"), active.end());
    EXPECT_NE(std::find(active.begin(), active.end(), "gradient_correction=on"), active.end());
  }
}

TEST(PhysicsOptions, XsphRuns) {
  PhysicsConfig p;
  p.xsph.enabled = true;
  expect_runs(p);
}

// Shepard filter (seed eqs. 12-13) on a uniform interior: the filtered density of an interior
// particle of a lattice at rest is the lattice's Shepard average, which equals rho where rho is
// uniform; near named structures only: particles far from them are untouched.
TEST(PhysicsOptions, PartialShepardFilterTouchesOnlyParticlesNearTheNamedStructure) {
  PhysicsConfig p;
  p.density.name = "shepard_filter";
  p.density.every_n_steps = 1;
  p.density.near_structures = {"right_wall"};
  p.density.within_m = 0.02;
  p.threads = 1;
  test::TankSpec tank;
  tank.length_m = 0.2;
  tank.depth_m = 0.1;
  tank.d0_m = 0.005;
  Fluid filtered(test::make_tank(tank, p));
  PhysicsConfig q = p;
  q.density.name = "continuity";
  Fluid plain(test::make_tank(tank, q));
  filtered.step(1e-5);
  plain.step(1e-5);
  const ParticleView a = filtered.particles(), b = plain.particles();
  int changed = 0;
  for (std::size_t i = 0; i < a.size; ++i) {
    ASSERT_EQ(a.id[i], b.id[i]);
    if (a.role[i] != ParticleRole::fluid) continue;
    if (a.rho[i] != b.rho[i]) {
      ++changed;
      EXPECT_GT(a.x[i], tank.length_m - 0.02 - 1e-9);   // only within 2 cm of the right wall
    }
  }
  EXPECT_GT(changed, 20);
}

TEST(PhysicsOptions, UnknownNamesAreErrorsListingTheKnownNames) {
  const auto expect_rejected = [](PhysicsConfig p, const std::string& key, const std::string& known) {
    try {
      Fluid fluid(small_column(p));
      FAIL() << "expected std::invalid_argument for " << key;
    } catch (const std::invalid_argument& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(key), std::string::npos) << m;
      EXPECT_NE(m.find(known), std::string::npos) << m;
    }
  };
  PhysicsConfig p;
  p.kernel.name = "gauss";
  expect_rejected(p, "kernel.name", "quadratic, cubic_spline, wendland_c2");
  p = {};
  p.viscosity.name = "none";
  expect_rejected(p, "viscosity.name", "sps_viscosity, artificial_viscosity, laminar_viscosity");
  p = {};
  p.density.name = "filter";
  expect_rejected(p, "density.name", "continuity, shepard_filter, delta_sph");
  p = {};
  p.time.name = "euler";
  expect_rejected(p, "time_integrator.name", "predictor_corrector, symplectic");
  p = {};
  p.walls.name = "ghost";
  expect_rejected(p, "walls.name", "repulsive_walls, dynamic_boundary");
  p = {};
  p.density.name = "shepard_filter";
  p.density.near_structures = {"breakwater"};
  p.density.within_m = 0.1;
  expect_rejected(p, "density.near_structures", "floor, left_wall, right_wall");
}

TEST(PhysicsOptions, ActivePhysicsNamesTheChoices) {
  PhysicsConfig p;
  const Fluid fluid(small_column(p));
  const auto active = fluid.active_physics();
  const std::vector<std::string> expected{"kernel=quadratic", "eos=tait", "viscosity=sps_viscosity",
                                          "density=continuity", "time=predictor_corrector",
                                          "walls=repulsive_walls", "xsph=off",
                                          "wall_strength=hardened"};
  EXPECT_EQ(active, expected);
}

TEST(PhysicsOptions, TimeStepBelowMinimumThrowsNamingTimeAndStep) {
  PhysicsConfig p;
  p.time.dt_min_s = 0.5e-3;   // above what the CFL condition allows here
  p.time.dt_max_s = 1.0;
  const Fluid fluid(small_column(p));
  try {
    (void)fluid.stable_time_step();
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("t = 0"), std::string::npos) << m;
    EXPECT_NE(m.find("step 0"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace coflume::sph
