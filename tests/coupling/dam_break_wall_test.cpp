// The dam break on a wall as shipped (cases/dam_break/zhou_impact.yaml: Adami walls, free slip), run
// through flume run's own path at d0 = 15 mm (H/d0 = 40) to t sqrt(g/H) = 5.2, against an
// independent 2D computation of the same flow: De Courcy et al. (2024), incompressible delta-SPH at
// 400 particles per H (tests/data/dambreak_wall_pressure_decourcy2024_P1..P4.csv). The scene's probe
// faces dcN_face_* cover their four sensor lines on the far wall; docs/dam_break_wall.md has the
// study at four resolutions (scripts/dam_break_wall_study.py) and why the experiment is not the
// oracle here.
#include "coupling/io/time_series_reader.hpp"
#include "coupling/run/run_scene.hpp"
#include "coupling/scene/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace coflume::run {
namespace {

namespace fs = std::filesystem;

constexpr double kH = 0.6, kG = 9.81, kRho0 = 1000.0;
constexpr double kBin = 0.05;                        // t* width of the bins both series are read in
constexpr double kPlateauFrom = 3.2, kPlateauTo = 5.2;
constexpr double kImpactPStar = 0.1;

struct Series {
  std::vector<double> t_star, p_star;
};

// The reference sensor PN as published: a header line, then "t_star, p_star" rows.
Series reference_sensor(int n) {
  const std::string path =
      std::string(COFLUME_TEST_DATA_DIR) + "/dambreak_wall_pressure_decourcy2024_P" + std::to_string(n) + ".csv";
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  Series s;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const std::size_t comma = line.find(',');
    if (comma == std::string::npos) continue;
    s.t_star.push_back(std::stod(line.substr(0, comma)));
    s.p_star.push_back(std::stod(line.substr(comma + 1)));
  }
  return s;
}

// The mean of the probes NAME_0 ... NAME_4 of a run (a dry probe reads no pressure), as t* and p*.
Series face_series(const io::TimeSeries& probes, const std::string& name) {
  Series s;
  std::vector<const std::vector<double>*> cols;
  for (int k = 0; k < 5; ++k) cols.push_back(&probes.column(name + "_" + std::to_string(k) + "_Pa"));
  for (std::size_t i = 0; i < probes.t_s.size(); ++i) {
    double sum = 0.0;
    for (const auto* c : cols) sum += std::isfinite((*c)[i]) ? (*c)[i] : 0.0;
    s.t_star.push_back(probes.t_s[i] * std::sqrt(kG / kH));
    s.p_star.push_back(sum / cols.size() / (kRho0 * kG * kH));
  }
  return s;
}

// Means of the samples in consecutive bins of width kBin from `from`; an empty bin is NaN.
std::vector<double> bin_means(const Series& s, double from, double to) {
  const int n = static_cast<int>(std::lround((to - from) / kBin));
  std::vector<double> sum(n, 0.0);
  std::vector<int> count(n, 0);
  for (std::size_t i = 0; i < s.t_star.size(); ++i) {
    const double b = std::floor((s.t_star[i] - from) / kBin);
    if (b < 0 || b >= n) continue;
    sum[static_cast<int>(b)] += s.p_star[i];
    ++count[static_cast<int>(b)];
  }
  std::vector<double> out(n);
  for (int b = 0; b < n; ++b) out[b] = count[b] ? sum[b] / count[b] : std::nan("");
  return out;
}

// The plateau: the mean over 3.2 <= t* <= 5.2 of the bin means (the reference is sampled unevenly).
double plateau(const Series& s) {
  double sum = 0.0;
  int n = 0;
  for (double v : bin_means(s, kPlateauFrom, kPlateauTo))
    if (std::isfinite(v)) {
      sum += v;
      ++n;
    }
  return n ? sum / n : std::nan("");
}

// The start of the first bin whose mean reaches p* = 0.1 (the impact on that line).
std::optional<double> impact(const Series& s) {
  const std::vector<double> bins = bin_means(s, 0.0, kPlateauFrom);
  for (std::size_t b = 0; b < bins.size(); ++b)
    if (std::isfinite(bins[b]) && bins[b] >= kImpactPStar) return b * kBin;
  return std::nullopt;
}

TEST(DamBreakWall, AdamiWallsLoadTheFarWallAsTheTwoDimensionalReferenceDoes) {
  const std::string path = std::string(COFLUME_SOURCE_DIR) + "/cases/dam_break/zhou_impact.yaml";
  const double end_s = kPlateauTo / std::sqrt(kG / kH) + 0.01;
  const scene::Scene s = scene::load_scene(path, {{"d0_m", "0.015"}, {"end_time_s", std::to_string(end_s)}});
  const fs::path out = fs::temp_directory_path() / "coflume_dam_break_wall";
  run_scene(s, {.out_dir = out, .overwrite = true, .threads = 2, .quiet = true});
  const io::TimeSeries probes = io::read_csv_time_series(out / "probes.csv");

  for (int n = 1; n <= 4; ++n) {
    SCOPED_TRACE("sensor line " + std::to_string(n));
    const Series ref = reference_sensor(n);
    const Series sph = face_series(probes, "dc" + std::to_string(n) + "_face");
    // The wall's loading through the plateau window: measured +11.9, +6.9, -0.5, -8.9 % at this
    // resolution (the study: -13.4..+16.0 % on the three lower lines and -4.5..-27.4 % at 0.16 m
    // over d0 = 15-4 mm). 15 % catches a wall that loses or adds a sixth of the load; mDBC walls on
    // this scene read 44 % above the reference at 0.16 m and 22 % at 0.06 m (tried).
    const double p_ref = plateau(ref), p_sph = plateau(sph);
    EXPECT_NEAR(p_sph / p_ref, 1.0, 0.15) << "plateau " << p_sph << " against " << p_ref;
    // The front's arrival at the three lower lines (z <= 0.064 m): the same 0.05 bin as the
    // reference's or the next (measured: the same bin). At 0.16 m the pressure rises slowly through
    // p* = 0.1 and the arrival is not sharp (0.2 early at this resolution), so it is not scored.
    if (n <= 3) {
      const std::optional<double> t_ref = impact(ref), t_sph = impact(sph);
      ASSERT_TRUE(t_ref && t_sph);
      EXPECT_NEAR(*t_sph, *t_ref, 0.1 + 1e-9) << "impact " << *t_sph << " against " << *t_ref;
    }
  }
}

}  // namespace
}  // namespace coflume::run
