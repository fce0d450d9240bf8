#pragma once
// What the SPH fluid is built from: the physics choices (by name, seed choice first) and the initial
// particles. This header is the contract between the scene loader (coupling/scene), the initial-state
// builder (sph/setup) and the solver (sph/fluid.hpp). Plain data, no defaults that hide a choice: the
// scene schema (coupling/scene) declares every key once with its unit, default and bounds and fills
// these structs; the numbers below are only there so a test can build a valid setup in a few lines,
// and they equal the schema's defaults (the seed study's choices; tests/coupling/scene_load_test.cpp
// checks that they agree). One has none: eos.depth_ref_m, which the scene derives from its geometry
// when it is 0 and the solver requires > 0.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace coflume::sph {

using Vec2 = Eigen::Vector2d;  // (x, z): x from the paddle's rest position into the flume, z up [m]

enum class ParticleRole : std::uint8_t { fluid = 0, wall = 1, paddle = 2 };

// One particle of the initial state, as the builder places it.
struct SeedParticle {
  Vec2 position = Vec2::Zero();          // [m]
  ParticleRole role = ParticleRole::fluid;
  Vec2 normal = Vec2::Zero();            // unit normal into the fluid, wall and paddle particles only
  double density_kg_m3 = 1000.0;         // hydrostatic for fluid, rho0 for boundaries
  std::uint16_t structure = 0;           // index into FluidSetup::structure_names (boundaries only)
  // Boundaries only: the length of wall line this particle stands for, half of each segment it
  // joins (the repulsive walls' pressure term integrates along the wall with it); 0 = the spacing.
  double wall_length_m = 0.0;
  // Boundaries only: how far behind the wall line the particle lies along its normal (at a vertex,
  // along the mitred normal); its mirror image in the fluid, the ghost node of mdbc_walls
  // (sph/physics/mdbc_walls.hpp), is at position + 2 wall_depth_m normal.
  double wall_depth_m = 0.0;
};

// Axis-aligned computational domain; a particle leaving it is lost (counted by the diagnostics).
struct Domain {
  double x_min_m = 0.0, x_max_m = 1.0, z_min_m = 0.0, z_max_m = 1.0;
};

// --- physics choices, each selected by its registered name (sph/physics/registry.cpp) ---

struct KernelChoice {
  std::string name = "quadratic";        // quadratic (seed eq. 3) | cubic_spline | wendland_c2
  double h_coef = 0.92;                  // h = h_coef * sqrt(2) * d0
  // Kernel gradient correction (Bonet & Lok 1999) of the fluid's neighbour sums in the momentum
  // equation: off (the seed) by default. sph/core/gradient_correction.hpp.
  bool gradient_correction = false;

  bool operator==(const KernelChoice&) const = default;
};

struct EquationOfState {                 // Tait, seed eq. 6/11
  double gamma = 7.0;
  double c0_coef = 10.0;                 // c0 = c0_coef * sqrt(g * depth_ref)
  double depth_ref_m = 0.0;              // depth used for c0 (the still-water depth); must be set (> 0)
  double rho0_kg_m3 = 1000.0;

  bool operator==(const EquationOfState&) const = default;
};

struct ViscosityChoice {
  std::string name = "sps_viscosity";    // sps_viscosity | artificial_viscosity | laminar_viscosity
  double alpha = 0.01;                   // artificial viscosity (Monaghan 1992)
  double nu_m2_s = 1.0e-6;               // kinematic viscosity (laminar and the laminar part of SPS)
  double smagorinsky_cs = 0.12;          // SPS (Dalrymple & Rogers 2006)
  double blin_ci = 0.0066;               // SPS isotropic part

  bool operator==(const ViscosityChoice&) const = default;
};

struct DensityTreatment {
  std::string name = "continuity";       // continuity (seed) | shepard_filter | delta_sph
  int every_n_steps = 30;                // shepard_filter (seed eqs. 12-13)
  std::vector<std::string> near_structures;  // shepard_filter only near these (empty: everywhere)
  double within_m = 0.0;                 // distance from those structures
  double delta = 0.1;                    // delta_sph coefficient (Molteni & Colagrossi 2009)
  bool hydrostatic_correction = false;   // delta_sph: diffuse only the non-hydrostatic density

  bool operator==(const DensityTreatment&) const = default;
};

struct TimeIntegration {
  std::string name = "predictor_corrector";  // predictor_corrector (Monaghan 1989) | symplectic
  double cfl = 0.2;                      // Monaghan & Kos (1999) variable dt factor
  double dt_min_s = 1.0e-8;              // below this the run stops: the step has collapsed
  double dt_max_s = 1.0e-3;

  bool operator==(const TimeIntegration&) const = default;
};

