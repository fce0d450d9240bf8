#pragma once
// A co-simulation component in the style of FMI 2.0 for Co-Simulation: a model with named real
// variables (each with a value reference, a causality and a unit) that advances in communication
// steps chosen by the master. The SPH fluid, the linear flume surrogate, the piston controller and an
// imported FMU are all Components; the master (master.hpp) only ever talks to this interface.
//
// Life cycle (the only legal order; the state names are those of Component::State):
//
//   instantiated --setup_experiment(start, stop)--> set_up
//   set_up       --enter_initialisation()-------->  initialising
//   initialising --exit_initialisation()--------->  stepping
//   stepping     --do_step(t, h)----------------->  stepping          (any number of times)
//   stepping     --terminate()------------------->  terminated
//   any state but terminated --do_step/... throws ComponentError--> failed
//   failed       --set_state(bytes)-------------->  stepping          (roll back to a saved state)
//   failed       --terminate()------------------->  terminated
//   any state    --set_state(bytes)-------------->  the state saved   (saves_state_in_every_state() only)
//
// What may be called in which state:
//   description()                     any state
//   set_real(parameter variables)     instantiated, set_up, initialising
//   set_real(input variables)         instantiated, set_up, initialising, stepping
//   get_real(any variable)            initialising, stepping, failed, terminated (failed: the values
//                                     the model held when it failed, for diagnosis only)
//   time()                            set_up, initialising, stepping, failed, terminated
//   get_state()                       stepping; every state if saves_state_in_every_state()
//   set_state()                       stepping, failed; every state if saves_state_in_every_state()
// A state saved outside stepping carries its life-cycle state, time and stop time: set_state puts the
// component back in that state (FMI 2.0 allows fmi2Get/SetFMUstate from instantiated to terminated).
// A state saved in stepping restores to stepping and keeps the current stop time.
//   do_step(t, h)                     stepping, with t == time() and h > 0 and t + h <= stop
// Outputs are set by the model; set_real on an output is an error whatever the state.
//
// Semantics of a step: do_step(t, h) advances the model from t to t + h using the inputs as they
// were last set (the value of an input is the value at the *end* of the step; a component that
// needs the value at the start too, such as the fluid's paddle motion, keeps the previous one).
// After it returns, get_real(outputs) gives the outputs at t + h.
//
// Errors (all are exceptions; no status codes):
//   CallOrderError (std::logic_error): the call is not legal in the current state (the message names
//     the call and the state). The component is unchanged and stays usable.
//   std::invalid_argument: a bad argument (unknown value reference, setting an output, sizes that do
//     not match, t != time(), h <= 0, stop before start, a step beyond stop, a state blob of another
//     model). The component is unchanged and stays usable.
//   ComponentError (std::runtime_error): the model itself failed (solver divergence, an FMU that
//     returned fmi2Error, ...). The component goes to `failed`: its variables are undefined; only
//     set_state (rollback), terminate and destruction are allowed. An error thrown by the model in
//     set_up/initialising also leads to failed. Exception: get_real and get_state are const and
//     leave the state as it was when they throw ComponentError (nothing was changed).
//
// Implementing a component: derive from Component and override the protected do_* hooks. The public
// functions check the state and the arguments first, so a hook is only called when its call is legal
// and its value references are known and of the allowed causality; the hook does the model's work.
// A hook reports model failure by throwing ComponentError (any other exception from a hook is
// wrapped into ComponentError), except do_set_state, which throws std::invalid_argument for a
// payload that does not fit, before changing anything (the component then stays as it was). The base class keeps the current time and saves/restores it with the
// state, so a hook never needs to.

#include "coupling/cosim/time.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace coflume::cosim {

using ValueReference = std::uint32_t;

// FMI 2.0 causalities we use; a variable of any other causality is not exchanged.
enum class Causality { parameter, input, output };
std::string_view to_string(Causality causality);

