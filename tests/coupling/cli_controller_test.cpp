// `flume controller` (coupling/app/controller_command.cpp) run as a program: the analytic CSV against
// the re-reflection formula written out here (docs/theory.md section 2) and against the golden table's
// |R| of the shallow-water gain, the surrogate CSV against the packet oracle (docs/theory.md section 6,
// oracle 6), the PNG written; bad arguments give a message naming the option and a non-zero exit.
#include "wavemaker/linear_wave_theory.hpp"
#include "wavemaker/wave_spectrum.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace wm = coflume::wavemaker;
const std::string kFlume = std::string(COFLUME_BINARY_DIR) + "/flume";
constexpr double kG = 9.81, kDepth = 0.325;
using cd = std::complex<double>;

struct CommandResult {
  int exit_code;
  std::string err;
};

fs::path fresh_dir(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("coflume_cli_controller_" + tag);
  fs::remove_all(d);
  return d;
}

CommandResult run_flume(const std::string& args, const fs::path& log_dir) {
  fs::create_directories(log_dir);
  const std::string cmd = kFlume + " " + args + " > " + (log_dir / "stdout").string() + " 2> " + (log_dir / "stderr").string();
  const int status = std::system(cmd.c_str());
  std::ifstream in(log_dir / "stderr");
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

// CSV with a header: one map column name -> values.
std::map<std::string, std::vector<double>> read_csv(const fs::path& p) {
  std::ifstream in(p);
  std::string line, cell;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream hs(line); std::getline(hs, cell, ',');) names.push_back(cell);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream ss(line);
    for (std::size_t i = 0; std::getline(ss, cell, ','); ++i) cols[names.at(i)].push_back(std::stod(cell));
  }
  return cols;
}

// |R| for a velocity gain G at the paddle (gauge at x = 0): R = 1 - 2 (G c0/w)/(1 + (G/w)(c0 - i c_e))
// (docs/theory.md section 2), written here independently of wavemaker/reflection_coefficient.cpp.
double reflection_at_paddle(cd gain, double omega, double c0, double c_e) {
  return std::abs(1.0 - 2.0 * gain * c0 / omega / (1.0 + gain / omega * cd(c0, -c_e)));
}

TEST(CliController, ShallowWaterGainCurvesMatchTheFormulaAndTheGoldenTable) {
  const fs::path out = fresh_dir("swg");
  const auto r = run_flume("controller --depth-m 0.325 --filter shallow_water_gain --drift none --skip-surrogate --out " +
                               out.string(),
                           out / "log");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "controller.png"));
  EXPECT_TRUE(fs::exists(out / "controller_measured.csv"));
  const auto a = read_csv(out / "controller_analytic.csv");
  const auto& kh = a.at("kh");
  ASSERT_GE(kh.size(), 100u);
  const double K = std::sqrt(kG / kDepth);
  for (std::size_t i = 0; i < kh.size(); ++i) {
    // kh is printed to 6 decimals, omega to 10 digits: take kh from omega (the golden-tested
    // dispersion solver), and check the printed kh against it to its rounding.
    const double omega = a.at("omega_rad_per_s")[i];
    const double kh_i = wm::wave_number_per_m(omega, kDepth, kG) * kDepth;
    EXPECT_NEAR(kh[i], kh_i, 6e-7) << "row " << i;
    const double c0 = wm::piston_height_to_stroke(kh_i);
    const double c_e = wm::piston_evanescent_sum(omega, kDepth, 400, kG);
    // The CSV prints 8 decimals: 1e-7 is its rounding.
    EXPECT_NEAR(a.at("R_continuous")[i], reflection_at_paddle(K, omega, c0, c_e), 1e-7) << "kh " << kh[i];
    EXPECT_NEAR(a.at("gain_magnitude_over_K")[i], 1.0, 1e-7);
    EXPECT_NEAR(a.at("gain_phase_deg")[i], 0.0, 1e-5);
    // The ideal gain omega / (c0 + i c_e) (x_g = 0).
    const cd ideal = omega / cd(c0, c_e);
    EXPECT_NEAR(a.at("ideal_magnitude_over_K")[i], std::abs(ideal) / K, 1e-7);
    EXPECT_NEAR(a.at("ideal_phase_deg")[i], std::arg(ideal) * 180.0 / std::numbers::pi, 1e-5);
    // With the explicit coupling's hold at dt = T/100 (the default): G e^{-i w dt/2} sinc^3(w dt/2)
    // (docs/wavemaker.md section 2).
    const double half = 0.5 * omega * (a.at("period_s")[i] / 100.0);
    const cd held = K * std::exp(cd(0.0, -half)) * std::pow(std::sin(half) / half, 3);
    EXPECT_NEAR(a.at("R_with_hold")[i], reflection_at_paddle(held, omega, c0, c_e), 1e-7) << "kh " << kh[i];
  }
  // Golden |R| of the shallow-water gain (8 significant digits), by linear interpolation in the
  // CSV's kh grid (spacing 0.025; |d2R/dkh2| < 0.1 on the table's range, so the interpolation error is
  // below 0.025^2/8 * 0.1 = 8e-6; 2e-5 allows that plus the 8-decimal rounding).
  std::ifstream in(std::string(COFLUME_TEST_DATA_DIR) + "/lwt_golden_h0.325.csv");
  std::string line;
  std::getline(in, line);
  int checked = 0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    if (v.size() != 10) continue;
    const double kh_row = v[3], r_golden = v[9];
    std::size_t i = 1;
    while (i + 1 < kh.size() && kh[i] < kh_row) ++i;
    const double w = (kh_row - kh[i - 1]) / (kh[i] - kh[i - 1]);
    const double r_csv = (1.0 - w) * a.at("R_continuous")[i - 1] + w * a.at("R_continuous")[i];
    EXPECT_NEAR(r_csv, r_golden, 2e-5) << "T = " << v[0] << " kh = " << kh_row;
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

