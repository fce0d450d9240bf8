// The FMI 2.0 co-simulation functions of an exported FMU, implemented on the cosim::Component that
// exported_model() makes. Every function the standard requires is exported (with default
// visibility; the build hides everything else with -fvisibility=hidden and a version script, so the
// statically linked libraries' symbols cannot clash with the importer's).
//
// Mapping: fmi2Instantiate makes the component (the GUID must match); fmi2SetupExperiment,
// fmi2Enter/ExitInitializationMode, fmi2DoStep, fmi2Terminate call the Component life cycle (times in
// seconds are rounded to the nearest 1 ns tick, which recovers the importer's exact tick for
// |t| < 4e6 s); fmi2Reset replaces the component by a fresh one; FMU states are Component::get_state
// blobs. Any exception becomes fmi2Error (fmi2Fatal for an unexpected one), with its message sent to
// the logger callback. Integer, Boolean and String access succeeds only for zero variables (the
// model has none); directional and input/output derivatives are not provided (fmi2Error), and the
// asynchronous-step status functions answer fmi2Discard except fmi2LastSuccessfulTime and
// fmi2Terminated. FMU states can be saved and restored in every state FMI 2.0 allows (instantiated
// to terminated, and after an error): a restored state brings back its life-cycle state too.
//
// Logging: errors go to the importer's logger always (categories logStatusError, logStatusFatal);
// debug messages (logEvents: life-cycle changes and state saves/restores; logFmiCalls: every call
// with its arguments) only while debug logging is on, for the categories fmi2SetDebugLogging named
// (none named = all; logAll = all). The categories are those of fmu::log_categories, declared in
// modelDescription.xml.

#include "coupling/fmu/description_guid.hpp"
#include "coupling/fmu/fmi2_api.hpp"
#include "coupling/fmu_export/exported_model.hpp"

#include <array>
#include <cstring>
#include <exception>
#include <fmt/format.h>
#include <memory>
#include <string>
#include <vector>

namespace {

using coflume::cosim::Component;
using coflume::fmu_export::exported_model;

using coflume::fmu::log_categories;
constexpr std::size_t category_count = std::size(log_categories);

std::size_t category_index(std::string_view name) {
  for (std::size_t i = 0; i < category_count; ++i) {
    if (name == log_categories[i].name) return i;
  }
  return category_count;
}

struct Instance {
  std::string name;
  fmi2CallbackFunctions callbacks{};
  bool logging_on = false;
  std::array<bool, category_count> category_on{};  // which debug categories are logged while on
  std::unique_ptr<Component> component;
};

struct SavedState {
  std::vector<std::uint8_t> bytes;
};

void log(const Instance* instance, fmi2Status status, const char* category, const std::string& message) {
  if (instance == nullptr || instance->callbacks.logger == nullptr) return;
  instance->callbacks.logger(instance->callbacks.componentEnvironment, instance->name.c_str(), status, category,
                             "%s", message.c_str());
}

// A debug message of `category` (logEvents or logFmiCalls): sent only while logging is on and the
// category (or logAll) is enabled. `message` is only built then.
template <class MakeMessage>
void debug(const Instance& instance, const char* category, MakeMessage&& make_message) {
  if (!instance.logging_on) return;
  const bool on = instance.category_on[category_index(category)] || instance.category_on[category_index("logAll")];
  if (on) log(&instance, fmi2OK, category, make_message());
}

std::string state_name(const Instance& instance) {
  return std::string(coflume::cosim::to_string(instance.component->state()));
}

// Runs `body` on the instance and turns exceptions into FMI status codes (FMI 2.0 section 2.1.3).
template <class F>
fmi2Status guarded(fmi2Component c, const char* function, F&& body) {
  auto* instance = static_cast<Instance*>(c);
  if (instance == nullptr) return fmi2Error;
  try {
    return body(*instance);
  } catch (const coflume::cosim::ComponentError& e) {
    log(instance, fmi2Error, "logStatusError", std::string(function) + ": " + e.what());
    return fmi2Error;
  } catch (const std::logic_error& e) {  // CallOrderError, std::invalid_argument
    log(instance, fmi2Error, "logStatusError", std::string(function) + ": " + e.what());
    return fmi2Error;
  } catch (const std::exception& e) {
    log(instance, fmi2Fatal, "logStatusFatal", std::string(function) + ": " + e.what());
    return fmi2Fatal;
  }
}

fmi2Status no_variables_of_type(Instance& instance, std::size_t nvr, const char* type) {
  if (nvr == 0) return fmi2OK;
  log(&instance, fmi2Error, "logStatusError", std::string("the model has no ") + type + " variables");
  return fmi2Error;
}

}  // namespace

