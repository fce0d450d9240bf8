#pragma once
// A recorded signal played back as a co-simulation component: it stands in for the fluid when a
// controller is replayed against the gauge record of an earlier run (coupling/run/replay.hpp).
//
// Variables (value reference, causality, unit):
//   <output>      1  output  <unit>  the recorded value at the component's current time
//   <inputs>   100..  input  <unit>  held and otherwise ignored (so that a controller's outputs can be
//                                    connected exactly as they were to the fluid)
// It reports the record's next interval as its stable step (StepSizeReporter), so a master that
// follows it steps on the recorded time grid; do_step(t, h) must land on a recorded time, else
// ComponentError naming the time. The state is the index of the current row and the held inputs.

#include "coupling/cosim/component.hpp"
#include "coupling/cosim/time.hpp"

#include <string>
#include <vector>

namespace coflume::cosim {

struct PlaybackInput {
  std::string name;
  std::string unit;
};

class PlaybackComponent final : public Component, public StepSizeReporter {
 public:
  // `times` strictly increasing and starting at the experiment's start; `values` one per time.
  // Throws std::invalid_argument when they do not fit.
  PlaybackComponent(std::vector<TimePoint> times, std::vector<double> values, std::string output_name,
                    std::string output_unit, std::vector<PlaybackInput> inputs);

  Duration next_stable_step() const override;
  TimePoint last_time() const { return times_.back(); }

 protected:
  void do_setup_experiment(TimePoint start, std::optional<TimePoint> stop) override;
  void do_enter_initialisation() override {}
  void do_exit_initialisation() override {}
  void do_do_step(TimePoint t, Duration h) override;
  void do_terminate() override {}
  void do_get_real(std::span<const ValueReference> references, std::span<double> values) const override;
  void do_set_real(std::span<const ValueReference> references, std::span<const double> values) override;
  std::vector<std::uint8_t> do_get_state() const override;
  void do_set_state(std::span<const std::uint8_t> bytes) override;

 private:
  std::vector<TimePoint> times_;
  std::vector<double> values_;
  std::vector<double> held_inputs_;
  std::size_t row_ = 0;
};

}  // namespace coflume::cosim