TEST(CliController, SurrogatePacketReflectionMatchesThePrediction) {
  // Two kh of the rational fit G1 in the modal flume at T/100; docs/theory.md oracle 6: within 0.01.
  const fs::path out = fresh_dir("g1");
  const auto r = run_flume("controller --depth-m 0.325 --drift none --kh-min 0.6 --kh-max 1.5 --kh-count 2 --out " +
                               out.string(),
                           out / "log");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto m = read_csv(out / "controller_measured.csv");
  ASSERT_EQ(m.at("kh").size(), 2u);
  EXPECT_NEAR(m.at("kh")[0], 0.6, 1e-6);
  EXPECT_NEAR(m.at("kh")[1], 1.5, 1e-6);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(m.at("R_measured")[i], m.at("R_predicted")[i], 0.01) << "kh " << m.at("kh")[i];
    EXPECT_GT(m.at("R_measured")[i], 0.0);
    EXPECT_NEAR(m.at("step_s")[i], m.at("period_s")[i] / 100.0, 1e-9);
  }
  // G1 = (1 + 0.80904 s~)/(1 + 1.06448 s~) (docs/theory.md section 2) in the analytic CSV at kh = 1.
  const auto a = read_csv(out / "controller_analytic.csv");
  const double K = std::sqrt(kG / kDepth), tau = std::sqrt(kDepth / kG);
  for (std::size_t i = 0; i < a.at("kh").size(); ++i) {
    const double omega = a.at("omega_rad_per_s")[i];
    const cd s(0.0, omega * tau);
    const cd g1 = K * (1.0 + 0.80904 * s) / (1.0 + 1.06448 * s);
    EXPECT_NEAR(a.at("gain_magnitude_over_K")[i], std::abs(g1) / K, 1e-7);
    const double c0 = wm::piston_height_to_stroke(wm::wave_number_per_m(omega, kDepth, kG) * kDepth);
    const double c_e = wm::piston_evanescent_sum(omega, kDepth, 400, kG);
    EXPECT_NEAR(a.at("R_continuous")[i], reflection_at_paddle(g1, omega, c0, c_e), 1e-7);
  }
}

