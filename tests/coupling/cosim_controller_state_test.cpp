// ControllerComponent states: saved and restored in every life-cycle state, and the layout earlier
// versions wrote in stepping (the held input, then the controller's bytes) still restores, so a run
// checkpointed by an older build resumes.
#include "coupling/cosim/controller_component.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <gtest/gtest.h>

namespace coflume::cosim {
namespace {

constexpr ValueReference eta_measured = 1, paddle_x = 10, height = 105;

// Steps of 0.01 s from step `first` on with a synthetic reflected wave at the gauge.
std::vector<double> run(ControllerComponent& c, int first, int steps) {
  std::vector<double> x;
  for (int k = first; k < first + steps; ++k) {
    const double t = 0.01 * k;
    c.set_real(eta_measured, 0.02 * std::sin(3.9 * t) + 0.004 * std::cos(1.3 * t));
    c.do_step(to_time_point(t), to_duration(0.01));
    x.push_back(c.get_real(paddle_x));
  }
  return x;
}

void initialise(Component& c) {
  c.setup_experiment(time_zero, std::nullopt);
  c.enter_initialisation();
  c.exit_initialisation();
}

void expect_bit_identical(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a[i]), std::bit_cast<std::uint64_t>(b[i])) << "step " << i;
  }
}

TEST(ControllerComponentState, AStateInTheLayoutOfEarlierVersionsStillRestores) {
  ControllerComponent a(exported_controller_configuration());
  initialise(a);
  run(a, 0, 200);
  // The earlier layout: "CFST", u32 name length, name, i64 ticks (unchanged), then the held input
  // and the controller's own bytes.
  const auto current = a.get_state();
  const std::size_t header = 4 + 4 + a.description().model_name.size() + 8;
  ASSERT_EQ(std::memcmp(current.data(), "CFST", 4), 0);
  std::vector<std::uint8_t> legacy(current.begin(), current.begin() + header);
  const double eta = a.get_real(eta_measured);
  const auto* eta_bytes = reinterpret_cast<const std::uint8_t*>(&eta);
  legacy.insert(legacy.end(), eta_bytes, eta_bytes + sizeof eta);
  const auto inner = a.controller().get_state();
  for (std::byte b : inner) legacy.push_back(static_cast<std::uint8_t>(b));

  ControllerComponent b(exported_controller_configuration());
  initialise(b);
  run(b, 0, 7);  // somewhere else entirely
  b.set_state(legacy);
  EXPECT_EQ(b.time(), to_time_point(2.0));
  expect_bit_identical(run(b, 200, 150), run(a, 200, 150));
}

TEST(ControllerComponentState, ParametersSetBeforeInitialisationComeBackWithTheState) {
  ControllerComponent a(exported_controller_configuration());
  a.set_real(height, 0.02);
  const auto saved = a.get_state();  // instantiated
  a.set_real(height, 0.07);
  a.set_state(saved);
  EXPECT_EQ(a.state(), Component::State::instantiated);
  initialise(a);
  EXPECT_EQ(a.get_real(height), 0.02);
  EXPECT_EQ(a.configuration().generation.height_m, 0.02);

  ControllerComponent reference(exported_controller_configuration());
  reference.set_real(height, 0.02);
  initialise(reference);
  expect_bit_identical(run(a, 0, 120), run(reference, 0, 120));
}

TEST(ControllerComponentState, APayloadOfAnotherParameterSetIsRefusedAndChangesNothing) {
  auto regular = exported_controller_configuration();
  auto irregular = regular;
  irregular.generation.signal = "none";  // no period/height/phase parameters
  ControllerComponent a(irregular);
  const auto saved = a.get_state();
  ControllerComponent b(regular);
  b.set_real(height, 0.02);
  EXPECT_THROW(b.set_state(saved), std::invalid_argument);
  EXPECT_EQ(b.state(), Component::State::instantiated);
  initialise(b);
  EXPECT_EQ(b.get_real(height), 0.02);
}

}  // namespace
}  // namespace coflume::cosim
