// The semi-infinite flume in the linear surrogate (cases/semi_infinite_flume/linear.yaml), run
// through flume run's own path: the absorbing paddle keeps the incident wave at the mid-flume
// gauges near the target although the far wall reflects everything, and the drift loop keeps the
// paddle's mean position near zero.
#include "coupling/io/time_series_reader.hpp"
#include "coupling/run/run_scene.hpp"
#include "coupling/scene/scene.hpp"
#include "wavemaker/analysis/wave_separation.hpp"
#include "wavemaker/linear_wave_theory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>

namespace coflume::run {
namespace {

namespace fs = std::filesystem;

// The case's surrogate scene: linear.yaml (PI corner 9.75 s) or linear_c78.yaml (7.8 s, the loop of
// the SPH run that meets both targets, sph_repulsive_corrected_h13_node_ramp26_c78.yaml).
class SemiInfiniteFlume : public ::testing::TestWithParam<const char*> {};

INSTANTIATE_TEST_SUITE_P(Scenes, SemiInfiniteFlume, ::testing::Values("linear", "linear_c78"));

TEST_P(SemiInfiniteFlume, LinearSurrogateKeepsTheIncidentWaveAndThePaddleMeanOver300Periods) {
  const std::string path =
      std::string(COFLUME_SOURCE_DIR) + "/cases/semi_infinite_flume/" + GetParam() + ".yaml";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  // 300 periods instead of the case's 1000, to keep CI fast; the steady state sets in after ~20.
  const std::string shorter =
      std::regex_replace(text.str(), std::regex("end_time_s: 1300.0"), "end_time_s: 390.0");
  scene::Scene s = scene::load_scene_text(shorter, path);
  ASSERT_DOUBLE_EQ(s.end_time_s, 390.0);
  const fs::path out = fs::temp_directory_path() / (std::string("coflume_semi_infinite_") + GetParam());
  run_scene(s, {.out_dir = out, .overwrite = true, .quiet = true});

  const io::TimeSeries probes = io::read_csv_time_series(out / "probes.csv");
  const double omega = 2.0 * std::numbers::pi / 1.3;
  const double k = wavemaker::wave_number_per_m(omega, 0.325);
  std::vector<double> xs{2.5, 2.9, 3.3};
  std::vector<wavemaker::Complex> zs;
  for (const char* g : {"G1_m", "G2_m", "G3_m"})
    zs.push_back(wavemaker::harmonic_amplitude(probes.t_s, probes.column(g), omega, 260.0, 390.0));
  const wavemaker::SeparatedWaves w = wavemaker::separate_waves(xs, zs, k);
  // Linear flume, rigid wall: the reflected wave equals the incident one.
  EXPECT_NEAR(w.reflection_coefficient, 1.0, 1e-4);
  // Issue 4's acceptance: incident height within 10 % of the target H = 0.10 m. With the
  // re-reflection |R| = 0.054 of the rational fit at kh = 1 (THEORY.md, with the T/100 hold) the
  // incident amplitude can lie anywhere in a_t / (1 +- |R|), i.e. within 5.7 %.
  EXPECT_NEAR(2.0 * w.incident_amplitude_m, 0.10, 0.10 * 0.10);
  EXPECT_NEAR(2.0 * w.incident_amplitude_m, 0.10, 0.10 * 0.057);

  // Mean paddle position over the last 100 periods, against the stroke S = H / c0 = 0.1009 m:
  // within 5 % of S (issue 4), and in fact far closer (the PI loop drives the mean to zero).
  const io::TimeSeries diag = io::read_csv_time_series(out / "diagnostics.csv");
  const auto& x = diag.column("paddle_x_m");
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (diag.t_s[i] >= 260.0) {
      sum += x[i];
      ++n;
    }
  const double stroke_m = 0.10 / wavemaker::piston_height_to_stroke(k * 0.325);
  EXPECT_LT(std::abs(sum / n), 0.05 * stroke_m);
  EXPECT_LT(std::abs(sum / n), 1e-4);

  // Issue 4's paddle criterion as worded: from the first reflection's return (10 s) on, the
  // one-period running mean stays within 5 % of S. Measured 4.8 % (the transient as the reflection
  // arrives, 10-14 s) with the critically damped, folded loop of linear.yaml; 5.7 % with zeta 0.707
  // (docs/wavemaker.md section 3), so this fails if the scene's loop loses its damping.
  std::size_t per_period = 0;
  while (per_period < diag.t_s.size() && diag.t_s[per_period] - diag.t_s[0] < 1.3) ++per_period;
  ASSERT_GT(per_period, 50u);
  double worst = 0.0, window = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    window += x[i];
    if (i >= per_period) window -= x[i - per_period];
    if (i + 1 >= per_period && diag.t_s[i + 1 - per_period] >= 10.0)
      worst = std::max(worst, std::abs(window / static_cast<double>(per_period)));
  }
  std::printf("[semi-infinite %s] paddle one-period mean after 10 s: at most %.4f m = %.2f %% of S\n",
              GetParam(), worst, 100.0 * worst / stroke_m);
  EXPECT_LT(worst, 0.05 * stroke_m);
}

}  // namespace
}  // namespace coflume::run
