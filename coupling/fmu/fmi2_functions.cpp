#include "coupling/fmu/fmi2_functions.hpp"

namespace coflume::fmu {

Fmi2Functions resolve_all(const SharedLibrary& library) {
  Fmi2Functions f{};
  f.get_types_platform = library.function<fmi2GetTypesPlatformTYPE>("fmi2GetTypesPlatform");
  f.get_version = library.function<fmi2GetVersionTYPE>("fmi2GetVersion");
  f.set_debug_logging = library.function<fmi2SetDebugLoggingTYPE>("fmi2SetDebugLogging");
  f.instantiate = library.function<fmi2InstantiateTYPE>("fmi2Instantiate");
  f.free_instance = library.function<fmi2FreeInstanceTYPE>("fmi2FreeInstance");
  f.setup_experiment = library.function<fmi2SetupExperimentTYPE>("fmi2SetupExperiment");
  f.enter_initialization_mode = library.function<fmi2EnterInitializationModeTYPE>("fmi2EnterInitializationMode");
  f.exit_initialization_mode = library.function<fmi2ExitInitializationModeTYPE>("fmi2ExitInitializationMode");
  f.terminate = library.function<fmi2TerminateTYPE>("fmi2Terminate");
  f.reset = library.function<fmi2ResetTYPE>("fmi2Reset");
  f.get_real = library.function<fmi2GetRealTYPE>("fmi2GetReal");
  f.get_integer = library.function<fmi2GetIntegerTYPE>("fmi2GetInteger");
  f.get_boolean = library.function<fmi2GetBooleanTYPE>("fmi2GetBoolean");
  f.get_string = library.function<fmi2GetStringTYPE>("fmi2GetString");
  f.set_real = library.function<fmi2SetRealTYPE>("fmi2SetReal");
  f.set_integer = library.function<fmi2SetIntegerTYPE>("fmi2SetInteger");
  f.set_boolean = library.function<fmi2SetBooleanTYPE>("fmi2SetBoolean");
  f.set_string = library.function<fmi2SetStringTYPE>("fmi2SetString");
  f.get_fmu_state = library.function<fmi2GetFMUstateTYPE>("fmi2GetFMUstate");
  f.set_fmu_state = library.function<fmi2SetFMUstateTYPE>("fmi2SetFMUstate");
  f.free_fmu_state = library.function<fmi2FreeFMUstateTYPE>("fmi2FreeFMUstate");
  f.serialized_fmu_state_size = library.function<fmi2SerializedFMUstateSizeTYPE>("fmi2SerializedFMUstateSize");
  f.serialize_fmu_state = library.function<fmi2SerializeFMUstateTYPE>("fmi2SerializeFMUstate");
  f.deserialize_fmu_state = library.function<fmi2DeSerializeFMUstateTYPE>("fmi2DeSerializeFMUstate");
  f.get_directional_derivative = library.function<fmi2GetDirectionalDerivativeTYPE>("fmi2GetDirectionalDerivative");
  f.set_real_input_derivatives = library.function<fmi2SetRealInputDerivativesTYPE>("fmi2SetRealInputDerivatives");
  f.get_real_output_derivatives = library.function<fmi2GetRealOutputDerivativesTYPE>("fmi2GetRealOutputDerivatives");
  f.do_step = library.function<fmi2DoStepTYPE>("fmi2DoStep");
  f.cancel_step = library.function<fmi2CancelStepTYPE>("fmi2CancelStep");
  f.get_status = library.function<fmi2GetStatusTYPE>("fmi2GetStatus");
  f.get_real_status = library.function<fmi2GetRealStatusTYPE>("fmi2GetRealStatus");
  f.get_integer_status = library.function<fmi2GetIntegerStatusTYPE>("fmi2GetIntegerStatus");
  f.get_boolean_status = library.function<fmi2GetBooleanStatusTYPE>("fmi2GetBooleanStatus");
  f.get_string_status = library.function<fmi2GetStringStatusTYPE>("fmi2GetStringStatus");
  return f;
}

}  // namespace coflume::fmu
