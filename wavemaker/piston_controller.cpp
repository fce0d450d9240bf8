#include "wavemaker/piston_controller.hpp"

#include "wavemaker/state_bytes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace coflume::wavemaker {

namespace {

constexpr std::uint32_t kStateMagic = 0x50435354;  // "PCST"
constexpr std::uint32_t kStateVersion = 2;  // 2 adds the target input; 1 is still read
constexpr double kTimeMatch_s = 1e-9;
// Most warnings kept in the log (later episodes are still counted).
constexpr std::size_t kMaxWarnings = 1000;

const PistonControllerConfig& validated(const PistonControllerConfig& c) {
  if (!(c.depth_m > 0.0) || !std::isfinite(c.depth_m))
    throw std::invalid_argument("wavemaker: controller depth_m must be set to a finite number > 0");
  if (!(c.gravity_m_per_s2 > 0.0)) throw std::invalid_argument("wavemaker: controller gravity_m_per_s2 must be > 0");
  if (!(c.gauge_distance_m >= 0.0) || !std::isfinite(c.gauge_distance_m))
    throw std::invalid_argument("wavemaker: controller gauge_distance_m must be a finite number >= 0");
  if (!(c.limits.max_displacement_m > 0.0)) throw std::invalid_argument("wavemaker: limits.max_displacement_m must be > 0");
  if (!(c.limits.max_acceleration_m_per_s2 > 0.0))
    throw std::invalid_argument("wavemaker: limits.max_acceleration_m_per_s2 must be > 0");
  if (c.target_from_input && c.generation.signal != "none")
    throw std::invalid_argument("wavemaker: a controller with target_from_input takes generation.signal none, not '" +
                                c.generation.signal + "'");
  return c;
}

template <class T>
void put(std::vector<std::byte>& out, const T& v) { put_state(out, v); }
template <class T>
void get(std::span<const std::byte>& in, T& v) { get_state(in, v, "wavemaker: controller state bytes are truncated"); }

}  // namespace

PistonController::PistonController(const PistonControllerConfig& config)
    : config_(validated(config)),
      signal_(make_generation_signal(config.generation, {config.depth_m, config.gauge_distance_m, config.gravity_m_per_s2})),
      drift_(config.drift),
      filter_(config.absorption, config.depth_m, config.gauge_distance_m, config.gravity_m_per_s2,
              drift_.fold_correction()),
      mean_level_(config.absorption.mean_level_period_s, config.absorption.mean_level_time_constant_s, config.depth_m,
                  config.gravity_m_per_s2),
      nf_(filter_.state_count()),
      mean_level_index_(nf_ + 1 + drift_.state_count()) {
  y_.assign(static_cast<std::size_t>(mean_level_index_ + mean_level_.state_count()), 0.0);
  solver_ = std::make_unique<OdeIntegrator>(
      static_cast<int>(y_.size()), [this](double t, const double* y, double* dy) { rhs(t, y, dy); }, config.solver);
  const PaddleTarget p0 = signal_->at(0.0);
  position_m_ = p0.position_m;
  velocity_m_per_s_ = p0.velocity_m_per_s;
  target_elevation_m_ = p0.elevation_at_gauge_m;
  last_position_ = position_m_;
  last_velocity_ = velocity_m_per_s_;
}

PistonController::~PistonController() = default;

void PistonController::set_target_elevation_m(double tau_m) {
  if (!config_.target_from_input)
    throw std::logic_error("wavemaker: set_target_elevation_m on a controller without target_from_input");
  if (!std::isfinite(tau_m)) throw std::invalid_argument("wavemaker: target_elevation_m must be finite");
  input_target_m_ = tau_m;
}

void PistonController::set_measured_elevation_m(double eta_m) {
  if (!std::isfinite(eta_m)) throw std::invalid_argument("wavemaker: measured_elevation_m must be finite");
  measured_m_ = eta_m;
}

double PistonController::correction_position_m() const { return y_[static_cast<std::size_t>(nf_)]; }

