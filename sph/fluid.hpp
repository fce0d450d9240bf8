#pragma once
// The SPH fluid solver: advances the particles of a FluidSetup in time. The paddle is a moving wall
// whose motion is set from outside before each step (by the coupling layer); probes read the state
// after a step. The solver knows nothing of wavemakers or coupling.
//
// Life cycle:
//   Fluid fluid(setup);                     // throws std::invalid_argument naming the bad choice
//   loop:
//     fluid.set_paddle_motion(start, end);  // optional; default: paddle at rest at X = 0
//     double dt = fluid.stable_time_step(); // Monaghan & Kos (1999) from the current state
//     fluid.step(dt);                       // one full step (both evaluations for predictor-corrector)
//     ... read particles(), diagnostics(), neighbours_of_point() ...
// Deterministic: the same setup on the same thread count gives bit-identical states.
//
// Monitors (setup.physics.monitors, docs/stability.md): after each step the solver checks for
// NaN/inf, lost particles, density bounds, particles in walls (every full_check_every_n_steps),
// the stable step collapsing and energy created without a source; a failed check throws
// MonitorTrip (sph/monitors/monitor_trip.hpp) with the state left as the failed step made it. Every
// full_check_every_n_steps steps that passed, the state is copied (save_state() bytes, reused
// buffer): last_good_state() then holds it, for the caller to write or to restore_state() from.

#include "sph/fluid_setup.hpp"
#include "sph/monitors/monitor_trip.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace coflume::sph {

// Paddle displacement X (positive into the flume) and velocity U = dX/dt at one instant.
struct PaddleMotion {
  double displacement_m = 0.0;
  double velocity_m_s = 0.0;
};

// Read-only view of the particle arrays (structure of arrays). Indices change when the solver
// re-sorts particles by cell; `id` is the stable identity of a particle (its index in the setup).
struct ParticleView {
  std::size_t size = 0;
  std::span<const double> x, z;          // position [m]
  std::span<const double> u, w;          // velocity [m/s]
  std::span<const double> rho;           // density [kg/m^3]
  std::span<const double> p;             // pressure [Pa]
  std::span<const double> mass;          // [kg per m of width]
  std::span<const ParticleRole> role;
  std::span<const std::uint16_t> structure;
  std::span<const std::uint32_t> id;
};

struct Diagnostics {
  double time_s = 0.0;
  std::int64_t steps = 0;
  double last_dt_s = 0.0;
  double fluid_mass_kg_m = 0.0;          // per metre of width
  double kinetic_energy_J_m = 0.0;
  double potential_energy_J_m = 0.0;     // relative to z = 0
  double rho_min_kg_m3 = 0.0, rho_max_kg_m3 = 0.0;
  std::int64_t particles_lost = 0;       // fluid particles that left the domain
  std::int64_t particles_in_walls = 0;   // fluid particles behind a wall (outside the fluid side)
};

// Wall time spent inside Fluid::step since construction, for a run's profile (not part of the state:
// a restored fluid keeps counting from its own start).
struct StepWallTimes {
  double state_step_s = 0.0;     // FluidState::step: the bare SPH step, of which
  double rates_s = 0.0;          //   the rate evaluations (pair sums, wall model, time-step limits)
  double neighbour_lists_s = 0.0;  //   the cell sorts and thread splits
  double monitors_s = 0.0;       // the monitors after each step and the last good state they keep
};

class Fluid {
 public:
  explicit Fluid(FluidSetup setup);
  ~Fluid();
  Fluid(Fluid&&) noexcept;
  Fluid& operator=(Fluid&&) noexcept;

  // Paddle motion at the start and end of the next step; inside the step the solver interpolates
  // (cubic Hermite in time from displacement and velocity at both ends). A start that differs from
  // paddle() moves the paddle there first and re-evaluates the rates (an extra evaluation); pass the
  // previous end as the next start to avoid it. Without a call before a step the paddle holds its
  // displacement (velocity eased to zero over the step); initially it is at rest at X = 0.
  void set_paddle_motion(const PaddleMotion& start, const PaddleMotion& end);
  double stable_time_step() const;
  void step(double dt_s);
  StepWallTimes step_wall_times() const;

  double time_s() const;
  std::int64_t steps() const;
  PaddleMotion paddle() const;           // at the current time
  double smoothing_length_m() const;
  double d0_m() const;
  double kernel_w(double r_m) const;     // the active kernel W(r, h) [1/m^2]
  const FluidSetup& setup() const;       // the setup it was built from (physics, names, domain)

  ParticleView particles() const;
  Diagnostics diagnostics() const;
  std::vector<std::string> active_physics() const;  // e.g. {"kernel=quadratic", "viscosity=sps_viscosity", ...}
  // Bytes held by the particle arrays, cell lists and sort scratch (capacity, not size).
  std::size_t memory_bytes() const;

  // Visits every particle within `radius_m` of `point` (any role) with its current index; lost fluid
  // particles (outside the domain, frozen) are not visited.
  void neighbours_of_point(const Vec2& point, double radius_m,
                           const std::function<void(std::size_t index, double distance_m)>& visit) const;

  // Full state for checkpoints (particles, time, paddle motion and the monitors' energy budget);
  // restoring it and stepping again is bit-identical to not stopping, monitors included.
  std::vector<std::uint8_t> save_state() const;
  // Accepts save_state() bytes (the monitors continue their saved energy budget) and
  // last_good_state() bytes (no budget: the restored state becomes the monitors' new baseline,
  // energy from it, paddle work 0). The restored state also becomes the last good state.
  void restore_state(std::span<const std::uint8_t> bytes);

  // The most recent state that passed every monitor (save_state() format; empty, step -1, when the
  // monitors are disabled). Valid until the next step() or restore_state().
  std::span<const std::uint8_t> last_good_state() const;
  std::int64_t last_good_step() const;
  double last_good_time_s() const;
  // The particles of last_good_state() (p from the equation of state of rho), for a snapshot; the
  // spans stay valid until the next step() or restore_state().
  ParticleView last_good_particles() const;
  // Energy monitor: E - E(0) - W_paddle [J/m] after the last step, and W_paddle (0 without monitors).
  double energy_budget_excess_J_m() const;
  double paddle_work_J_m() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace coflume::sph
