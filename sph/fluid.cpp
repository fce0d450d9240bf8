// Fluid: the public face of the SPH solver. The algorithm itself is FluidState::step
// (sph/core/fluid_state.cpp); this file answers queries and keeps checkpoints.

#include "sph/fluid.hpp"

#include "sph/core/fluid_state.hpp"
#include "sph/monitors/particles_in_walls.hpp"
#include "sph/monitors/step_monitors.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace coflume::sph {

// The decoded particle arrays of a saved state (for last_good_particles()).
struct DecodedState {
  std::size_t size = 0, fluid_count = 0;
  std::vector<double> x, z, u, w, rho, p, mass, rest_x, rest_z, normal_x, normal_z;
  std::vector<std::uint32_t> id;
  std::vector<ParticleRole> role;
  std::vector<std::uint16_t> structure;
};

void write_state(const FluidState& s, std::vector<std::uint8_t>& out);
void decode_state(std::span<const std::uint8_t> bytes, const TaitEquationOfState& eos,
                  DecodedState& out);

struct Fluid::Impl {
  explicit Impl(FluidSetup s) : state(std::move(s)) {
    if (state.setup.physics.monitors.enabled) {
      monitors.emplace(state.setup.physics.monitors, state);
      keep_good_state();
    }
  }
  // Makes the current state the initial one (after settling): time and step count 0, the
  // monitors' energy budget rebased, the good state kept.
  void restart_clock() {
    state.time_s = 0.0;
    state.steps = 0;
    if (monitors) {
      monitors->rebase(state);
      keep_good_state();
    }
  }
  // Copies the current state as the last good one (the buffer's capacity is reused).
  void keep_good_state() {
    write_state(state, good_bytes);
    good_step = state.steps;
    good_time_s = state.time_s;
    good_decoded_step = -1;
  }
  FluidState state;
  std::optional<StepMonitors> monitors;
  StepWallTimes wall;
  std::vector<std::uint8_t> good_bytes;
  std::int64_t good_step = -1;
  double good_time_s = 0.0;
  mutable DecodedState good_decoded;
  mutable std::int64_t good_decoded_step = -1;
};

// With physics.settle_s the fluid first steps that long with the paddle at rest (no motion set:
// it holds X = 0), exactly as a caller stepping it by hand would, then restarts its clock.
Fluid::Fluid(FluidSetup setup) : impl_(std::make_unique<Impl>(std::move(setup))) {
  const double settle_s = impl_->state.setup.physics.settle_s;
  if (!(settle_s > 0.0)) return;
  while (time_s() < settle_s) step(stable_time_step());
  impl_->restart_clock();
}
Fluid::~Fluid() = default;
Fluid::Fluid(Fluid&&) noexcept = default;
Fluid& Fluid::operator=(Fluid&&) noexcept = default;

void Fluid::set_paddle_motion(const PaddleMotion& start, const PaddleMotion& end) {
  for (double v : {start.displacement_m, start.velocity_m_s, end.displacement_m, end.velocity_m_s}) {
    if (!std::isfinite(v)) throw std::invalid_argument("set_paddle_motion: expected finite values");
  }
  impl_->state.next_start = start;
  impl_->state.next_end = end;
  impl_->state.motion_set = true;
}

double Fluid::stable_time_step() const {
  const FluidState& s = impl_->state;
  const double dt = std::min(s.time_step.dt_s(s.limits), s.setup.physics.time.dt_max_s);
  if (!(dt >= s.setup.physics.time.dt_min_s)) {
    throw std::runtime_error("SPH time step collapsed: dt = " + std::to_string(dt) +
                             " s < time.dt_min_s = " +
                             std::to_string(s.setup.physics.time.dt_min_s) + " s at t = " +
                             std::to_string(s.time_s) + " s, step " + std::to_string(s.steps));
  }
  return dt;
}

void Fluid::step(double dt_s) {
  using Clock = std::chrono::steady_clock;
  Impl& m = *impl_;
  const double paddle_u_start =
      m.state.motion_set ? m.state.next_start.velocity_m_s : m.state.paddle_now.velocity_m_s;
  const auto start = Clock::now();
  m.state.step(dt_s);
  const auto stepped = Clock::now();
  m.wall.state_step_s += std::chrono::duration<double>(stepped - start).count();
  if (!m.monitors) return;
  std::optional<TripReport> trip = m.monitors->after_step(m.state, dt_s, paddle_u_start);
  if (!trip && m.monitors->full_check_due(m.state.steps)) m.keep_good_state();
  m.wall.monitors_s += std::chrono::duration<double>(Clock::now() - stepped).count();
  if (trip) {
    trip->last_good_step = m.good_step;
    trip->last_good_time_s = m.good_time_s;
    throw MonitorTrip(std::move(*trip));
  }
}

