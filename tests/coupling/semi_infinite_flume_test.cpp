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
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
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
  // re-reflection |R| = 0.054 of the rational fit at kh = 1 (docs/theory.md, with the T/100 hold) the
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

// The same flume in an irregular sea (JONSWAP, gamma 3.3, T_p = 1.3 s: k_p h = 1.01; H_m0 = 0.03 m,
// 2,000 components), separated by `flume reflection --spectral` over the case's 1000 peak periods
// (from 30 s on; 10 Hann segments of 213 s): the rigid wall of the lossless surrogate reflects every
// frequency whole, so R(f) = 1. The bulk K_r, an energy-weighted mean over about 160 bins, must be
// within 0.01 of 1. Per bin the ratio of two segment-averaged spectra scatters: the wall's echo
// reaches the gauges 7-10 s after the incident wave, so within a segment the two records are not
// the same signal (measured here: rms 0.018, largest 0.06); required rms <= 0.03 and every bin
// within 0.1 where the incident density is at least 5 % of its peak. The incident H_m0 is the target
// within the absorbing paddle's re-reflection (<= 5.4 % at k h ~ 1) and 3 % of estimate scatter.
// The command also writes the spectrum CSV and the PNG.
TEST(SemiInfiniteFlumeIrregular, SpectralSeparationFindsTheRigidWallsFullReflectionAtEveryFrequency) {
  const std::string path = std::string(COFLUME_SOURCE_DIR) + "/cases/semi_infinite_flume/linear.yaml";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string irregular = std::regex_replace(text.str(), std::regex("end_time_s: 1300.0"), "end_time_s: 1300.0");
  irregular = std::regex_replace(irregular, std::regex("generation: \\{[^}]*\\}"),
                                 "generation: {signal: jonswap, significant_height_m: 0.03, peak_period_s: 1.3, "
                                 "ramp_duration_s: 10.0, component_count: 2000}");
  ASSERT_NE(irregular.find("jonswap"), std::string::npos);
  const fs::path out = fs::temp_directory_path() / "coflume_semi_infinite_jonswap";
  fs::remove_all(out);
  const fs::path scene = fs::temp_directory_path() / "coflume_semi_infinite_jonswap.yaml";
  std::ofstream(scene) << irregular;
  run_scene(scene::load_scene(scene.string()), {.out_dir = out, .quiet = true});
  const std::string flume = std::string(COFLUME_BINARY_DIR) + "/flume";
  ASSERT_EQ(std::system((flume + " reflection " + out.string() + " --spectral --from-s 30 > /dev/null").c_str()), 0);
  EXPECT_TRUE(fs::exists(out / "reflection_spectrum.png"));
  std::ifstream j(out / "reflection.json");
  const nlohmann::json r = nlohmann::json::parse(j);
  EXPECT_EQ(r.at("method").get<std::string>(), "least_squares_mansard_funke_per_frequency");
  EXPECT_NEAR(r.at("bulk_reflection_coefficient").get<double>(), 1.0, 0.01);
  EXPECT_NEAR(r.at("incident").at("hm0_m").get<double>(), 0.03, 0.03 * (0.054 + 0.03));
  EXPECT_NEAR(r.at("incident").at("tp_s").get<double>(), 1.3, 0.15);
  // reflection_spectrum.csv: f_hz, S_incident_m2_per_hz, S_reflected_m2_per_hz, R, singular.
  std::vector<double> f, si, rr, singular;
  std::ifstream csv(out / "reflection_spectrum.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "f_hz,S_incident_m2_per_hz,S_reflected_m2_per_hz,R,singular");
  while (std::getline(csv, line)) {
    std::stringstream row(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(row, cell, ',')) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 5u) << line;
    f.push_back(v[0]), si.push_back(v[1]), rr.push_back(v[3]), singular.push_back(v[4]);
  }
  double peak = 0.0;
  for (std::size_t i = 0; i < si.size(); ++i)
    if (singular[i] == 0.0) peak = std::max(peak, si[i]);
  int checked = 0;
  double sum2 = 0.0;
  for (std::size_t i = 0; i < si.size(); ++i) {
    if (singular[i] != 0.0 || si[i] < 0.05 * peak) continue;
    ++checked;
    sum2 += (rr[i] - 1.0) * (rr[i] - 1.0);
    EXPECT_NEAR(rr[i], 1.0, 0.1) << "f = " << f[i] << " Hz";
  }
  ASSERT_GT(checked, 100);
  EXPECT_LT(std::sqrt(sum2 / checked), 0.03);
}

