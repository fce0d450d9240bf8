// Every scene key, declared once: key, unit, default, bounds, description. Loading, validation and
// docs/scene_format.md all come from these declarations (STYLE.md 8). Defaults are the seed study's
// choices (Didier et al., seed paper, "SPH numerical model").
#include "coupling/scene/scene_schema.hpp"

#include "coupling/cosim/time.hpp"
#include "coupling/io/signal_name.hpp"

#include "sph/physics/registry.hpp"
#include "sph/setup/polygon_geometry.hpp"
#include "wavemaker/registry.hpp"

#include <fmt/format.h>

#include <limits>
#include <set>

namespace coflume::scene {

namespace {

// A step of the run's clock: at least one tick (1 ns), at most the longest run (coupling/cosim/time.hpp).
const Bounds kClockStep = Bounds::closed(cosim::seconds_per_tick, cosim::max_scene_time_s);
// A time scale of the controller (a wave period, a loop's corner period or time constant): at least
// 1 ms. Its ODE solver (Adams-Moulton) fails on loops faster than about a microsecond, and no
// wavemaker's are near either.
const Bounds kControllerTime = Bounds::at_least(1e-3);

std::vector<std::string> to_strings(std::span<const std::string_view> names) {
  return {names.begin(), names.end()};
}

// The registries list the seed study's choice first: it is the default.
std::optional<std::string> seed_choice(std::span<const std::string_view> names) {
  return std::string(names.front());
}

Section<sph::Domain> domain_section() {
  return Section<sph::Domain>("domain", "Axis-aligned computational domain; fluid leaving it is lost.")
      .real("x_min_m", &sph::Domain::x_min_m, "m", std::nullopt, Bounds::none(), "left edge")
      .real("x_max_m", &sph::Domain::x_max_m, "m", std::nullopt, Bounds::none(), "right edge")
      .real("z_min_m", &sph::Domain::z_min_m, "m", std::nullopt, Bounds::none(), "bottom edge")
      .real("z_max_m", &sph::Domain::z_max_m, "m", std::nullopt, Bounds::none(), "top edge")
      .check([](const sph::Domain& d, const YAML::Node& n, const LoadContext& ctx,
                const std::string& path) {
        if (!(d.x_max_m > d.x_min_m))
          ctx.fail(n["x_max_m"], join_path(path, "x_max_m"), "expected x_max_m > x_min_m");
        if (!(d.z_max_m > d.z_min_m))
          ctx.fail(n["z_max_m"], join_path(path, "z_max_m"), "expected z_max_m > z_min_m");
      });
}

Section<GeometryInput> geometry_section() {
  auto wall = Section<sph::WallPolyline>(
                  "wall", "A solid boundary polyline; the fluid lies on the LEFT of the direction of "
                          "travel (a floor drawn towards +x has the fluid above it).")
                  .text("name", &sph::WallPolyline::name, std::nullopt,
                        "name of the structure (probes and the partial Shepard filter refer to it)")
                  .points("points_m", &sph::WallPolyline::points, "m", 2, "vertices [[x, z], ...]");
  auto paddle =
      Section<sph::PaddleSpec>("paddle",
                               "The piston paddle: a vertical moving wall, fluid on its +x side.")
          .real("rest_x_m", &sph::PaddleSpec::rest_x_m, "m", 0.0, Bounds::none(),
                "x of the paddle at rest (X = 0)")
          .real("z_bottom_m", &sph::PaddleSpec::z_bottom_m, "m", std::nullopt, Bounds::none(),
                "lower end")
          .real("z_top_m", &sph::PaddleSpec::z_top_m, "m", std::nullopt, Bounds::none(), "upper end")
          .check([](const sph::PaddleSpec& p, const YAML::Node& n, const LoadContext& ctx,
                    const std::string& path) {
            if (!(p.z_top_m > p.z_bottom_m))
              ctx.fail(n["z_top_m"], join_path(path, "z_top_m"), "expected z_top_m > z_bottom_m");
          });
  auto fill = Section<sph::FillRegion>("fill", "A region filled with water up to a level.")
                  .text("name", &sph::FillRegion::name, std::nullopt, "name of the fill")
                  .points("polygon_m", &sph::FillRegion::polygon, "m", 3,
                          "polygon vertices [[x, z], ...] (closed implicitly)")
                  .real("level_m", &sph::FillRegion::fill_level_m, "m", std::nullopt,
                        Bounds::none(), "z of this fill's free surface");
  return Section<GeometryInput>("geometry", "Solid walls, the paddle and the water fills.")
      .list("walls", &GeometryInput::walls, wall, 1, "solid boundary polylines")
      .optional_section("paddle", &GeometryInput::paddle, paddle, "the moving paddle")
      .list("fills", &GeometryInput::fills, fill, 1, "water fill regions")
      .real("wall_clearance_coef", &GeometryInput::wall_clearance_coef, "", 0.5,
            Bounds::closed(0.0, 2.0),
            "lattice points closer than this times d0 to a wall or the paddle are not filled")
      .optional_point("lattice_origin_m", &GeometryInput::lattice_origin_m, "m",
                      "a point of the fluid lattice (points at origin + (i+1/2, j+1/2) d0); "
                      "absent: the domain's lower-left corner. Set it to the paddle foot so the "
                      "first column sits d0/2 from the paddle.");
}

Section<sph::PhysicsConfig> physics_section() {
  using sph::PhysicsConfig;
  auto kernel =
      Section<sph::KernelChoice>("kernel", "Smoothing kernel W(r, h), 2D-normalised.")
          .selector("name", &sph::KernelChoice::name, to_strings(sph::known_kernels()), seed_choice(sph::known_kernels()),
                    "kernel (quadratic: Johnson et al. 1996, the seed's eq. 3)")
          .real("h_coef", &sph::KernelChoice::h_coef, "", 0.92, Bounds::closed(0.5, 3.0),
                "h = h_coef * sqrt(2) * d0")
          .flag("gradient_correction", &sph::KernelChoice::gradient_correction, false,
                "renormalise the kernel gradient of the momentum sums, L_a = (sum_b V_b r_ba x grad W_ab)^-1 "
                "(Bonet & Lok 1999), blended out where the support is truncated (surface, walls)");
  auto eos =
      Section<sph::EquationOfState>("equation_of_state",
                                    "Tait equation P = B((rho/rho0)^gamma - 1), B = c0^2 rho0/gamma "
                                    "(seed eq. 6).")
          .real("gamma", &sph::EquationOfState::gamma, "", 7.0, Bounds::closed(1.0, 10.0),
                "polytropic exponent")
          .real("c0_coef", &sph::EquationOfState::c0_coef, "", 10.0, Bounds::closed(1.0, 100.0),
                "c0 = c0_coef * sqrt(g * depth_ref_m)")
          .real("depth_ref_m", &sph::EquationOfState::depth_ref_m, "m", 0.0,
                Bounds::non_negative(),
                "depth for c0; 0 takes the still-water depth above the lowest fill vertex")
          .real("rho0_kg_m3", &sph::EquationOfState::rho0_kg_m3, "kg/m^3", 1000.0,
                Bounds::positive(), "reference density");
  auto viscosity =
      Section<sph::ViscosityChoice>("viscosity", "Viscous term Pi_ab of the momentum equation (seed eq. 8).")
          .selector("name", &sph::ViscosityChoice::name, to_strings(sph::known_viscosities()), seed_choice(sph::known_viscosities()),
                    "sps_viscosity: Gotoh et al. 2001 as in Dalrymple & Rogers 2006; "
                    "artificial_viscosity: Monaghan 1992; laminar_viscosity: Lo & Shao 2002")
          .real("alpha", &sph::ViscosityChoice::alpha, "", 0.01, Bounds::closed(0.0, 1.0),
                "artificial viscosity coefficient", {"artificial_viscosity"})
          .real("nu_m2_s", &sph::ViscosityChoice::nu_m2_s, "m^2/s", 1.0e-6, Bounds::non_negative(),
                "kinematic viscosity (laminar part)", {"sps_viscosity", "laminar_viscosity"})
          .real("smagorinsky_cs", &sph::ViscosityChoice::smagorinsky_cs, "", 0.12,
                Bounds::closed(0.0, 1.0), "Smagorinsky constant", {"sps_viscosity"})
          .real("blin_ci", &sph::ViscosityChoice::blin_ci, "", 0.0066, Bounds::closed(0.0, 1.0),
                "isotropic SPS constant (Blin et al. 2002)", {"sps_viscosity"});
  auto density =
      Section<sph::DensityTreatment>("density", "How density evolves: continuity (seed eq. 9) and "
                                                "optional filter or diffusion.")
          .selector("name", &sph::DensityTreatment::name, to_strings(sph::known_density_treatments()),
                    seed_choice(sph::known_density_treatments()),
                    "continuity: eq. 9 only (seed); shepard_filter: eqs. 12-13 every N steps; "
                    "delta_sph: Molteni & Colagrossi 2009 diffusion")
          .integer("every_n_steps", &sph::DensityTreatment::every_n_steps, 30,
                   Bounds::at_least(1), "filter period in steps", {"shepard_filter"})
          .names("near_structures", &sph::DensityTreatment::near_structures,
                 "filter only near these walls (empty: everywhere)", {"shepard_filter"})
          .real("within_m", &sph::DensityTreatment::within_m, "m", 0.0, Bounds::non_negative(),
                "distance from near_structures inside which the filter acts", {"shepard_filter"})
          .real("delta", &sph::DensityTreatment::delta, "", 0.1, Bounds::closed(0.0, 1.0),
                "diffusion coefficient", {"delta_sph"})
          .flag("hydrostatic_correction", &sph::DensityTreatment::hydrostatic_correction, false,
                "diffuse only the non-hydrostatic part of the density difference, "
                "[p_b - p_a - (rho_a + rho_b)/2 g (z_a - z_b)] / c0^2 (after Fourtakas et al. 2019)", {"delta_sph"});
  auto time =
      Section<sph::TimeIntegration>("time_integrator",
                                    "Time stepping with variable dt after Monaghan & Kos (1999).")
          .selector("name", &sph::TimeIntegration::name, to_strings(sph::known_time_integrators()),
                    seed_choice(sph::known_time_integrators()), "predictor_corrector: Monaghan 1989 (seed); symplectic")
          .real("cfl", &sph::TimeIntegration::cfl, "", 0.2, Bounds::open_closed(0.0, 1.0),
                "CFL factor of the variable time step")
          .real("dt_min_s", &sph::TimeIntegration::dt_min_s, "s", 1.0e-8, kClockStep,
                "a step below this stops the run (collapse)")
          .real("dt_max_s", &sph::TimeIntegration::dt_max_s, "s", 1.0e-3, Bounds::positive(),
                "upper bound of the time step")
          .check([](const sph::TimeIntegration& t, const YAML::Node& n, const LoadContext& ctx,
                    const std::string& path) {
            if (!(t.dt_max_s > t.dt_min_s))
              ctx.fail(n, join_path(path, "dt_max_s"), "expected dt_max_s > dt_min_s");
          });
  auto walls =
      Section<sph::WallModel>("walls", "Boundary model for walls and paddle.")
          .selector("name", &sph::WallModel::name, to_strings(sph::known_wall_models()), seed_choice(sph::known_wall_models()),
                    "repulsive_walls: Monaghan & Kos 1999 (seed); dynamic_boundary: Crespo et al. 2007; "
                    "adami_walls: Adami, Hu & Adams 2012, boundary particles take the fluid's extrapolated "
                    "pressure and mirrored velocity; mdbc_walls: English et al. 2022 (mDBC), the same layers take the "
                    "density interpolated to first order at their mirror image in the fluid (docs/physics.md)")
          .real("spacing_coef", &sph::WallModel::spacing_coef, "", 1.0, Bounds::closed(0.25, 2.0),
                "boundary particle spacing / d0")
          .integer("layers", &sph::WallModel::layers, 1, Bounds::closed(1, 6),
                   "layers of boundary particles; adami_walls and mdbc_walls lay at least as many as fill the kernel "
                   "support (3 for h_coef 0.92, 4 for 1.3), the first d0/2 behind the wall line")
          .text("slip", &sph::WallModel::slip, "free_slip",
                "free_slip: only the normal velocity mirrored at the wall, no shear (a real wall's boundary "
                "layer is far thinner than d0); no_slip: the whole velocity mirrored, the viscous term holds "
                "the fluid at the wall's velocity (with artificial viscosity a wall friction of "
                "nu = alpha h c0 / 8)",
                {"adami_walls", "mdbc_walls"})
          .flag("delta_sph_across_wall", &sph::WallModel::delta_sph_across_wall, true,
                "delta-SPH's density diffusion takes the boundary particles as the fluid's neighbours (their "
                "density is the fluid's extrapolated to them); false: between fluid particles only, which held the "
                "stability suite's overtopping jet with mdbc_walls but not the LNEC case (docs/stability.md)",
                {"adami_walls", "mdbc_walls"})
          .text("continuity_velocity", &sph::WallModel::continuity_velocity, "wall",
                "the boundary particles' velocity in the fluid's continuity sum: wall (the wall's own motion: "
                "zero, the paddle's on the paddle), with which the density follows the kernel sum of the "
                "positions near a wall; mirrored (the slip's, as in the momentum sum) (docs/physics.md, Adami "
                "walls, and \"Level under waves\")",
                {"adami_walls", "mdbc_walls"})
          .real("guard_speed_coef", &sph::WallModel::guard_speed_coef, "", 0.25, Bounds::closed(0.0, 1.0),
                "the approach speed, in units of c0, that the walls' short-range guard stops (a repulsion from "
                "each boundary particle within 0.75 d0 of energy (guard_speed_coef c0)^2 / 2): it keeps a jet "
                "that falls faster than weakly compressible SPH assumes (u > 0.1 c0) out of the wall; 0 turns "
                "it off (docs/physics.md)",
                {"adami_walls", "mdbc_walls"})
          .text("strength", &sph::WallModel::strength, "hardened",
                "seed: the eps terms of Monaghan & Kos / SPHysics; hardened: a surface floor that holds a "
                "lone particle against gravity and an approach term scaled by c_ref, capped at 3 "
                "(docs/physics.md)",
                {"repulsive_walls"})
          .real("range_h_coef", &sph::WallModel::range_h_coef, "", 0.0, Bounds::closed(0.0, 3.0),
                "the wall force's own length h_w = range_h_coef sqrt(2) d0 (range 2 h_w); 0 = the kernel's h "
                "(the seed): a wide kernel would hold the fluid 2h off every wall",
                {"repulsive_walls"})
          .flag("pressure_term", &sph::WallModel::pressure_term, false,
                "add the pressure force of the fluid the kernel misses behind the wall line, "
                "(P_a + P_w)/rho_a sum_w W_aw l_w n_w (a boundary integral along the wall), its hydrostatic "
                "gradient and its continuity; the repulsion then only guards (no eps(z) depth term, the seed's "
                "floor e_s): with the gradient and hydrostatic corrections still water meets 2 % (docs/physics.md)",
                {"repulsive_walls"})
          .check([](const sph::WallModel& w, const YAML::Node& n, const LoadContext& ctx,
                    const std::string& path) {
            if (w.strength != "seed" && w.strength != "hardened")
              ctx.fail(n["strength"], join_path(path, "strength"),
                       "expected 'seed' or 'hardened', got '" + w.strength + "'");
            if (w.slip != "no_slip" && w.slip != "free_slip")
              ctx.fail(n["slip"], join_path(path, "slip"),
                       "expected 'no_slip' or 'free_slip', got '" + w.slip + "'");
            if (w.continuity_velocity != "mirrored" && w.continuity_velocity != "wall")
              ctx.fail(n["continuity_velocity"], join_path(path, "continuity_velocity"),
                       "expected 'mirrored' or 'wall', got '" + w.continuity_velocity + "'");
          });
  auto xsph = Section<sph::XsphChoice>("xsph", "XSPH velocity correction (Monaghan 1994); off in the seed.")
                  .flag("enabled", &sph::XsphChoice::enabled, false, "apply XSPH to positions")
                  .real("epsilon", &sph::XsphChoice::epsilon, "", 0.5, Bounds::closed(0.0, 1.0),
                        "XSPH coefficient");
  using sph::MonitorConfig;
  auto monitors =
      Section<MonitorConfig>("monitors", "Checks after every step (sph/monitors); a trip stops the run with a diagnostic and writes the last good state (docs/stability.md).")
          .flag("enabled", &MonitorConfig::enabled, true, "all monitors (off: no checks, no good-state copies)")
          .flag("check_finite", &MonitorConfig::check_finite, true, "NaN or infinite positions, velocities, densities")
          .flag("check_density", &MonitorConfig::check_density, true, "density outside the bounds below")
          .real("density_ratio_min", &MonitorConfig::density_ratio_min, "", 0.8, Bounds::open_closed(0.0, 1.0), "lower bound of rho/rho0")
          .real("density_ratio_max", &MonitorConfig::density_ratio_max, "", 1.25, Bounds::closed(1.0, 10.0), "upper bound of rho/rho0")
          .flag("check_lost", &MonitorConfig::check_lost, true, "fluid particles leaving the domain")
          .integer("max_lost_particles", &MonitorConfig::max_lost_particles, std::int64_t{0}, Bounds::at_least(0), "trip above this many lost particles")
          .flag("check_in_walls", &MonitorConfig::check_in_walls, true, "fluid particles behind a wall")
          .integer("max_particles_in_walls", &MonitorConfig::max_particles_in_walls, std::int64_t{0}, Bounds::at_least(0), "trip above this many")
          .flag("check_time_step", &MonitorConfig::check_time_step, true, "the stable step collapsing")
          .real("dt_collapse_fraction", &MonitorConfig::dt_collapse_fraction, "", 0.02, Bounds::open_closed(0.0, 1.0), "trip when the stable dt falls below this fraction of the initial one")
          .flag("check_energy", &MonitorConfig::check_energy, true, "energy growing without a source")
          .real("energy_tolerance", &MonitorConfig::energy_tolerance, "", 0.02, Bounds::positive(), "allowed growth of E_kin + E_pot over E(0) + paddle work, times M g D")
          .real("paddle_work_margin", &MonitorConfig::paddle_work_margin, "", 0.25, Bounds::non_negative(), "extra allowance, times the integral of |F_paddle U| dt")
          .integer("full_check_every_n_steps", &MonitorConfig::full_check_every_n_steps, 10, Bounds::closed(1, 1e6), "wall check and good-state copy every N steps");
  return Section<PhysicsConfig>("physics", "The SPH terms; only those listed are built and run.")
      .section("monitors", &PhysicsConfig::monitors, monitors, false)
      .section("kernel", &PhysicsConfig::kernel, kernel, false)
      .section("equation_of_state", &PhysicsConfig::eos, eos, false)
      .section("viscosity", &PhysicsConfig::viscosity, viscosity, false)
      .section("density", &PhysicsConfig::density, density, false)
      .section("time_integrator", &PhysicsConfig::time, time, false)
      .section("walls", &PhysicsConfig::walls, walls, false)
      .section("xsph", &PhysicsConfig::xsph, xsph, false)
      .real("gravity_m_s2", &PhysicsConfig::gravity_m_s2, "m/s^2", 9.81, Bounds::non_negative(),
            "gravity (downwards)")
      .real("settle_s", &PhysicsConfig::settle_s, "s", 0.0, Bounds::closed(0.0, 60.0),
            "let the built fluid settle this long with the paddle at rest and call that t = 0 (the "
            "paddle gauge is tared after it; sph::PhysicsConfig::settle_s)")
      .integer("threads", &PhysicsConfig::threads, 0, Bounds::closed(0, 1024),
               "OpenMP threads (0: all cores)")
      .selector("pair_arithmetic", &PhysicsConfig::pair_arithmetic, {"double", "float"}, std::string("double"),
                "precision of the density and momentum pair sums: double, or float (eight float lanes: "
                "about 15 % faster than double on a CPU with AVX2 lanes, 20-30 % slower than the AVX-512 "
                "double columns; positions and r_ab stay double; docs/performance_sph.md)");
}

Section<ProbeRequest> probe_section() {
  return Section<ProbeRequest>("probe", "One probe; its series is named after `name`.")
      .selector("kind", &ProbeRequest::kind,
                {"surface_elevation", "paddle_surface_elevation", "point_pressure", "overtopping_volume", "run_up",
                 "front_position", "depth_integrated_flux"},
                std::nullopt, "what the probe measures")
      .text("name", &ProbeRequest::name, std::nullopt, "column name of the series (e.g. G1)")
      .real("x_m", &ProbeRequest::x_m, "m", std::nullopt, Bounds::none(), "x of the probe",
            {"surface_elevation", "point_pressure", "depth_integrated_flux"})
      .real("z_m", &ProbeRequest::z_m, "m", std::nullopt, Bounds::none(), "z of the probe",
            {"point_pressure"})
      .real("offset_m", &ProbeRequest::offset_m, "m", 0.0, Bounds::non_negative(),
            "distance in front of the moving paddle", {"paddle_surface_elevation"})
      .points("region_m", &ProbeRequest::region_m, "m", 3, "polygon of the overtopping tank",
              {"overtopping_volume"})
      .point("from_m", &ProbeRequest::from_m, "m", "start of the slope segment", {"run_up"})
      .point("to_m", &ProbeRequest::to_m, "m", "end of the slope segment", {"run_up"})
      .real("band_m", &ProbeRequest::band_m, "m", std::nullopt, Bounds::positive(),
            "thickness of the band searched above the slope or floor", {"run_up", "front_position"})
      .real("floor_z_m", &ProbeRequest::floor_z_m, "m", std::nullopt, Bounds::none(),
            "z of the floor the front runs on", {"front_position"});
}


Section<wavemaker::AbsorptionConfig> absorption_section(const wavemaker::AbsorptionConfig& defaults) {
  return Section<wavemaker::AbsorptionConfig>("absorption", "Active absorption: U = U_target - G (eta_m - eta_t) (docs/theory.md section 2).")
          .selector("filter", &wavemaker::AbsorptionConfig::filter,
                    to_strings(wavemaker::known_absorption_filters()), "rational_fit",
                    "none; shallow_water_gain: G = sqrt(g/h) (seed, DualSPHysics); rational_fit: "
                    "causal fit of the ideal gain; user_rational: your N(s~)/D(s~)")
          .integer("rational_fit_order", &wavemaker::AbsorptionConfig::rational_fit_order, defaults.rational_fit_order,
                   Bounds::closed(1, 4),
                   "order of the fitted filter: 1 (max |R| 6.5 % for kh <= 2), 2 (4.4 %) or 4 (2.7 %)",
                   {"rational_fit"})
          .reals("user_numerator", &wavemaker::AbsorptionConfig::user_numerator,
                 "N(s~) coefficients, ascending powers of s~ = s sqrt(h/g)", {"user_rational"})
          .reals("user_denominator", &wavemaker::AbsorptionConfig::user_denominator,
                 "D(s~) coefficients, ascending powers", {"user_rational"})
          .flag("compensate_gauge_distance", &wavemaker::AbsorptionConfig::compensate_gauge_distance,
                defaults.compensate_gauge_distance, "append a first-order Pade delay compensation of the gauge distance",
                {"shallow_water_gain", "rational_fit", "user_rational"})
          .real("mean_level_period_s", &wavemaker::AbsorptionConfig::mean_level_period_s, "s", 0.0,
                Bounds::non_negative(),
                "second-order mean-level compensation: design period whose wavenumber k sets the "
                "estimate b = 2k coth(2kh) <eta_t (eta_m - eta_t)> taken off the gauge "
                "(docs/wavemaker.md section 3, Mean-level compensation); 0 = off",
                {"shallow_water_gain", "rational_fit", "user_rational"})
          .real("mean_level_time_constant_s", &wavemaker::AbsorptionConfig::mean_level_time_constant_s, "s",
                std::numeric_limits<double>::quiet_NaN(), kControllerTime,
                "time constant of the estimate's low-pass (default mean_level_period_s / 2)",
                {"shallow_water_gain", "rational_fit", "user_rational"});
}

Section<wavemaker::DriftConfig> drift_section(const std::string& default_method = "pi_position_loop") {
  return Section<wavemaker::DriftConfig>("drift", "Paddle drift correction (docs/theory.md section 3).")
          .selector("method", &wavemaker::DriftConfig::method,
                    to_strings(wavemaker::known_drift_corrections()), default_method,
                    "pi_position_loop: X' = U - 2 zeta w_c X - w_c^2 Y; leaky_integrator: "
                    "X' = U - X/tau; event_return: ease back past a threshold; none")
          .real("corner_period_s", &wavemaker::DriftConfig::corner_period_s, "s",
                wavemaker::DriftConfig{}.corner_period_s, kControllerTime,
                "2 pi / omega_c; a 1 mm gauge bias moves the paddle's mean up to 0.0726 sqrt(g/h) T_c mm (16 mm "
                "at h = 0.5 m for 50 s); a slower corner absorbs long waves better (docs/theory.md section 3)",
                {"pi_position_loop"})
          .real("damping_ratio", &wavemaker::DriftConfig::damping_ratio, "", 0.70710678118654752,
                Bounds::open_closed(0.0, 2.0), "zeta", {"pi_position_loop"})
          .real("time_constant_s", &wavemaker::DriftConfig::time_constant_s, "s", 30.0,
                kControllerTime, "tau_d", {"leaky_integrator"})
          .real("return_threshold_m", &wavemaker::DriftConfig::return_threshold_m, "m", 0.05,
                Bounds::positive(), "|X_c| that starts a return", {"event_return"})
          .real("return_duration_s", &wavemaker::DriftConfig::return_duration_s, "s", 2.0,
                kControllerTime, "duration of the return ramp", {"event_return"})
          .real("fold_period_s", &wavemaker::DriftConfig::fold_period_s, "s", 0.0, Bounds::non_negative(),
                "design period at which the absorption filter undoes the loop's gain and phase lead "
                "(docs/theory.md section 3: fold it into the filter design), so a faster corner costs no "
                "reflection there; 0 = off",
                {"pi_position_loop", "leaky_integrator"});
}

Section<wavemaker::OdeSolverConfig> solver_section() {
  return Section<wavemaker::OdeSolverConfig>("solver", "The SUNDIALS integrator of the controller states.")
          .selector("method", &wavemaker::OdeSolverConfig::method,
                    to_strings(wavemaker::known_ode_solvers()), "cvode",
                    "cvode: Adams-Moulton; arkode_explicit: embedded Runge-Kutta")
          .real("relative_tolerance", &wavemaker::OdeSolverConfig::relative_tolerance, "", 1e-8,
                Bounds::open_closed(0.0, 1e-2), "relative tolerance")
          .real("absolute_tolerance", &wavemaker::OdeSolverConfig::absolute_tolerance, "m", 1e-12,
                Bounds::positive(), "absolute tolerance on every state")
          .integer("max_internal_steps", &wavemaker::OdeSolverConfig::max_internal_steps, 100000L,
                   Bounds::closed(1, 1e9), "internal steps allowed per communication step")
          .integer("cvode_max_order", &wavemaker::OdeSolverConfig::cvode_max_order, 0, Bounds::closed(0, 12),
                   "largest Adams order CVODE may use (0: its default, 12)", {"cvode"})
          .real("initial_step_fraction", &wavemaker::OdeSolverConfig::initial_step_fraction, "", -1.0,
                Bounds::closed(-1.0, 1.0),
                "first internal step after each re-initialisation, as a fraction of the communication "
                "step (negative: the method's default, CVODE 1e-4, ARKODE 0.3; 0: the solver's own "
                "estimate, which costs right-hand-side evaluations)");
}

Section<wavemaker::PistonControllerConfig> controller_section() {
  using wavemaker::PistonControllerConfig;
  const std::vector<std::string> regular{"regular", "regular_second_order"};
  const std::vector<std::string> spectral{"jonswap", "pierson_moskowitz"};
  const std::vector<std::string> analytic{"regular", "regular_second_order", "jonswap",
                                          "pierson_moskowitz"};
  auto generation =
      Section<wavemaker::GenerationConfig>("generation", "The wave the paddle generates (wavemaker/generation_signal.hpp).")
          .selector("signal", &wavemaker::GenerationConfig::signal,
                    to_strings(wavemaker::known_generation_signals()), "regular",
                    "regular: linear piston signal with ramp; regular_second_order: Madsen (1971) "
                    "second-order paddle motion; jonswap / pierson_moskowitz: irregular, fixed seed; "
                    "from_file: paddle motion from a CSV (t_s, x_m)")
          .real("period_s", &wavemaker::GenerationConfig::period_s, "s", std::nullopt,
                kControllerTime, "wave period T", regular)
          .real("height_m", &wavemaker::GenerationConfig::height_m, "m", std::nullopt,
                Bounds::non_negative(), "wave height H", regular)
          .real("phase_rad", &wavemaker::GenerationConfig::phase_rad, "rad", 0.0, Bounds::none(),
                "phase of the paddle sine", regular)
          .real("ramp_duration_s", &wavemaker::GenerationConfig::ramp_duration_s, "s", 5.0,
                Bounds::non_negative(), "raised-cosine ramp-up (0: none)", analytic)
          .real("significant_height_m", &wavemaker::GenerationConfig::significant_height_m, "m",
                std::nullopt, Bounds::positive(), "spectral significant height H_m0", spectral)
          .real("peak_period_s", &wavemaker::GenerationConfig::peak_period_s, "s", std::nullopt,
                kControllerTime, "spectral peak period T_p", spectral)
          .real("peak_enhancement", &wavemaker::GenerationConfig::peak_enhancement, "", 3.3,
                Bounds::closed(1.0, 10.0), "JONSWAP gamma", {"jonswap"})
          .real("min_frequency_hz", &wavemaker::GenerationConfig::min_frequency_hz, "Hz",
                std::numeric_limits<double>::quiet_NaN(), Bounds::positive(),
                "lowest component (default 0.5 / T_p)", spectral)
          .real("max_frequency_hz", &wavemaker::GenerationConfig::max_frequency_hz, "Hz",
                std::numeric_limits<double>::quiet_NaN(), Bounds::positive(),
                "highest component (default 3 / T_p)", spectral)
          .integer("component_count", &wavemaker::GenerationConfig::component_count, 200,
                   Bounds::closed(1, 100000), "number of spectral components", spectral)
          .integer("seed", &wavemaker::GenerationConfig::seed, std::uint64_t{1},
                   Bounds::closed(0, 2e9), "seed of the random phases", spectral)
          .text("file_path", &wavemaker::GenerationConfig::file_path, std::nullopt,
                "CSV of the paddle motion (header, then t_s,x_m rows)", {"from_file"});
  auto limits =
      Section<wavemaker::ControllerLimits>("limits", "Machine limits; a warning is recorded when one bites.")
          .real("max_displacement_m", &wavemaker::ControllerLimits::max_displacement_m, "m",
                std::numeric_limits<double>::infinity(), Bounds::positive(),
                "largest |X| (half the stroke); the generated wave must fit")
          .real("max_acceleration_m_s2", &wavemaker::ControllerLimits::max_acceleration_m_per_s2,
                "m/s^2", std::numeric_limits<double>::infinity(), Bounds::positive(),
                "largest |dU/dt|");
  return Section<PistonControllerConfig>("controller", "The piston controller (wavemaker/piston_controller.hpp).")
      .real("depth_m", &PistonControllerConfig::depth_m, "m", 0.0, Bounds::non_negative(),
            "still-water depth at the paddle; 0: physics.equation_of_state.depth_ref_m")
      .real("gauge_distance_m", &PistonControllerConfig::gauge_distance_m, "m", 0.0,
            Bounds::non_negative(), "distance of the absorption gauge in front of the paddle")
      .section("generation", &PistonControllerConfig::generation, generation, true)
      .section("absorption", &PistonControllerConfig::absorption, absorption_section({}), false)
      .section("drift", &PistonControllerConfig::drift, drift_section(), false)
      .section("limits", &PistonControllerConfig::limits, limits, false)
      .section("solver", &PistonControllerConfig::solver, solver_section(), false);
}

Section<HybridRequest> hybrid_section() {
  const TwoSignalInletRequest two_default;
  auto two_signal =
      Section<TwoSignalInletRequest>(
          "two_signal",
          "The two-signal inlet (wavemaker/two_signal_inlet.hpp, docs/theory.md section 7): elevation and "
          "depth-integrated flux at hybrid.inlet_gauge_distance_m on both sides of the interface, through causal "
          "kernels of the exact linear absorber.")
          .real("sample_step_s", &TwoSignalInletRequest::sample_step_s, "s", 0.0, Bounds::non_negative(),
                "the kernels' sample step; 0: 0.0275 sqrt(d/g) (5 ms at d = 0.325 m); no longer than the "
                "communication step")
          .real("kernel_duration_s", &TwoSignalInletRequest::kernel_duration_s, "s", 0.0, Bounds::non_negative(),
                "the kernels' length; 0: 44 sqrt(d/g) (8 s at d = 0.325 m)")
          .real("full_response_kh", &TwoSignalInletRequest::full_response_kh, "", two_default.full_response_kh,
                Bounds::positive(), "the kernels follow the exact absorber up to this kh ...")
          .real("taper_ratio", &TwoSignalInletRequest::taper_ratio, "", two_default.taper_ratio,
                Bounds::open_closed(1.0, 10.0), "... and are tapered to zero at this many times it")
          .section("drift", &TwoSignalInletRequest::drift, drift_section("none"), false);
  auto inlet = Section<HybridInletRequest>(
                   "inlet", "The near field's inlet: a virtual piston at the interface whose absorber passes the far "
                            "field's wave on and absorbs what the near field sends back (docs/theory.md section 7).")
                   .selector("absorber", &HybridInletRequest::absorber, {"filter", "two_signal"}, "filter",
                             "filter: the absorption filter on the elevation at the inlet's gauge (2.1-3.0 % "
                             "re-reflection over kh 0.3-2 at order 4); two_signal: elevation and flux on both sides "
                             "(0.02-0.31 % at 5 d, in the modal flume)")
                   .section("absorption", &HybridInletRequest::absorption, absorption_section(HybridInletRequest{}.absorption),
                            false, {"filter"})
                   .section("drift", &HybridInletRequest::drift, drift_section(), false, {"filter"})
                   .section("solver", &HybridInletRequest::solver, solver_section(), false, {"filter"})
                   .section("two_signal", &HybridInletRequest::two_signal, two_signal, false, {"two_signal"});
  return Section<HybridRequest>("hybrid",
                                "The hybrid fluid (docs/coupling.md, Hybrid fluid): the modal linear flume from the paddle "
                                "to the interface, SPH from there on. The geometry is the whole flume; flume cuts it at the "
                                "interface, and the bed must be flat from the paddle to there.")
      .real("interface_x_m", &HybridRequest::interface_x_m, "m", std::nullopt, Bounds::positive(),
            "the interface's distance from the paddle's rest position, rounded to a whole number of d0 (the "
            "near field keeps the whole flume's particle lattice)")
      .real("modes_per_depth", &HybridRequest::modes_per_depth, "", 80.0, Bounds::at_least(10.0),
            "kappa_max d of the far field's modal flumes (80 resolves the near field at a piston face)")
      .real("inlet_gauge_distance_m", &HybridRequest::inlet_gauge_distance_m, "m", 0.0, Bounds::non_negative(),
            "the inlet absorber's gauge in front of the inlet, in the SPH (and for the two-signal inlet the far "
            "field's section as far behind it); 0: the offset of the paddle's absorption gauge (the "
            "paddle_surface_elevation probe), or 5 d for the two-signal inlet")
      .section("inlet", &HybridRequest::inlet, inlet, false);
}

Section<CouplingRequest> coupling_section() {
  return Section<CouplingRequest>("coupling", "How the master couples fluid and controller (docs/coupling.md).")
      .selector("communication_step", &CouplingRequest::communication_step, {"fluid_step", "fixed"},
                "fluid_step", "fluid_step: one exchange per fluid step; fixed: every step_s")
      .real("step_s", &CouplingRequest::step_s, "s", std::nullopt, kClockStep,
            "fixed communication step (keep below T/80, docs/theory.md section 2)", {"fixed"})
      .text("algorithm", &CouplingRequest::algorithm, "gauss_seidel",
            "gauss_seidel (controller first, then fluid) or jacobi")
      .integer("record_every_n_steps", &CouplingRequest::record_every_n_steps, 1,
               Bounds::at_least(1), "record the exchanged signals every N communication steps")
      .flag("tare_paddle_gauge", &CouplingRequest::tare_paddle_gauge, true,
            "zero the paddle gauge in still water at t = 0, as a physical gauge is (the SPH surface "
            "reads slightly low near the paddle; an uncorrected bias integrates into paddle drift)")
      .check([](const CouplingRequest& c, const YAML::Node& n, const LoadContext& ctx,
                const std::string& path) {
        if (c.algorithm != "gauss_seidel" && c.algorithm != "jacobi")
          ctx.fail(n["algorithm"], join_path(path, "algorithm"),
                   "expected one of gauss_seidel, jacobi; got '" + c.algorithm + "'");
      });
}

Section<LinearFlumeRequest> linear_flume_section() {
  return Section<LinearFlumeRequest>("linear_flume",
                                     "The modal linear flume: piston at x = 0, a fully reflecting wall at x = length_m "
                                     "(docs/theory.md section 4). Its probes: surface_elevation at any x_m in the flume, and "
                                     "one paddle_surface_elevation, the absorption gauge.")
      .real("depth_m", &LinearFlumeRequest::depth_m, "m", std::nullopt, Bounds::positive(),
            "still-water depth")
      .real("length_m", &LinearFlumeRequest::length_m, "m", std::nullopt, Bounds::positive(),
            "distance from the paddle to the far wall")
      .integer("mode_count", &LinearFlumeRequest::mode_count, std::nullopt, Bounds::closed(1, 1e6),
               "number of modes; kappa_max = mode_count pi / length_m: about 25/depth resolves the "
               "far field, about 80/depth the near field at the paddle")
      .real("max_step_s", &LinearFlumeRequest::max_step_s, "s", 0.01, kClockStep,
            "communication step when coupling.communication_step is fluid_step (keep below T/80)")
      .flag("paddle_gauge_moves", &LinearFlumeRequest::paddle_gauge_moves, true,
            "the absorption gauge rides with the paddle (else fixed at its rest position)");
}

Section<OutputRequest> output_section() {
  return Section<OutputRequest>("output", "What a run writes and how often.")
      .real("probe_interval_s", &OutputRequest::probe_interval_s, "s", 0.0025,
            Bounds::non_negative(), "probe sampling period (0: every step; seed: 400 Hz)")
      .real("snapshot_interval_s", &OutputRequest::snapshot_interval_s, "s", 0.0,
            Bounds::non_negative(), "particle snapshot period (0: none)")
      .real("progress_interval_s", &OutputRequest::progress_interval_s, "s", 10.0,
            Bounds::positive(), "wall-clock period of progress log lines when not on a terminal")
      .real("checkpoint_interval_s", &OutputRequest::checkpoint_interval_s, "s", 0.0,
            Bounds::non_negative(),
            "simulated-time period of checkpoints for `flume run --resume` (0: none by simulated time)")
      .real("checkpoint_wall_interval_s", &OutputRequest::checkpoint_wall_interval_s, "s", 600.0,
            Bounds::non_negative(),
            "wall-clock period of checkpoints (0: none by wall clock; SIGINT/SIGTERM always write one)");
}

bool inside(const sph::Domain& d, const sph::Vec2& p) {
  return p.x() >= d.x_min_m && p.x() <= d.x_max_m && p.y() >= d.z_min_m && p.y() <= d.z_max_m;
}

// A probe's name heads its columns in probes.csv and names its HDF5 datasets.
void check_probe_name(const ProbeRequest& p, const YAML::Node& node, const std::string& path,
                      const LoadContext& ctx) {
  if (!io::is_signal_name(p.name))
    ctx.fail(node["name"], path + ".name",
             fmt::format("expected a probe name that can head a column: {}; got '{}'", io::signal_name_rule, p.name));
}

// A polygon (closed) or wall polyline must not cross or touch itself: the builder's even-odd fill
// would half fill a bow tie, and a wall's layers would overlap. A repeated first vertex at the end
// closes the ring and is not an edge of its own.
void check_simple(const std::vector<sph::Vec2>& points, bool closed, const YAML::Node& node, const std::string& path,
                  const LoadContext& ctx) {
  std::vector<sph::Vec2> ring = points;
  if (ring.size() > 2 && ring.front() == ring.back()) {
    ring.pop_back();
    closed = true;
  }
  std::optional<sph::EdgeCrossing> c;
  try {
    c = sph::first_self_crossing(ring, closed);
  } catch (const std::invalid_argument& e) {
    ctx.fail(node, path, std::string("expected a simple polygon that can be checked: ") + e.what());
  }
  if (!c) return;
  const auto edge = [&](std::size_t e) { return fmt::format("edge {} (points {}-{})", e, e, (e + 1) % ring.size()); };
  ctx.fail(node[c->first_edge], fmt::format("{}[{}]", path, c->first_edge),
           fmt::format("expected a {} that does not cross itself; {} and {} meet at ({:g}, {:g})",
                       closed ? "polygon" : "polyline", edge(c->first_edge), edge(c->second_edge), c->at_m.x(),
                       c->at_m.y()));
}

// Cross-section checks that need the whole scene: everything inside the domain, names resolve.
// The linear flume has no geometry: only elevation probes along [0, length].
void check_linear_scene(const SceneInput& s, const YAML::Node& root, const LoadContext& ctx) {
  std::set<std::string> probe_names;
  const ProbeRequest* gauge = find_absorption_gauge(s.probes);
  for (std::size_t i = 0; i < s.probes.size(); ++i) {
    const ProbeRequest& p = s.probes[i];
    const YAML::Node node = root["probes"][i];
    const std::string path = fmt::format("probes[{}]", i);
    check_probe_name(p, node, path, ctx);
    if (!probe_names.insert(p.name).second)
      ctx.fail(node["name"], path + ".name", "expected a unique probe name; '" + p.name + "' is used twice");
    if (p.kind == "paddle_surface_elevation" && &p != gauge)
      ctx.fail(node["kind"], path + ".kind",
               "the linear fluid measures at one absorption gauge, '" + gauge->name +
                   "'; expected one paddle_surface_elevation probe, got a second");
    if (p.kind != "surface_elevation" && p.kind != "paddle_surface_elevation")
      ctx.fail(node["kind"], path + ".kind",
               "the linear fluid has only surface_elevation and paddle_surface_elevation probes, got '" +
                   p.kind + "'");
    if (p.kind == "surface_elevation" && (p.x_m < 0.0 || p.x_m > s.linear.length_m))
      ctx.fail(node["x_m"], path + ".x_m",
               fmt::format("probe outside the flume: expected 0 <= x_m <= {:g} m", s.linear.length_m));
  }
}

void check_scene(const SceneInput& s, const YAML::Node& root, const LoadContext& ctx,
                 const std::string&) {
  if (s.fluid == "linear") return check_linear_scene(s, root, ctx);
  const sph::Domain& d = s.domain;
  const auto outside = [&](const sph::Vec2& p) {
    return fmt::format("expected a point inside the domain x [{:g}, {:g}] m, z [{:g}, {:g}] m, got "
                       "({:g}, {:g})",
                       d.x_min_m, d.x_max_m, d.z_min_m, d.z_max_m, p.x(), p.y());
  };
  if (s.still_water_level_m < d.z_min_m || s.still_water_level_m > d.z_max_m)
    ctx.fail(root["still_water_level_m"], "still_water_level_m",
             "expected a level inside the domain's z range");
  const YAML::Node geo = root["geometry"];
  std::set<std::string> wall_names;
  for (std::size_t i = 0; i < s.geometry.walls.size(); ++i) {
    const auto& w = s.geometry.walls[i];
    const std::string path = fmt::format("geometry.walls[{}]", i);
    if (!wall_names.insert(w.name).second)
      ctx.fail(geo["walls"][i]["name"], path + ".name", "expected a unique wall name; '" + w.name +
                                                            "' is used twice");
    for (std::size_t k = 0; k < w.points.size(); ++k)
      if (!inside(d, w.points[k]))
        ctx.fail(geo["walls"][i]["points_m"][k], fmt::format("{}.points_m[{}]", path, k),
                 outside(w.points[k]));
    for (std::size_t k = 0; k + 1 < w.points.size(); ++k)
      if (w.points[k] == w.points[k + 1])
        ctx.fail(geo["walls"][i]["points_m"][k + 1], fmt::format("{}.points_m[{}]", path, k + 1),
                 fmt::format("expected a point other than the one before it (points {} and {} coincide: a "
                             "segment of zero length)",
                             k, k + 1));
    check_simple(w.points, false, geo["walls"][i]["points_m"], path + ".points_m", ctx);
  }
  for (std::size_t i = 0; i < s.geometry.fills.size(); ++i) {
    const auto& f = s.geometry.fills[i];
    for (std::size_t k = 0; k < f.polygon.size(); ++k)
      if (!inside(d, f.polygon[k]))
        ctx.fail(geo["fills"][i]["polygon_m"][k],
                 fmt::format("geometry.fills[{}].polygon_m[{}]", i, k),
                 "fluid outside the domain: " + outside(f.polygon[k]));
    check_simple(f.polygon, true, geo["fills"][i]["polygon_m"], fmt::format("geometry.fills[{}].polygon_m", i), ctx);
  }
  if (s.geometry.paddle) {
    const auto& p = *s.geometry.paddle;
    if (!inside(d, {p.rest_x_m, p.z_bottom_m}) || !inside(d, {p.rest_x_m, p.z_top_m}))
      ctx.fail(geo["paddle"], "geometry.paddle", "expected the paddle inside the domain");
  }
  for (std::size_t i = 0; i < s.physics.density.near_structures.size(); ++i) {
    const auto& n = s.physics.density.near_structures[i];
    if (!wall_names.count(n))
      ctx.fail(root["physics"]["density"]["near_structures"][i],
               fmt::format("physics.density.near_structures[{}]", i),
               "expected the name of a wall (" + join_names({wall_names.begin(), wall_names.end()}) +
                   "), got '" + n + "'");
  }
  std::set<std::string> probe_names;
  for (std::size_t i = 0; i < s.probes.size(); ++i) {
    const ProbeRequest& p = s.probes[i];
    const YAML::Node node = root["probes"][i];
    const std::string path = fmt::format("probes[{}]", i);
    check_probe_name(p, node, path, ctx);
    if (!probe_names.insert(p.name).second)
      ctx.fail(node["name"], path + ".name", "expected a unique probe name; '" + p.name +
                                                 "' is used twice");
    if (p.kind == "surface_elevation" && (p.x_m < d.x_min_m || p.x_m > d.x_max_m))
      ctx.fail(node["x_m"], path + ".x_m", "probe outside the domain: " + outside({p.x_m, d.z_min_m}));
    if (p.kind == "depth_integrated_flux" && (p.x_m < d.x_min_m || p.x_m > d.x_max_m))
      ctx.fail(node["x_m"], path + ".x_m", "probe outside the domain: " + outside({p.x_m, d.z_min_m}));
    if (p.kind == "point_pressure" && !inside(d, {p.x_m, p.z_m}))
      ctx.fail(node["x_m"], path + ".x_m", "probe outside the domain: " + outside({p.x_m, p.z_m}));
    if (p.kind == "paddle_surface_elevation" && !s.geometry.paddle)
      ctx.fail(node["kind"], path + ".kind", "a paddle_surface_elevation needs a geometry.paddle");
    for (std::size_t k = 0; k < p.region_m.size(); ++k)
      if (!inside(d, p.region_m[k]))
        ctx.fail(node["region_m"][k], fmt::format("{}.region_m[{}]", path, k),
                 "probe outside the domain: " + outside(p.region_m[k]));
    if (!p.region_m.empty()) check_simple(p.region_m, true, node["region_m"], path + ".region_m", ctx);
    if (p.kind == "run_up" && (!inside(d, p.from_m) || !inside(d, p.to_m)))
      ctx.fail(node["from_m"], path + ".from_m", "probe outside the domain");
  }
}

Section<SceneInput> make_scene_schema() {
  return Section<SceneInput>("scene", "The top level of a scene file.")
      .text("name", &SceneInput::name, std::nullopt, "name of the case")
      .prose("description", &SceneInput::description, "", "what the scene shows")
      .real("end_time_s", &SceneInput::end_time_s, "s", std::nullopt, Bounds::open_closed(0.0, cosim::max_scene_time_s),
            "simulated time")
      .selector("fluid", &SceneInput::fluid, {"sph", "linear", "hybrid"}, "sph",
                "the fluid component: sph (the SPH solver), linear (the modal linear flume "
                "surrogate, docs/theory.md section 4: controller designs in seconds) or hybrid (the "
                "linear flume from the paddle to hybrid.interface_x_m, SPH from there on)")
      .real("d0_m", &SceneInput::d0_m, "m", std::nullopt, Bounds::positive(),
            "initial particle spacing (resolution)", {"sph", "hybrid"})
      .real("still_water_level_m", &SceneInput::still_water_level_m, "m", std::nullopt,
            Bounds::none(), "z of the still water surface", {"sph", "hybrid"})
      .section("domain", &SceneInput::domain, domain_section(), true, {"sph", "hybrid"})
      .section("geometry", &SceneInput::geometry, geometry_section(), true, {"sph", "hybrid"})
      .section("physics", &SceneInput::physics, physics_section(), false, {"sph", "hybrid"})
      .section("linear_flume", &SceneInput::linear, linear_flume_section(), true, {"linear"})
      .section("hybrid", &SceneInput::hybrid, hybrid_section(), true, {"hybrid"})
      .list("probes", &SceneInput::probes, probe_section(), 0, "probes")
      .section("output", &SceneInput::output, output_section(), false)
      .optional_section("controller", &SceneInput::controller, controller_section(),
                        "the piston controller driving the paddle (absent: paddle at rest)")
      .optional_section("controller_fmu", &SceneInput::controller_fmu,
                        Section<ControllerFmuRequest>("controller_fmu",
                                                      "A controller built in another tool, as an FMI 2.0 co-simulation FMU with the variables "
                                                      "eta_measured_m (input), paddle_x_m and paddle_u_m_s (outputs).")
                            .text("path", &ControllerFmuRequest::path, std::nullopt,
                                  "the .fmu file; relative to the scene file's folder"),
                        "an FMU controller instead of the built-in one (not both)")
      .section("coupling", &SceneInput::coupling, coupling_section(), false)
      .check(check_scene);
}

}  // namespace

const Section<SceneInput>& scene_schema() {
  static const Section<SceneInput> schema = make_scene_schema();
  return schema;
}

}  // namespace coflume::scene