#define COFLUME_FMI2_EXPORT extern "C" __attribute__((visibility("default")))

COFLUME_FMI2_EXPORT const char* fmi2GetTypesPlatform(void) { return coflume::fmu::fmi2_types_platform; }
COFLUME_FMI2_EXPORT const char* fmi2GetVersion(void) { return coflume::fmu::fmi2_version; }

COFLUME_FMI2_EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean logging_on, std::size_t n_categories,
                                                   const fmi2String categories[]) {
  return guarded(c, "fmi2SetDebugLogging", [&](Instance& i) {
    std::array<bool, category_count> on{};
    if (n_categories == 0) on.fill(true);
    for (std::size_t k = 0; k < n_categories; ++k) {
      const std::string_view name = categories != nullptr && categories[k] != nullptr ? categories[k] : "";
      const std::size_t index = category_index(name);
      if (index == category_count) {
        std::string known;
        for (const auto& category : log_categories) known += std::string(known.empty() ? "" : ", ") + category.name;
        log(&i, fmi2Error, "logStatusError",
            fmt::format("fmi2SetDebugLogging: unknown log category '{}'; this FMU has: {}", name, known));
        return fmi2Error;
      }
      on[index] = true;
    }
    i.logging_on = logging_on != 0;
    i.category_on = on;
    debug(i, "logFmiCalls", [&] { return fmt::format("fmi2SetDebugLogging(loggingOn = {}, {} categories)",
                                                     i.logging_on, n_categories); });
    return fmi2OK;
  });
}

COFLUME_FMI2_EXPORT fmi2Component fmi2Instantiate(fmi2String instance_name, fmi2Type type, fmi2String guid,
                                                  fmi2String, const fmi2CallbackFunctions* functions, fmi2Boolean,
                                                  fmi2Boolean logging_on) {
  auto instance = std::make_unique<Instance>();
  instance->name = instance_name ? instance_name : "";
  if (functions != nullptr) instance->callbacks = *functions;
  instance->logging_on = logging_on != 0;
  instance->category_on.fill(true);  // until fmi2SetDebugLogging names some
  try {
    if (type != fmi2CoSimulation) {
      log(instance.get(), fmi2Error, "logStatusError", "only fmi2CoSimulation is supported");
      return nullptr;
    }
    instance->component = exported_model().make();
    const std::string expected = coflume::fmu::description_guid(instance->component->description());
    if (guid == nullptr || expected != guid) {
      log(instance.get(), fmi2Error, "logStatusError",
          "GUID '" + std::string(guid ? guid : "") + "' does not match this FMU's '" + expected + "'");
      return nullptr;
    }
  } catch (const std::exception& e) {
    log(instance.get(), fmi2Fatal, "logStatusFatal", std::string("fmi2Instantiate: ") + e.what());
    return nullptr;
  }
  debug(*instance, "logEvents", [&] { return fmt::format("instantiated '{}'", instance->name); });
  return instance.release();
}

COFLUME_FMI2_EXPORT void fmi2FreeInstance(fmi2Component c) { delete static_cast<Instance*>(c); }

