// The target elevation each signal reports at the absorption gauge is what its paddle motion produces
// in the modal flume (before the wall's reflection returns), so the absorption loop sees no error
// from the generated wave itself.
#include "wavemaker/linear_flume.hpp"
#include "wavemaker/piston_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace coflume::wavemaker {
namespace {

// rms(eta_gauge - eta_target) / rms(eta_target) over [t_from, t_to], absorption off (open loop).
double target_mismatch(GenerationConfig gen, double gauge_m, double t_from, double t_to, double dt) {
  PistonControllerConfig c;
  c.depth_m = 0.325;
  c.gauge_distance_m = gauge_m;
  c.generation = gen;
  c.absorption.filter = "none";
  c.drift.method = "none";
  PistonController ctrl(c);
  const double l = 60.0;
  // kappa_max d = 150 resolves the near field at the gauge (docs/theory.md section 4).
  LinearFlume flume({c.depth_m, l, static_cast<int>(150.0 / c.depth_m * l / std::numbers::pi), 9.81});
  const int gauge = flume.add_gauge(gauge_m, false);
  double x_prev = ctrl.paddle_position_m(), err2 = 0.0, ref2 = 0.0;
  for (int n = 0; (n + 1) * dt <= t_to; ++n) {
    ctrl.do_step(ctrl.time_s(), dt);
    flume.step((ctrl.paddle_position_m() - x_prev) / dt, dt);
    x_prev = ctrl.paddle_position_m();
    if ((n + 1) * dt >= t_from) {
      const double e = flume.gauge_elevation_m(gauge) - ctrl.target_elevation_m();
      err2 += e * e;
      ref2 += ctrl.target_elevation_m() * ctrl.target_elevation_m();
    }
  }
  return std::sqrt(err2 / ref2);
}

TEST(GenerationConsistency, RegularTargetMatchesTheFlumeAtTheGauge) {
  GenerationConfig g;
  g.period_s = 1.3;
  g.height_m = 0.05;
  g.ramp_duration_s = 3.9;
  // After the ramp; the wall's reflection returns to the paddle after ~ 100 s. 1 %: modal truncation
  // of the near field and the sinc^2 of the straight-line paddle path between steps (T/200).
  EXPECT_LT(target_mismatch(g, 0.0, 10.0, 40.0, 1.3 / 200.0), 0.01);
  EXPECT_LT(target_mismatch(g, 0.05, 10.0, 40.0, 1.3 / 200.0), 0.01);
}

TEST(GenerationConsistency, JonswapTargetMatchesTheFlumeAtTheGauge) {
  GenerationConfig g;
  g.signal = "jonswap";
  g.significant_height_m = 0.05;
  g.peak_period_s = 1.5;
  g.ramp_duration_s = 5.0;
  // The shortest components (3/T_p, kh ~ 8) have most evanescent content; 2 % overall.
  EXPECT_LT(target_mismatch(g, 0.05, 10.0, 50.0, 1.5 / 200.0), 0.02);
}

}  // namespace
}  // namespace coflume::wavemaker
