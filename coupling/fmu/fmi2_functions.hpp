#pragma once
// The table of FMI 2.0 functions an importer calls, resolved from an FMU's shared library.

#include "coupling/fmu/fmi2_api.hpp"
#include "coupling/fmu/shared_library.hpp"

namespace coflume::fmu {

// Every function FMI 2.0 requires a co-simulation FMU to export (sections 2.1 and 4.2).
struct Fmi2Functions {
  fmi2GetTypesPlatformTYPE* get_types_platform;
  fmi2GetVersionTYPE* get_version;
  fmi2SetDebugLoggingTYPE* set_debug_logging;
  fmi2InstantiateTYPE* instantiate;
  fmi2FreeInstanceTYPE* free_instance;
  fmi2SetupExperimentTYPE* setup_experiment;
  fmi2EnterInitializationModeTYPE* enter_initialization_mode;
  fmi2ExitInitializationModeTYPE* exit_initialization_mode;
  fmi2TerminateTYPE* terminate;
  fmi2ResetTYPE* reset;
  fmi2GetRealTYPE* get_real;
  fmi2GetIntegerTYPE* get_integer;
  fmi2GetBooleanTYPE* get_boolean;
  fmi2GetStringTYPE* get_string;
  fmi2SetRealTYPE* set_real;
  fmi2SetIntegerTYPE* set_integer;
  fmi2SetBooleanTYPE* set_boolean;
  fmi2SetStringTYPE* set_string;
  fmi2GetFMUstateTYPE* get_fmu_state;
  fmi2SetFMUstateTYPE* set_fmu_state;
  fmi2FreeFMUstateTYPE* free_fmu_state;
  fmi2SerializedFMUstateSizeTYPE* serialized_fmu_state_size;
  fmi2SerializeFMUstateTYPE* serialize_fmu_state;
  fmi2DeSerializeFMUstateTYPE* deserialize_fmu_state;
  fmi2GetDirectionalDerivativeTYPE* get_directional_derivative;
  fmi2SetRealInputDerivativesTYPE* set_real_input_derivatives;
  fmi2GetRealOutputDerivativesTYPE* get_real_output_derivatives;
  fmi2DoStepTYPE* do_step;
  fmi2CancelStepTYPE* cancel_step;
  fmi2GetStatusTYPE* get_status;
  fmi2GetRealStatusTYPE* get_real_status;
  fmi2GetIntegerStatusTYPE* get_integer_status;
  fmi2GetBooleanStatusTYPE* get_boolean_status;
  fmi2GetStringStatusTYPE* get_string_status;
};

// Resolves every function of Fmi2Functions; throws FmuLoadError naming the first one missing.
Fmi2Functions resolve_all(const SharedLibrary& library);

}  // namespace coflume::fmu