// --jonswap-tp-s: the shallow-water gain's spectrum-weighted K_r for a JONSWAP sea, against the
// same weighting of the |R| formula above (written in this file, independent of the controller
// code; the JSON prints 8 decimals). No absorption reflects everything: K_r = 1.
TEST(CliController, JonswapSpectrumWeightedReflectionMatchesTheFormula) {
  const fs::path out = fresh_dir("jonswap");
  const auto r = run_flume("controller --depth-m 0.325 --filter shallow_water_gain --drift none --skip-surrogate "
                           "--jonswap-tp-s 1.3 --jonswap-gamma 3.3 --out " + out.string(), out / "log");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out / "controller_spectral.json");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string json = ss.str();
  const auto value = [&](const std::string& key) {
    const std::size_t at = json.find("\"" + key + "\": ");
    EXPECT_NE(at, std::string::npos) << key;
    return std::stod(json.substr(at + key.size() + 4));
  };
  const double K = std::sqrt(kG / kDepth);
  const double expected = wm::spectrum_weighted_reflection(
      [&](double f) {
        const double omega = 2.0 * std::numbers::pi * f;
        const double kh = wm::wave_number_per_m(omega, kDepth, kG) * kDepth;
        return reflection_at_paddle(K, omega, wm::piston_height_to_stroke(kh),
                                    wm::piston_evanescent_sum(omega, kDepth, 400, kG));
      },
      1.3, 3.3);
  EXPECT_NEAR(value("K_r_continuous"), expected, 2e-8);
  EXPECT_GT(value("K_r_continuous"), 0.0);
  EXPECT_LT(value("K_r_continuous"), 0.2);   // the shallow-water gain absorbs most of a kh ~ 1 sea
  const fs::path none = fresh_dir("jonswap_none");
  ASSERT_EQ(run_flume("controller --depth-m 0.325 --filter none --drift none --skip-surrogate --jonswap-tp-s 1.3 --out " +
                          none.string(), none / "log").exit_code, 0);
  std::ifstream in2(none / "controller_spectral.json");
  std::stringstream s2;
  s2 << in2.rdbuf();
  EXPECT_NE(s2.str().find("\"K_r_continuous\": 1.00000000"), std::string::npos) << s2.str();
}

// `flume check` on a modal-flume scene (no particles) summarises it instead of building an SPH state;
// the JONSWAP variant is a base plus its generation.
TEST(CliController, CheckSummarisesTheLinearFlumeScenes) {
  for (const char* scene : {"linear.yaml", "linear_jonswap.yaml"}) {
    const fs::path out = fresh_dir(std::string("check_") + scene);
    const auto r = run_flume("check " + std::string(COFLUME_SOURCE_DIR) + "/cases/semi_infinite_flume/" + scene, out);
    EXPECT_EQ(r.exit_code, 0) << scene << "\n" << r.err;
    std::ifstream in(out / "stdout");
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_NE(ss.str().find("modal flume surrogate"), std::string::npos) << ss.str();
    EXPECT_NE(ss.str().find("100000 communication steps"), std::string::npos) << ss.str();
  }
}

TEST(CliController, BadArgumentsExitNonZeroWithAMessageNamingTheOption) {
  struct Case {
    std::string args, expected;
  };
  const std::vector<Case> cases{
      {"--depth-m 0.325 --filter magic", "magic"},
      {"--depth-m 0.325 --kh-min 0", "--kh-min"},
      {"--depth-m 0.325 --kh-count 0", "--kh-count"},
      {"--depth-m 0.325 --steps-per-period 2", "--steps-per-period"},
      {"--depth-m 0.325 --filter user_rational --numerator 1,abc --denominator 1,1", "--numerator"},
      {"--depth-m -1", "depth_m"},
      {"--depth-m 0.325 --drift sideways", "sideways"},
  };
  int n = 0;
  for (const auto& c : cases) {
    const fs::path out = fresh_dir("bad" + std::to_string(n++));
    const auto r = run_flume("controller --skip-surrogate " + c.args + " --out " + (out / "o").string(), out);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out / "o" / "controller_analytic.csv")) << c.args;  // refused before writing
  }
  const fs::path out = fresh_dir("missing_out");
  const auto r = run_flume("controller --depth-m 0.325", out);  // --out is required
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
}

