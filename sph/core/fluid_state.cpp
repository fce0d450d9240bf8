#include "sph/core/fluid_state.hpp"

#include "sph/physics/registry.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace coflume::sph {

namespace {

constexpr double kFarAway_m = 1.0e10;   // padding particles sit here: never within any support

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

void validate(const FluidSetup& s) {
  const PhysicsConfig& p = s.physics;
  require(s.d0_m > 0.0, "d0_m: expected > 0");
  require(p.kernel.h_coef > 0.0, "kernel.h_coef: expected > 0");
  require(p.eos.gamma > 0.0, "eos.gamma: expected > 0");
  require(p.eos.c0_coef > 0.0, "eos.c0_coef: expected > 0");
  require(p.eos.depth_ref_m > 0.0, "eos.depth_ref_m: expected > 0");
  require(p.eos.rho0_kg_m3 > 0.0, "eos.rho0_kg_m3: expected > 0");
  require(p.gravity_m_s2 > 0.0, "gravity_m_s2: expected > 0");
  require(p.time.cfl > 0.0 && p.time.cfl <= 1.0, "time.cfl: expected in (0, 1]");
  require(p.time.dt_min_s > 0.0 && p.time.dt_min_s < p.time.dt_max_s,
          "time.dt_min_s/dt_max_s: expected 0 < dt_min_s < dt_max_s");
  require(p.walls.spacing_coef > 0.0, "walls.spacing_coef: expected > 0");
  require(p.threads >= 0, "threads: expected >= 0 (0: OpenMP default)");
  require(s.domain.x_min_m < s.domain.x_max_m && s.domain.z_min_m < s.domain.z_max_m,
          "domain: expected x_min_m < x_max_m and z_min_m < z_max_m");
  require(!s.particles.empty(), "particles: expected at least one particle");
  require(s.particles.size() < (std::size_t{1} << 31), "particles: at most 2^31 - 1 particles");
  require_known_name("kernel.name", p.kernel.name, known_kernels());
  require_known_name("viscosity.name", p.viscosity.name, known_viscosities());
  require_known_name("density.name", p.density.name, known_density_treatments());
  require_known_name("time_integrator.name", p.time.name, known_time_integrators());
  require_known_name("walls.name", p.walls.name, known_wall_models());
}

template <class T>
void allocate(AlignedVector<T>& v, std::size_t n, T pad) {
  v.assign(n + ParticleStore::kPadding, pad);
}

}  // namespace

