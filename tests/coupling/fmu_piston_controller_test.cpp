// The piston controller FMU (build/coflume_piston_controller.fmu) against the in-process
// ControllerComponent: bit-identical paddle motion over a run and after a state restore, a complete
// modelDescription.xml, and only fmi2 symbols exported (SUNDIALS hidden).
#include "coupling/cosim/controller_component.hpp"
#include "coupling/fmu/fmu_archive.hpp"
#include "coupling/fmu/fmu_component.hpp"
#include "coupling/fmu/model_description.hpp"
#include "wavemaker/linear_wave_theory.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>
#include <set>

namespace coflume::fmu {
namespace {

const std::filesystem::path controller_fmu = std::filesystem::path(COFLUME_BINARY_DIR) / "coflume_piston_controller.fmu";

struct Trace {
  std::vector<double> x_m, u_m_s;
};

// A run with absorption active: the measured elevation is a synthetic reflected wave, so the
// absorption filter and the drift loop both work; uneven steps exercise the variable step.
Trace drive(cosim::Component& c, int steps, double height_m) {
  const auto& vars = c.description();
  c.set_real(vars.variable("height_m").reference, height_m);
  c.setup_experiment(cosim::time_zero, std::nullopt);
  c.enter_initialisation();
  c.exit_initialisation();
  const auto eta = vars.variable("eta_measured_m").reference;
  const auto x = vars.variable("paddle_x_m").reference;
  const auto u = vars.variable("paddle_u_m_s").reference;
  Trace trace;
  cosim::TimePoint t = cosim::time_zero;
  for (int k = 0; k < steps; ++k) {
    const cosim::Duration h = cosim::to_duration(k % 2 == 0 ? 0.004 : 0.0065);
    const double t_s = cosim::to_seconds(t);
    c.set_real(eta, 0.02 * std::sin(3.9 * t_s) + 0.004 * std::cos(1.3 * t_s));
    c.do_step(t, h);
    t += h;
    trace.x_m.push_back(c.get_real(x));
    trace.u_m_s.push_back(c.get_real(u));
  }
  return trace;
}

void expect_bit_identical(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a[i]), std::bit_cast<std::uint64_t>(b[i])) << what << " at step " << i;
  }
}

TEST(FmuPistonController, ExportedFmuGivesBitIdenticalPaddleMotionToTheInProcessController) {
  cosim::ControllerComponent in_process(cosim::exported_controller_configuration());
  auto fmu = FmuComponent::load(controller_fmu);
  const auto expected = drive(in_process, 1500, 0.04);  // 8 s: through the ramp into regular waves
  const auto actual = drive(*fmu, 1500, 0.04);
  expect_bit_identical(actual.x_m, expected.x_m, "paddle_x_m");
  expect_bit_identical(actual.u_m_s, expected.u_m_s, "paddle_u_m_s");
  double max_x = 0.0;
  for (double v : expected.x_m) max_x = std::max(max_x, std::abs(v));
  EXPECT_GT(max_x, 0.01);  // the paddle did move (stroke for H = 0.04 m at kh ~ 1 is ~ 4 cm)
}

TEST(FmuPistonController, StateRestoreThroughTheFmuContinuesBitIdentically) {
  auto fmu = FmuComponent::load(controller_fmu);
  drive(*fmu, 400, 0.05);
  const auto saved = fmu->get_state();
  const auto t0 = fmu->time();
  const auto run_on = [&] {
    std::vector<double> x;
    cosim::TimePoint t = t0;
    for (int k = 0; k < 200; ++k) {
      fmu->set_real(1, 0.01 * std::sin(0.1 * k));
      fmu->do_step(t, cosim::to_duration(0.005));
      t += cosim::to_duration(0.005);
      x.push_back(fmu->get_real(10));
    }
    return x;
  };
  const auto first = run_on();
  fmu->set_state(saved);
  expect_bit_identical(run_on(), first, "paddle_x_m after restore");
}

