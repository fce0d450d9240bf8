#include "coupling/cosim/component.hpp"

#include <algorithm>
#include <cstring>
#include <fmt/format.h>
#include <unordered_set>

namespace coflume::cosim {

std::string_view to_string(Causality causality) {
  switch (causality) {
    case Causality::parameter: return "parameter";
    case Causality::input: return "input";
    case Causality::output: return "output";
  }
  return "unknown";
}

std::string_view to_string(Component::State state) {
  switch (state) {
    case Component::State::instantiated: return "instantiated";
    case Component::State::set_up: return "set_up";
    case Component::State::initialising: return "initialising";
    case Component::State::stepping: return "stepping";
    case Component::State::failed: return "failed";
    case Component::State::terminated: return "terminated";
  }
  return "unknown";
}

const VariableDescription& ComponentDescription::variable(std::string_view name) const {
  for (const auto& v : variables) {
    if (v.name == name) return v;
  }
  std::string known;
  for (const auto& v : variables) known += (known.empty() ? "" : ", ") + v.name;
  throw std::invalid_argument(
      fmt::format("model '{}' has no variable '{}'; known variables: {}", model_name, name, known));
}

const VariableDescription* ComponentDescription::find(ValueReference reference) const {
  for (const auto& v : variables) {
    if (v.reference == reference) return &v;
  }
  return nullptr;
}

void validate(const ComponentDescription& description) {
  if (description.model_name.empty()) {
    throw std::invalid_argument("component description: model_name is empty");
  }
  std::unordered_set<std::string> names;
  std::unordered_set<ValueReference> references;
  for (const auto& v : description.variables) {
    const bool bad_name =
        v.name.empty() || std::any_of(v.name.begin(), v.name.end(), [](unsigned char c) {
          return c <= ' ' || c == ',' || c == '"' || c == '/' || c == 0x7f;
        });
    if (bad_name) {
      throw std::invalid_argument(fmt::format(
          "model '{}': variable name '{}' must be non-empty and free of whitespace, control "
          "characters, ',', '\"' and '/'",
          description.model_name, v.name));
    }
    if (!names.insert(v.name).second) {
      throw std::invalid_argument(
          fmt::format("model '{}': variable name '{}' is declared twice", description.model_name, v.name));
    }
    if (!references.insert(v.reference).second) {
      throw std::invalid_argument(fmt::format("model '{}': value reference {} of '{}' is already used",
                                              description.model_name, v.reference, v.name));
    }
    if (v.unit.empty()) {
      throw std::invalid_argument(fmt::format(
          "model '{}': variable '{}' has no unit (use \"1\" for dimensionless)", description.model_name, v.name));
    }
  }
}

Component::Component(ComponentDescription description) : description_(std::move(description)) {
  validate(description_);
  for (std::size_t i = 0; i < description_.variables.size(); ++i) {
    index_of_reference_.emplace(description_.variables[i].reference, i);
  }
}

void Component::require_state(std::string_view call, std::initializer_list<State> allowed) const {
  if (std::find(allowed.begin(), allowed.end(), state_) != allowed.end()) return;
  std::string legal;
  for (State s : allowed) legal += (legal.empty() ? "" : ", ") + std::string(to_string(s));
  throw CallOrderError(fmt::format("component '{}': {} called in state '{}'; legal only in: {}",
                                   description_.model_name, call, to_string(state_), legal));
}

namespace {
// Carries a hook's std::invalid_argument through run_hook without marking the component failed.
struct BadStateBlob : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};
}  // namespace

template <class F>
void Component::run_hook(std::string_view call, F&& hook) {
  try {
    hook();
  } catch (const BadStateBlob& e) {
    throw std::invalid_argument(fmt::format("component '{}': {}: {}", description_.model_name, call, e.what()));
  } catch (const ComponentError&) {
    state_ = State::failed;
    throw;
  } catch (const std::exception& e) {
    state_ = State::failed;
    throw ComponentError(
        fmt::format("component '{}': {} failed: {}", description_.model_name, call, e.what()));
  }
}

TimePoint Component::time() const {
  require_state("time", {State::set_up, State::initialising, State::stepping, State::failed, State::terminated});
  return time_;
}

void Component::setup_experiment(TimePoint start, std::optional<TimePoint> stop) {
  require_state("setup_experiment", {State::instantiated});
  if (stop && *stop < start) {
    throw std::invalid_argument(fmt::format("component '{}': setup_experiment stop time {} s is before start {} s",
                                            description_.model_name, to_seconds(*stop), to_seconds(start)));
  }
  run_hook("setup_experiment", [&] { do_setup_experiment(start, stop); });
  time_ = start;
  stop_ = stop;
  state_ = State::set_up;
}

