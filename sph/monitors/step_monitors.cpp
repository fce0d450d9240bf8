#include "sph/monitors/step_monitors.hpp"

#include "sph/core/fluid_state.hpp"
#include "sph/monitors/particles_in_walls.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace coflume::sph {

namespace {

constexpr double kBandWidthInD0 = 2.0;      // width of the band in front of the paddle [d0]
constexpr std::size_t kNearestKept = 4;     // nearest distances reported in a trip

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

void validate(const MonitorConfig& c) {
  require(c.density_ratio_min > 0.0 && c.density_ratio_min < 1.0 && c.density_ratio_max > 1.0,
          "monitors.density_ratio_min/max: expected 0 < min < 1 < max");
  require(c.max_lost_particles >= 0, "monitors.max_lost_particles: expected >= 0");
  require(c.max_particles_in_walls >= 0, "monitors.max_particles_in_walls: expected >= 0");
  require(c.dt_collapse_fraction >= 0.0 && c.dt_collapse_fraction < 1.0,
          "monitors.dt_collapse_fraction: expected in [0, 1)");
  require(c.energy_tolerance >= 0.0, "monitors.energy_tolerance: expected >= 0");
  require(c.paddle_work_margin >= 0.0, "monitors.paddle_work_margin: expected >= 0");
  require(c.full_check_every_n_steps >= 1, "monitors.full_check_every_n_steps: expected >= 1");
}

double stable_dt_unclamped(const FluidState& s) { return s.time_step.dt_s(s.limits); }

}  // namespace

StepMonitors::StepMonitors(const MonitorConfig& config, const FluidState& s) : config_(config) {
  validate(config_);
  const ParticleStore& ps = s.particles;
  double z_low = std::numeric_limits<double>::infinity();
  double mass = 0.0;
  for (std::size_t i = 0; i < ps.fluid_count; ++i) {
    z_low = std::min(z_low, ps.z[i]);
    mass += ps.mass[i];
  }
  const double depth = std::max(s.setup.still_water_level_m - z_low, s.d0_m);
  energy_scale_J_m_ = mass * s.model.gravity_m_s2 * depth;
  dt0_s_ = stable_dt_unclamped(s);
  double face = -std::numeric_limits<double>::infinity();
  for (std::size_t i = ps.fluid_count; i < ps.size; ++i) {
    if (ps.role[i] != ParticleRole::paddle) continue;
    has_paddle_ = true;
    face = std::max(face, ps.rest_x[i - ps.fluid_count]);
  }
  // adami_walls lays its first layer d0/2 behind the paddle line (sph/physics/adami_walls.hpp).
  if (s.model.adami_walls) face += AdamiWalls::kFirstLayerOffsetInD0 * s.d0_m;
  paddle_face_rest_x_m_ = has_paddle_ ? face : 0.0;
  band_m_ = kBandWidthInD0 * s.d0_m;
  rebase(s);
}

void StepMonitors::rebase(const FluidState& s) {
  const FluidSweep f = sweep(s);
  energy0_J_m_ = f.energy_J_m;
  paddle_force_N_m_ = f.paddle_force_N_m;
  paddle_work_J_m_ = 0.0;
  paddle_abs_work_J_m_ = 0.0;
  last_excess_J_m_ = 0.0;
}

FluidSweep StepMonitors::sweep(const FluidState& s) const {
  const ParticleStore& ps = s.particles;
  const double g = s.model.gravity_m_s2;
  const double* x = ps.x.data();
  const double* z = ps.z.data();
  const double* u = ps.u.data();
  const double* w = ps.w.data();
  const double* rho = ps.rho.data();
  const double* p = ps.p.data();
  const double* m = ps.mass.data();
  // In chunks that depend only on the particle count, summed each in index order and then added in
  // chunk order: the same state gives the same sums whatever the thread count (deterministic
  // trips), and the sweep, done every step, no longer runs on one thread while the others wait.
  struct Part {
    double energy = 0.0, nan_probe = 0.0, force = 0.0;
    double rho_lo = std::numeric_limits<double>::infinity();
    double rho_hi = -std::numeric_limits<double>::infinity();
  };
  constexpr std::size_t kMaxParts = 256;
  const std::size_t n = ps.fluid_count, active = ps.fluid_active;
  const std::size_t chunk = std::max<std::size_t>(8192, (n + kMaxParts - 1) / kMaxParts);
  const auto parts = static_cast<std::ptrdiff_t>((n + chunk - 1) / chunk);
  std::array<Part, kMaxParts> part;
  const double face = paddle_face_rest_x_m_ + s.paddle_now.displacement_m;
  const double band_hi = face + band_m_;
  const bool paddle = has_paddle_;
#pragma omp parallel for schedule(static) num_threads(s.model.threads)
  for (std::ptrdiff_t c = 0; c < parts; ++c) {
    Part q;
    const std::size_t b = static_cast<std::size_t>(c) * chunk, e = std::min(n, b + chunk);
    for (std::size_t i = b; i < e; ++i) {
      q.energy += m[i] * (0.5 * (u[i] * u[i] + w[i] * w[i]) + g * z[i]);
      q.nan_probe += (x[i] - x[i]) + (rho[i] - rho[i]);   // 0 when finite, NaN otherwise
      if (i < active) {
        q.rho_lo = std::min(q.rho_lo, rho[i]);
        q.rho_hi = std::max(q.rho_hi, rho[i]);
        if (paddle && x[i] > face && x[i] < band_hi) q.force += p[i];
      }
    }
    part[static_cast<std::size_t>(c)] = q;
  }
  double energy = 0.0, nan_probe = 0.0, force = 0.0;
  double rho_lo = std::numeric_limits<double>::infinity(), rho_hi = -rho_lo;
  for (std::ptrdiff_t c = 0; c < parts; ++c) {
    const Part& q = part[static_cast<std::size_t>(c)];
    energy += q.energy;
    nan_probe += q.nan_probe;
    force += q.force;
    rho_lo = std::min(rho_lo, q.rho_lo);
    rho_hi = std::max(rho_hi, q.rho_hi);
  }
  FluidSweep f;
  f.energy_J_m = energy;
  f.finite = std::isfinite(energy) && nan_probe == 0.0;
  f.rho_min_kg_m3 = rho_lo;
  f.rho_max_kg_m3 = rho_hi;
  f.paddle_force_N_m = force * s.d0_m * s.d0_m / band_m_;
  return f;
}

