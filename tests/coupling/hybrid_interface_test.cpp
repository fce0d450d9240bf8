// The hybrid fluid's interface (coupling/cosim/interface_component.hpp, docs/theory.md section 7) with a
// linear near field, against the whole flume in one modal model: the same controller and paddle, the
// flume cut at x_i into the linear far field and a modal near field behind the inlet piston. Linear
// theory is the oracle: a transparent interface gives the near field the whole flume's wave and sends
// nothing back into the far field.
#include "coupling/cosim/controller_component.hpp"
#include "coupling/cosim/interface_component.hpp"
#include "coupling/cosim/linear_flume_component.hpp"
#include "coupling/cosim/master.hpp"
#include "wavemaker/absorption_experiment.hpp"
#include "wavemaker/linear_wave_theory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>

namespace coflume::cosim {
namespace {

constexpr double depth_m = 0.325;
constexpr double g = 9.81;
constexpr double modes_per_depth = 80.0;  // kappa_max d: the near field at each piston face resolved

struct Wave {
  double kh, period_s, omega, cg;
};

Wave wave_of(double kh) {
  const double k = kh / depth_m;
  const double omega = std::sqrt(g * k * std::tanh(kh));
  return {kh, 2.0 * std::numbers::pi / omega, omega, wavemaker::group_velocity_m_per_s(omega, depth_m)};
}

int modes_for(double length_m) { return static_cast<int>(std::ceil(modes_per_depth / depth_m * length_m / std::numbers::pi)); }

constexpr double steps_per_period = 1000.0;  // an SPH step is T/1000 or shorter

// The real paddle: regular waves, absorbing (order 4), so that what the interface sends back is not
// sent on again and the far field's error is the interface's own.
std::unique_ptr<ControllerComponent> paddle(const Wave& w) {
  auto c = exported_controller_configuration();
  c.depth_m = depth_m;
  c.generation.signal = "regular";
  c.generation.period_s = w.period_s;
  c.generation.height_m = 0.01;
  c.generation.ramp_duration_s = 2.0 * w.period_s;
  c.absorption.rational_fit_order = 4;
  c.drift.method = "none";
  return std::make_unique<ControllerComponent>(c);
}

wavemaker::PistonControllerConfig inlet_controller(double gauge_distance_m = 0.0) {
  auto c = exported_controller_configuration();
  c.absorption.rational_fit_order = 4;
  c.absorption.compensate_gauge_distance = gauge_distance_m > 0.0;
  c.drift.method = "none";
  return c;
}

std::unique_ptr<LinearFlumeComponent> modal_flume(double length_m, std::vector<LinearFlumeProbe> probes, const Wave& w,
                                                  double paddle_gauge_distance_m = 0.0) {
  LinearFlumeComponentConfig c;
  c.paddle_gauge_distance_m = paddle_gauge_distance_m;
  c.flume = {depth_m, length_m, modes_for(length_m), g};
  c.probes = std::move(probes);
  c.max_step = to_duration(w.period_s / steps_per_period);
  return std::make_unique<LinearFlumeComponent>(c);
}

// The whole flume: controller -> fluid. The hybrid: controller -> interface -> near field, as a
// hybrid run couples them (coupling/run/run_scene.cpp).
void connect_whole(Master& m) {
  m.connect("fluid.eta_paddle_gauge_m", "controller.eta_measured_m");
  m.connect("controller.paddle_x_m", "fluid.paddle_x_m");
  m.connect("controller.paddle_u_m_s", "fluid.paddle_u_m_s");
}

void connect_hybrid(Master& m, bool two_signal = false) {
  if (two_signal) m.connect("fluid.q_paddle_gauge_m2_per_s", "interface.q_inlet_m2_per_s");
  m.connect("interface.eta_paddle_gauge_m", "controller.eta_measured_m");
  m.connect("controller.paddle_x_m", "interface.paddle_x_m");
  m.connect("controller.paddle_u_m_s", "interface.paddle_u_m_s");
  m.connect("fluid.eta_paddle_gauge_m", "interface.eta_inlet_m");
  m.connect("interface.inlet_x_m", "fluid.paddle_x_m");
  m.connect("interface.inlet_u_m_s", "fluid.paddle_u_m_s");
}

// The whole flume (controller -> modal flume of whole_length_m with whole_probes) and the hybrid (the
// same controller -> interface at xi with far_probes -> modal near field of whole_length_m - xi with
// near_probes), both to end_s; the filter inlet, or the two-signal one when given.
struct FlumePair {
  std::unique_ptr<Master> whole, hybrid;
  double predicted = 0.0;  // the filter inlet's analytic |R| at the wave's frequency and step (0 for two-signal)
};

FlumePair flume_pair(const Wave& w, double xi, double whole_length_m, double end_s, std::vector<LinearFlumeProbe> whole_probes,
                     std::vector<FarFieldProbe> far_probes, std::vector<LinearFlumeProbe> near_probes, double inlet_gauge_m,
                     const std::optional<wavemaker::TwoSignalInletConfig>& two_signal) {
  FlumePair p;
  p.whole = std::make_unique<Master>(MasterOptions{.stop = to_time_point(end_s)});
  p.whole->add_component("controller", paddle(w));
  p.whole->add_component("fluid", modal_flume(whole_length_m, std::move(whole_probes), w));
  connect_whole(*p.whole);
  InterfaceComponentConfig ic;
  ic.far_field = {.depth_m = depth_m, .interface_x_m = xi, .modes_per_depth = modes_per_depth, .valid_until_s = end_s + 1.0,
                  .inlet_gauge_distance_m = inlet_gauge_m, .gravity_m_per_s2 = g};
  ic.probes = std::move(far_probes);
  ic.inlet = inlet_controller(inlet_gauge_m);
  ic.two_signal = two_signal;
  auto interface = std::make_unique<InterfaceComponent>(ic);
  if (!two_signal) p.predicted = wavemaker::analytic_reflection(interface->inlet(), w.omega, w.period_s / steps_per_period);
  p.hybrid = std::make_unique<Master>(MasterOptions{.stop = to_time_point(end_s)});
  p.hybrid->add_component("controller", paddle(w));
  p.hybrid->add_component("interface", std::move(interface));
  p.hybrid->add_component("fluid", modal_flume(whole_length_m - xi, std::move(near_probes), w, inlet_gauge_m));
  connect_hybrid(*p.hybrid, two_signal.has_value());
  return p;
}

// Complex amplitude of `series` at omega, least squares over whole periods.
struct Fit {
  double omega, start_s, end_s;
  std::complex<double> sum{};
  double weight = 0.0;
  void add(double t, double dt, double eta) {
    if (t <= start_s || t > end_s) return;
    sum += eta * std::exp(std::complex<double>(0.0, -omega * t)) * dt;
    weight += dt;
  }
  std::complex<double> amplitude() const { return 2.0 * sum / weight; }
};

struct Crossing {
  double near_ratio;     // |near field, hybrid| / |near field, whole flume|
  double near_error;     // |hybrid - whole| / |whole| in the near field (amplitude and phase)
  double far_returned;   // |hybrid - whole| / |whole at x_i| in the far field: what the interface sends back
  double incident_error; // |eta_I - whole at x_i| / |whole at x_i|
  double predicted;      // |R| of the inlet's absorber at this frequency and step (linear theory)
};

// The two-signal inlet (wavemaker/two_signal_inlet.hpp) with its depth-scaled sample step and kernels.
wavemaker::TwoSignalInletConfig two_signal_inlet(const std::string& drift = "none") {
  wavemaker::TwoSignalInletConfig c;
  c.absorber.sample_step_s = wavemaker::two_signal_default_sample_step_s(depth_m, g);
  c.absorber.kernel_duration_s = wavemaker::two_signal_default_kernel_duration_s(depth_m, g);
  c.drift.method = drift;
  return c;
}

// x_i = 3 m; probes 1.5 m before and 2 m after it; the whole flume long enough that its end's reflection
// is not back at the near probe before the window ends. `two_signal`: that inlet instead of the filter.
Crossing cross(const Wave& w, double inlet_gauge_m,
               std::optional<wavemaker::TwoSignalInletConfig> two_signal = std::nullopt) {
  const double xi = 3.0, x_far = 1.5, x_near = xi + 2.0;
  const double start_s = 2.0 * w.period_s + x_near / w.cg + 3.0 * w.period_s;
  const double end_s = start_s + 6.0 * w.period_s;
  const double c_max = std::sqrt(g * depth_m);
  const double length_m = 0.5 * (end_s * c_max + x_near) + 2.0;

  FlumePair pair = flume_pair(w, xi, length_m, end_s, {{"far", x_far}, {"near", x_near}, {"interface", xi}},
                              {{"far", x_far}}, {{"near", x_near - xi}}, inlet_gauge_m, two_signal);
  Master& whole = *pair.whole;
  Master& hybrid = *pair.hybrid;
  const double predicted = pair.predicted;

  Fit whole_near{w.omega, start_s, end_s}, whole_far = whole_near, hybrid_near = whole_near, hybrid_far = whole_near;
  Fit whole_interface = whole_near, incident = whole_near;
  whole.initialise();
  hybrid.initialise();
  while (whole.step()) {
    EXPECT_TRUE(hybrid.step());
    EXPECT_EQ(whole.time(), hybrid.time());
    const double t = to_seconds(whole.time()), dt = to_seconds(whole.last_step());
    whole_near.add(t, dt, whole.value("fluid.eta_near_m"));
    whole_far.add(t, dt, whole.value("fluid.eta_far_m"));
    hybrid_near.add(t, dt, hybrid.value("fluid.eta_near_m"));
    hybrid_far.add(t, dt, hybrid.value("interface.eta_far_m"));
    whole_interface.add(t, dt, whole.value("fluid.eta_interface_m"));
    incident.add(t, dt, hybrid.value("interface.eta_incident_m"));
  }
  const auto wn = whole_near.amplitude(), hn = hybrid_near.amplitude();
  const auto wf = whole_far.amplitude(), hf = hybrid_far.amplitude();
  const auto wi = whole_interface.amplitude();
  return {std::abs(hn) / std::abs(wn), std::abs(hn - wn) / std::abs(wn), std::abs(hf - wf) / std::abs(wi),
          std::abs(incident.amplitude() - wi) / std::abs(wi), predicted};
}

// Linear theory of the inlet (docs/theory.md section 7): with the far field exact, the near field gets
// (1 - R) eta_I and the far field gets R eta_I back, R the inlet absorber's reflection coefficient at
// this frequency with the coupling's hold (wavemaker::analytic_reflection). Tolerances: the incident
// wave within 0.5 % (the far field is exact; what is left is the least-squares fit over six periods and
// the other frequencies of the ramp's transient); near-field error and the wave sent back within 0.6 %
// (absolute) of |R|; and the amplitude criterion, the near-field height within 3 %.
// With the gauge 0.04 m in front of the inlet (an SPH gauge keeps a few d0 off the moving wall), the
// target tau = eta_F(x_i - x_g) - eta_Z(x_g) and the filter's gauge-distance compensation.
TEST(HybridInterface, ALinearNearFieldReceivesTheWholeFlumesWaveUpToTheInletAbsorbersReflection) {
  for (double x_g : {0.0, 0.04})
  for (double kh : {0.3, 0.5, 0.75, 1.0, 1.5, 2.0}) {
    const Crossing c = cross(wave_of(kh), x_g);
    std::printf("x_g %.2f kh %.2f: incident error %.4f, near amplitude ratio %.4f, near error %.4f, sent back %.4f, "
                "|R| %.4f\n",
                x_g, kh, c.incident_error, c.near_ratio, c.near_error, c.far_returned, c.predicted);
    EXPECT_LT(c.incident_error, 0.005) << "kh " << kh << " x_g " << x_g;
    EXPECT_NEAR(c.near_error, c.predicted, 0.006) << "kh " << kh << " x_g " << x_g;
    EXPECT_NEAR(c.far_returned, c.predicted, 0.006) << "kh " << kh << " x_g " << x_g;
    EXPECT_NEAR(c.near_ratio, 1.0, 0.03) << "kh " << kh << " x_g " << x_g;
  }
}

// The two-signal inlet in the same harness: the sections five depths out on both sides (x_s = 1.625 m),
// sampled every 0.0275 sqrt(h/g) = 5 ms, kernels 8 s long, no drift loop. Oracle: the whole flume. No
// wave returns from the near field within the window, so both errors are the generation's: the kernels'
// truncation (their responses are within 0.03-0.19 % of the exact ones at x_s = 5 h, 0.2-0.7 % at 3 h)
// and the least-squares fit. Tolerance: under 0.4 % near-field error (amplitude and phase) and sent
// back, the 3 % and 2 % with room to spare; the filter inlet above gives 2.1-3.0 %.
TEST(HybridInterface, TheTwoSignalInletPassesTheWholeFlumesWaveWithinFourTenthsOfAPercent) {
  for (double kh : {0.3, 0.5, 0.75, 1.0, 1.5, 2.0}) {
    const Crossing c = cross(wave_of(kh), 5.0 * depth_m, two_signal_inlet());
    std::printf("two-signal kh %.2f: incident error %.4f, near amplitude ratio %.4f, near error %.4f, sent back %.4f\n",
                kh, c.incident_error, c.near_ratio, c.near_error, c.far_returned);
    EXPECT_LT(c.near_error, 0.004) << "kh " << kh;
    EXPECT_LT(c.far_returned, 0.004) << "kh " << kh;
    EXPECT_NEAR(c.near_ratio, 1.0, 0.004) << "kh " << kh;
  }
}

// A wall 4 m behind the interface reflects everything: the wave crosses the interface twice, the real
// paddle absorbs what comes back (order 4, so a little is sent again), and the whole flume with the
// same wall is the oracle, sample by sample. kh 1 (T = 1.13 s, H = 0.01 m), 80 s: about 50 periods
// after the first reflection is back at the far probe. Reported: the rms of hybrid - whole at the far
// probe (1.5 m from the paddle) and the near probe (2 m behind the interface) over the last 60 s,
// against the whole flume's rms at the interface, and the inlet's largest |X| and its mean over the
// last 10 s. Measured: two-signal 0.12 % far, 0.65 % near, |X| <= 5.8 mm, mean 0.38 mm (0.31 mm after
// 300 s: bounded without a drift loop); the filter inlet 0.36 % and 1.42 %. The test holds the
// two-signal inlet to 1 % rms and |X| under 10 mm.
struct WallRun {
  double far_rms, near_rms, inlet_max_m, inlet_mean_last_m;
};

WallRun wall_run(std::optional<wavemaker::TwoSignalInletConfig> two_signal, double inlet_gauge_m, double end_s = 80.0) {
  const Wave w = wave_of(1.0);
  const double xi = 3.0, x_far = 1.5, x_near = xi + 2.0, wall = xi + 4.0, start_s = 20.0;
  FlumePair pair = flume_pair(w, xi, wall, end_s, {{"far", x_far}, {"near", x_near}, {"interface", xi}}, {{"far", x_far}},
                              {{"near", x_near - xi}}, inlet_gauge_m, two_signal);
  Master& whole = *pair.whole;
  Master& hybrid = *pair.hybrid;
  double ref = 0.0, far = 0.0, near = 0.0, x_max = 0.0, x_sum = 0.0;
  long n = 0, n_last = 0;
  whole.initialise();
  hybrid.initialise();
  while (whole.step()) {
    EXPECT_TRUE(hybrid.step());
    const double t = to_seconds(whole.time()), x = hybrid.value("interface.inlet_x_m");
    x_max = std::max(x_max, std::abs(x));
    if (t > end_s - 10.0) { x_sum += x; ++n_last; }
    if (t <= start_s) continue;
    ref += std::pow(whole.value("fluid.eta_interface_m"), 2);
    far += std::pow(hybrid.value("interface.eta_far_m") - whole.value("fluid.eta_far_m"), 2);
    near += std::pow(hybrid.value("fluid.eta_near_m") - whole.value("fluid.eta_near_m"), 2);
    ++n;
  }
  return {std::sqrt(far / ref), std::sqrt(near / ref), x_max, x_sum / static_cast<double>(n_last)};
}

TEST(HybridInterface, AWallsReflectionCrossesBackThroughTheTwoSignalInletAsInTheWholeFlume) {
  const WallRun filter = wall_run(std::nullopt, 0.04);
  const WallRun two = wall_run(two_signal_inlet(), 5.0 * depth_m);
  for (const auto& [name, r] : {std::pair{"filter", filter}, std::pair{"two-signal", two}})
    std::printf("wall 4 m behind, kh 1, 80 s, %s inlet: rms error far %.4f near %.4f; inlet |X| max %.2f mm, mean over the "
                "last 10 s %.3f mm\n",
                name, r.far_rms, r.near_rms, 1e3 * r.inlet_max_m, 1e3 * r.inlet_mean_last_m);
  EXPECT_LT(two.far_rms, 0.01);
  EXPECT_LT(two.near_rms, 0.01);
  EXPECT_LT(two.inlet_max_m, 0.01);
}

// An irregular sea through the interface: JONSWAP T_p = 2 s (k_p h = 0.6), gamma 3.3, components over
// 0.5-2 f_p (kh 0.2-1.4), in both flumes; over 50 s after the waves are established, the near field's
// and the far field's differences from the whole flume, rms against the whole flume's rms at the
// interface. Linear theory: each component crosses with its |R(kh)| (2.2-2.9 % in this band), so the
// rms differences are about 2.5 %; tolerance 3.5 % (the 3 % amplitude criterion is per
// component, met above; the rms mixes the amplitude and phase errors of all of them). The two-signal
// inlet at x_s = 5 d (0.04-0.31 % per component above): tolerance 0.5 %.
TEST(HybridInterface, AJonswapSeaCrossesWithTheAbsorbersReflection) {
  const double peak_period_s = 2.0;  // communication step T_p / 1000 (modal_flume's max_step)
  const double xi = 3.0, x_far = 1.5, x_near = xi + 2.0, start_s = 20.0, end_s = 70.0;
  const double length_m = 0.5 * (end_s * std::sqrt(g * depth_m) + x_near) + 2.0;
  auto jonswap_paddle = [&] {
    auto c = exported_controller_configuration();
    c.depth_m = depth_m;
    c.generation.signal = "jonswap";
    c.generation.significant_height_m = 0.02;
    c.generation.peak_period_s = peak_period_s;
    c.generation.max_frequency_hz = 2.0 / peak_period_s;
    c.generation.ramp_duration_s = 4.0;
    c.absorption.rational_fit_order = 4;
    c.drift.method = "none";
    return std::make_unique<ControllerComponent>(c);
  };
  const Wave w{0.6, peak_period_s, 2.0 * std::numbers::pi / peak_period_s, 1.0};  // only its period is used
  for (bool two_signal : {false, true}) {
    const double x_s = two_signal ? 5.0 * depth_m : 0.0;
    Master whole(MasterOptions{.stop = to_time_point(end_s)});
    whole.add_component("controller", jonswap_paddle());
    whole.add_component("fluid", modal_flume(length_m, {{"far", x_far}, {"near", x_near}, {"interface", xi}}, w));
    connect_whole(whole);
    InterfaceComponentConfig ic;
    ic.far_field = {.depth_m = depth_m, .interface_x_m = xi, .modes_per_depth = modes_per_depth,
                    .valid_until_s = end_s + 1.0, .inlet_gauge_distance_m = x_s, .gravity_m_per_s2 = g};
    ic.probes = {{"far", x_far}};
    ic.inlet = inlet_controller();
    if (two_signal) ic.two_signal = two_signal_inlet();
    Master hybrid(MasterOptions{.stop = to_time_point(end_s)});
    hybrid.add_component("controller", jonswap_paddle());
    hybrid.add_component("interface", std::make_unique<InterfaceComponent>(ic));
    hybrid.add_component("fluid", modal_flume(length_m - xi, {{"near", x_near - xi}}, w, x_s));
    connect_hybrid(hybrid, two_signal);
    double sum_ref = 0.0, sum_near = 0.0, sum_far = 0.0, sum_incident = 0.0;
    whole.initialise();
    hybrid.initialise();
    while (whole.step()) {
      ASSERT_TRUE(hybrid.step());
      if (to_seconds(whole.time()) <= start_s) continue;
      const double ref = whole.value("fluid.eta_interface_m");
      sum_ref += ref * ref;
      sum_near += std::pow(hybrid.value("fluid.eta_near_m") - whole.value("fluid.eta_near_m"), 2);
      sum_far += std::pow(hybrid.value("interface.eta_far_m") - whole.value("fluid.eta_far_m"), 2);
      sum_incident += std::pow(hybrid.value("interface.eta_incident_m") - ref, 2);
    }
    const double near = std::sqrt(sum_near / sum_ref), far = std::sqrt(sum_far / sum_ref);
    const double incident = std::sqrt(sum_incident / sum_ref);
    std::printf("JONSWAP T_p %.1f s, %s inlet: rms near-field error %.4f, sent back %.4f, incident error %.4f (of the "
                "rms at x_i)\n",
                peak_period_s, two_signal ? "two-signal" : "filter", near, far, incident);
    EXPECT_LT(near, two_signal ? 0.005 : 0.035);
    EXPECT_LT(far, two_signal ? 0.005 : 0.035);
    EXPECT_LT(incident, 0.01);
  }
}

std::unique_ptr<Master> short_hybrid(double stop_s, double valid_until_s, bool two_signal = false) {
  const Wave w = wave_of(1.0);
  const double x_s = two_signal ? 1.0 : 0.0;
  InterfaceComponentConfig ic;
  ic.far_field = {.depth_m = depth_m, .interface_x_m = 2.0, .modes_per_depth = modes_per_depth,
                  .valid_until_s = valid_until_s, .inlet_gauge_distance_m = x_s, .gravity_m_per_s2 = g};
  ic.probes = {{"far", 1.0}};
  ic.inlet = inlet_controller();
  if (two_signal) ic.two_signal = two_signal_inlet("pi_position_loop");
  auto hybrid = std::make_unique<Master>(MasterOptions{.stop = to_time_point(stop_s)});
  hybrid->add_component("controller", paddle(w));
  hybrid->add_component("interface", std::make_unique<InterfaceComponent>(ic));
  hybrid->add_component("fluid", modal_flume(6.0, {{"near", 1.0}}, w, x_s));
  connect_hybrid(*hybrid, two_signal);
  return hybrid;
}

TEST(HybridInterface, ARestoredStateStepsOnBitIdentically) {
  for (bool two_signal : {false, true}) {
  SCOPED_TRACE(two_signal ? "two-signal inlet" : "filter inlet");
  auto master = short_hybrid(4.0, 4.0, two_signal);
  master->initialise();
  for (int i = 0; i < 1500; ++i) ASSERT_TRUE(master->step());  // past the wave's arrival at the inlet
  const auto saved = master->save_state();
  std::vector<double> first;
  for (int i = 0; i < 500; ++i) {
    ASSERT_TRUE(master->step());
    for (const char* v : {"interface.eta_far_m", "interface.inlet_x_m", "interface.eta_incident_m", "fluid.eta_near_m"})
      first.push_back(master->value(v));
  }
  master->restore_state(saved);
  std::size_t k = 0;
  for (int i = 0; i < 500; ++i) {
    ASSERT_TRUE(master->step());
    for (const char* v : {"interface.eta_far_m", "interface.inlet_x_m", "interface.eta_incident_m", "fluid.eta_near_m"})
      ASSERT_EQ(master->value(v), first[k++]) << v << " at step " << i;
  }
  EXPECT_GT(std::abs(first[first.size() - 4]), 1e-4);  // the far probe sees the wave
  }
}

TEST(HybridInterface, RefusesARunLongerThanItsFaceModelIsExact) {
  auto master = short_hybrid(5.0, 4.0);
  try {
    master->initialise();
    FAIL() << "a run to 5 s with a far field valid until 4 s was accepted";
  } catch (const ComponentError& e) {
    EXPECT_NE(std::string(e.what()).find("exact until t = 4 s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace coflume::cosim