double PistonController::mean_level_estimate_m() const {
  return mean_level_.active() ? y_[static_cast<std::size_t>(mean_level_index_)] : 0.0;
}

long PistonController::last_rhs_evaluations() const { return solver_->last_rhs_evaluations(); }

const OdeStepStatistics& PistonController::last_solver_statistics() const { return solver_->last_statistics(); }

void PistonController::rhs(double t, const double* y, double* dy) const {
  // The absorber sees eta_t - (eta_m - b): the estimated second-order mean level b taken off.
  double error = held_error_m_;
  if (mean_level_.active()) {
    const double b = y[mean_level_index_];
    error += b;
    dy[mean_level_index_] = mean_level_.derivative(b, held_target_m_, held_target_m_ - held_error_m_);
  }
  const double uc = filter_.derivative(y, error, dy);
  const double xc = y[nf_];
  const double* yd = y + nf_ + 1;
  dy[nf_] = uc - drift_.restoring_velocity(xc, yd) + drift_.return_velocity(event_, t);
  drift_.derivative(xc, yd, dy + nf_ + 1);
}

void PistonController::do_step(double t, double h) {
  if (!(h > 0.0) || !std::isfinite(h)) throw std::invalid_argument("wavemaker: do_step needs a finite h_s > 0");
  if (std::abs(t - time_s_) > kTimeMatch_s)
    throw std::invalid_argument("wavemaker: do_step at t_s = " + std::to_string(t) + " but the controller is at " +
                                std::to_string(time_s_));
  // Explicit coupling: the error of time t is held over the step.
  held_target_m_ = signal_->at(t).elevation_at_gauge_m + input_target_m_;
  held_error_m_ = held_target_m_ - measured_m_;
  const double t_end = t + h;
  solver_->advance(t, t_end, y_.data());
  if (drift_.return_finished(event_, t_end)) event_.active = false;
  const PaddleTarget target = signal_->at(t_end);
  // Velocity at the end of the step from the right-hand side (held error).
  double dy_buf[16];
  std::vector<double> dy_heap;
  double* dy = dy_buf;
  if (y_.size() > 16) { dy_heap.resize(y_.size()); dy = dy_heap.data(); }
  rhs(t_end, y_.data(), dy);
  position_m_ = target.position_m + y_[static_cast<std::size_t>(nf_)];
  velocity_m_per_s_ = target.velocity_m_per_s + dy[nf_];
  target_elevation_m_ = target.elevation_at_gauge_m + input_target_m_;
  time_s_ = t_end;
  // Acceleration and stroke limits.
  apply_limits(h, target);
  // Event-driven return starts at a step end.
  const double xc = y_[static_cast<std::size_t>(nf_)];
  if (drift_.should_start_return(event_, t_end, xc)) event_ = {true, t_end, xc};
}

void PistonController::note_limit(bool biting, bool& active, const char* name, double value, double bound, long& counter) {
  if (biting) {
    ++counter;
    if (!active) {
      ControllerWarning w{name, time_s_, value, bound,
                          std::string("paddle ") + name + " limit " + std::to_string(bound) + " reached at t = " +
                              std::to_string(time_s_) + " s (unlimited value " + std::to_string(value) + ")"};
      if (warnings_.size() < kMaxWarnings) warnings_.push_back(w);
      if (on_warning_) on_warning_(w);
    }
  }
  active = biting;
}