struct WallModel {
  // repulsive_walls (Monaghan & Kos 1999) | dynamic_boundary (Crespo et al. 2007) | adami_walls
  // (Adami, Hu & Adams 2012, sph/physics/adami_walls.hpp) | mdbc_walls (English et al. 2022,
  // sph/physics/mdbc_walls.hpp)
  std::string name = "repulsive_walls";
  double spacing_coef = 1.0;             // boundary particle spacing / d0
  // layers of boundary particles (dynamic_boundary needs >= 2; adami_walls and mdbc_walls take at least as many as
  // fill the kernel support, sph/setup/boundary_particles.hpp boundary_layers)
  int layers = 1;
  // adami_walls and mdbc_walls only: "free_slip" (only the normal velocity mirrored: no shear at the wall; the
  // default, since the boundary layer of a real wall is far thinner than d0) or "no_slip" (the whole
  // velocity mirrored: the viscous term holds the fluid at the wall's velocity; with artificial
  // viscosity that is a wall friction of nu = alpha h c0 / 8, far above water's).
  std::string slip = "free_slip";
  // adami_walls and mdbc_walls only: delta-SPH's density diffusion takes the boundary particles as
  // neighbours of the fluid (true, the default) or runs between fluid particles only (false).
  bool delta_sph_across_wall = true;
  // adami_walls and mdbc_walls only: the boundary particles' velocity in the fluid's continuity sum,
  // "wall" (the wall's own motion: zero, the paddle's for paddle particles; the default), with which
  // the fluid's density follows the kernel sum of the particles' positions, or "mirrored" (the
  // velocity the slip imposes, as in the momentum sum) (sph/physics/adami_walls.hpp).
  std::string continuity_velocity = "wall";
  // adami_walls and mdbc_walls only: the approach speed, in units of c0, that the short-range guard
  // stops (its energy e = (guard_speed_coef c0)^2 / 2; sph/physics/adami_walls.hpp).
  double guard_speed_coef = 0.25;
  // repulsive_walls only: "seed" (Monaghan & Kos / SPHysics eps terms) or "hardened" (a surface
  // floor that holds a lone particle against gravity, and an approach term scaled by c_ref with a
  // cap of 3), sph/physics/repulsive_walls.hpp.
  std::string strength = "hardened";
  // repulsive_walls only: the wall force's own length h_w = range_h_coef sqrt(2) d0 (range 2 h_w,
  // amplitude 0.01 c_ref^2 / h_w); 0 (default) = the kernel's h, as Monaghan & Kos and the seed.
  // A wide kernel otherwise holds the fluid 2h off every wall (docs/physics.md).
  double range_h_coef = 0.0;
  // repulsive_walls only: add the pressure force, hydrostatic gradient and continuity of the fluid
  // that the kernel misses behind the wall line, boundary integrals along the wall
  // (sph/physics/repulsive_walls.hpp); the repulsion then only guards (no eps(z) depth term, the
  // seed's floor e_s). Off in the seed.
  bool pressure_term = false;

  bool operator==(const WallModel&) const = default;
};

struct XsphChoice {
  bool enabled = false;                  // off in the seed (its instabilities, seed p. 6)
  double epsilon = 0.5;

  bool operator==(const XsphChoice&) const = default;
};

// Run-time health checks after every step (sph/monitors/step_monitors.hpp, docs/stability.md). A
// failed check throws sph::MonitorTrip (sph/monitors/monitor_trip.hpp); Fluid::last_good_state()
// then holds the most recent state that passed every check.
struct MonitorConfig {
  bool enabled = true;                   // all monitors; off: no checks and no good-state copies
  bool check_finite = true;              // NaN or infinite x, z, u, w, rho of any fluid particle
  bool check_density = true;             // rho / rho0 of an active fluid particle outside the bounds
  double density_ratio_min = 0.8;        // [-] rho / rho0 lower bound
  double density_ratio_max = 1.25;       // [-] rho / rho0 upper bound
  bool check_lost = true;                // fluid particles that left the domain
  std::int64_t max_lost_particles = 0;   // trip when more than this many are lost
  bool check_in_walls = true;            // fluid particles behind a wall (run every full check)
  std::int64_t max_particles_in_walls = 0;  // trip when more than this many are behind a wall
  bool check_time_step = true;           // stable dt below a fraction of the initial stable dt
  double dt_collapse_fraction = 0.02;    // [-] trip when dt_stable < this * dt_stable(t = 0)
  bool check_energy = true;              // E_kin + E_pot above E(0) + paddle work + tolerance
  double energy_tolerance = 0.02;        // [-] allowed growth, times M g (still level - lowest fluid z)
  double paddle_work_margin = 0.25;      // [-] extra allowance, times the integral of |F_paddle U| dt
  int full_check_every_n_steps = 10;     // wall check and good-state copy every N steps (>= 1)

  bool operator==(const MonitorConfig&) const = default;
};

struct PhysicsConfig {
  KernelChoice kernel;
  EquationOfState eos;
  ViscosityChoice viscosity;
  DensityTreatment density;
  TimeIntegration time;
  WallModel walls;
  XsphChoice xsph;
  MonitorConfig monitors;
  double gravity_m_s2 = 9.81;
  // Settling before the run: the fluid steps this long with the paddle at rest, then that state is
  // the initial one (time and step count 0, the energy monitor rebased). The built lattice is not
  // in equilibrium next to repulsive walls (the first row sits d0/2 off the wall line, the force's
  // equilibrium is closer), so the surface near the paddle moves by a few tenths of d0 in the first
  // half second; a paddle gauge tared at t = 0 would carry that as a bias (docs/coupling.md).
  double settle_s = 0.0;
  int threads = 0;                       // OpenMP threads; 0 = what OpenMP chooses
  // Precision of the pair arithmetic in the density and momentum sums: "double" (default) or
  // "float" (eight float lanes, faster; positions stay double). sph/core/rate_evaluation.hpp.
  std::string pair_arithmetic = "double";

  bool operator==(const PhysicsConfig&) const = default;
};

struct FluidSetup {
  Domain domain;
  double d0_m = 0.01;                    // initial particle spacing
  double still_water_level_m = 0.325;    // z of the still surface (hydrostatic initial pressure)
  PhysicsConfig physics;
  std::vector<std::string> structure_names;  // names of the solid polylines, indexed by SeedParticle::structure
  std::vector<SeedParticle> particles;   // the initial state, built by sph/setup
};

}  // namespace coflume::sph