FluidState::FluidState(FluidSetup s)
    : setup((validate(s), std::move(s))),
      d0_m(setup.d0_m),
      model{CellGrid{},
            make_kernel(setup.physics.kernel.name,
                        setup.physics.kernel.h_coef * std::sqrt(2.0) * setup.d0_m),
            Viscosity{},
            TaitEquationOfState(setup.physics.eos.rho0_kg_m3, setup.physics.eos.gamma,
                                setup.physics.eos.c0_coef *
                                    std::sqrt(setup.physics.gravity_m_s2 *
                                              setup.physics.eos.depth_ref_m)),
            std::nullopt, std::nullopt, std::nullopt, std::nullopt, std::nullopt, std::nullopt},
      integrator(make_time_integrator(setup.physics.time.name)),
      time_step{setup.physics.time.cfl} {
  const PhysicsConfig& phys = setup.physics;
  const double h = phys.kernel.h_coef * std::sqrt(2.0) * d0_m;
  const double rho0 = phys.eos.rho0_kg_m3;
  const double c0 = model.eos.c0_m_s;
  model.h_m = h;
  model.eta2_m2 = 0.01 * h * h;
  model.gravity_m_s2 = phys.gravity_m_s2;
  model.threads = phys.threads > 0 ? phys.threads : omp_get_max_threads();
  model.lanes = fastest_lane_width();
  model.viscosity = make_viscosity(phys.viscosity, h, d0_m, c0);
  const bool dynamic = phys.walls.name == DynamicBoundary::kName;
  const bool adami = lays_wall_layers(phys.walls.name);   // adami_walls or mdbc_walls
  if (dynamic) {
    model.dynamic_boundary = DynamicBoundary{rho0};
  } else if (adami) {
    model.adami_walls = AdamiWalls{AdamiWalls::parse_slip(phys.walls.slip), rho0, model.eos.b_pa,
                                   model.eos.gamma, phys.gravity_m_s2};
    model.adami_walls->guard_range_m = AdamiWalls::kGuardRangeInD0 * d0_m;
    model.adami_walls->delta_sph_across_wall = phys.walls.delta_sph_across_wall;
    model.adami_walls->continuity_at_wall_velocity =
        AdamiWalls::parse_continuity_velocity(phys.walls.continuity_velocity);
    model.adami_walls->guard_energy_m2_s2 = AdamiWalls::guard_energy_of(phys.walls.guard_speed_coef, c0);
    if (phys.walls.name == MdbcWalls::kName) model.mdbc_walls = MdbcWalls::from_setup(setup);
  } else {
    const double depth = setup.still_water_level_m - setup.domain.z_min_m;
    // The wall's amplitude is that of c0 = 10 sqrt(g depth_ref) whatever c0 (repulsive_walls.hpp).
    constexpr double kWallReferenceSpeedCoef = 10.0;
    const double c_ref =
        kWallReferenceSpeedCoef * std::sqrt(phys.gravity_m_s2 * phys.eos.depth_ref_m);
    // The wall pairs are found in the kernel's cells: the wall's range may not exceed the kernel's.
    require(phys.walls.range_h_coef >= 0.0 && phys.walls.range_h_coef <= phys.kernel.h_coef,
            "walls.range_h_coef: expected 0 (the kernel's h) or a value in (0, kernel.h_coef]");
    const double h_wall = phys.walls.range_h_coef > 0.0 ? phys.walls.range_h_coef * std::sqrt(2.0) * d0_m : h;
    model.repulsive_walls = RepulsiveWalls{h_wall, phys.walls.spacing_coef * d0_m,
                                           setup.still_water_level_m,
                                           depth > 0.0 ? depth : phys.eos.depth_ref_m, c0, c_ref};
    // The builder leaves the first fluid row d0/2 from the wall line (sph/setup).
    model.repulsive_walls->choose_strength(phys.walls.strength, 0.5 * d0_m, phys.gravity_m_s2);
    if (phys.walls.pressure_term) {
      // The sums along the wall line stand for everything behind it: a second layer would count it twice.
      require(phys.walls.layers == 1, "walls.pressure_term: expected walls.layers 1 with repulsive_walls, got " +
                                          std::to_string(phys.walls.layers));
      RepulsiveWalls& w = *model.repulsive_walls;
      w.use_pressure_term();
      w.wall_length_by_id.assign(setup.particles.size(), 0.0);
      for (std::size_t k = 0; k < setup.particles.size(); ++k) {
        const SeedParticle& sp = setup.particles[k];
        if (sp.role == ParticleRole::fluid) continue;
        require(sp.wall_length_m >= 0.0, "particles[" + std::to_string(k) +
                                             "].wall_length_m: expected >= 0 (0: the spacing)");
        w.wall_length_by_id[k] = sp.wall_length_m > 0.0 ? sp.wall_length_m : w.spacing_m;
      }
    }
  }
  if (phys.density.name == "delta_sph") {
    require(phys.density.delta >= 0.0, "density.delta: expected >= 0");
    model.delta_sph = DeltaSph{phys.density.delta * h * c0, model.eta2_m2,
                               phys.density.hydrostatic_correction ? phys.gravity_m_s2 : 0.0,
                               1.0 / (c0 * c0)};
  } else if (phys.density.name == ShepardFilter::kName) {
    std::vector<std::uint16_t> ids;
    for (const std::string& name : phys.density.near_structures) {
      const auto it = std::find(setup.structure_names.begin(), setup.structure_names.end(), name);
      if (it == setup.structure_names.end()) {
        std::string list;
        for (const auto& k : setup.structure_names) list += (list.empty() ? "" : ", ") + k;
        throw std::invalid_argument("density.near_structures: unknown structure '" + name +
                                    "'; known: " + list);
      }
      ids.push_back(static_cast<std::uint16_t>(it - setup.structure_names.begin()));
    }
    shepard.emplace(phys.density.every_n_steps, std::move(ids), phys.density.within_m);
  }
  if (phys.xsph.enabled) model.xsph = Xsph{phys.xsph.epsilon};
  model.gradient_correction = phys.kernel.gradient_correction;
  if (phys.pair_arithmetic != "double" && phys.pair_arithmetic != "float")
    throw std::invalid_argument("pair_arithmetic: expected 'double' or 'float', got '" + phys.pair_arithmetic + "'");
  model.float_pairs = phys.pair_arithmetic == "float";
  terms = IntegrationTerms{phys.xsph.enabled, dynamic, rho0};

  // Grid over the domain and every initial particle, cells of the kernel support.
  double x_lo = setup.domain.x_min_m, x_hi = setup.domain.x_max_m;
  double z_lo = setup.domain.z_min_m, z_hi = setup.domain.z_max_m;
  for (const SeedParticle& sp : setup.particles) {
    x_lo = std::min(x_lo, sp.position.x());
    x_hi = std::max(x_hi, sp.position.x());
    z_hi = std::max(z_hi, sp.position.y());
    z_lo = std::min(z_lo, sp.position.y());
  }
  model.grid = CellGrid::covering(x_lo, x_hi, z_lo, z_hi, 2.0 * h);

  // Particles: fluid first, then boundary, each in setup order; id = index in the setup.
  ParticleStore& ps = particles;
  ps.size = setup.particles.size();
  ps.fluid_count = static_cast<std::size_t>(
      std::count_if(setup.particles.begin(), setup.particles.end(),
                    [](const SeedParticle& sp) { return sp.role == ParticleRole::fluid; }));
  const std::size_t n = ps.size, nb = ps.size - ps.fluid_count;
  for (auto* v : {&ps.x, &ps.z}) allocate(*v, n, kFarAway_m);
  for (auto* v : {&ps.u, &ps.w, &ps.p, &ps.mass, &ps.p_over_rho2, &ps.x0, &ps.z0, &ps.u0, &ps.w0})
    allocate(*v, n, 0.0);
  allocate(ps.rho, n, rho0);
  allocate(ps.rho0, n, rho0);
  allocate(ps.id, n, std::uint32_t{0});
  allocate(ps.role, n, ParticleRole::wall);
  allocate(ps.structure, n, std::uint16_t{0});
  for (auto* v : {&ps.ax, &ps.az, &ps.drho}) allocate(*v, n, 0.0f);
  if (std::holds_alternative<SpsViscosity>(model.viscosity)) {
    for (auto* v : {&ps.sps_xx, &ps.sps_xz, &ps.sps_zz}) allocate(*v, n, 0.0f);
  }
  if (model.xsph) {
    for (auto* v : {&ps.xsph_u, &ps.xsph_w}) allocate(*v, n, 0.0f);
  }
  if (model.gradient_correction) {
    for (auto* v : {&ps.kgc_xx, &ps.kgc_zz}) allocate(*v, n, 1.0f);
    allocate(ps.kgc_xz, n, 0.0f);
  }
  for (auto* v : {&ps.rest_x, &ps.rest_z, &ps.normal_x, &ps.normal_z}) allocate(*v, nb, 0.0);
  if (model.repulsive_walls && model.repulsive_walls->pressure_term) allocate(ps.wall_p, nb, 0.0);

  const double fluid_mass = rho0 * d0_m * d0_m;
  const double spacing = phys.walls.spacing_coef * d0_m;
  const double boundary_mass = model.boundary_in_sums() ? rho0 * spacing * spacing : fluid_mass;
  std::size_t next_fluid = 0, next_boundary = ps.fluid_count;
  for (std::size_t k = 0; k < n; ++k) {
    const SeedParticle& sp = setup.particles[k];
    const bool fluid = sp.role == ParticleRole::fluid;
    const std::size_t i = fluid ? next_fluid++ : next_boundary++;
    require(sp.density_kg_m3 > 0.0 && std::isfinite(sp.density_kg_m3),
            "particles[" + std::to_string(k) + "].density_kg_m3: expected > 0");
    ps.x[i] = sp.position.x();
    ps.z[i] = sp.position.y();
    ps.rho[i] = sp.density_kg_m3;
    ps.id[i] = static_cast<std::uint32_t>(k);
    ps.role[i] = sp.role;
    ps.structure[i] = fluid ? 0 : sp.structure;
    ps.mass[i] = fluid ? fluid_mass : boundary_mass;
    if (!fluid) {
      const double len = sp.normal.norm();
      require(std::abs(len - 1.0) < 1.0e-6,
              "particles[" + std::to_string(k) +
                  "].normal: expected a unit normal into the fluid for a boundary particle");
      const std::size_t b = i - ps.fluid_count;
      ps.rest_x[b] = sp.position.x();
      ps.rest_z[b] = sp.position.y();
      ps.normal_x[b] = sp.normal.x() / len;
      ps.normal_z[b] = sp.normal.y() / len;
    }
  }
  update_neighbour_lists();
  evaluate_rates_now();
}