StepWallTimes Fluid::step_wall_times() const {
  StepWallTimes t = impl_->wall;
  t.rates_s = impl_->state.phase_wall.rates_s;
  t.neighbour_lists_s = impl_->state.phase_wall.neighbour_lists_s;
  return t;
}

std::span<const std::uint8_t> Fluid::last_good_state() const { return impl_->good_bytes; }
std::int64_t Fluid::last_good_step() const { return impl_->good_step; }
double Fluid::last_good_time_s() const { return impl_->good_time_s; }

ParticleView Fluid::last_good_particles() const {
  const Impl& m = *impl_;
  if (m.good_step < 0) return {};
  DecodedState& d = m.good_decoded;
  if (m.good_decoded_step != m.good_step) {
    decode_state(m.good_bytes, m.state.model.eos, d);
    m.good_decoded_step = m.good_step;
  }
  const std::size_t n = d.size;
  return {n, d.x, d.z, d.u, d.w, d.rho, d.p, d.mass, d.role, d.structure, d.id};
}

double Fluid::energy_budget_excess_J_m() const {
  return impl_->monitors ? impl_->monitors->energy_budget_excess_J_m() : 0.0;
}
double Fluid::paddle_work_J_m() const {
  return impl_->monitors ? impl_->monitors->paddle_work_J_m() : 0.0;
}
double Fluid::time_s() const { return impl_->state.time_s; }
std::int64_t Fluid::steps() const { return impl_->state.steps; }
PaddleMotion Fluid::paddle() const { return impl_->state.paddle_now; }
double Fluid::smoothing_length_m() const { return impl_->state.model.h_m; }
double Fluid::d0_m() const { return impl_->state.d0_m; }
double Fluid::kernel_w(double r_m) const { return kernel_value(impl_->state.model.kernel, r_m); }
const FluidSetup& Fluid::setup() const { return impl_->state.setup; }

ParticleView Fluid::particles() const {
  const ParticleStore& ps = impl_->state.particles;
  const std::size_t n = ps.size;
  return {n,
          {ps.x.data(), n},
          {ps.z.data(), n},
          {ps.u.data(), n},
          {ps.w.data(), n},
          {ps.rho.data(), n},
          {ps.p.data(), n},
          {ps.mass.data(), n},
          {ps.role.data(), n},
          {ps.structure.data(), n},
          {ps.id.data(), n}};
}

Diagnostics Fluid::diagnostics() const {
  const FluidState& s = impl_->state;
  const ParticleStore& ps = s.particles;
  Diagnostics d;
  d.time_s = s.time_s;
  d.steps = s.steps;
  d.last_dt_s = s.last_dt_s;
  d.rho_min_kg_m3 = std::numeric_limits<double>::infinity();
  d.rho_max_kg_m3 = -std::numeric_limits<double>::infinity();
  const double g = s.model.gravity_m_s2;
  for (std::size_t i = 0; i < ps.fluid_count; ++i) {   // serial: sums in a fixed order
    d.fluid_mass_kg_m += ps.mass[i];
    d.kinetic_energy_J_m += 0.5 * ps.mass[i] * (ps.u[i] * ps.u[i] + ps.w[i] * ps.w[i]);
    d.potential_energy_J_m += ps.mass[i] * g * ps.z[i];
    d.rho_min_kg_m3 = std::min(d.rho_min_kg_m3, ps.rho[i]);
    d.rho_max_kg_m3 = std::max(d.rho_max_kg_m3, ps.rho[i]);
  }
  // Inside a wall: on the wrong side of the nearest boundary particle's normal (within 2h).
  d.particles_in_walls = count_particles_in_walls(s).count;
  d.particles_lost = static_cast<std::int64_t>(ps.fluid_count - ps.fluid_active);
  return d;
}

std::size_t Fluid::memory_bytes() const {
  const FluidState& s = impl_->state;
  const ParticleStore& ps = s.particles;
  std::size_t bytes = 0;
  const auto add = [&](const auto& v) { bytes += v.capacity() * sizeof(v[0]); };
  for (const auto* v : {&ps.x, &ps.z, &ps.u, &ps.w, &ps.rho, &ps.p, &ps.mass, &ps.x0, &ps.z0,
                        &ps.u0, &ps.w0, &ps.rho0, &ps.p_over_rho2, &ps.rest_x, &ps.rest_z,
                        &ps.normal_x, &ps.normal_z, &ps.wall_p})
    add(*v);
  for (const auto* v : {&ps.ax, &ps.az, &ps.drho, &ps.sps_xx, &ps.sps_xz, &ps.sps_zz, &ps.xsph_u,
                        &ps.xsph_w, &ps.kgc_xx, &ps.kgc_xz, &ps.kgc_zz})
    add(*v);
  add(ps.id);
  add(ps.role);
  add(ps.structure);
  add(s.fluid_cells.start);
  add(s.boundary_cells.start);
  add(s.scratch.permutation);
  add(s.scratch.cursor);
  if (s.model.mdbc_walls) {   // mDBC's ghost offsets, by particle id
    add(s.model.mdbc_walls->ghost_dx_by_id);
    add(s.model.mdbc_walls->ghost_dz_by_id);
  }
  return bytes;
}