void Component::enter_initialisation() {
  require_state("enter_initialisation", {State::set_up});
  run_hook("enter_initialisation", [&] { do_enter_initialisation(); });
  state_ = State::initialising;
}

void Component::exit_initialisation() {
  require_state("exit_initialisation", {State::initialising});
  run_hook("exit_initialisation", [&] { do_exit_initialisation(); });
  state_ = State::stepping;
}

void Component::do_step(TimePoint t, Duration h) {
  require_state("do_step", {State::stepping});
  if (t != time_) {
    throw std::invalid_argument(fmt::format("component '{}': do_step from t = {} s but the component is at {} s",
                                            description_.model_name, to_seconds(t), to_seconds(time_)));
  }
  if (h <= Duration::zero()) {
    throw std::invalid_argument(fmt::format("component '{}': do_step size h = {} ns must be positive",
                                            description_.model_name, h.count()));
  }
  if (stop_ && t + h > *stop_) {
    throw std::invalid_argument(fmt::format("component '{}': do_step to {} s goes beyond the stop time {} s",
                                            description_.model_name, to_seconds(t + h), to_seconds(*stop_)));
  }
  run_hook("do_step", [&] { do_do_step(t, h); });
  time_ = t + h;
}

void Component::terminate() {
  require_state("terminate", {State::stepping, State::failed});
  if (state_ == State::failed) {
    // The model failed already; release what it holds but report nothing new.
    try {
      do_terminate();
    } catch (const std::exception&) {
    }
  } else {
    run_hook("terminate", [&] { do_terminate(); });
  }
  state_ = State::terminated;
}

void Component::get_real(std::span<const ValueReference> references, std::span<double> values) const {
  require_state("get_real", {State::initialising, State::stepping, State::failed, State::terminated});
  if (references.size() != values.size()) {
    throw std::invalid_argument(fmt::format("component '{}': get_real with {} references but {} values",
                                            description_.model_name, references.size(), values.size()));
  }
  for (ValueReference r : references) {
    if (!index_of_reference_.contains(r)) {
      throw std::invalid_argument(
          fmt::format("component '{}': get_real of unknown value reference {}", description_.model_name, r));
    }
  }
  try {
    do_get_real(references, values);
  } catch (const ComponentError&) {
    throw;
  } catch (const std::exception& e) {
    throw ComponentError(fmt::format("component '{}': get_real failed: {}", description_.model_name, e.what()));
  }
}

void Component::set_real(std::span<const ValueReference> references, std::span<const double> values) {
  require_state("set_real", {State::instantiated, State::set_up, State::initialising, State::stepping});
  if (references.size() != values.size()) {
    throw std::invalid_argument(fmt::format("component '{}': set_real with {} references but {} values",
                                            description_.model_name, references.size(), values.size()));
  }
  for (ValueReference r : references) {
    const auto it = index_of_reference_.find(r);
    if (it == index_of_reference_.end()) {
      throw std::invalid_argument(
          fmt::format("component '{}': set_real of unknown value reference {}", description_.model_name, r));
    }
    const VariableDescription& v = description_.variables[it->second];
    if (v.causality == Causality::output) {
      throw std::invalid_argument(
          fmt::format("component '{}': set_real of output '{}' (outputs are computed by the model)",
                      description_.model_name, v.name));
    }
    if (v.causality == Causality::parameter && state_ == State::stepping) {
      throw CallOrderError(fmt::format(
          "component '{}': set_real of parameter '{}' in state 'stepping'; parameters are fixed after "
          "exit_initialisation",
          description_.model_name, v.name));
    }
  }
  run_hook("set_real", [&] { do_set_real(references, values); });
}

double Component::get_real(ValueReference reference) const {
  double value = 0.0;
  get_real(std::span<const ValueReference>(&reference, 1), std::span<double>(&value, 1));
  return value;
}

void Component::set_real(ValueReference reference, double value) {
  set_real(std::span<const ValueReference>(&reference, 1), std::span<const double>(&value, 1));
}

// State blobs. Saved in `stepping` (the master's rollback and the run's checkpoints): "CFST", u32
// name length, model name, i64 time ticks, then the model's own bytes. Saved in any other state (only
// a component whose saves_state_in_every_state() is true): "CFSL", u32 name length, model name, u8
// life-cycle state, i64 time ticks, u8 has stop time, i64 stop ticks, then the model's bytes.
namespace {
constexpr char stepping_magic[4] = {'C', 'F', 'S', 'T'};
constexpr char life_cycle_magic[4] = {'C', 'F', 'S', 'L'};

void append_bytes(std::vector<std::uint8_t>& bytes, const void* data, std::size_t size) {
  const std::size_t at = bytes.size();
  bytes.resize(at + size);
  if (size != 0) std::memcpy(bytes.data() + at, data, size);
}

template <class T>
void append(std::vector<std::uint8_t>& bytes, const T& value) {
  append_bytes(bytes, &value, sizeof value);
}

constexpr Component::State all_states[] = {Component::State::instantiated, Component::State::set_up,
                                           Component::State::initialising, Component::State::stepping,
                                           Component::State::failed,       Component::State::terminated};
}  // namespace

