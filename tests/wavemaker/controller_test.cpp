// PistonController component behaviour: state round trip (bit-identical continuation), limits and
// their warnings, configuration errors; generation signals: reproducibility, spectrum, file reading.
#include "wavemaker/generation_signal.hpp"
#include "wavemaker/piston_controller.hpp"
#include "wavemaker/wave_spectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <numbers>

namespace coflume::wavemaker {
namespace {

PistonControllerConfig seed_config() {
  PistonControllerConfig c;
  c.depth_m = 0.325;
  c.generation.signal = "regular";
  c.generation.period_s = 1.3;
  c.generation.height_m = 0.1;
  c.generation.ramp_duration_s = 2.0;
  c.drift.method = "pi_position_loop";
  return c;
}

double fake_gauge(double t) { return 0.03 * std::sin(4.0 * t) + 0.001; }

TEST(PistonController, RestoredStateContinuesBitIdentically) {
  for (const char* method : {"cvode", "arkode_explicit"}) {
    auto cfg = seed_config();
    cfg.solver.method = method;
    cfg.absorption.rational_fit_order = 2;
    PistonController a(cfg), b(cfg);
    const double dt = 0.013;
    for (int n = 0; n < 300; ++n) { a.set_measured_elevation_m(fake_gauge(a.time_s())); a.do_step(a.time_s(), dt); }
    const auto saved = a.get_state();
    std::vector<double> xs;
    for (int n = 0; n < 200; ++n) { a.set_measured_elevation_m(fake_gauge(a.time_s())); a.do_step(a.time_s(), dt); xs.push_back(a.paddle_position_m()); }
    b.set_state(saved);
    for (int n = 0; n < 200; ++n) {
      b.set_measured_elevation_m(fake_gauge(b.time_s()));
      b.do_step(b.time_s(), dt);
      ASSERT_EQ(b.paddle_position_m(), xs[static_cast<std::size_t>(n)]) << method << " step " << n;  // bit-identical
    }
    EXPECT_EQ(a.get_state(), b.get_state());
  }
}

TEST(PistonController, StateFromAnotherConfigurationIsRejected) {
  auto cfg = seed_config();
  PistonController a(cfg);
  cfg.drift.method = "none";
  PistonController b(cfg);
  EXPECT_THROW(b.set_state(a.get_state()), std::invalid_argument);
  std::vector<std::byte> junk(5);
  EXPECT_THROW(a.set_state(junk), std::invalid_argument);
}

// State version 2 added the target input (target_from_input, the hybrid fluid's inlet) after the
// measured elevation; a version-1 state (the same bytes without it) still restores, and a state that holds
// a target input is refused by a controller that takes none.
TEST(PistonController, VersionOneStatesRestoreAndTargetInputsNeedATargetController) {
  const auto cfg = seed_config();
  PistonController a(cfg), b(cfg);
  for (int n = 0; n < 100; ++n) { a.set_measured_elevation_m(fake_gauge(a.time_s())); a.do_step(a.time_s(), 0.013); }
  std::vector<std::byte> v1 = a.get_state();
  const std::uint32_t one = 1;
  std::memcpy(v1.data() + 4, &one, sizeof one);
  const std::size_t target_at = 12 + 8 + 8 * static_cast<std::size_t>(a.ode_state_count()) + 8;
  v1.erase(v1.begin() + static_cast<std::ptrdiff_t>(target_at), v1.begin() + static_cast<std::ptrdiff_t>(target_at + 8));
  b.set_state(v1);
  EXPECT_EQ(b.get_state(), a.get_state());

  auto inlet_cfg = seed_config();
  inlet_cfg.generation.signal = "none";
  inlet_cfg.target_from_input = true;
  PistonController inlet(inlet_cfg);
  inlet.set_target_elevation_m(0.01);
  inlet.set_measured_elevation_m(0.0);
  inlet.do_step(0.0, 0.013);
  EXPECT_GT(inlet.paddle_velocity_m_per_s(), 0.0);  // the target pulls the inlet forward
  auto plain_cfg = inlet_cfg;
  plain_cfg.target_from_input = false;
  PistonController plain(plain_cfg);
  EXPECT_THROW(plain.set_state(inlet.get_state()), std::invalid_argument);
  EXPECT_THROW(plain.set_target_elevation_m(0.01), std::logic_error);
}

TEST(PistonController, StrokeLimitHoldsAndWarnsOncePerEpisode) {
  auto cfg = seed_config();
  cfg.generation.height_m = 0.14;  // S/2 = 70 mm
  cfg.limits.max_displacement_m = 0.05;
  PistonController c(cfg);
  int callbacks = 0;
  c.set_warning_callback([&](const ControllerWarning& w) { ++callbacks; EXPECT_EQ(w.limit, "stroke"); });
  for (int n = 0; n < 1000; ++n) {
    c.set_measured_elevation_m(c.target_elevation_m());
    c.do_step(c.time_s(), 0.013);
    ASSERT_LE(std::abs(c.paddle_position_m()), 0.05 + 1e-15);
  }
  // 13 s at T = 1.3 s after a 2 s ramp: about two episodes per period (crest and trough).
  EXPECT_GE(callbacks, 14);
  EXPECT_LE(callbacks, 22);
  EXPECT_EQ(static_cast<int>(c.warnings().size()), callbacks);
  EXPECT_GT(c.stroke_limited_steps(), callbacks);  // several steps per episode, one warning each
}

TEST(PistonController, AccelerationLimitBoundsVelocityChangePerStep) {
  auto cfg = seed_config();
  cfg.limits.max_acceleration_m_per_s2 = 0.5;  // the wave needs (S/2) w^2 ~ 1.2 m/s^2
  PistonController c(cfg);
  double u_prev = c.paddle_velocity_m_per_s();
  for (int n = 0; n < 500; ++n) {
    c.set_measured_elevation_m(c.target_elevation_m());
    c.do_step(c.time_s(), 0.013);
    ASSERT_LE(std::abs(c.paddle_velocity_m_per_s() - u_prev), 0.5 * 0.013 * (1 + 1e-12));
    u_prev = c.paddle_velocity_m_per_s();
  }
  ASSERT_FALSE(c.warnings().empty());
  EXPECT_EQ(c.warnings().front().limit, "acceleration");
}

TEST(PistonController, ConfigurationErrorsNameTheField) {
  PistonControllerConfig c;  // depth missing
  try { PistonController p(c); FAIL(); } catch (const std::invalid_argument& e) { EXPECT_NE(std::string(e.what()).find("depth_m"), std::string::npos); }
  c = seed_config();
  c.generation.period_s = -1.0;
  try { PistonController p(c); FAIL(); } catch (const std::invalid_argument& e) { EXPECT_NE(std::string(e.what()).find("period_s"), std::string::npos); }
  c = seed_config();
  c.drift.method = "wobble";
  try { PistonController p(c); FAIL(); } catch (const std::invalid_argument& e) { EXPECT_NE(std::string(e.what()).find("leaky_integrator"), std::string::npos); }
  c = seed_config();
  c.solver.method = "euler";
  EXPECT_THROW(PistonController p(c), std::invalid_argument);
  c = seed_config();
  PistonController p(c);
  EXPECT_THROW(p.do_step(1.0, 0.01), std::invalid_argument);  // not at the controller's time
}

TEST(PistonController, EventReturnBringsTheCorrectionBack) {
  // Model (a) bias with event_return: the offset never grows far past the threshold.
  PistonControllerConfig c;
  c.depth_m = 0.325;
  c.generation.signal = "none";
  c.absorption.filter = "shallow_water_gain";
  c.drift.method = "event_return";
  c.drift.return_threshold_m = 0.02;
  c.drift.return_duration_s = 1.3;
  PistonController p(c);
  double worst = 0.0;
  for (int n = 0; n < 6000; ++n) {
    p.set_measured_elevation_m(1e-3);
    p.do_step(p.time_s(), 0.01);
    worst = std::max(worst, std::abs(p.paddle_position_m()));
  }
  // Drift -5.5 mm/s: below threshold + one step + drift during a return (1.3 s -> 7 mm).
  EXPECT_LT(worst, 0.02 + 0.008);
}

TEST(GenerationSignals, RegularRampAndTargetConsistency) {
  GenerationConfig g;
  g.period_s = 1.3;
  g.height_m = 0.14;
  g.ramp_duration_s = 2.6;
  const auto s = make_generation_signal(g, {0.325, 0.0, 9.81});
  EXPECT_EQ(s->at(0.0).position_m, 0.0);
  EXPECT_NEAR(s->nominal_stroke_m(), 0.141227, 1e-6);
  // After the ramp: X = (S/2) sin wt, eta_t = (S/2)(c0 cos wt + c_e sin wt) at x_g = 0.
  const double w = 2 * std::numbers::pi / 1.3, t = 5.123;
  EXPECT_NEAR(s->at(t).position_m, 0.5 * 0.141227 * std::sin(w * t), 1e-6);
  EXPECT_NEAR(s->at(t).elevation_at_gauge_m, 0.5 * 0.141227 * (0.991313 * std::cos(w * t) + 0.059467 * std::sin(w * t)), 1e-6);
  // Velocity is the derivative of position (also during the ramp).
  for (double tt : {0.7, 1.9, 4.0}) {
    const double fd = (s->at(tt + 1e-6).position_m - s->at(tt - 1e-6).position_m) / 2e-6;
    EXPECT_NEAR(s->at(tt).velocity_m_per_s, fd, 1e-7);
  }
}

TEST(GenerationSignals, IrregularIsReproducibleAndHasTheRequestedHm0) {
  GenerationConfig g;
  g.signal = "jonswap";
  g.significant_height_m = 0.1;
  g.peak_period_s = 1.5;
  g.seed = 42;
  const auto a = make_generation_signal(g, {0.325, 0.0, 9.81});
  const auto b = make_generation_signal(g, {0.325, 0.0, 9.81});
  g.seed = 43;
  const auto c = make_generation_signal(g, {0.325, 0.0, 9.81});
  EXPECT_EQ(a->at(12.3).position_m, b->at(12.3).position_m);
  EXPECT_NE(a->at(12.3).position_m, c->at(12.3).position_m);
  const auto amps = jonswap_component_amplitudes_m(0.1, 1.5, 3.3, 1 / 3.0, 2.0, 300);
  double m0 = 0.0;
  for (double v : amps) m0 += 0.5 * v * v;
  EXPECT_NEAR(4.0 * std::sqrt(m0), 0.1, 1e-12);
  // Peak at f_p: the largest component sits in the bin containing 1/T_p.
  std::size_t jmax = 0;
  for (std::size_t j = 0; j < amps.size(); ++j) if (amps[j] > amps[jmax]) jmax = j;
  EXPECT_NEAR(1.0 / 3.0 + (jmax + 0.5) * (2.0 - 1.0 / 3.0) / 300.0, 1.0 / 1.5, (2.0 - 1.0 / 3.0) / 300.0);
}

TEST(GenerationSignals, FileSignalMatchesTheAnalyticRegularWave) {
  // A file holding the regular wave (after its ramp) gives the same target elevation at the gauge.
  const std::string path = ::testing::TempDir() + "paddle_regular.csv";
  const double w = 2 * std::numbers::pi / 1.3, a = 0.05;
  {
    std::ofstream out(path);
    out << "t_s,x_m\n";
    for (int n = 0; n <= 13000; ++n) {
      const double t = n * 0.002;
      const double r = t < 2.6 ? 0.5 * (1 - std::cos(std::numbers::pi * t / 2.6)) : 1.0;
      out << t << "," << r * a * std::sin(w * t) << "\n";
    }
  }
  GenerationConfig g;
  g.signal = "from_file";
  g.file_path = path;
  const auto f = make_generation_signal(g, {0.325, 0.02, 9.81});
  GenerationConfig r;
  r.period_s = 1.3;
  r.height_m = 2 * a * 0.9913132869329071;
  r.ramp_duration_s = 2.6;
  const auto s = make_generation_signal(r, {0.325, 0.02, 9.81});
  for (double t : {8.0, 12.345, 17.0}) {
    EXPECT_NEAR(f->at(t).position_m, s->at(t).position_m, 2e-6);
    // Linear interpolation of the file and the tabulated transfer function: 0.5 % of the amplitude.
    EXPECT_NEAR(f->at(t).elevation_at_gauge_m, s->at(t).elevation_at_gauge_m, 0.005 * a) << t;
  }
  std::remove(path.c_str());
}

TEST(GenerationSignals, BadFileRowNamesFileAndLine) {
  const std::string path = ::testing::TempDir() + "paddle_bad.csv";
  { std::ofstream out(path); out << "t_s,x_m\n0,0\n0.1,0.001\n0.2,abc\n"; }
  GenerationConfig g;
  g.signal = "from_file";
  g.file_path = path;
  try {
    make_generation_signal(g, {0.325, 0.0, 9.81});
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find("line 4"), std::string::npos) << m;
  }
  { std::ofstream out(path); out << "0,0\n0.1,0.001\n0.05,0\n"; }
  try { make_generation_signal(g, {0.325, 0.0, 9.81}); FAIL(); } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
  g.signal = "bogus";
  EXPECT_THROW(make_generation_signal(g, {0.325, 0.0, 9.81}), std::invalid_argument);
}

}  // namespace
}  // namespace coflume::wavemaker