std::vector<std::string> Fluid::active_physics() const {
  const FluidSetup& s = impl_->state.setup;
  const PhysicsConfig& p = s.physics;
  std::vector<std::string> out{"kernel=" + p.kernel.name, "eos=tait",
                               "viscosity=" + p.viscosity.name, "density=" + p.density.name,
                               "time=" + p.time.name, "walls=" + p.walls.name,
                               std::string("xsph=") + (p.xsph.enabled ? "on" : "off")};
  if (p.walls.name == RepulsiveWalls::kName) out.push_back("wall_strength=" + p.walls.strength);
  if (p.kernel.gradient_correction) out.push_back("gradient_correction=on");
  if (p.density.name == DeltaSph::kName && p.density.hydrostatic_correction)
    out.push_back("hydrostatic_correction=on");
  if (p.walls.name == RepulsiveWalls::kName && p.walls.pressure_term) out.push_back("wall_pressure_term=on");
  if (p.pair_arithmetic != "double") out.push_back("pair_arithmetic=" + p.pair_arithmetic);
  if (p.walls.name == RepulsiveWalls::kName && p.walls.range_h_coef > 0.0)
  {
    char text[48];
    std::snprintf(text, sizeof text, "wall_range_h_coef=%g", p.walls.range_h_coef);
    out.emplace_back(text);
  }
  return out;
}

void Fluid::neighbours_of_point(
    const Vec2& point, double radius_m,
    const std::function<void(std::size_t index, double distance_m)>& visit) const {
  const FluidState& s = impl_->state;
  const ParticleStore& ps = s.particles;
  const CellGrid& grid = s.model.grid;
  if (!(radius_m >= 0.0)) throw std::invalid_argument("neighbours_of_point: radius_m expected >= 0");
  const int reach = static_cast<int>(std::ceil(radius_m / grid.cell_m));
  const int col = grid.column_of(point.x()), row = grid.row_of(point.y());
  const int r0 = std::max(row - reach, 0), r1 = std::min(row + reach, grid.rows - 1);
  const double r2max = radius_m * radius_m;
  for (const CellStarts* cells : {&s.fluid_cells, &s.boundary_cells}) {
    for (int c = std::max(col - reach, 0); c <= std::min(col + reach, grid.columns - 1); ++c) {
      for (std::uint32_t j = cells->start[c * grid.rows + r0];
           j < cells->start[c * grid.rows + r1 + 1]; ++j) {
        const double dx = ps.x[j] - point.x(), dz = ps.z[j] - point.y();
        const double r2 = dx * dx + dz * dz;
        if (r2 <= r2max) visit(j, std::sqrt(r2));
      }
    }
  }
}

// --- checkpoints ---

namespace {

// "CFLFSPH2": version 2 adds the paddle acceleration after motion_set (adami_walls' wall term).
constexpr std::uint64_t kStateMagic = 0x32485053464C4643ULL;

struct Writer {
  std::vector<std::uint8_t>& bytes;   // appended to; its capacity is reused between saves
  void append(const void* data, std::size_t n) {
    const std::size_t at = bytes.size();
    bytes.resize(at + n);
    std::memcpy(bytes.data() + at, data, n);
  }
  template <class T>
  void value(const T& v) {
    append(&v, sizeof(T));
  }
  template <class V>
  void array(const V& v, std::size_t n) {
    append(v.data(), n * sizeof(typename V::value_type));
  }
};

struct Reader {
  std::span<const std::uint8_t> bytes;
  std::size_t at = 0;
  void need(std::size_t n) {
    if (at + n > bytes.size()) throw std::invalid_argument("restore_state: truncated state");
  }
  template <class T>
  T value() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, bytes.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
  }
  template <class V>
  void array(V& v, std::size_t n) {
    const std::size_t size = n * sizeof(typename V::value_type);
    need(size);
    std::memcpy(v.data(), bytes.data() + at, size);
    at += size;
  }
};

template <class Io, class S>
void each_array(Io& io, S& ps) {
  const std::size_t n = ps.size, nb = ps.size - ps.fluid_count;
  io.array(ps.x, n); io.array(ps.z, n); io.array(ps.u, n); io.array(ps.w, n);
  io.array(ps.rho, n); io.array(ps.mass, n); io.array(ps.id, n); io.array(ps.role, n);
  io.array(ps.structure, n);
  io.array(ps.rest_x, nb); io.array(ps.rest_z, nb); io.array(ps.normal_x, nb);
  io.array(ps.normal_z, nb);
}



}  // namespace

