// What `flume check`'s "amplifies:" line predicts happens: in the lossless modal flume closed by a
// rigid wall, waves in the band where the absorber's |R| exceeds 1 (wavemaker::check_amplification)
// grow out of the irregular sea's own transients, no faster than the predicted e-fold time; with the
// absorption gauge moved onto the paddle, where the check finds no such band below 3.9 Hz, the same
// band does not grow. The scene is the semi-infinite flume's surrogate with the SPH scenes' absorber
// and gauge distance (0.06 m, without the gauge-delay compensation) in a JONSWAP sea.
#include "coupling/io/time_series_reader.hpp"
#include "coupling/run/run_scene.hpp"
#include "coupling/scene/scene.hpp"
#include "wavemaker/absorption_experiment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

namespace coflume::run {
namespace {

namespace fs = std::filesystem;

std::string scene_text(double gauge_m) {
  const std::string g = std::to_string(gauge_m);
  return "name: absorber_amplification\n"
         "end_time_s: 330.0\n"
         "fluid: linear\n"
         "linear_flume: {depth_m: 0.325, length_m: 5.865, mode_count: 480, max_step_s: 0.013}\n"
         "controller:\n"
         "  gauge_distance_m: " + g + "\n"
         "  generation: {signal: jonswap, significant_height_m: 0.0325, peak_period_s: 1.3,\n"
         "               peak_enhancement: 3.3, ramp_duration_s: 10.4}\n"
         "  absorption: {filter: rational_fit}\n"
         "  drift: {method: pi_position_loop, corner_period_s: 7.8, damping_ratio: 1.0, fold_period_s: 1.3}\n"
         "probes:\n"
         "  - {name: eta_paddle, kind: paddle_surface_elevation, offset_m: " + g + "}\n"
         "  - {name: G2, kind: surface_elevation, x_m: 2.9}\n"
         "output:\n"
         "  probe_interval_s: 0.013\n";
}

// The energy of x in [f_lo, f_hi] over the Hann-windowed samples with t in [t0, t0 + span), by a
// direct DFT at the window's own frequency spacing 1 / span.
double band_energy(const io::TimeSeries& s, const std::vector<double>& x, double t0, double span, double f_lo,
                   double f_hi) {
  std::vector<double> t, y;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (s.t_s[i] >= t0 && s.t_s[i] < t0 + span) {
      t.push_back(s.t_s[i]);
      y.push_back(x[i]);
    }
  double mean = 0.0;
  for (const double v : y) mean += v / static_cast<double>(y.size());
  double energy = 0.0;
  for (double f = std::ceil(f_lo * span) / span; f <= f_hi; f += 1.0 / span) {
    double re = 0.0, im = 0.0;
    for (std::size_t i = 0; i < y.size(); ++i) {
      const double w = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * (t[i] - t0) / span);
      re += w * (y[i] - mean) * std::cos(2.0 * std::numbers::pi * f * t[i]);
      im += w * (y[i] - mean) * std::sin(2.0 * std::numbers::pi * f * t[i]);
    }
    energy += re * re + im * im;
  }
  return energy;
}

struct Growth {
  double ratio;         // rms in the band, last window over the window at 100 s
  double efold_time_s;  // from a least-squares line through ln(rms) over 110-330 s
};

Growth growth_in_band(double gauge_m, double f_lo, double f_hi, const char* tag) {
  const scene::Scene s = scene::load_scene_text(scene_text(gauge_m), std::string("absorber_amplification_") + tag);
  const fs::path out = fs::temp_directory_path() / (std::string("coflume_absorber_amplification_") + tag);
  run_scene(s, {.out_dir = out, .overwrite = true, .quiet = true});
  const io::TimeSeries probes = io::read_csv_time_series(out / "probes.csv");
  const auto& g2 = probes.column("G2_m");
  constexpr double span = 20.0;
  std::vector<double> t, ln_rms;
  for (double t0 = 110.0; t0 + span <= 330.0 + 1e-9; t0 += span) {
    t.push_back(t0 + 0.5 * span);
    ln_rms.push_back(0.5 * std::log(band_energy(probes, g2, t0, span, f_lo, f_hi)));
  }
  double tm = 0.0, ym = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    tm += t[i] / static_cast<double>(t.size());
    ym += ln_rms[i] / static_cast<double>(t.size());
  }
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    sxy += (t[i] - tm) * (ln_rms[i] - ym);
    sxx += (t[i] - tm) * (t[i] - tm);
  }
  const double first = 0.5 * std::log(band_energy(probes, g2, 90.0, span, f_lo, f_hi));
  return {std::exp(ln_rms.back() - first), sxx / sxy};
}

TEST(AbsorberAmplification, TheModalFlumeGrowsWhereTheCheckSaysTheAbsorberAmplifiesAndNowhereElse) {
  wavemaker::PistonControllerConfig ahead = scene::load_scene_text(scene_text(0.06), "ahead").controller.value();
  const wavemaker::FlumeExtent extent{.length_m = 5.865,
                                      .max_frequency_hz = 7.99,  // the top mode, 480 pi / 5.865 m
                                      .step_s = 0.013};
  const auto a = wavemaker::check_amplification(ahead, extent);
  ASSERT_TRUE(a.has_value());
  // The band around the fastest growth (|R| 2.13 at 2.88 Hz, T_e 57 s); its core, where |R| > 1.5.
  EXPECT_GT(a->f_hz, 2.5);
  EXPECT_LT(a->f_hz, 3.3);
  const double f_lo = 2.7, f_hi = 3.1;
  ASSERT_GE(f_lo, a->f_lo_hz);
  ASSERT_LE(f_hi, a->f_hi_hz);

  const Growth grows = growth_in_band(0.06, f_lo, f_hi, "ahead");
  std::printf("[amplification] gauge 0.06 m: rms in %.1f-%.1f Hz x%.1f from 100 s to 320 s, e-fold %.0f s "
              "(check: %.0f s at |R| %.2f)\n",
              f_lo, f_hi, grows.ratio, grows.efold_time_s, a->efold_time_s, a->reflection);
  // Grows, at least e-fold twice over the 220 s (measured x18, e-fold 73 s).
  EXPECT_GT(grows.ratio, std::exp(2.0));
  // T_e leaves out the absorber's own delay, so the flume grows no faster than it (measured 1.3 T_e).
  EXPECT_GE(grows.efold_time_s, 0.9 * a->efold_time_s);
  EXPECT_LE(grows.efold_time_s, 2.0 * a->efold_time_s);

  // The gauge on the paddle: nothing amplifies in the band, and it does not grow.
  wavemaker::PistonControllerConfig on_paddle = ahead;
  on_paddle.gauge_distance_m = 0.0;
  const auto b = wavemaker::check_amplification(on_paddle, extent);
  ASSERT_TRUE(b.has_value());
  EXPECT_GT(b->f_lo_hz, 3.5);
  const Growth steady = growth_in_band(0.0, f_lo, f_hi, "on_paddle");
  std::printf("[amplification] gauge on the paddle: rms in %.1f-%.1f Hz x%.2f from 100 s to 320 s, growth rate "
              "%.2g 1/s\n", f_lo, f_hi, steady.ratio, 1.0 / steady.efold_time_s);
  // The band's rms scatters by +-50 % from window to window here (the sea's transients, no growth:
  // x1.39 and a fitted rate of 0.2 / T_e measured), against x18 and 0.8 / T_e with the gauge ahead.
  EXPECT_LT(steady.ratio, 3.0);
  EXPECT_LT(1.0 / steady.efold_time_s, 0.4 / a->efold_time_s);
}

}  // namespace
}  // namespace coflume::run