// docs/theory.md section 3, "Drift under a gauge bias": the FMU's default wave (T = 1.6 s, H = 0.05 m,
// h = 0.5 m) in front of a fluid that makes exactly the target wave, read by a gauge with a constant
// 3 mm offset. The paddle's mean over each wave period must stay within one Biesel stroke S
// (51 mm) of zero: 48 mm is predicted with the default 50 s corner (16.1 mm per mm of bias); the
// earlier 100 s corner gave 96 mm, about two strokes.
TEST(FmuPistonController, AThreeMillimetreGaugeBiasKeepsThePaddleMeanWithinOneStroke) {
  auto fmu = FmuComponent::load(controller_fmu);
  const auto& vars = fmu->description();
  const auto eta = vars.variable("eta_measured_m").reference;
  const auto x = vars.variable("paddle_x_m").reference;
  const auto target = vars.variable("eta_target_m").reference;
  fmu->setup_experiment(cosim::time_zero, std::nullopt);
  fmu->enter_initialisation();
  fmu->exit_initialisation();
  const double period_s = 1.6, height_m = 0.05, depth_m = 0.5, bias_m = 0.003, step_s = 0.01;
  const int per_period = 160;  // T / step
  const double kh = wavemaker::wave_number_per_m(2.0 * std::numbers::pi / period_s, depth_m) * depth_m;
  const double stroke_m = height_m / wavemaker::piston_height_to_stroke(kh);
  std::vector<double> positions;
  cosim::TimePoint t = cosim::time_zero;
  for (int k = 0; k < 200 * per_period; ++k) {  // 320 s: past the drift's peak and its return
    fmu->set_real(eta, fmu->get_real(target) + bias_m);
    fmu->do_step(t, cosim::to_duration(step_s));
    t += cosim::to_duration(step_s);
    positions.push_back(fmu->get_real(x));
  }
  double largest_mean = 0.0, window = 0.0;
  for (std::size_t k = 0; k < positions.size(); ++k) {
    window += positions[k];
    if (k >= per_period) window -= positions[k - per_period];
    if (k + 1 >= per_period) largest_mean = std::max(largest_mean, std::abs(window / per_period));
  }
  EXPECT_GT(largest_mean, 0.5 * stroke_m);  // the bias does drive the paddle: the check can fail
  EXPECT_LT(largest_mean, stroke_m) << "stroke " << stroke_m << " m";
}

TEST(FmuPistonController, ModelDescriptionIsCompleteWithUniqueReferencesAndDeclaredUnits) {
  UnpackedFmu unpacked(controller_fmu);
  const auto md = read_model_description(unpacked.directory() / "modelDescription.xml");
  EXPECT_EQ(md.model_identifier, "coflume_piston_controller");
  EXPECT_TRUE(std::filesystem::exists(unpacked.directory() / "binaries/linux64/coflume_piston_controller.so"));
  const auto expected = cosim::ControllerComponent::make_description(cosim::exported_controller_configuration(),
                                                                     "coflume_piston_controller");
  ASSERT_EQ(md.variables.variables.size(), expected.variables.size());
  std::set<cosim::ValueReference> references;
  std::vector<std::size_t> outputs;
  for (std::size_t i = 0; i < expected.variables.size(); ++i) {
    const auto& v = md.variables.variables[i];
    EXPECT_EQ(v.name, expected.variables[i].name);
    EXPECT_EQ(v.unit, expected.variables[i].unit);
    EXPECT_TRUE(references.insert(v.reference).second) << v.name;
    EXPECT_NE(std::find(md.unit_definitions.begin(), md.unit_definitions.end(), v.unit), md.unit_definitions.end());
    if (v.causality == cosim::Causality::output) outputs.push_back(i + 1);
  }
  EXPECT_EQ(outputs.size(), 3u);  // paddle_x_m, paddle_u_m_s, eta_target_m
  EXPECT_EQ(md.output_indices, outputs);
}

TEST(FmuPistonController, OnlyFmi2FunctionsAreExportedSoSundialsStaysHidden) {
  // nm (binutils) lists the dynamic symbol table; every defined one must be an fmi2 function.
  const auto so = std::filesystem::path(COFLUME_FMU_LIBRARY_DIR) / "coflume_piston_controller.so";
  const std::string command = "nm -D --defined-only '" + so.string() + "'";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char line[512];
  int fmi2 = 0;
  std::vector<std::string> others;
  while (fgets(line, sizeof line, pipe) != nullptr) {
    const std::string s(line);
    const auto name = s.substr(s.find_last_of(' ') + 1);
    if (name.rfind("fmi2", 0) == 0) {
      ++fmi2;
    } else {
      others.push_back(name);
    }
  }
  ASSERT_EQ(pclose(pipe), 0);
  EXPECT_EQ(fmi2, 34);  // every FMI 2.0 co-simulation function (fmu/fmi2_api.hpp)
  EXPECT_TRUE(others.empty()) << "also exported: " << others.front();
}

}  // namespace
}  // namespace coflume::fmu