COFLUME_FMI2_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean, fmi2Real, fmi2Real start_time,
                                                   fmi2Boolean stop_time_defined, fmi2Real stop_time) {
  return guarded(c, "fmi2SetupExperiment", [&](Instance& i) {
    using coflume::cosim::to_time_point;
    std::optional<coflume::cosim::TimePoint> stop;
    if (stop_time_defined) stop = to_time_point(stop_time);
    i.component->setup_experiment(to_time_point(start_time), stop);
    debug(i, "logFmiCalls", [&] {
      return stop ? fmt::format("fmi2SetupExperiment(startTime = {} s, stopTime = {} s)", start_time, stop_time)
                  : fmt::format("fmi2SetupExperiment(startTime = {} s, no stop time)", start_time);
    });
    return fmi2OK;
  });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2EnterInitializationMode", [](Instance& i) {
    i.component->enter_initialisation();
    debug(i, "logEvents", [&] { return "fmi2EnterInitializationMode: now " + state_name(i); });
    return fmi2OK;
  });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2ExitInitializationMode", [](Instance& i) {
    i.component->exit_initialisation();
    debug(i, "logEvents", [&] { return "fmi2ExitInitializationMode: now " + state_name(i); });
    return fmi2OK;
  });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2Terminate(fmi2Component c) {
  return guarded(c, "fmi2Terminate", [](Instance& i) {
    i.component->terminate();
    debug(i, "logEvents", [&] { return "fmi2Terminate: now " + state_name(i); });
    return fmi2OK;
  });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2Reset(fmi2Component c) {
  return guarded(c, "fmi2Reset", [](Instance& i) {
    i.component = exported_model().make();  // back to the state after fmi2Instantiate
    debug(i, "logEvents", [] { return std::string("fmi2Reset: now instantiated, parameters at their start values"); });
    return fmi2OK;
  });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], std::size_t nvr,
                                           fmi2Real value[]) {
  return guarded(c, "fmi2GetReal", [&](Instance& i) {
    i.component->get_real(std::span(vr, nvr), std::span(value, nvr));
    return fmi2OK;
  });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], std::size_t nvr,
                                           const fmi2Real value[]) {
  return guarded(c, "fmi2SetReal", [&](Instance& i) {
    i.component->set_real(std::span(vr, nvr), std::span(value, nvr));
    debug(i, "logFmiCalls", [&] {
      std::string list;
      for (std::size_t k = 0; k < nvr; ++k) list += fmt::format("{}{} = {}", k ? ", " : "", vr[k], value[k]);
      return fmt::format("fmi2SetReal({})", list);
    });
    return fmi2OK;
  });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference[], std::size_t nvr,
                                              fmi2Integer[]) {
  return guarded(c, "fmi2GetInteger", [&](Instance& i) { return no_variables_of_type(i, nvr, "Integer"); });
}
COFLUME_FMI2_EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference[], std::size_t nvr,
                                              fmi2Boolean[]) {
  return guarded(c, "fmi2GetBoolean", [&](Instance& i) { return no_variables_of_type(i, nvr, "Boolean"); });
}
COFLUME_FMI2_EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference[], std::size_t nvr,
                                             fmi2String[]) {
  return guarded(c, "fmi2GetString", [&](Instance& i) { return no_variables_of_type(i, nvr, "String"); });
}
COFLUME_FMI2_EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference[], std::size_t nvr,
                                              const fmi2Integer[]) {
  return guarded(c, "fmi2SetInteger", [&](Instance& i) { return no_variables_of_type(i, nvr, "Integer"); });
}
COFLUME_FMI2_EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference[], std::size_t nvr,
                                              const fmi2Boolean[]) {
  return guarded(c, "fmi2SetBoolean", [&](Instance& i) { return no_variables_of_type(i, nvr, "Boolean"); });
}
COFLUME_FMI2_EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference[], std::size_t nvr,
                                             const fmi2String[]) {
  return guarded(c, "fmi2SetString", [&](Instance& i) { return no_variables_of_type(i, nvr, "String"); });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* state) {
  return guarded(c, "fmi2GetFMUstate", [&](Instance& i) {
    auto bytes = i.component->get_state();
    if (*state != nullptr) {
      static_cast<SavedState*>(*state)->bytes = std::move(bytes);  // FMI 2.0 2.1.8: overwrite
    } else {
      *state = new SavedState{std::move(bytes)};
    }
    debug(i, "logEvents", [&] { return "fmi2GetFMUstate: saved in state " + state_name(i); });
    return fmi2OK;
  });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
  return guarded(c, "fmi2SetFMUstate", [&](Instance& i) {
    if (state == nullptr) throw std::invalid_argument("null FMU state");
    i.component->set_state(static_cast<SavedState*>(state)->bytes);
    debug(i, "logEvents", [&] { return "fmi2SetFMUstate: restored, now " + state_name(i); });
    return fmi2OK;
  });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* state) {
  return guarded(c, "fmi2FreeFMUstate", [&](Instance&) {
    if (state != nullptr) {
      delete static_cast<SavedState*>(*state);
      *state = nullptr;
    }
    return fmi2OK;
  });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, std::size_t* size) {
  return guarded(c, "fmi2SerializedFMUstateSize", [&](Instance&) {
    if (state == nullptr) throw std::invalid_argument("null FMU state");
    *size = static_cast<SavedState*>(state)->bytes.size();
    return fmi2OK;
  });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte serialized[],
                                                     std::size_t size) {
  return guarded(c, "fmi2SerializeFMUstate", [&](Instance&) {
    if (state == nullptr) throw std::invalid_argument("null FMU state");
    const auto& bytes = static_cast<SavedState*>(state)->bytes;
    if (size < bytes.size()) throw std::invalid_argument("buffer smaller than fmi2SerializedFMUstateSize");
    std::memcpy(serialized, bytes.data(), bytes.size());
    return fmi2OK;
  });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serialized[], std::size_t size,
                                                       fmi2FMUstate* state) {
  return guarded(c, "fmi2DeSerializeFMUstate", [&](Instance&) {
    const auto* begin = reinterpret_cast<const std::uint8_t*>(serialized);
    *state = new SavedState{std::vector<std::uint8_t>(begin, begin + size)};
    return fmi2OK;
  });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], std::size_t,
                                                            const fmi2ValueReference[], std::size_t, const fmi2Real[],
                                                            fmi2Real[]) {
  return guarded(c, "fmi2GetDirectionalDerivative", [](Instance& i) {
    log(&i, fmi2Error, "logStatusError", "directional derivatives are not provided");
    return fmi2Error;
  });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], std::size_t,
                                                           const fmi2Integer[], const fmi2Real[]) {
  return guarded(c, "fmi2SetRealInputDerivatives", [](Instance& i) {
    log(&i, fmi2Error, "logStatusError", "input derivatives are not used (canInterpolateInputs = false)");
    return fmi2Error;
  });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], std::size_t,
                                                            const fmi2Integer[], fmi2Real[]) {
  return guarded(c, "fmi2GetRealOutputDerivatives", [](Instance& i) {
    log(&i, fmi2Error, "logStatusError", "output derivatives are not provided (maxOutputDerivativeOrder = 0)");
    return fmi2Error;
  });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real current_communication_point,
                                          fmi2Real communication_step_size, fmi2Boolean) {
  return guarded(c, "fmi2DoStep", [&](Instance& i) {
    i.component->do_step(coflume::cosim::to_time_point(current_communication_point),
                         coflume::cosim::to_duration(communication_step_size));
    debug(i, "logFmiCalls", [&] {
      return fmt::format("fmi2DoStep(t = {} s, h = {} s)", current_communication_point, communication_step_size);
    });
    return fmi2OK;
  });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2CancelStep(fmi2Component c) {
  return guarded(c, "fmi2CancelStep", [](Instance& i) {
    log(&i, fmi2Error, "logStatusError", "steps are synchronous; there is nothing to cancel");
    return fmi2Error;
  });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*) {
  return guarded(c, "fmi2GetStatus", [](Instance&) { return fmi2Discard; });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Real* value) {
  return guarded(c, "fmi2GetRealStatus", [&](Instance& i) {
    if (kind != fmi2LastSuccessfulTime) return fmi2Discard;
    *value = coflume::cosim::to_seconds(i.component->time());
    return fmi2OK;
  });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) {
  return guarded(c, "fmi2GetIntegerStatus", [](Instance&) { return fmi2Discard; });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Boolean* value) {
  return guarded(c, "fmi2GetBooleanStatus", [&](Instance& i) {
    if (kind != fmi2Terminated) return fmi2Discard;
    *value = i.component->state() == Component::State::terminated ? coflume::fmu::fmi2_true : coflume::fmu::fmi2_false;
    return fmi2OK;
  });
}

COFLUME_FMI2_EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) {
  return guarded(c, "fmi2GetStringStatus", [](Instance&) { return fmi2Discard; });
}
