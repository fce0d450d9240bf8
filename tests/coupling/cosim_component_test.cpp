// The component life cycle of coupling/cosim/component.hpp, checked on a mock component: legal call
// order, the documented error for each illegal call, failure and rollback, state save/restore.
#include "tests/coupling/cosim_mock_component.hpp"

#include <gtest/gtest.h>

namespace coflume::cosim {
namespace {

using testing::MockComponent;

std::unique_ptr<MockComponent> make_integrator() {
  // y += u * h per step; gain parameter k multiplies u.
  ComponentDescription d{"integrator",
                         "y' = k u",
                         {{"u_m_s", 10, Causality::input, "m/s", 0.0, ""},
                          {"k_1", 11, Causality::parameter, "1", 1.0, ""},
                          {"y_m", 12, Causality::output, "m", 0.0, ""}}};
  return std::make_unique<MockComponent>(
      d, [](TimePoint, Duration h, std::vector<double>& v) { v[2] += v[1] * v[0] * to_seconds(h); });
}

void initialise(Component& c, std::optional<TimePoint> stop) {
  c.setup_experiment(time_zero, stop);
  c.enter_initialisation();
  c.exit_initialisation();
}

TEST(CosimComponent, LegalLifeCycleCallsHooksInOrder) {
  auto c = make_integrator();
  c->set_real(11, 2.0);
  initialise(*c, to_time_point(1.0));
  c->set_real(10, 3.0);
  c->do_step(time_zero, to_duration(0.5));
  EXPECT_EQ(c->get_real(12), 3.0);  // 2 * 3 * 0.5
  EXPECT_EQ(c->time(), to_time_point(0.5));
  c->terminate();
  EXPECT_EQ(c->state(), Component::State::terminated);
  EXPECT_EQ(c->calls, (std::vector<std::string>{"setup_experiment", "enter_initialisation", "exit_initialisation",
                                                "do_step", "terminate"}));
}

TEST(CosimComponent, CallsOutOfOrderThrowCallOrderErrorAndChangeNothing) {
  auto c = make_integrator();
  EXPECT_THROW(c->do_step(time_zero, to_duration(0.1)), CallOrderError);
  EXPECT_THROW(c->enter_initialisation(), CallOrderError);
  EXPECT_THROW(c->get_real(12), CallOrderError);
  EXPECT_THROW(c->get_state(), CallOrderError);
  EXPECT_THROW(c->terminate(), CallOrderError);
  EXPECT_EQ(c->state(), Component::State::instantiated);
  c->setup_experiment(time_zero, std::nullopt);
  EXPECT_THROW(c->setup_experiment(time_zero, std::nullopt), CallOrderError);
  EXPECT_THROW(c->exit_initialisation(), CallOrderError);
  c->enter_initialisation();
  c->exit_initialisation();
  EXPECT_THROW(c->set_real(11, 5.0), CallOrderError);  // parameter after initialisation
  c->terminate();
  EXPECT_THROW(c->do_step(time_zero, to_duration(0.1)), CallOrderError);
  EXPECT_TRUE(c->calls.size() == 4u);  // no hook ran for a rejected call
  try {
    c->terminate();
    FAIL() << "terminate twice must throw";
  } catch (const CallOrderError& e) {
    EXPECT_NE(std::string(e.what()).find("terminate called in state 'terminated'"), std::string::npos) << e.what();
  }
}

TEST(CosimComponent, BadArgumentsThrowInvalidArgumentAndLeaveItUsable) {
  auto c = make_integrator();
  initialise(*c, to_time_point(1.0));
  EXPECT_THROW(c->set_real(12, 1.0), std::invalid_argument);    // an output
  EXPECT_THROW(c->set_real(99, 1.0), std::invalid_argument);    // unknown reference
  EXPECT_THROW(c->do_step(to_time_point(0.1), to_duration(0.1)), std::invalid_argument);  // t != time()
  EXPECT_THROW(c->do_step(time_zero, Duration::zero()), std::invalid_argument);
  EXPECT_THROW(c->do_step(time_zero, to_duration(1.5)), std::invalid_argument);  // beyond stop
  EXPECT_EQ(c->state(), Component::State::stepping);
  c->do_step(time_zero, to_duration(1.0));  // exactly to stop is allowed
  EXPECT_EQ(c->time(), to_time_point(1.0));
}

TEST(CosimComponent, ModelFailureEntersFailedAndOnlyRollbackOrTerminateRemain) {
  auto c = make_integrator();
  initialise(*c, std::nullopt);
  c->set_real(10, 1.0);
  c->do_step(time_zero, to_duration(0.25));
  const auto saved = c->get_state();
  c->fail_next_step = true;
  EXPECT_THROW(c->do_step(to_time_point(0.25), to_duration(0.25)), ComponentError);
  EXPECT_EQ(c->state(), Component::State::failed);
  EXPECT_THROW(c->set_real(10, 2.0), CallOrderError);
  EXPECT_THROW(c->get_state(), CallOrderError);  // this model saves states in stepping only
  EXPECT_THROW(c->do_step(to_time_point(0.25), to_duration(0.25)), CallOrderError);
  EXPECT_NO_THROW(c->get_real(12));  // allowed for diagnosis; the value is whatever the model held
  c->set_state(saved);  // roll back
  EXPECT_EQ(c->state(), Component::State::stepping);
  EXPECT_EQ(c->time(), to_time_point(0.25));
  c->do_step(to_time_point(0.25), to_duration(0.25));
  EXPECT_EQ(c->get_real(12), 0.5);
}

TEST(CosimComponent, StateRestoreGivesBitIdenticalContinuation) {
  auto a = make_integrator();
  initialise(*a, std::nullopt);
  a->set_real(10, 0.1);
  a->do_step(time_zero, to_duration(0.3));
  const auto saved = a->get_state();
  a->do_step(to_time_point(0.3), to_duration(0.7));
  const double first = a->get_real(12);
  a->set_state(saved);
  EXPECT_EQ(a->time(), to_time_point(0.3));
  a->do_step(to_time_point(0.3), to_duration(0.7));
  EXPECT_EQ(a->get_real(12), first);
}

TEST(CosimComponent, StateOfAnotherModelIsRejected) {
  auto a = make_integrator();
  auto b = testing::make_delay();
  initialise(*a, std::nullopt);
  initialise(*b, std::nullopt);
  try {
    a->set_state(b->get_state());
    FAIL() << "a state of another model must be rejected";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("model 'delay'"), std::string::npos) << e.what();
  }
  const std::vector<std::uint8_t> garbage{1, 2, 3};
  EXPECT_THROW(a->set_state(garbage), std::invalid_argument);
  EXPECT_EQ(a->state(), Component::State::stepping);
}

TEST(CosimComponent, DescriptionsWithDuplicatesOrMissingUnitsAreRejected) {
  EXPECT_THROW(validate({"m", "", {{"a_m", 1, Causality::input, "m", 0, ""}, {"a_m", 2, Causality::output, "m", 0, ""}}}),
               std::invalid_argument);
  EXPECT_THROW(validate({"m", "", {{"a_m", 1, Causality::input, "m", 0, ""}, {"b_m", 1, Causality::output, "m", 0, ""}}}),
               std::invalid_argument);
  EXPECT_THROW(validate({"m", "", {{"a_m", 1, Causality::input, "", 0, ""}}}), std::invalid_argument);
  EXPECT_THROW(validate({"m", "", {{"a m", 1, Causality::input, "m", 0, ""}}}), std::invalid_argument);
  EXPECT_NO_THROW(validate({"m", "", {{"a_m", 1, Causality::input, "m", 0, ""}, {"b_m", 2, Causality::output, "m", 0, ""}}}));
}

}  // namespace
}  // namespace coflume::cosim