namespace {
// Adds the wall time of its scope to `seconds`.
class ScopeWallTime {
 public:
  explicit ScopeWallTime(double& seconds) : seconds_(seconds), start_(std::chrono::steady_clock::now()) {}
  ~ScopeWallTime() { seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  ScopeWallTime(const ScopeWallTime&) = delete;
  ScopeWallTime& operator=(const ScopeWallTime&) = delete;

 private:
  double& seconds_;
  std::chrono::steady_clock::time_point start_;
};
}  // namespace

void FluidState::update_neighbour_lists() {
  const ScopeWallTime timed(phase_wall.neighbour_lists_s);
  sort_fluid_by_cell(model.grid, setup.domain, particles, fluid_cells, scratch, model.threads);
  sort_boundary_by_cell(model.grid, particles, boundary_cells, scratch, model.threads);
  split_among_threads(model.grid, fluid_cells, boundary_cells, model.boundary_in_sums(), model.threads,
                      split);
}

void FluidState::evaluate_rates_now() {
  const ScopeWallTime timed(phase_wall.rates_s);
  limits = evaluate_rates(model, lists(), particles);
}

void FluidState::place_paddle(const PaddleMotion& m, double acceleration_m_s2) {
  if (model.adami_walls) {
    model.adami_walls->paddle_u_m_s = m.velocity_m_s;
    model.adami_walls->paddle_a_m_s2 = acceleration_m_s2;
  }
  paddle_acceleration_m_s2 = acceleration_m_s2;
  ParticleStore& ps = particles;
  for (std::size_t i = ps.fluid_count; i < ps.size; ++i) {
    if (ps.role[i] != ParticleRole::paddle) continue;
    ps.x[i] = ps.rest_x[i - ps.fluid_count] + m.displacement_m;
    ps.u[i] = m.velocity_m_s;
  }
}

void FluidState::step(double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw std::invalid_argument("step: dt_s expected finite and > 0, got " + std::to_string(dt_s));
  }
  // Paddle trajectory over the step; without set_paddle_motion the paddle holds still.
  const PaddleMotion rest{paddle_now.displacement_m, 0.0};
  const PaddleTrajectory paddle{time_s, dt_s, motion_set ? next_start : paddle_now,
                                motion_set ? next_end : rest};
  motion_set = false;
  // Rates at t^n: kept from the end of the last step unless the paddle's start state changed.
  // (The acceleration, which only adami_walls reads, is left out of this test: the cubic of this step
  // starts with another dU/dt than the last one ended with, and a second evaluation per step for that
  // alone would cost a third of the step; the rates at t^n keep the last step's end value.)
  if (paddle.start.displacement_m != paddle_now.displacement_m ||
      paddle.start.velocity_m_s != paddle_now.velocity_m_s) {
    paddle_now = paddle.start;
    place_paddle(paddle_now, paddle.acceleration_at(time_s));
    update_neighbour_lists();
    evaluate_rates_now();
  }
  std::visit(
      [&](const auto& scheme) {
        save_step_start(terms, split, particles);
        scheme.predict(terms, split, dt_s, particles);       // to t + dt/2 with the rates at t^n
        place_paddle(paddle.at(time_s + 0.5 * dt_s), paddle.acceleration_at(time_s + 0.5 * dt_s));
        evaluate_rates_now();                                // seed eqs. 8-9 at t + dt/2
        scheme.correct(terms, split, dt_s, particles);       // to t + dt
      },
      integrator);
  paddle_now = paddle.end;
  place_paddle(paddle_now, paddle.acceleration_at(time_s + dt_s));
  time_s += dt_s;
  ++steps;
  last_dt_s = dt_s;
  update_neighbour_lists();
  if (shepard && shepard->due(steps)) shepard->apply(model, lists(), particles);  // eqs. 12-13
  evaluate_rates_now();                                      // rates at t^{n+1}, and the next dt
}

}  // namespace coflume::sph
