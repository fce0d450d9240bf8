// `flume theory` (coupling/app/theory_command.cpp) run as a program: its JSON against the golden
// linear-wave-theory table (tests/data/lwt_golden_h0.325.csv, docs/theory.md section 6 oracles
// 1 and 2) and against formulas written out here; bad arguments give a message and a non-zero exit.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace {

namespace fs = std::filesystem;
const std::string kFlume = std::string(COFLUME_BINARY_DIR) + "/flume";
constexpr double kG = 9.81;  // the golden table's gravity

struct CommandResult {
  int exit_code;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CommandResult run_flume(const std::string& args, const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("coflume_cli_theory_" + tag);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cmd = kFlume + " " + args + " > " + (dir / "out").string() + " 2> " + (dir / "err").string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out"), slurp(dir / "err")};
}

struct GoldenRow {
  double period_s, depth_m, k_per_m, kh, wavelength_m, c0_piston, c0_flap, k1h, c_e_400, r_shallow;
};

std::vector<GoldenRow> golden_rows() {
  std::ifstream in(std::string(COFLUME_TEST_DATA_DIR) + "/lwt_golden_h0.325.csv");
  std::string line;
  std::getline(in, line);
  std::vector<GoldenRow> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::vector<double> v;
    std::string cell;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    if (v.size() == 10) rows.push_back({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9]});
  }
  return rows;
}

TEST(CliTheory, JsonMatchesTheGoldenTableForEveryPeriod) {
  const auto rows = golden_rows();
  ASSERT_GE(rows.size(), 4u);
  const double height_m = 0.1;
  for (const auto& row : rows) {
    const auto r = run_flume("theory --period-s " + std::to_string(row.period_s) + " --depth-m " +
                                 std::to_string(row.depth_m) + " --height-m " + std::to_string(height_m),
                             "golden");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_DOUBLE_EQ(j["gravity_m_per_s2"].get<double>(), kG);  // the command's default is the table's
    // docs/theory.md section 6: dispersion and Biesel to 1e-10 relative (the JSON prints round-trip
    // doubles), c_e with 400 modes (the command's default) to 1e-6 absolute.
    EXPECT_NEAR(j["k_per_m"].get<double>() / row.k_per_m - 1.0, 0.0, 1e-10) << "T = " << row.period_s;
    EXPECT_NEAR(j["kh"].get<double>() / row.kh - 1.0, 0.0, 1e-10);
    EXPECT_NEAR(j["wavelength_m"].get<double>() / row.wavelength_m - 1.0, 0.0, 1e-10);
    EXPECT_NEAR(j["c0_piston_H_over_S"].get<double>() / row.c0_piston - 1.0, 0.0, 1e-10);
    EXPECT_NEAR(j["k1_per_m"].get<double>() * row.depth_m / row.k1h - 1.0, 0.0, 1e-10);
    EXPECT_EQ(j["evanescent_modes"].get<int>(), 400);
    EXPECT_NEAR(j["c_e"].get<double>(), row.c_e_400, 1e-6);
    // Definitions, to rounding: S = H / c0, c = omega / k = L / T, omega = 2 pi / T.
    const double omega = 2.0 * std::numbers::pi / row.period_s;
    EXPECT_NEAR(j["stroke_m"].get<double>() / (height_m / row.c0_piston) - 1.0, 0.0, 1e-10);
    EXPECT_NEAR(j["omega_rad_per_s"].get<double>() / omega - 1.0, 0.0, 1e-12);
    EXPECT_NEAR(j["phase_speed_m_per_s"].get<double>() / (row.wavelength_m / row.period_s) - 1.0, 0.0, 1e-10);
    // Group velocity c_g = (c/2)(1 + 2kh/sinh 2kh) written out here from the golden kh.
    const double cg = 0.5 * (omega / row.k_per_m) * (1.0 + 2.0 * row.kh / std::sinh(2.0 * row.kh));
    EXPECT_NEAR(j["group_velocity_m_per_s"].get<double>() / cg - 1.0, 0.0, 1e-9);
    // Stokes second harmonic a2 = (k H^2/16) cosh kh (2 + cosh 2kh) / sinh^3 kh (docs/theory.md section 1).
    const double kh = row.kh, s = std::sinh(kh);
    const double a2 = row.k_per_m * height_m * height_m / 16.0 * std::cosh(kh) * (2.0 + std::cosh(2.0 * kh)) / (s * s * s);
    EXPECT_NEAR(j["stokes_second_harmonic_m"].get<double>() / a2 - 1.0, 0.0, 1e-9);
  }
}

TEST(CliTheory, GravityAndModeCountOptionsAreUsed) {
  // --gravity-m-per-s2 is used: the JSON solves omega^2 = g k tanh kh with g = 1.62, and at T = 20 s in
  // h = 0.1 m (kh = 0.078) c is within (kh)^2/6 = 1.0e-3 of sqrt(g h) (1.2e-3 allows the next term).
  const auto r = run_flume("theory --period-s 20 --depth-m 0.1 --height-m 0.01 --gravity-m-per-s2 1.62 --evanescent-modes 50",
                           "gravity");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["gravity_m_per_s2"].get<double>(), 1.62);
  EXPECT_EQ(j["evanescent_modes"].get<int>(), 50);
  const double k = j["k_per_m"].get<double>(), omega = j["omega_rad_per_s"].get<double>();
  EXPECT_NEAR(omega * omega / (1.62 * k * std::tanh(0.1 * k)), 1.0, 1e-12);
  EXPECT_NEAR(j["phase_speed_m_per_s"].get<double>() / std::sqrt(1.62 * 0.1), 1.0, 1.2e-3);
}

TEST(CliTheory, BadArgumentsExitNonZeroWithAMessageNamingTheParameter) {
  {
    const auto r = run_flume("theory --period-s 1.3 --depth-m -0.3 --height-m 0.1", "negative_depth");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("depth_m"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;  // no half-written JSON
  }
  {
    const auto r = run_flume("theory --period-s 0 --depth-m 0.3 --height-m 0.1", "zero_period");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("period"), std::string::npos) << r.err;
  }
  {
    const auto r = run_flume("theory --period-s 1.3 --depth-m 0.3 --height-m 0.1 --evanescent-modes 0", "modes");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("--evanescent-modes"), std::string::npos) << r.err;
  }
  {
    const auto r = run_flume("theory --period-s 1.3 --depth-m 0.3", "missing_height");  // required option
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("--height-m"), std::string::npos) << r.err;
  }
  {
    const auto r = run_flume("theory --period-s abc --depth-m 0.3 --height-m 0.1", "not_a_number");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("--period-s"), std::string::npos) << r.err;
  }
}

}  // namespace