void write_state(const FluidState& s, std::vector<std::uint8_t>& out) {
  out.clear();
  Writer w{out};
  w.value(kStateMagic);
  w.value(static_cast<std::uint64_t>(s.particles.size));
  w.value(static_cast<std::uint64_t>(s.particles.fluid_count));
  w.value(s.time_s);
  w.value(s.steps);
  w.value(s.last_dt_s);
  w.value(s.paddle_now);
  w.value(s.next_start);
  w.value(s.next_end);
  w.value(static_cast<std::uint8_t>(s.motion_set));
  w.value(s.paddle_acceleration_m_s2);
  each_array(w, s.particles);
}

void decode_state(std::span<const std::uint8_t> bytes, const TaitEquationOfState& eos,
                  DecodedState& d) {
  Reader r{bytes};
  if (r.value<std::uint64_t>() != kStateMagic) {
    throw std::invalid_argument("decode_state: not an SPH fluid state");
  }
  d.size = r.value<std::uint64_t>();
  d.fluid_count = r.value<std::uint64_t>();
  r.value<double>();          // time
  r.value<std::int64_t>();    // steps
  r.value<double>();          // last dt
  r.value<PaddleMotion>();
  r.value<PaddleMotion>();
  r.value<PaddleMotion>();
  r.value<std::uint8_t>();
  r.value<double>();          // paddle acceleration
  const std::size_t n = d.size, nb = d.size - d.fluid_count;
  for (auto* v : {&d.x, &d.z, &d.u, &d.w, &d.rho, &d.p, &d.mass}) v->resize(n);
  d.id.resize(n);
  d.role.resize(n);
  d.structure.resize(n);
  for (auto* v : {&d.rest_x, &d.rest_z, &d.normal_x, &d.normal_z}) v->resize(nb);
  each_array(r, d);
  for (std::size_t i = 0; i < n; ++i) d.p[i] = eos.pressure_pa(d.rho[i]);
}

// save_state(): the particle state (write_state), then, when the monitors run, a tagged copy of
// their energy budget, so a resumed run keeps checking against the same baseline. The last good
// state (write_state only) has no budget: restoring it rebases the monitors.
constexpr std::uint64_t kBudgetTag = 0x3154454744554243ULL;  // "CBUDGET1"

std::vector<std::uint8_t> Fluid::save_state() const {
  std::vector<std::uint8_t> bytes;
  write_state(impl_->state, bytes);
  if (impl_->monitors) {
    Writer w{bytes};
    w.value(kBudgetTag);
    w.value(impl_->monitors->budget());
  }
  return bytes;
}

void Fluid::restore_state(std::span<const std::uint8_t> bytes) {
  FluidState& s = impl_->state;
  Reader r{bytes};
  if (r.value<std::uint64_t>() != kStateMagic) {
    throw std::invalid_argument("restore_state: not an SPH fluid state");
  }
  if (r.value<std::uint64_t>() != s.particles.size ||
      r.value<std::uint64_t>() != s.particles.fluid_count) {
    throw std::invalid_argument(
        "restore_state: particle counts differ from this Fluid's setup (restore into a Fluid built "
        "from the same setup)");
  }
  s.time_s = r.value<double>();
  s.steps = r.value<std::int64_t>();
  s.last_dt_s = r.value<double>();
  s.paddle_now = r.value<PaddleMotion>();
  s.next_start = r.value<PaddleMotion>();
  s.next_end = r.value<PaddleMotion>();
  s.motion_set = r.value<std::uint8_t>() != 0;
  const double paddle_acceleration = r.value<double>();
  each_array(r, s.particles);
  std::optional<StepMonitors::Budget> budget;
  if (r.at != bytes.size()) {
    if (r.value<std::uint64_t>() != kBudgetTag) throw std::invalid_argument("restore_state: trailing bytes");
    budget = r.value<StepMonitors::Budget>();
    if (r.at != bytes.size()) throw std::invalid_argument("restore_state: trailing bytes");
  }
  // The saved arrays are already sorted (stable sort: identity), so this rebuilds the same lists and
  // the same rates as the run that saved them (the paddle's particles are where the arrays put them;
  // place_paddle sets the wall model's paddle motion).
  s.place_paddle(s.paddle_now, paddle_acceleration);
  s.update_neighbour_lists();
  s.evaluate_rates_now();
  // The restored state is the last good state; the monitors continue the saved budget, or, for a
  // state without one (last_good_state()), take it as their new baseline.
  if (impl_->monitors) {
    if (budget)
      impl_->monitors->restore_budget(*budget);
    else
      impl_->monitors->rebase(s);
    impl_->keep_good_state();
  }
}

}  // namespace coflume::sph