struct VariableDescription {
  std::string name;            // unique within the component, e.g. "paddle_x_m"
  ValueReference reference{};  // unique within the component
  Causality causality = Causality::output;
  std::string unit;            // SI unit symbol, e.g. "m", "m/s", "1" for dimensionless; never empty
  double start = 0.0;          // value before the first set/step (inputs, parameters) or initial output
  std::string description;
};

struct ComponentDescription {
  std::string model_name;      // e.g. "coflume_piston_controller"
  std::string description;
  std::vector<VariableDescription> variables;

  // Throws std::invalid_argument if `name` is not a variable; the message lists the known names.
  const VariableDescription& variable(std::string_view name) const;
  const VariableDescription* find(ValueReference reference) const;
};

// Checks a description: names and value references unique, names non-empty and free of ',', '"',
// '/', whitespace and control characters (they become CSV columns and HDF5 dataset names), units
// non-empty. Throws std::invalid_argument naming the model and the offending variable.
void validate(const ComponentDescription& description);

class CallOrderError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

class ComponentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Component {
 public:
  enum class State { instantiated, set_up, initialising, stepping, failed, terminated };

  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  const ComponentDescription& description() const { return description_; }
  State state() const { return state_; }
  TimePoint time() const;
  std::optional<TimePoint> stop_time() const { return stop_; }

  // Fixes the time interval the model must be valid on; `stop` empty = open-ended.
  void setup_experiment(TimePoint start, std::optional<TimePoint> stop);
  void enter_initialisation();
  void exit_initialisation();
  void do_step(TimePoint t, Duration h);
  void terminate();

  void get_real(std::span<const ValueReference> references, std::span<double> values) const;
  void set_real(std::span<const ValueReference> references, std::span<const double> values);
  double get_real(ValueReference reference) const;
  void set_real(ValueReference reference, double value);

  // The full model state (including time) as bytes; set_state(get_state()) followed by the same
  // calls gives bit-identical outputs to never having saved.
  std::vector<std::uint8_t> get_state() const;
  void set_state(std::span<const std::uint8_t> bytes);

 protected:
  // `description` is validated (validate()); the component starts in `instantiated`.
  explicit Component(ComponentDescription description);

  virtual void do_setup_experiment(TimePoint start, std::optional<TimePoint> stop) = 0;
  virtual void do_enter_initialisation() = 0;
  virtual void do_exit_initialisation() = 0;
  virtual void do_do_step(TimePoint t, Duration h) = 0;
  virtual void do_terminate() = 0;
  virtual void do_get_real(std::span<const ValueReference> references, std::span<double> values) const = 0;
  virtual void do_set_real(std::span<const ValueReference> references, std::span<const double> values) = 0;
  virtual std::vector<std::uint8_t> do_get_state() const = 0;
  virtual void do_set_state(std::span<const std::uint8_t> bytes) = 0;
  // True for a component whose do_get_state/do_set_state work in every life-cycle state (before
  // initialisation they must carry what set_real set); the base class then allows get_state and
  // set_state in every state. Default false: states are saved and restored in stepping only.
  virtual bool saves_state_in_every_state() const { return false; }

 private:
  void require_state(std::string_view call, std::initializer_list<State> allowed) const;
  template <class F> void run_hook(std::string_view call, F&& hook);

  ComponentDescription description_;
  std::unordered_map<ValueReference, std::size_t> index_of_reference_;
  State state_ = State::instantiated;
  TimePoint time_{};
  std::optional<TimePoint> stop_;
};

std::string_view to_string(Component::State state);

// Optional interface of a component that knows the largest step it can take next (the SPH fluid's
// Monaghan & Kos stability limit, a model with its own adaptive step). The master uses it for the
// "follow a component's step" communication step policy. Only meaningful in state stepping.
class StepSizeReporter {
 public:
  virtual ~StepSizeReporter() = default;
  // The largest stable step from time() on, already rounded down to whole ticks; > 0.
  virtual Duration next_stable_step() const = 0;
};

}  // namespace coflume::cosim
