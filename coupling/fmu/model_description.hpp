#pragma once
// modelDescription.xml of an FMI 2.0 co-simulation FMU (FMI 2.0 standard, section 2.2): what the
// importer needs, parsed with tinyxml2, and the writer used by the FMU export to generate it.

#include "coupling/cosim/component.hpp"

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace coflume::fmu {

// A modelDescription.xml that is not well-formed or not a usable FMI 2.0 co-simulation description.
// The message names the file and what is wrong (element, attribute, expected value).
class ModelDescriptionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// <DefaultExperiment>: what an importer uses when the user gives nothing (FMI 2.0 section 2.2.5).
struct DefaultExperiment {
  double start_time_s = 0.0;
  double stop_time_s = 0.0;
  std::optional<double> tolerance;  // the model's relative solver tolerance, if it has one
  double step_size_s = 0.0;         // the suggested communication step
};

// The FMU's log categories (<LogCategories>, FMI 2.0 section 2.2.4), in the order declared; the export
// writes them and fmi2SetDebugLogging accepts exactly these names.
struct LogCategory {
  const char* name;
  const char* description;
};
inline constexpr LogCategory log_categories[] = {
    {"logEvents", "life-cycle changes (initialisation, terminate, reset) and FMU state saves and restores"},
    {"logFmiCalls", "every FMI function call with its arguments"},
    {"logStatusError", "errors: the call returned fmi2Error (sent whether debug logging is on or not)"},
    {"logStatusFatal", "fatal errors: the call returned fmi2Fatal (sent whether debug logging is on or not)"},
    {"logAll", "all of the above"},
};

struct ModelDescription {
  std::string fmi_version;       // must be "2.0"
  std::string model_name;
  std::string guid;
  std::string version;           // fmiModelDescription's optional version attribute ("" if absent)
  std::optional<DefaultExperiment> default_experiment;  // absent if the element is
  std::vector<std::string> log_categories;              // LogCategories/Category names
  std::string model_identifier;  // <CoSimulation modelIdentifier=...>: binaries/linux64/<id>.so
  bool can_get_and_set_fmu_state = false;
  bool can_serialize_fmu_state = false;
  bool can_handle_variable_step = false;
  // The exchanged variables: ScalarVariables of type Real with causality parameter, input or output
  // (others, e.g. local or Integer variables, are not exchanged and not listed). A Real without a
  // unit attribute gets "1" (dimensionless).
  cosim::ComponentDescription variables;
  std::vector<std::size_t> output_indices;  // ModelStructure/Outputs, 1-based ScalarVariable indices
  std::size_t scalar_variable_count = 0;    // all ScalarVariables (for checking the indices)
  std::vector<std::string> unit_definitions;  // UnitDefinitions/Unit names
};

// Throws ModelDescriptionError: not well-formed XML, root not fmiModelDescription, fmiVersion not
// "2.0", no CoSimulation element or modelIdentifier, a ScalarVariable without name/valueReference
// or with an unparsable one, duplicate names or value references, an output missing from
// ModelStructure/Outputs.
ModelDescription parse_model_description(const std::string& xml, const std::string& source_name);
ModelDescription read_model_description(const std::filesystem::path& path);

// Everything the FMU export declares beyond the component's variables.
struct ExportInfo {
  std::string model_identifier;  // the shared library's base name
  std::string guid;
  std::string version;           // the model's version: CoFlume's, e.g. "0.1.0"
  DefaultExperiment default_experiment;
};

// A complete FMI 2.0 co-simulation modelDescription.xml for `description` (parameters: fixed,
// initial exact, start; inputs: continuous, start; outputs: continuous, initial calculated, listed
// in ModelStructure Outputs and InitialUnknowns); every unit declared in UnitDefinitions;
// canGetAndSetFMUstate and canSerializeFMUstate true; version, generationTool "CoFlume <version>",
// DefaultExperiment and the LogCategories of log_categories.
std::string write_model_description(const cosim::ComponentDescription& description, const ExportInfo& info);

}  // namespace coflume::fmu