// A design whose sampled loop is unstable at the communication step: `flume controller` still writes
// every file and exits 0, says UNSTABLE for the packet that diverged and writes its |R| as inf with
// the time it diverged (the absorber study's sixth-order fit at T/100: kh 0.3 diverges, kh 0.6 does not;
// tests/wavemaker/packet_absorption_test.cpp).
TEST(CliController, AnUnstableDesignIsReportedPerPacketAndTheRunCompletes) {
  const fs::path out = fresh_dir("unstable");
  const auto r = run_flume("controller --depth-m 0.325 --filter user_rational --numerator "
                           "1,2.8871888967894996,4.195145354529611,3.560933098706246,2.1760494060122664,"
                           "0.7688844764680748,0.2888226770247949 --denominator 1,3.049186692877119,"
                           "4.293487616139402,3.7822588986430885,1.9010346769572233,0.6980573769205394,"
                           "0.08870060743089453 --drift none --kh-min 0.3 --kh-max 0.6 --kh-count 2 --out " +
                               out.string(),
                           out / "log");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream log(out / "log" / "stdout");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("kh 0.300: UNSTABLE"), std::string::npos) << text;
  EXPECT_NE(text.find("1 of 2 packets diverged"), std::string::npos) << text;
  std::ifstream csv(out / "controller_measured.csv");
  std::string header, first, second;
  std::getline(csv, header);
  std::getline(csv, first);
  std::getline(csv, second);
  EXPECT_EQ(header.substr(header.rfind(',') + 1), "diverged_at_s");
  EXPECT_NE(first.find(",inf,"), std::string::npos) << first;
  EXPECT_GT(std::stod(first.substr(first.rfind(',') + 1)), 0.0) << first;
  EXPECT_EQ(second.back(), ',') << second;  // kh 0.6 is stable: no divergence time
  EXPECT_TRUE(fs::exists(out / "controller.png"));
}

// scripts/controller_sweep.py: the designs come back ranked by their spectrum-weighted K_r, each with
// the K_r and drift `flume controller` reports for it alone; an unstable design ranks last; a bad
// design table stops the sweep naming the file and line before anything runs.
TEST(CliController, ControllerSweepRanksDesignsByTheirOwnReportsAndFlagsTheUnstable) {
  const fs::path out = fresh_dir("sweep");
  fs::create_directories(out);
  const fs::path table = out / "designs.csv";
  // g6: the absorber study's sixth-order fit, whose sampled loop diverges at T/100 below kh 0.3
  // (AnUnstableDesignIsReportedPerPacketAndTheRunCompletes); this sea's band starts at kh 0.22.
  std::ofstream(table) << "name,filter,rational-fit-order,drift,numerator,denominator\n"
                          "swg,shallow_water_gain,,pi_position_loop,,\n"
                          "g1,rational_fit,1,pi_position_loop,,\n"
                          "g6,user_rational,,none,\"1,2.8871888967894996,4.195145354529611,3.560933098706246,"
                          "2.1760494060122664,0.7688844764680748,0.2888226770247949\",\"1,3.049186692877119,"
                          "4.293487616139402,3.7822588986430885,1.9010346769572233,0.6980573769205394,"
                          "0.08870060743089453\"\n";
  const std::string script = std::string(COFLUME_SOURCE_DIR) + "/scripts/controller_sweep.py";
  const std::string common = " --depth-m 0.325 --jonswap-tp-s 2.6 --kh-count 2 --flume " + kFlume;
  const int rc = std::system(("/usr/bin/python3 " + script + " " + table.string() + common + " --out " +
                              (out / "run").string() + " > " + (out / "log").string() + " 2>&1").c_str());
  ASSERT_EQ(WEXITSTATUS(rc), 0);
  std::ifstream in(out / "run" / "ranking.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::vector<double> k_r;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    names.push_back(cells.at(1));
    k_r.push_back(std::stod(cells.at(3)));
    // Each K_r is the one the design's own controller_spectral.json reports.
    std::ifstream js(out / "run" / cells.at(1) / "controller_spectral.json");
    const nlohmann::json spectral = nlohmann::json::parse(js);
    EXPECT_NEAR(k_r.back(), spectral.at("K_r_with_hold").get<double>(), 1e-5 * k_r.back()) << cells.at(1);
  }
  ASSERT_EQ(names, (std::vector<std::string>{"g1", "swg", "g6"}));  // G1 3.2 %, swg 3.6 % with the hold, unstable last
  EXPECT_LT(k_r[0], k_r[1]);

  std::ofstream(out / "bad.csv") << "name,filter\ng1,rational_fit\ng1,shallow_water_gain\n";
  const int bad = std::system(("/usr/bin/python3 " + script + " " + (out / "bad.csv").string() + common + " --out " +
                               (out / "bad_run").string() + " > " + (out / "bad_log").string() + " 2>&1").c_str());
  EXPECT_NE(WEXITSTATUS(bad), 0);
  std::ifstream bad_log(out / "bad_log");
  const std::string text((std::istreambuf_iterator<char>(bad_log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("bad.csv:3: column 1: design name 'g1'"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(out / "bad_run" / "g1"));
}

}  // namespace
