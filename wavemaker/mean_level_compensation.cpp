#include "wavemaker/mean_level_compensation.hpp"

#include "wavemaker/linear_wave_theory.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace coflume::wavemaker {

MeanLevelEstimator::MeanLevelEstimator(double period, double time_constant_s, double depth_m, double gravity) {
  if (!(period >= 0.0) || !std::isfinite(period))
    throw std::invalid_argument("wavemaker: absorption.mean_level_period_s must be a finite number >= 0 (0 = off), got " +
                                std::to_string(period));
  const double tau = std::isnan(time_constant_s) ? 0.5 * period : time_constant_s;
  if (!(tau > 0.0 || (period == 0.0 && std::isnan(time_constant_s))) || !std::isfinite(tau))
    throw std::invalid_argument("wavemaker: absorption.mean_level_time_constant_s must be a finite number > 0, got " +
                                std::to_string(tau));
  if (period == 0.0) return;
  const double k = wave_number_per_m(2.0 * std::numbers::pi / period, depth_m, gravity);
  coefficient_per_m_ = 2.0 * k / std::tanh(2.0 * k * depth_m);
  time_constant_s_ = tau;
}

}  // namespace coflume::wavemaker
