#pragma once
// Controller design checks shared by the tests and `flume controller`:
//  - analytic |R| of a controller configuration (docs/theory.md section 2 with the loop gain G H and,
//    optionally, the coupling's hold factor for a communication step), and
//  - the measured |R| of a narrow-band packet absorbed by the controller in the modal flume.
// Packet experiment: the flume starts with a left-going Gaussian packet (carrier k0 from kh, envelope
// sigma = packet_sigma_wavelengths L) set directly in the modal state, the controller (generation
// forced to "none") absorbs it through the explicit coupling loop, and |R| = sqrt(E_out / E_in) from
// the modal wave energy once the re-reflected packet has left the paddle. The prediction weighs
// |R(omega_i)|^2 with the packet's modal energy, so it is exact in linear theory whatever the width.

#include "wavemaker/piston_controller.hpp"
#include "wavemaker/two_signal_absorber.hpp"

#include <optional>
#include <string>

namespace coflume::wavemaker {

// The controller as the analyses here take it: its absorption and drift, no wave of its own.
PistonControllerConfig without_generation(PistonControllerConfig controller);

// The lowest seiche of a flume of this length and depth, sqrt(g h) / (2 L) [Hz].
double lowest_seiche_hz(double depth_m, double length_m, double gravity_m_per_s2);

// |R| at omega for the controller's loop gain; step_s > 0 includes coupling_hold_factor(omega, step_s).
double analytic_reflection(const PistonController& controller, double omega_rad_per_s, double step_s,
                           int evanescent_mode_count = 400);

struct PacketExperimentConfig {
  double kh = 1.0;                         // carrier k0 h, > 0
  double steps_per_period = 100.0;         // communication step T / steps_per_period
  double packet_sigma_wavelengths = 2.0;   // envelope standard deviation / L
  // kappa_max d of the flume. The near field at a gauge on the paddle converges slowly with it: a
  // design with a high gain at high frequency (the order-4 fit with a folded drift loop) diverges at
  // 100 whatever the step and is stable, within 0.005 of the formula, from 150 on. Where the top
  // mode's frequency would lie within 15 % of the step's Nyquist frequency pi/h (as at kh 0.3, T/100
  // with 200), more modes are taken, so that it lies 15 % above: there the truncated flume resonates
  // with the hold (result's mode_count says how many were used).
  double modes_per_depth = 200.0;
  double amplitude_m = 0.01;               // carrier amplitude (linear: any)
};

struct PacketExperimentResult {
  double kh, period_s, step_s, flume_length_m, simulated_s;
  int mode_count;
  double measured;            // sqrt(E_out / E_in)
  double predicted;           // energy-weighted |R| with the coupling hold
  double predicted_carrier;   // |R(omega_0)| with the coupling hold
  double continuous_carrier;  // |R(omega_0)| without hold (continuous-time loop)
  double max_paddle_excursion_m;
  // The sampled loop diverged: the flume's wave energy passed kDivergedEnergyRatio times the packet's
  // (or the controller's solver failed after it had grown past the packet's), and the run stopped
  // there; measured is then +infinity and diverged_at_s the time.
  bool diverged = false;
  double diverged_at_s = 0.0;
};

// Energy gain at which a packet experiment stops as diverged: |R| = 100.
inline constexpr double kDivergedEnergyRatio = 1e4;

// Throws std::invalid_argument for a bad experiment, and what the controller throws when its solver
// fails before the packet has grown (a solver failure after growth is reported as divergence).
PacketExperimentResult run_packet_absorption(const PistonControllerConfig& controller,
                                             const PacketExperimentConfig& experiment);

// The same packet absorbed by a two-signal piston (wavemaker/two_signal_absorber.hpp) fed the
// elevation and the flux at its section (absorber_config.section_distance_m); its sample step is the
// experiment's T / steps_per_period (sample_step_s is ignored). |R| = sqrt(E_out / E_in).
struct TwoSignalPacketResult {
  double kh, period_s, step_s;
  double measured;
  double elevation_kernel_noncausal_share, flux_kernel_noncausal_share;
  double max_paddle_excursion_m;
};
TwoSignalPacketResult run_two_signal_packet_absorption(const TwoSignalAbsorberConfig& absorber_config,
                                                       const PacketExperimentConfig& experiment);

// The kh band around the best-absorbed kh where the analytic |R| (continuous loop, the controller as
// configured: its filter, gauge distance and drift loop) stays at or below `limit`, on a grid of kh
// 0.02..4 (step 0.01). Empty when no kh of the grid meets the limit.
struct KhBand {
  double lo, hi;
};
std::optional<KhBand> reflection_band(const PistonController& controller, double limit);

// What `flume check` says about a scene's absorption: the analytic |R| (continuous loop) at the kh of
// the generated wave (regular: its period; jonswap/pierson_moskowitz: the kh range where the spectrum
// is above 5 % of its peak, the worst |R| there and the spectrum-weighted K_r), the band where |R| <=
// 5 %, and a warning when the wave leaves that band. Empty for a filter "none" or a signal without a
// frequency (none, from_file).
struct AbsorptionCheck {
  double kh_lo = 0.0, kh_hi = 0.0;   // the wave's kh (equal for a regular wave)
  double worst_reflection = 0.0;     // the largest |R| over them
  double bulk_reflection = -1.0;     // spectrum-weighted K_r (spectra only; -1 otherwise)
  std::optional<KhBand> band;        // |R| <= 5 %
  std::string warning;               // empty when the wave lies in the band
};
std::optional<AbsorptionCheck> check_absorption(const PistonControllerConfig& controller);

// Where the absorber gives back more than it receives, |R| > 1. In a flume of length L closed by a
// fully reflecting structure a wave of frequency f then grows by |R(f)| every round trip 2L / c_g(f):
// an e-fold time T_e = (2L / c_g(f)) / ln|R(f)| unless the fluid damps it (the modal flume does not).
// Scanned on a logarithmic grid of kScannedFrequencies from the flume's lowest seiche c0 / (2L),
// c0 = sqrt(g h), to max_frequency_hz (the shortest wave the fluid carries), with the loop sampled at
// step_s (0: continuous). Reports the frequency of the shortest T_e and the band of |R| > 1 around it;
// empty when |R| <= 1 over the whole scan.
struct FlumeExtent {
  double length_m = 0.0;          // paddle to the reflecting structure
  double max_frequency_hz = 0.0;  // the shortest wave the fluid carries
  double step_s = 0.0;            // the loop's sample-and-hold step (0: continuous)
};
struct Amplification {
  double f_lo_hz, f_hi_hz;  // the band of |R| > 1 around f_hz
  double f_hz, kh;          // where T_e is shortest
  double reflection;        // |R| there
  double efold_time_s;      // T_e there
};
inline constexpr int kScannedFrequencies = 4000;
std::optional<Amplification> check_amplification(const PistonControllerConfig& controller,
                                                 const FlumeExtent& flume);

// Drift under a constant gauge bias, feedback model (a) of docs/theory.md section 3: the controller
// alone (generation off), its measured elevation held at bias_m for duration_s in steps of step_s
// (duration_s <= 0: ten times the drift loop's time scale, 2 pi / omega_c for pi_position_loop, tau_d
// for leaky_integrator, else 600 s). It is the worst case of a biased gauge in front of a paddle: a
// fluid that answers the paddle's own long wave (model (b), a semi-infinite flume) halves the drive.
struct BiasDriftResult {
  double bias_m, step_s, duration_s;
  double peak_m;       // the largest |X| [m] over the run (X is the mean position: no waves)
  double peak_time_s;  // when it happened
  double end_m;        // X at the end of the run
};
BiasDriftResult run_held_bias_drift(const PistonControllerConfig& controller, double bias_m, double step_s,
                                    double duration_s = 0.0);

}  // namespace coflume::wavemaker