void PistonController::apply_limits(double h, const PaddleTarget& target) {
  const auto& lim = config_.limits;
  double& xc = y_[static_cast<std::size_t>(nf_)];
  // Acceleration: |U(t+h) - U(t)| <= a_max h; the position follows the trapezoid of the limited velocity.
  {
    const double u_prev = last_velocity_;
    const double a = (velocity_m_per_s_ - u_prev) / h;
    const bool bite = std::isfinite(lim.max_acceleration_m_per_s2) && std::abs(a) > lim.max_acceleration_m_per_s2;
    if (bite) {
      velocity_m_per_s_ = u_prev + std::copysign(lim.max_acceleration_m_per_s2 * h, a);
      position_m_ = last_position_ + 0.5 * h * (u_prev + velocity_m_per_s_);
      xc = position_m_ - target.position_m;
    }
    note_limit(bite, accel_active_, "acceleration", a, lim.max_acceleration_m_per_s2, accel_steps_);
  }
  // Stroke: |X| <= X_max; at the limit the paddle does not move further out.
  {
    const double x = position_m_;
    const bool bite = std::abs(x) > lim.max_displacement_m;
    if (bite) {
      position_m_ = std::copysign(lim.max_displacement_m, x);
      if (velocity_m_per_s_ * x > 0.0) velocity_m_per_s_ = 0.0;
      xc = position_m_ - target.position_m;
    }
    note_limit(bite, stroke_active_, "stroke", x, lim.max_displacement_m, stroke_steps_);
  }
  last_position_ = position_m_;
  last_velocity_ = velocity_m_per_s_;
}

std::complex<double> PistonController::loop_gain(double omega) const {
  return filter_.gain(omega) * drift_.velocity_transfer(omega);
}

std::vector<std::byte> PistonController::get_state() const {
  std::vector<std::byte> out;
  out.reserve(128 + 8 * y_.size());
  put(out, kStateMagic);
  put(out, kStateVersion);
  put(out, static_cast<std::uint32_t>(y_.size()));
  put(out, time_s_);
  for (double v : y_) put(out, v);
  put(out, measured_m_);
  put(out, input_target_m_);
  put(out, held_error_m_);
  put(out, position_m_);
  put(out, velocity_m_per_s_);
  put(out, target_elevation_m_);
  put(out, last_position_);
  put(out, last_velocity_);
  put(out, static_cast<std::uint8_t>(event_.active));
  put(out, event_.start_s);
  put(out, event_.start_offset_m);
  put(out, static_cast<std::uint8_t>(stroke_active_));
  put(out, static_cast<std::uint8_t>(accel_active_));
  put(out, stroke_steps_);
  put(out, accel_steps_);
  return out;
}

void PistonController::set_state(std::span<const std::byte> in) {
  std::uint32_t magic = 0, version = 0, n = 0;
  get(in, magic);
  get(in, version);
  get(in, n);
  if (magic != kStateMagic || (version != kStateVersion && version != 1))
    throw std::invalid_argument("wavemaker: bytes are not a piston controller state (version 1 or 2)");
  if (n != y_.size())
    throw std::invalid_argument("wavemaker: controller state has " + std::to_string(n) + " ODE states, this configuration " +
                                std::to_string(y_.size()));
  double t = 0.0;
  get(in, t);
  std::vector<double> y(n);
  for (double& v : y) get(in, v);
  double meas, input_target = 0.0, held, pos, vel, tgt, lp, lv, es, eo;
  std::uint8_t ea, sa, aa;
  long ss, as;
  get(in, meas);
  if (version >= 2) get(in, input_target);
  get(in, held); get(in, pos); get(in, vel); get(in, tgt); get(in, lp); get(in, lv);
  get(in, ea); get(in, es); get(in, eo); get(in, sa); get(in, aa); get(in, ss); get(in, as);
  if (!in.empty()) throw std::invalid_argument("wavemaker: controller state bytes are longer than expected");
  if (input_target != 0.0 && !config_.target_from_input)
    throw std::invalid_argument("wavemaker: the state holds a target input, this controller takes none (target_from_input)");
  time_s_ = t;
  std::copy(y.begin(), y.end(), y_.begin());
  measured_m_ = meas; input_target_m_ = input_target; held_error_m_ = held; position_m_ = pos; velocity_m_per_s_ = vel; target_elevation_m_ = tgt;
  last_position_ = lp; last_velocity_ = lv;
  event_ = {ea != 0, es, eo};
  stroke_active_ = sa != 0; accel_active_ = aa != 0;
  stroke_steps_ = ss; accel_steps_ = as;
}

}  // namespace coflume::wavemaker