TripParticle describe_particle(const FluidState& s, std::size_t i) {
  const ParticleStore& ps = s.particles;
  TripParticle t;
  t.present = true;
  t.index = i;
  t.id = ps.id[i];
  t.role = ps.role[i];
  t.position_m = Vec2(ps.x[i], ps.z[i]);
  t.velocity_m_s = Vec2(ps.u[i], ps.w[i]);
  t.density_kg_m3 = ps.rho[i];
  t.pressure_Pa = ps.p[i];
  return t;
}

TripNeighbourhood neighbourhood_of(const FluidState& s, std::size_t index) {
  const ParticleStore& ps = s.particles;
  const CellGrid& grid = s.model.grid;
  TripNeighbourhood n;
  n.radius_m = 2.0 * s.model.h_m;
  const double px = ps.x[index], pz = ps.z[index];
  if (!std::isfinite(px) || !std::isfinite(pz)) return n;   // nowhere: no neighbours
  n.density_min_kg_m3 = std::numeric_limits<double>::infinity();
  n.density_max_kg_m3 = -n.density_min_kg_m3;
  std::vector<double> distances;
  const double r2max = n.radius_m * n.radius_m;
  const int col = grid.column_of(px), row = grid.row_of(pz);
  for (const CellStarts* cells : {&s.fluid_cells, &s.boundary_cells}) {
    for_each_neighbour_range(grid, cells->start.data(), col, row,
                             [&](std::uint32_t b, std::uint32_t e, int) {
                               for (std::uint32_t j = b; j < e; ++j) {
                                 if (j == index) continue;
                                 const double dx = ps.x[j] - px, dz = ps.z[j] - pz;
                                 const double r2 = dx * dx + dz * dz;
                                 if (!(r2 <= r2max)) continue;
                                 ++n.count;
                                 distances.push_back(std::sqrt(r2));
                                 if (ps.role[j] == ParticleRole::fluid) {
                                   ++n.fluid_count;
                                   n.density_min_kg_m3 = std::min(n.density_min_kg_m3, ps.rho[j]);
                                   n.density_max_kg_m3 = std::max(n.density_max_kg_m3, ps.rho[j]);
                                 }
                               }
                             });
  }
  if (n.fluid_count == 0) n.density_min_kg_m3 = n.density_max_kg_m3 = 0.0;
  std::sort(distances.begin(), distances.end());
  distances.resize(std::min(distances.size(), kNearestKept));
  n.nearest_m = std::move(distances);
  return n;
}

namespace {

TripReport base_report(const FluidState& s, const char* monitor, const char* quantity,
                       double value, double limit) {
  TripReport r;
  r.monitor = monitor;
  r.step = s.steps;
  r.time_s = s.time_s;
  r.quantity = quantity;
  r.value = value;
  r.limit = limit;
  return r;
}

void attach_particle(const FluidState& s, std::size_t index, TripReport& r) {
  r.worst = describe_particle(s, index);
  r.neighbourhood = neighbourhood_of(s, index);
}

std::size_t first_non_finite(const ParticleStore& ps) {
  for (std::size_t i = 0; i < ps.fluid_count; ++i) {
    for (double v : {ps.x[i], ps.z[i], ps.u[i], ps.w[i], ps.rho[i]}) {
      if (!std::isfinite(v)) return i;
    }
  }
  return 0;
}

std::size_t extreme_density(const ParticleStore& ps, double rho0, double lo, double hi) {
  std::size_t worst = 0;
  double worst_excess = -1.0;
  for (std::size_t i = 0; i < ps.fluid_active; ++i) {
    const double ratio = ps.rho[i] / rho0;
    const double excess = std::max(lo - ratio, ratio - hi);
    if (excess > worst_excess) {
      worst_excess = excess;
      worst = i;
    }
  }
  return worst;
}

template <class Magnitude>
std::size_t largest(const ParticleStore& ps, Magnitude magnitude) {
  std::size_t worst = 0;
  double best = -1.0;
  for (std::size_t i = 0; i < ps.fluid_active; ++i) {
    const double v = magnitude(i);
    if (v > best) {
      best = v;
      worst = i;
    }
  }
  return worst;
}

}  // namespace

