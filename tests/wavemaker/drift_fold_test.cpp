// The drift loop folded into the absorption filter (docs/theory.md section 3, "fold it into the filter
// design"; drift_correction.hpp): at the design frequency the folded loop gain equals the absorption
// filter's own gain, so a corner ten times faster than omega/50 costs no reflection there; the
// state-space realisation does in time what the formula says (packet in the modal flume, and the
// controller alone against an independent RK4 integration of the same equations); and a fold the
// loop cannot have is refused with the key's name.
#include "wavemaker/absorption_experiment.hpp"
#include "wavemaker/drift_correction.hpp"
#include "wavemaker/piston_controller.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace coflume::wavemaker {
namespace {

constexpr double g = 9.81, h = 0.325, period = 1.3;
const double omega = 2.0 * std::numbers::pi / period;

PistonControllerConfig absorbing(const char* filter, const char* drift, double corner_over_omega, double fold_period_s) {
  PistonControllerConfig c;
  c.depth_m = h;
  c.generation.signal = "none";
  c.absorption.filter = filter;
  c.drift.method = drift;
  c.drift.corner_frequency_rad_per_s = omega * corner_over_omega;
  c.drift.time_constant_s = 1.0 / (omega * corner_over_omega);
  c.drift.fold_period_s = fold_period_s;
  return c;
}

TEST(DriftFold, LoopGainAtTheDesignFrequencyIsTheFiltersOwn) {
  for (const char* filter : {"shallow_water_gain", "rational_fit"}) {
    const PistonController bare(absorbing(filter, "none", 0.2, 0.0));
    for (const char* drift : {"pi_position_loop", "leaky_integrator"}) {
      const PistonController folded(absorbing(filter, drift, 0.2, period));
      const PistonController unfolded(absorbing(filter, drift, 0.2, 0.0));
      const std::complex<double> want = bare.loop_gain(omega);
      EXPECT_LT(std::abs(folded.loop_gain(omega) - want), 1e-12 * std::abs(want)) << filter << " " << drift;
      // Unfolded, the fast corner leads the phase by 16 (PI) or 11 (leaky) degrees: a real change.
      EXPECT_GT(std::abs(unfolded.loop_gain(omega) - want), 0.15 * std::abs(want)) << filter << " " << drift;
      EXPECT_NEAR(analytic_reflection(folded, omega, 0.0), analytic_reflection(bare, omega, 0.0), 1e-12);
    }
  }
}

TEST(DriftFold, PacketReflectionInTheModalFlumeMatchesTheFormula) {
  // Narrow-band packet at kh = 1 (carrier close to the design period 2 pi sqrt(h / (g tanh 1))):
  // measured |R| within 0.01 of the energy-weighted formula with the coupling hold (as oracle 6b),
  // and the folded fast loop's carrier |R| within 0.005 of the loop without any drift correction,
  // while the same corner unfolded is docs/theory.md's 11.8 %-class penalty.
  const double omega_kh1 = std::sqrt(g / h * std::tanh(1.0));
  const double t_kh1 = 2.0 * std::numbers::pi / omega_kh1;
  PistonControllerConfig folded = absorbing("shallow_water_gain", "pi_position_loop", 0.1, t_kh1);
  folded.drift.corner_frequency_rad_per_s = omega_kh1 / 10.0;
  PistonControllerConfig unfolded = folded;
  unfolded.drift.fold_period_s = 0.0;
  PistonControllerConfig bare = folded;
  bare.drift.method = "none";
  bare.drift.fold_period_s = 0.0;
  PacketExperimentConfig e;
  e.kh = 1.0;
  const auto rf = run_packet_absorption(folded, e);
  const auto ru = run_packet_absorption(unfolded, e);
  const auto rb = run_packet_absorption(bare, e);
  EXPECT_NEAR(rf.measured, rf.predicted, 0.01);
  EXPECT_NEAR(rf.continuous_carrier, rb.continuous_carrier, 0.005);
  EXPECT_GT(ru.continuous_carrier, rb.continuous_carrier + 0.04);
  RecordProperty("packet_R", "folded " + std::to_string(rf.measured) + " (pred " + std::to_string(rf.predicted) +
                                 "), unfolded " + std::to_string(ru.measured) + ", none " + std::to_string(rb.measured));
}

// The controller alone, error held at -delta (docs/theory.md feedback model (a)), shallow-water gain K,
// PI at omega_c with the fold (gain a, all-pass delay T): U_c = a K q-filtered step, X_c' = U_c -
// 2 zeta w_c X_c - w_c^2 Y, Y' = X_c. The all-pass (1 - sT/2)/(1 + sT/2) on a step e = -delta gives
// -delta (1 - 2 exp(-2t/T)); integrated here with classical RK4 at dt = 1e-4 s, independent of the
// controller's state-space form and CVODE.
double rk4_folded_position(double a, double T, double wc, double zeta, double delta, double t_end) {
  const double K = std::sqrt(g / h);
  auto f = [&](double t, const std::array<double, 2>& s) {
    const double uc = -a * K * delta * (1.0 - 2.0 * std::exp(-2.0 * t / T));
    return std::array<double, 2>{uc - 2.0 * zeta * wc * s[0] - wc * wc * s[1], s[0]};
  };
  std::array<double, 2> s{0.0, 0.0};
  const double dt = 1e-4;
  const long n = std::lround(t_end / dt);
  for (long i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    const auto k1 = f(t, s);
    const auto k2 = f(t + 0.5 * dt, {s[0] + 0.5 * dt * k1[0], s[1] + 0.5 * dt * k1[1]});
    const auto k3 = f(t + 0.5 * dt, {s[0] + 0.5 * dt * k2[0], s[1] + 0.5 * dt * k2[1]});
    const auto k4 = f(t + dt, {s[0] + dt * k3[0], s[1] + dt * k3[1]});
    for (int j = 0; j < 2; ++j) s[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
  }
  return s[0];
}

TEST(DriftFold, BiasResponseOfTheControllerMatchesAnIndependentIntegration) {
  const double delta = 1e-3;
  PistonControllerConfig c = absorbing("shallow_water_gain", "pi_position_loop", 0.2, period);
  c.solver.relative_tolerance = 1e-11;
  c.solver.absolute_tolerance = 1e-15;
  PistonController ctrl(c);
  const InBandCorrection fold = ctrl.drift().fold_correction();
  EXPECT_GT(fold.delay_s, 0.0);
  const double wc = ctrl.drift().corner_frequency_rad_per_s(), zeta = ctrl.drift().damping_ratio();
  const double dt = 0.01;
  for (double t_check : {1.0, 4.0, 10.0}) {
    while (ctrl.time_s() < t_check - 1e-9) {
      ctrl.set_measured_elevation_m(delta);
      ctrl.do_step(ctrl.time_s(), dt);
    }
    const double want = rk4_folded_position(fold.gain, fold.delay_s, wc, zeta, delta, t_check);
    EXPECT_NEAR(ctrl.paddle_position_m(), want, 1e-6 * std::abs(want) + 1e-12) << "t " << t_check;
  }
}

TEST(DriftFold, AFoldTheLoopCannotHaveIsRefusedByName) {
  auto message = [](PistonControllerConfig c) {
    try {
      PistonController ctrl(c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // Design period longer than the loop's own: the lead reaches 90 degrees.
  EXPECT_NE(message(absorbing("rational_fit", "pi_position_loop", 0.2, 10.0 * period)).find("fold_period_s"), std::string::npos);
  // A fold needs a linear loop.
  EXPECT_NE(message(absorbing("rational_fit", "event_return", 0.2, period)).find("fold_period_s"), std::string::npos);
  EXPECT_NE(message(absorbing("rational_fit", "pi_position_loop", 0.2, -1.0)).find("fold_period_s"), std::string::npos);
  EXPECT_EQ(message(absorbing("rational_fit", "pi_position_loop", 0.2, period)), "");
}

}  // namespace
}  // namespace coflume::wavemaker
