#pragma once
// An absorbing piston driven by two signals at a section a distance x_s in front of it: the elevation
// eta and the depth-integrated flux Q there (docs/studies/2026-12-24-two-signal-inlet.md). In linear
// theory the progressive waves at the section separate, eta_ret = (eta - Q/c)/2 (c = omega/k), the
// returning wave reaches the piston after e^{-i k x_s}, and a piston of velocity U radiates
// (H/S)(kh) U / omega (Biesel), so the velocity that cancels its reflection is
//   U(omega) = -(omega / (2 H/S)) e^{-i k x_s} eta(x_s) + (k / (2 H/S)) e^{-i k x_s} Q(x_s):
// zero-phase factors times a propagation delay of at least x_s / sqrt(g h), the lead time a gauge on
// the piston lacks. Each becomes a causal FIR kernel at a fixed sample step dt: the response (with
// the inverse of the velocity's hold between samples: e^{i omega dt/2} for a zero-order hold,
// e^{i omega dt} / sinc^2(omega dt/2) for the ramp from one sample's velocity to the next) sampled on an FFT grid, full up to kh = full_response_kh and
// tapered by a raised cosine to zero at taper_ratio times that, transformed (Eigen's FFT), its part at
// negative times dropped and the rest cut at kernel_duration_s. The dropped part limits |R|: at
// h = 0.325 m, T/200, 8 s kernels, x_s = 3 h, packets in the modal flume come back with 0.08-0.24 %
// over kh 0.3-2 (tests/wavemaker/two_signal_absorber_test.cpp).
// The kernels pass steady signals (zero-frequency gains -sqrt(g h)/(2 h) on eta and 1/(2 h) on Q): the
// hybrid inlet that uses them (two_signal_inlet.hpp) holds them with a drift loop.

#include <cstddef>
#include <vector>

namespace coflume::wavemaker {

// How the velocity goes from one sample to the next: held (a step at each sample), or ramped linearly
// from the last sample's velocity to this one's over the following sample step (continuous, one step
// later; what a piston that must not jerk the fluid needs).
enum class VelocityHold { zero_order, ramp };

struct TwoSignalAbsorberConfig {
  double depth_m = 0.0;                // h > 0
  double section_distance_m = 0.0;     // x_s > 0: the section in front of the piston
  double sample_step_s = 0.0;          // dt > 0: eta and Q sampled, U held, at this step
  double kernel_duration_s = 8.0;      // the kernels' length (taps = round(duration / dt))
  double full_response_kh = 4.0;       // the response is whole below this kh ...
  double taper_ratio = 1.5;            // ... and zero above taper_ratio times it (> 1)
  VelocityHold hold = VelocityHold::zero_order;
  double gravity_m_per_s2 = 9.81;
};

class TwoSignalAbsorber {
 public:
  // Throws std::invalid_argument naming the field for a bad configuration.
  explicit TwoSignalAbsorber(const TwoSignalAbsorberConfig& config);

  // One sample: the elevation [m] and flux [m^2/s] at the section now; returns the velocity [m/s] to
  // hold until the next sample.
  double step(double elevation_m, double flux_m2_per_s);

  const std::vector<double>& elevation_kernel() const { return h_eta_; }
  const std::vector<double>& flux_kernel() const { return h_q_; }
  // The share of each full kernel's norm that lay at negative times and was dropped.
  double elevation_kernel_noncausal_share() const { return noncausal_eta_; }
  double flux_kernel_noncausal_share() const { return noncausal_q_; }

  // The sample history (for checkpoints): set_state(state()) and the same samples give bit-identical
  // velocities. set_state throws std::invalid_argument, changing nothing, for another kernel length.
  struct State {
    std::vector<double> elevation, flux;   // newest first
  };
  State state() const;
  void set_state(const State& state);

 private:
  TwoSignalAbsorberConfig config_;
  std::vector<double> h_eta_, h_q_;
  double noncausal_eta_ = 0.0, noncausal_q_ = 0.0;
  std::vector<double> eta_ring_, q_ring_;   // ring buffers, newest at head_
  std::size_t head_ = 0;
};

}  // namespace coflume::wavemaker