std::vector<std::uint8_t> Component::get_state() const {
  if (saves_state_in_every_state()) {
    require_state("get_state", {State::instantiated, State::set_up, State::initialising, State::stepping,
                                State::failed, State::terminated});
  } else {
    require_state("get_state", {State::stepping});
  }
  std::vector<std::uint8_t> payload;
  try {
    payload = do_get_state();
  } catch (const ComponentError&) {
    throw;
  } catch (const std::exception& e) {
    throw ComponentError(fmt::format("component '{}': get_state failed: {}", description_.model_name, e.what()));
  }
  const bool stepping = state_ == State::stepping;
  std::vector<std::uint8_t> bytes;
  append_bytes(bytes, stepping ? stepping_magic : life_cycle_magic, sizeof stepping_magic);
  append(bytes, static_cast<std::uint32_t>(description_.model_name.size()));
  append_bytes(bytes, description_.model_name.data(), description_.model_name.size());
  if (!stepping) append(bytes, static_cast<std::uint8_t>(state_));
  append(bytes, static_cast<std::int64_t>(time_.time_since_epoch().count()));
  if (!stepping) {
    append(bytes, static_cast<std::uint8_t>(stop_.has_value()));
    append(bytes, static_cast<std::int64_t>(stop_ ? stop_->time_since_epoch().count() : 0));
  }
  append_bytes(bytes, payload.data(), payload.size());
  return bytes;
}

void Component::set_state(std::span<const std::uint8_t> bytes) {
  if (saves_state_in_every_state()) {
    require_state("set_state", {State::instantiated, State::set_up, State::initialising, State::stepping,
                                State::failed, State::terminated});
  } else {
    require_state("set_state", {State::stepping, State::failed});
  }
  const auto reject = [&](std::string_view why) {
    throw std::invalid_argument(fmt::format("component '{}': set_state: {}", description_.model_name, why));
  };
  std::size_t at = 0;
  const auto read = [&]<class T>(T& value) {
    if (bytes.size() < at + sizeof value) reject("truncated state");
    std::memcpy(&value, bytes.data() + at, sizeof value);
    at += sizeof value;
  };
  char magic[4] = {};
  read(magic);
  const bool stepping = std::memcmp(magic, stepping_magic, sizeof magic) == 0;
  if (!stepping && std::memcmp(magic, life_cycle_magic, sizeof magic) != 0) {
    reject("not a component state (bad header)");
  }
  std::uint32_t name_size = 0;
  read(name_size);
  if (bytes.size() < at + name_size) reject("truncated state");
  const std::string_view name(reinterpret_cast<const char*>(bytes.data() + at), name_size);
  at += name_size;
  if (name != description_.model_name) reject(fmt::format("the state is of model '{}'", name));
  State saved_in = State::stepping;
  std::int64_t ticks = 0;
  std::uint8_t has_stop = 0;
  std::int64_t stop_ticks = 0;
  if (!stepping) {
    std::uint8_t code = 0;
    read(code);
    if (std::none_of(std::begin(all_states), std::end(all_states),
                     [&](State s) { return static_cast<std::uint8_t>(s) == code; })) {
      reject(fmt::format("unknown life-cycle state code {}", code));
    }
    saved_in = static_cast<State>(code);
    if (!saves_state_in_every_state()) {
      reject(fmt::format("the state was saved in '{}'; this component restores only states saved in 'stepping'",
                         to_string(saved_in)));
    }
  }
  read(ticks);
  if (!stepping) {
    read(has_stop);
    read(stop_ticks);
  }
  const auto payload = bytes.subspan(at);
  // A hook checks the payload before it changes anything, so its std::invalid_argument (a blob that
  // does not fit the model) leaves the component unchanged; any other error means it failed.
  run_hook("set_state", [&] {
    try {
      do_set_state(payload);
    } catch (const std::invalid_argument& e) {
      throw BadStateBlob(e.what());
    }
  });
  time_ = TimePoint(Duration(ticks));
  if (!stepping) stop_ = has_stop ? std::optional<TimePoint>(TimePoint(Duration(stop_ticks))) : std::nullopt;
  state_ = saved_in;
}

}  // namespace coflume::cosim