// The absorber's own R(f) in the shipped JONSWAP flume (cases/semi_infinite_flume/linear_jonswap.yaml,
// 1000 peak periods): `flume reflection --absorber` from the paddle gauge, the paddle and the
// generation signal agrees with the design's analytic |R| with the coupling hold within 0.01 wherever
// the arriving density is above 5 % of its peak (issue 21's acceptance for the modal flume; 0.003 seen),
// and the bulk K_r with the analytic one weighted by the same density within 0.002 (2e-5 seen).
TEST(SemiInfiniteFlumeIrregular, TheAbsorbersMeasuredReflectionMatchesItsDesignOverTheSpectrum) {
  const fs::path out = fs::temp_directory_path() / "coflume_semi_infinite_absorber";
  fs::remove_all(out);
  run_scene(scene::load_scene(std::string(COFLUME_SOURCE_DIR) + "/cases/semi_infinite_flume/linear_jonswap.yaml"),
            {.out_dir = out, .quiet = true});
  const std::string flume = std::string(COFLUME_BINARY_DIR) + "/flume";
  ASSERT_EQ(std::system((flume + " reflection " + out.string() + " --absorber --from-s 100 > /dev/null").c_str()), 0);
  std::ifstream j(out / "absorber_reflection.json");
  const nlohmann::json r = nlohmann::json::parse(j);
  EXPECT_LT(r.at("largest_difference_from_analytic_in_band").get<double>(), 0.01);
  EXPECT_NEAR(r.at("bulk_reflection_coefficient").get<double>(),
              r.at("bulk_reflection_analytic_with_hold").get<double>(), 0.002);
  EXPECT_GT(r.at("bulk_reflection_coefficient").get<double>(), 0.02);  // a real absorber, not a perfect one
  EXPECT_LT(r.at("bulk_reflection_coefficient").get<double>(), 0.15);
  const auto band = r.at("bulk_band_hz");
  EXPECT_LT(band[0].get<double>(), 1.0 / 1.3);  // the band holds the peak
  EXPECT_GT(band[1].get<double>(), 1.0 / 1.3);

  // The report card of the same run (scripts/absorber_report.py): one JSON and one PNG, the incident
  // H_m0 at G1-G3 against the target (-2.8 %, cases/semi_infinite_flume/README.md), the absorber's
  // figures as above, the paddle's drift against its nominal stroke, the wave energy budget.
  const std::string script = std::string(COFLUME_SOURCE_DIR) + "/scripts/absorber_report.py";
  ASSERT_EQ(std::system(("/usr/bin/python3 " + script + " " + out.string() + " --from-s 100 --flume " + flume +
                         " > /dev/null").c_str()),
            0);
  EXPECT_TRUE(fs::exists(out / "absorber_report.png"));
  std::ifstream card_file(out / "absorber_report.json");
  const nlohmann::json card = nlohmann::json::parse(card_file);
  EXPECT_NEAR(card.at("incident").at("error").get<double>(), 0.0, 0.05);
  EXPECT_EQ(card.at("absorber").at("bulk_reflection_coefficient"), r.at("bulk_reflection_coefficient"));
  // The paddle's mean over ten peak periods (which passes at most 6 % of any generated component) stays
  // within 5 % of the nominal stroke (issue 21's acceptance; 4.2 % seen); over one period, which passes
  // most of the sea's longest components, it reaches 17.6 %.
  const double stroke = card.at("paddle").at("nominal_stroke_m").get<double>();
  EXPECT_LT(card.at("paddle").at("largest_mean_over_10_periods_m").get<double>(), 0.05 * stroke);
  EXPECT_LT(card.at("paddle").at("largest_running_mean_m").get<double>(), 0.25 * stroke);
  EXPECT_GT(card.at("budget").at("wave_energy_J_per_m").at("max").get<double>(), 0.0);
}


// `flume reflection` separates with the run's own depth: linear_flume.depth_m for the modal flume
// (scene::still_water_depth_m), not the SPH equation of state's. At 0.5 m the wave number of
// T = 1.3 s is the 0.5 m one, and the wall still reflects fully.
TEST(SemiInfiniteFlume, ReflectionSeparatesWithTheLinearFlumesOwnDepth) {
  const std::string flume = std::string(COFLUME_BINARY_DIR) + "/flume";
  const fs::path out = fs::temp_directory_path() / "coflume_semi_infinite_depth_0.5";
  const fs::path json = fs::temp_directory_path() / "coflume_semi_infinite_depth_0.5.json";
  const std::string scene = std::string(COFLUME_SOURCE_DIR) + "/cases/semi_infinite_flume/linear.yaml";
  ASSERT_EQ(std::system((flume + " run " + scene + " --set linear_flume.depth_m=0.5 --set end_time_s=40 --out " +
                         out.string() + " --overwrite --quiet > /dev/null").c_str()), 0);
  ASSERT_EQ(std::system((flume + " reflection " + out.string() + " --period-s 1.3 --from-s 30 > " +
                         json.string()).c_str()), 0);
  std::ifstream in(json);
  const nlohmann::json r = nlohmann::json::parse(in);
  EXPECT_DOUBLE_EQ(r.at("depth_m").get<double>(), 0.5);
  EXPECT_NEAR(r.at("reflection_coefficient").get<double>(), 1.0, 0.02);
}

}  // namespace
}  // namespace coflume::run
