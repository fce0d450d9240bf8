// The controller and the linear flume surrogate coupled through the master (Gauss-Seidel,
// controller first, communication step following the surrogate): the generated far-field wave
// has the height Biesel's piston transfer function promises.
#include "coupling/cosim/controller_component.hpp"
#include "coupling/cosim/linear_flume_component.hpp"
#include "coupling/cosim/master.hpp"
#include "wavemaker/linear_wave_theory.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>

namespace coflume::cosim {
namespace {

constexpr double depth_m = 0.5;
constexpr double period_s = 1.6;
constexpr double height_m = 0.05;

std::unique_ptr<ControllerComponent> generation_only_controller() {
  auto config = exported_controller_configuration();  // regular T = 1.6 s, H = 0.05 m, d = 0.5 m
  config.absorption.filter = "none";                  // pure generation: the paddle follows Biesel's stroke
  config.drift.method = "none";
  return std::make_unique<ControllerComponent>(config);
}

std::unique_ptr<LinearFlumeComponent> surrogate(double probe_x_m) {
  LinearFlumeComponentConfig config;
  config.flume = {.depth_m = depth_m, .length_m = 40.0, .mode_count = 640, .gravity_m_per_s2 = 9.81};  // kappa_max ~ 25/d
  config.probes = {{"far", probe_x_m}};
  config.max_step = to_duration(period_s / 100.0);
  return std::make_unique<LinearFlumeComponent>(config);
}

std::unique_ptr<Master> coupled_flume(double stop_s, double probe_x_m) {
  auto master = std::make_unique<Master>(
      MasterOptions{.stop = to_time_point(stop_s), .step = FollowComponentStep{"fluid", std::nullopt}});
  master->add_component("controller", generation_only_controller());
  master->add_component("fluid", surrogate(probe_x_m));
  master->connect("fluid.eta_paddle_gauge_m", "controller.eta_measured_m");
  master->connect("controller.paddle_x_m", "fluid.paddle_x_m");
  master->connect("controller.paddle_u_m_s", "fluid.paddle_u_m_s");
  return master;
}

TEST(CosimControllerSurrogate, CoupledRunGeneratesTheBieselWaveHeight) {
  const double probe_x_m = 6.0;  // 12 depths from the paddle: the evanescent near field has decayed
  const double omega = 2.0 * std::numbers::pi / period_s;
  const double cg = wavemaker::group_velocity_m_per_s(omega, depth_m);
  // Window: after the 5 s ramp and the front's travel to the probe, before the wall's reflection
  // (40 m away) is back at the probe; 10 whole periods for the harmonic fit.
  const double start_s = 5.0 + probe_x_m / cg + 4.0 * period_s;
  const double end_s = start_s + 10.0 * period_s;
  ASSERT_LT(end_s, (2.0 * 40.0 - probe_x_m) / cg);
  auto coupled = coupled_flume(end_s, probe_x_m);
  Master& master = *coupled;
  master.initialise();
  // Least-squares fit eta = a cos(wt) + b sin(wt) + c over the window (orthogonal over whole periods,
  // so sums suffice up to the endpoint rectangle rule with dt = T/100).
  double sum_cos = 0.0, sum_sin = 0.0, weight = 0.0;
  while (master.step()) {
    const double t = to_seconds(master.time());
    if (t <= start_s) continue;
    const double dt = to_seconds(master.last_step());
    const double eta = master.value("fluid.eta_far_m");
    sum_cos += eta * std::cos(omega * t) * dt;
    sum_sin += eta * std::sin(omega * t) * dt;
    weight += dt;
  }
  const double amplitude_m = 2.0 * std::hypot(sum_cos, sum_sin) / weight;
  // Tolerance 0.5 %: the surrogate's far field matches Biesel to 0.03 % (docs/theory.md section 4); what is
  // left is the trapezoidal hold of U per step (T/100: ~0.1 %) and the rectangle-rule fit.
  EXPECT_NEAR(amplitude_m, height_m / 2.0, 0.005 * height_m / 2.0) << "amplitude " << amplitude_m << " m";
  RecordProperty("far_field_amplitude_m", std::to_string(amplitude_m));
  std::printf("far-field amplitude %.6f m (Biesel target %.6f m), %lld steps\n", amplitude_m, height_m / 2.0,
              static_cast<long long>(master.steps_taken()));
  EXPECT_EQ(master.time(), to_time_point(end_s));
  // The paddle stroke is Biesel's S = H / c0.
  const double kh = wavemaker::regular_wave_theory(period_s, depth_m, height_m).kh;
  EXPECT_GT(kh, 0.8);
  EXPECT_LT(kh, 1.3);
}

TEST(CosimControllerSurrogate, ControllerComponentMatchesTheBareController) {
  // The adapter adds nothing: same outputs as PistonController driven directly, bit for bit.
  auto config = exported_controller_configuration();
  ControllerComponent component(config);
  wavemaker::PistonController bare(config);
  component.setup_experiment(time_zero, std::nullopt);
  component.enter_initialisation();
  component.exit_initialisation();
  TimePoint t = time_zero;
  for (int k = 0; k < 500; ++k) {
    const double eta = 0.01 * std::sin(0.05 * k);
    component.set_real(1, eta);
    component.do_step(t, to_duration(0.01));
    bare.set_measured_elevation_m(eta);
    bare.do_step(to_seconds(t), 0.01);
    t += to_duration(0.01);
    ASSERT_EQ(component.get_real(10), bare.paddle_position_m()) << k;
    ASSERT_EQ(component.get_real(11), bare.paddle_velocity_m_per_s()) << k;
    ASSERT_EQ(component.get_real(12), bare.target_elevation_m()) << k;
  }
}

TEST(CosimControllerSurrogate, ParametersOverrideTheBaseConfiguration) {
  ControllerComponent component(exported_controller_configuration());
  component.set_real(component.description().variable("period_s").reference, 2.0);
  component.setup_experiment(time_zero, std::nullopt);
  component.enter_initialisation();
  EXPECT_EQ(component.controller().config().generation.period_s, 2.0);
  component.set_real(component.description().variable("depth_m").reference, -1.0);
  EXPECT_THROW(component.exit_initialisation(), ComponentError);  // rebuilt with a bad depth
}

}  // namespace
}  // namespace coflume::cosim
