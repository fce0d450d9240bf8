#include "coupling/cosim/playback_component.hpp"

#include "coupling/cosim/state_bytes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace coflume::cosim {

namespace {
constexpr ValueReference kOutput = 1;
constexpr ValueReference kFirstInput = 100;

ComponentDescription describe(const std::string& output_name, const std::string& output_unit,
                              const std::vector<PlaybackInput>& inputs) {
  ComponentDescription d{"coflume_playback", "a recorded signal played back on its own time grid", {}};
  d.variables.push_back({output_name, kOutput, Causality::output, output_unit, 0.0, "recorded value"});
  for (std::size_t i = 0; i < inputs.size(); ++i)
    d.variables.push_back({inputs[i].name, kFirstInput + static_cast<ValueReference>(i), Causality::input, inputs[i].unit, 0.0,
                           "held, not used"});
  return d;
}
}  // namespace

PlaybackComponent::PlaybackComponent(std::vector<TimePoint> times, std::vector<double> values,
                                     std::string output_name, std::string output_unit,
                                     std::vector<PlaybackInput> inputs)
    : Component(describe(output_name, output_unit, inputs)), times_(std::move(times)), values_(std::move(values)),
      held_inputs_(inputs.size(), 0.0) {
  if (times_.size() < 2) throw std::invalid_argument("playback: a record needs at least two rows");
  if (values_.size() != times_.size())
    throw std::invalid_argument(fmt::format("playback: {} values for {} times", values_.size(), times_.size()));
  for (std::size_t i = 1; i < times_.size(); ++i)
    if (times_[i] <= times_[i - 1])
      throw std::invalid_argument(fmt::format("playback: times not increasing at row {} ({} s after {} s)", i + 1,
                                              to_seconds(times_[i]), to_seconds(times_[i - 1])));
}

void PlaybackComponent::do_setup_experiment(TimePoint start, std::optional<TimePoint>) {
  if (start != times_.front())
    throw ComponentError(fmt::format("playback: the experiment starts at {} s, the record at {} s", to_seconds(start),
                                     to_seconds(times_.front())));
  row_ = 0;
}

Duration PlaybackComponent::next_stable_step() const {
  if (row_ + 1 >= times_.size())
    throw ComponentError(fmt::format("playback: the record ends at {} s", to_seconds(times_.back())));
  return times_[row_ + 1] - times_[row_];
}

void PlaybackComponent::do_do_step(TimePoint t, Duration h) {
  const TimePoint end = t + h;
  const auto it = std::lower_bound(times_.begin() + static_cast<std::ptrdiff_t>(row_), times_.end(), end);
  if (it == times_.end() || *it != end)
    throw ComponentError(fmt::format("playback: a step to {:.9f} s does not land on a recorded time", to_seconds(end)));
  row_ = static_cast<std::size_t>(it - times_.begin());
}

void PlaybackComponent::do_get_real(std::span<const ValueReference> references, std::span<double> values) const {
  for (std::size_t i = 0; i < references.size(); ++i)
    values[i] = references[i] == kOutput ? values_[row_] : held_inputs_[references[i] - kFirstInput];
}

void PlaybackComponent::do_set_real(std::span<const ValueReference> references, std::span<const double> values) {
  // The base class has refused the output already: every reference here is an input.
  for (std::size_t i = 0; i < references.size(); ++i) held_inputs_[references[i] - kFirstInput] = values[i];
}

std::vector<std::uint8_t> PlaybackComponent::do_get_state() const {
  const auto row = static_cast<std::uint64_t>(row_);
  std::vector<std::uint8_t> out(sizeof row + held_inputs_.size() * sizeof(double));
  std::memcpy(out.data(), &row, sizeof row);
  if (!held_inputs_.empty()) std::memcpy(out.data() + sizeof row, held_inputs_.data(), held_inputs_.size() * sizeof(double));
  return out;
}

void PlaybackComponent::do_set_state(std::span<const std::uint8_t> bytes) {
  // Decode everything first: a rejected state leaves the component as it was.
  const char* truncated = "playback: state truncated";
  const auto row = take_bytes<std::uint64_t>(bytes, truncated);
  if (row >= times_.size()) throw std::invalid_argument("playback: state row beyond the record");
  std::vector<double> held(held_inputs_.size());
  for (double& v : held) v = take_bytes<double>(bytes, truncated);
  if (!bytes.empty()) throw std::invalid_argument("playback: state has trailing bytes");
  row_ = static_cast<std::size_t>(row);
  held_inputs_ = std::move(held);
}

}  // namespace coflume::cosim
