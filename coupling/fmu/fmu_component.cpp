#include "coupling/fmu/fmu_component.hpp"

#include "coupling/fmu/fmi2_api.hpp"
#include "coupling/fmu/fmi2_functions.hpp"
#include "coupling/fmu/shared_library.hpp"

#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <fmt/format.h>

namespace coflume::fmu {

namespace {

constexpr const char* status_name(int status) {
  constexpr const char* names[] = {"fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"};
  return status >= 0 && status <= fmi2Pending ? names[status] : "unknown status";
}

}  // namespace

struct FmuComponent::Loaded {
  std::unique_ptr<UnpackedFmu> unpacked;
  ModelDescription model;
  std::unique_ptr<SharedLibrary> library;
  Fmi2Functions fmi2{};
  fmi2CallbackFunctions callbacks{};  // must outlive the instance (the FMU may keep the pointer)
  fmi2Component instance = nullptr;
  std::string instance_name;
  std::vector<std::string> log;
};

namespace {
extern "C" void record_fmu_log(fmi2ComponentEnvironment environment, fmi2String, fmi2Status status,
                               fmi2String category, fmi2String message, ...) {
  auto* loaded = static_cast<FmuComponent::Loaded*>(environment);
  char text[2048];
  va_list arguments;
  va_start(arguments, message);
  std::vsnprintf(text, sizeof text, message ? message : "", arguments);
  va_end(arguments);
  loaded->log.push_back(fmt::format("[{}] {}: {}", status_name(status), category ? category : "", text));
}
}  // namespace

std::unique_ptr<FmuComponent> FmuComponent::load(const std::filesystem::path& fmu, FmuLoadOptions options) {
  auto loaded = std::make_unique<Loaded>();
  loaded->unpacked = std::make_unique<UnpackedFmu>(fmu);
  const auto& directory = loaded->unpacked->directory();
  const auto xml = directory / "modelDescription.xml";
  if (!std::filesystem::exists(xml)) {
    throw FmuLoadError(fmt::format("FMU '{}' has no modelDescription.xml", fmu.string()));
  }
  loaded->model = read_model_description(xml);
  // Name errors after the archive, not the temporary directory.
  const auto binary = directory / "binaries" / "linux64" / (loaded->model.model_identifier + ".so");
  if (!std::filesystem::exists(binary)) {
    throw FmuLoadError(fmt::format("FMU '{}' has no binaries/linux64/{}.so", fmu.string(),
                                   loaded->model.model_identifier));
  }
  try {
    loaded->library = std::make_unique<SharedLibrary>(binary);
    loaded->fmi2 = resolve_all(*loaded->library);
  } catch (const FmuLoadError& e) {
    throw FmuLoadError(fmt::format("FMU '{}': {}", fmu.string(), e.what()));
  }
  const std::string version = loaded->fmi2.get_version();
  if (version != fmi2_version) {
    throw FmuLoadError(fmt::format("FMU '{}': fmi2GetVersion returns '{}', expected '2.0'", fmu.string(), version));
  }
  loaded->callbacks = {record_fmu_log, std::calloc, std::free, nullptr, loaded.get()};
  loaded->instance_name = options.instance_name;
  const std::string resources = "file://" + (directory / "resources").string();
  loaded->instance = loaded->fmi2.instantiate(loaded->instance_name.c_str(), fmi2CoSimulation,
                                              loaded->model.guid.c_str(), resources.c_str(), &loaded->callbacks,
                                              fmi2_false, options.logging_on ? fmi2_true : fmi2_false);
  if (loaded->instance == nullptr) {
    std::string log;
    for (const auto& line : loaded->log) log += "\n  " + line;
    throw FmuLoadError(fmt::format("FMU '{}': fmi2Instantiate failed{}", fmu.string(), log));
  }
  return std::unique_ptr<FmuComponent>(new FmuComponent(std::move(loaded)));
}

FmuComponent::FmuComponent(std::unique_ptr<Loaded> loaded)
    : Component(loaded->model.variables), loaded_(std::move(loaded)) {}

FmuComponent::~FmuComponent() {
  if (loaded_ && loaded_->instance != nullptr) loaded_->fmi2.free_instance(loaded_->instance);
}

const ModelDescription& FmuComponent::model_description() const { return loaded_->model; }
const std::vector<std::string>& FmuComponent::log() const { return loaded_->log; }

void FmuComponent::check(int status, const char* function) const {
  if (status == fmi2OK || status == fmi2Warning) return;
  std::string log;
  const std::size_t shown = 5;
  const auto& lines = loaded_->log;
  for (std::size_t i = lines.size() > shown ? lines.size() - shown : 0; i < lines.size(); ++i) log += "\n  " + lines[i];
  throw cosim::ComponentError(
      fmt::format("FMU '{}': {} returned {}{}", loaded_->model.model_name, function, status_name(status), log));
}

void FmuComponent::do_setup_experiment(cosim::TimePoint start, std::optional<cosim::TimePoint> stop) {
  check(loaded_->fmi2.setup_experiment(loaded_->instance, fmi2_false, 0.0, cosim::to_seconds(start),
                                       stop ? fmi2_true : fmi2_false, stop ? cosim::to_seconds(*stop) : 0.0),
        "fmi2SetupExperiment");
}

void FmuComponent::do_enter_initialisation() {
  check(loaded_->fmi2.enter_initialization_mode(loaded_->instance), "fmi2EnterInitializationMode");
}

void FmuComponent::do_exit_initialisation() {
  check(loaded_->fmi2.exit_initialization_mode(loaded_->instance), "fmi2ExitInitializationMode");
}

void FmuComponent::do_do_step(cosim::TimePoint t, cosim::Duration h) {
  check(loaded_->fmi2.do_step(loaded_->instance, cosim::to_seconds(t), cosim::to_seconds(h), fmi2_false),
        "fmi2DoStep");
}

void FmuComponent::do_terminate() { check(loaded_->fmi2.terminate(loaded_->instance), "fmi2Terminate"); }

void FmuComponent::do_get_real(std::span<const cosim::ValueReference> references, std::span<double> values) const {
  check(loaded_->fmi2.get_real(loaded_->instance, references.data(), references.size(), values.data()),
        "fmi2GetReal");
}

void FmuComponent::do_set_real(std::span<const cosim::ValueReference> references, std::span<const double> values) {
  check(loaded_->fmi2.set_real(loaded_->instance, references.data(), references.size(), values.data()),
        "fmi2SetReal");
}

std::vector<std::uint8_t> FmuComponent::do_get_state() const {
  if (!loaded_->model.can_get_and_set_fmu_state || !loaded_->model.can_serialize_fmu_state) {
    throw cosim::ComponentError(fmt::format("FMU '{}' does not declare canGetAndSetFMUstate and "
                                            "canSerializeFMUstate; its state cannot be saved",
                                            loaded_->model.model_name));
  }
  fmi2FMUstate state = nullptr;
  check(loaded_->fmi2.get_fmu_state(loaded_->instance, &state), "fmi2GetFMUstate");
  std::size_t size = 0;
  std::vector<std::uint8_t> bytes;
  int status = loaded_->fmi2.serialized_fmu_state_size(loaded_->instance, state, &size);
  if (status <= fmi2Warning) {
    bytes.resize(size);
    status = loaded_->fmi2.serialize_fmu_state(loaded_->instance, state, reinterpret_cast<fmi2Byte*>(bytes.data()),
                                               size);
  }
  loaded_->fmi2.free_fmu_state(loaded_->instance, &state);
  check(status, "fmi2SerializeFMUstate");
  return bytes;
}

void FmuComponent::do_set_state(std::span<const std::uint8_t> bytes) {
  if (!loaded_->model.can_get_and_set_fmu_state || !loaded_->model.can_serialize_fmu_state) {
    throw cosim::ComponentError(fmt::format("FMU '{}' cannot restore a state", loaded_->model.model_name));
  }
  fmi2FMUstate state = nullptr;
  const int status = loaded_->fmi2.deserialize_fmu_state(
      loaded_->instance, reinterpret_cast<const fmi2Byte*>(bytes.data()), bytes.size(), &state);
  if (status > fmi2Warning) {
    // Nothing changed in the instance: the blob does not fit this FMU.
    throw std::invalid_argument(fmt::format("FMU '{}': fmi2DeSerializeFMUstate rejected the state ({})",
                                            loaded_->model.model_name, status_name(status)));
  }
  const int set_status = loaded_->fmi2.set_fmu_state(loaded_->instance, state);
  loaded_->fmi2.free_fmu_state(loaded_->instance, &state);
  check(set_status, "fmi2SetFMUstate");
}

}  // namespace coflume::fmu