std::optional<TripReport> StepMonitors::after_step(const FluidState& s, double dt_s,
                                                   double paddle_u_start_m_s) {
  const MonitorConfig& c = config_;
  const ParticleStore& ps = s.particles;
  const FluidSweep f = sweep(s);

  if (c.check_finite && !f.finite) {
    TripReport r = base_report(s, "finite", "non-finite fluid values (x, z, u, w or rho)", NAN, 0.0);
    attach_particle(s, first_non_finite(ps), r);
    return r;
  }
  const auto lost = static_cast<std::int64_t>(ps.fluid_count - ps.fluid_active);
  if (c.check_lost && lost > c.max_lost_particles) {
    TripReport r = base_report(s, "lost", "fluid particles outside the domain",
                               static_cast<double>(lost), static_cast<double>(c.max_lost_particles));
    attach_particle(s, ps.fluid_active, r);   // the first lost one (frozen where it left)
    return r;
  }
  const double rho0 = s.setup.physics.eos.rho0_kg_m3;
  if (c.check_density && ps.fluid_active > 0 &&
      (f.rho_min_kg_m3 < c.density_ratio_min * rho0 || f.rho_max_kg_m3 > c.density_ratio_max * rho0)) {
    const bool low = f.rho_min_kg_m3 < c.density_ratio_min * rho0;
    TripReport r = base_report(s, "density", low ? "min rho/rho0" : "max rho/rho0",
                               (low ? f.rho_min_kg_m3 : f.rho_max_kg_m3) / rho0,
                               low ? c.density_ratio_min : c.density_ratio_max);
    attach_particle(s, extreme_density(ps, rho0, c.density_ratio_min, c.density_ratio_max), r);
    return r;
  }
  if (c.check_in_walls && full_check_due(s.steps)) {
    const InWallsCount in = count_particles_in_walls(s);
    if (in.count > c.max_particles_in_walls) {
      TripReport r = base_report(s, "in_walls", "fluid particles behind a wall",
                                 static_cast<double>(in.count),
                                 static_cast<double>(c.max_particles_in_walls));
      const std::size_t wall = s.particles.structure[in.deepest_wall_index];
      r.detail = "the deepest " + std::to_string(1e3 * in.deepest_m) + " mm (" +
                 std::to_string(in.deepest_m / s.setup.d0_m) + " d0) behind the line of wall '" +
                 (wall < s.setup.structure_names.size() ? s.setup.structure_names[wall] : std::string("?")) + "'";
      attach_particle(s, in.deepest_index, r);
      return r;
    }
  }
  if (c.check_time_step) {
    const double dt = stable_dt_unclamped(s);
    if (!(dt >= c.dt_collapse_fraction * dt0_s_)) {
      TripReport r = base_report(s, "time_step", "stable dt / initial stable dt", dt / dt0_s_,
                                 c.dt_collapse_fraction);
      r.detail = "stable dt = " + std::to_string(dt) + " s, initial " + std::to_string(dt0_s_) +
                 " s (force limit " + std::to_string(s.limits.force_s) + " s, sound limit " +
                 std::to_string(s.limits.sound_s) + " s)";
      attach_particle(s, largest(ps, [&](std::size_t i) {
                        return std::hypot(double(ps.ax[i]), double(ps.az[i]));
                      }), r);
      return r;
    }
  }
  // Paddle work by the trapezoidal rule over the step just taken.
  const double power_start = paddle_force_N_m_ * paddle_u_start_m_s;
  const double power_end = f.paddle_force_N_m * s.paddle_now.velocity_m_s;
  paddle_work_J_m_ += 0.5 * (power_start + power_end) * dt_s;
  paddle_abs_work_J_m_ += 0.5 * (std::abs(power_start) + std::abs(power_end)) * dt_s;
  paddle_force_N_m_ = f.paddle_force_N_m;
  const double allowed = c.energy_tolerance * energy_scale_J_m_ +
                         c.paddle_work_margin * paddle_abs_work_J_m_;
  last_excess_J_m_ = f.energy_J_m - energy0_J_m_ - paddle_work_J_m_;
  if (c.check_energy && last_excess_J_m_ > allowed) {
    TripReport r = base_report(s, "energy", "E - E(0) - W_paddle [J/m]", last_excess_J_m_, allowed);
    r.detail = "E = " + std::to_string(f.energy_J_m) + " J/m, E(0) = " +
               std::to_string(energy0_J_m_) + " J/m, paddle work = " +
               std::to_string(paddle_work_J_m_) + " J/m, allowed growth = " +
               std::to_string(allowed) + " J/m";
    attach_particle(s, largest(ps, [&](std::size_t i) { return std::hypot(ps.u[i], ps.w[i]); }),
                    r);
    return r;
  }
  return std::nullopt;
}

}  // namespace coflume::sph
