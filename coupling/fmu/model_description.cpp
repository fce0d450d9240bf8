#include "coupling/fmu/model_description.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <set>
#include <sstream>
#include <tinyxml2.h>

namespace coflume::fmu {

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw ModelDescriptionError(fmt::format("{}: {}", source, what));
}

bool bool_attribute(const tinyxml2::XMLElement* e, const char* name) {
  const char* value = e->Attribute(name);
  return value != nullptr && std::strcmp(value, "true") == 0;
}

std::optional<cosim::Causality> exchanged_causality(const char* causality) {
  // FMI 2.0 default causality is "local".
  const std::string c = causality == nullptr ? "local" : causality;
  if (c == "parameter") return cosim::Causality::parameter;
  if (c == "input") return cosim::Causality::input;
  if (c == "output") return cosim::Causality::output;
  return std::nullopt;
}

// An xs:unsignedInt attribute (valueReference, index): decimal digits only. tinyxml2's
// QueryUnsignedAttribute reads with sscanf("%u"), which takes "-1" as 4294967295 and "7abc" as 7.
std::optional<unsigned> unsigned_attribute(const tinyxml2::XMLElement* e, const char* name) {
  const char* text = e->Attribute(name);
  if (text == nullptr || *text < '0' || *text > '9') return std::nullopt;
  const char* end = text + std::strlen(text);
  unsigned value = 0;
  const auto [last, error] = std::from_chars(text, end, value);
  if (error != std::errc() || last != end) return std::nullopt;
  return value;
}

// A real attribute: absent gives nullopt; present, it must be a whole finite number (DoubleAttribute
// would turn "abc" into the default silently). `where` names the element in the message.
std::optional<double> real_attribute(const tinyxml2::XMLElement* e, const char* name, const std::string& source,
                                     const std::string& where) {
  const char* text = e->Attribute(name);
  if (text == nullptr) return std::nullopt;
  const char* end = text + std::strlen(text);
  double value = 0.0;
  const auto [last, error] = std::from_chars(text, end, value);
  if (error != std::errc() || last != end || !std::isfinite(value)) {
    fail(source, fmt::format("{} has {}=\"{}\", expected a finite number", where, name, text));
  }
  return value;
}

// The start attribute of a Real: absent gives 0.
double start_attribute(const tinyxml2::XMLElement* real, const std::string& source, const char* variable) {
  return real_attribute(real, "start", source, fmt::format("ScalarVariable '{}'", variable)).value_or(0.0);
}

}  // namespace

ModelDescription parse_model_description(const std::string& xml, const std::string& source) {
  tinyxml2::XMLDocument document;
  if (document.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    fail(source, fmt::format("not well-formed XML: {} (line {})", document.ErrorStr(), document.ErrorLineNum()));
  }
  const auto* root = document.RootElement();
  if (root == nullptr || std::strcmp(root->Name(), "fmiModelDescription") != 0) {
    fail(source, "the root element must be <fmiModelDescription>");
  }
  ModelDescription md;
  md.fmi_version = root->Attribute("fmiVersion") ? root->Attribute("fmiVersion") : "";
  if (md.fmi_version != "2.0") {
    fail(source, fmt::format("fmiVersion is '{}', expected '2.0' (only FMI 2.0 is supported)", md.fmi_version));
  }
  md.model_name = root->Attribute("modelName") ? root->Attribute("modelName") : "";
  md.guid = root->Attribute("guid") ? root->Attribute("guid") : "";
  if (md.model_name.empty()) fail(source, "<fmiModelDescription> has no modelName");
  if (md.guid.empty()) fail(source, "<fmiModelDescription> has no guid");
  md.version = root->Attribute("version") ? root->Attribute("version") : "";

  const auto* cs = root->FirstChildElement("CoSimulation");
  if (cs == nullptr) fail(source, "no <CoSimulation> element: not a co-simulation FMU");
  md.model_identifier = cs->Attribute("modelIdentifier") ? cs->Attribute("modelIdentifier") : "";
  if (md.model_identifier.empty()) fail(source, "<CoSimulation> has no modelIdentifier");
  md.can_get_and_set_fmu_state = bool_attribute(cs, "canGetAndSetFMUstate");
  md.can_serialize_fmu_state = bool_attribute(cs, "canSerializeFMUstate");
  md.can_handle_variable_step = bool_attribute(cs, "canHandleVariableCommunicationStepSize");

  if (const auto* units = root->FirstChildElement("UnitDefinitions")) {
    for (auto* u = units->FirstChildElement("Unit"); u != nullptr; u = u->NextSiblingElement("Unit")) {
      if (u->Attribute("name")) md.unit_definitions.emplace_back(u->Attribute("name"));
    }
  }

  if (const auto* categories = root->FirstChildElement("LogCategories")) {
    for (auto* c = categories->FirstChildElement("Category"); c != nullptr; c = c->NextSiblingElement("Category")) {
      if (c->Attribute("name")) md.log_categories.emplace_back(c->Attribute("name"));
    }
  }
  if (const auto* experiment = root->FirstChildElement("DefaultExperiment")) {
    // FMI 2.0 gives no defaults for absent attributes; 0 here means "not given".
    DefaultExperiment d;
    d.start_time_s = real_attribute(experiment, "startTime", source, "<DefaultExperiment>").value_or(0.0);
    d.stop_time_s = real_attribute(experiment, "stopTime", source, "<DefaultExperiment>").value_or(0.0);
    d.tolerance = real_attribute(experiment, "tolerance", source, "<DefaultExperiment>");
    d.step_size_s = real_attribute(experiment, "stepSize", source, "<DefaultExperiment>").value_or(0.0);
    md.default_experiment = d;
  }

  md.variables.model_name = md.model_name;
  md.variables.description = root->Attribute("description") ? root->Attribute("description") : "";
  const auto* variables = root->FirstChildElement("ModelVariables");
  if (variables == nullptr) fail(source, "no <ModelVariables> element");
  std::vector<bool> is_exchanged_output;  // per ScalarVariable: an output?
  for (auto* sv = variables->FirstChildElement("ScalarVariable"); sv != nullptr;
       sv = sv->NextSiblingElement("ScalarVariable")) {
    ++md.scalar_variable_count;
    const char* name = sv->Attribute("name");
    if (name == nullptr || *name == '\0') {
      fail(source, fmt::format("ScalarVariable {} has no name", md.scalar_variable_count));
    }
    const auto reference = unsigned_attribute(sv, "valueReference");
    if (!reference) {
      fail(source, fmt::format("ScalarVariable '{}' has no valid valueReference (expected an unsigned integer)", name));
    }
    const auto causality = exchanged_causality(sv->Attribute("causality"));
    const auto* real = sv->FirstChildElement("Real");
    is_exchanged_output.push_back(causality == cosim::Causality::output);  // any type must be listed
    if (!causality || real == nullptr) continue;
    cosim::VariableDescription v;
    v.name = name;
    v.reference = *reference;
    v.causality = *causality;
    v.unit = real->Attribute("unit") ? real->Attribute("unit") : "1";
    v.start = start_attribute(real, source, name);
    v.description = sv->Attribute("description") ? sv->Attribute("description") : "";
    md.variables.variables.push_back(std::move(v));
  }
  try {
    cosim::validate(md.variables);
  } catch (const std::invalid_argument& e) {
    fail(source, e.what());
  }

  const auto* structure = root->FirstChildElement("ModelStructure");
  if (const auto* outputs = structure ? structure->FirstChildElement("Outputs") : nullptr) {
    for (auto* u = outputs->FirstChildElement("Unknown"); u != nullptr; u = u->NextSiblingElement("Unknown")) {
      const auto index = unsigned_attribute(u, "index");
      if (!index || *index < 1 || *index > md.scalar_variable_count) {
        fail(source, "ModelStructure/Outputs has an Unknown without a valid index");
      }
      md.output_indices.push_back(*index);
    }
  }
  for (std::size_t i = 0; i < is_exchanged_output.size(); ++i) {
    if (is_exchanged_output[i] &&
        std::find(md.output_indices.begin(), md.output_indices.end(), i + 1) == md.output_indices.end()) {
      fail(source, fmt::format("output ScalarVariable {} is not listed in ModelStructure/Outputs", i + 1));
    }
  }
  return md;
}

ModelDescription read_model_description(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelDescriptionError(fmt::format("{}: cannot open", path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_model_description(text.str(), path.string());
}

std::string write_model_description(const cosim::ComponentDescription& description, const ExportInfo& info) {
  cosim::validate(description);
  tinyxml2::XMLDocument document;
  document.InsertEndChild(document.NewDeclaration(R"(xml version="1.0" encoding="UTF-8")"));
  auto* root = document.NewElement("fmiModelDescription");
  document.InsertEndChild(root);
  root->SetAttribute("fmiVersion", "2.0");
  root->SetAttribute("modelName", description.model_name.c_str());
  root->SetAttribute("guid", info.guid.c_str());
  root->SetAttribute("description", description.description.c_str());
  root->SetAttribute("version", info.version.c_str());
  root->SetAttribute("generationTool", ("CoFlume " + info.version).c_str());
  root->SetAttribute("variableNamingConvention", "flat");
  root->SetAttribute("numberOfEventIndicators", 0);

  auto* cs = root->InsertNewChildElement("CoSimulation");
  cs->SetAttribute("modelIdentifier", info.model_identifier.c_str());
  cs->SetAttribute("needsExecutionTool", "false");
  cs->SetAttribute("canHandleVariableCommunicationStepSize", "true");
  cs->SetAttribute("canInterpolateInputs", "false");
  cs->SetAttribute("canRunAsynchronuously", "false");  // the standard's spelling
  cs->SetAttribute("canBeInstantiatedOnlyOncePerProcess", "false");
  cs->SetAttribute("canNotUseMemoryManagementFunctions", "true");
  cs->SetAttribute("canGetAndSetFMUstate", "true");
  cs->SetAttribute("canSerializeFMUstate", "true");
  cs->SetAttribute("providesDirectionalDerivative", "false");

  std::set<std::string> units;
  for (const auto& v : description.variables) units.insert(v.unit);
  auto* unit_definitions = root->InsertNewChildElement("UnitDefinitions");
  for (const auto& u : units) unit_definitions->InsertNewChildElement("Unit")->SetAttribute("name", u.c_str());

  auto* categories = root->InsertNewChildElement("LogCategories");
  for (const auto& category : log_categories) {
    auto* element = categories->InsertNewChildElement("Category");
    element->SetAttribute("name", category.name);
    element->SetAttribute("description", category.description);
  }

  const auto& experiment = info.default_experiment;
  auto* default_experiment = root->InsertNewChildElement("DefaultExperiment");
  default_experiment->SetAttribute("startTime", fmt::format("{}", experiment.start_time_s).c_str());
  default_experiment->SetAttribute("stopTime", fmt::format("{}", experiment.stop_time_s).c_str());
  if (experiment.tolerance) default_experiment->SetAttribute("tolerance", fmt::format("{}", *experiment.tolerance).c_str());
  default_experiment->SetAttribute("stepSize", fmt::format("{}", experiment.step_size_s).c_str());

  auto* variables = root->InsertNewChildElement("ModelVariables");
  std::vector<std::size_t> outputs;
  for (std::size_t i = 0; i < description.variables.size(); ++i) {
    const auto& v = description.variables[i];
    auto* sv = variables->InsertNewChildElement("ScalarVariable");
    sv->SetAttribute("name", v.name.c_str());
    sv->SetAttribute("valueReference", v.reference);
    if (!v.description.empty()) sv->SetAttribute("description", v.description.c_str());
    sv->SetAttribute("causality", std::string(cosim::to_string(v.causality)).c_str());
    auto* real = sv->InsertNewChildElement("Real");
    real->SetAttribute("unit", v.unit.c_str());
    // Start values with the shortest round-trip form, so the importer reads the identical double.
    const std::string start = fmt::format("{}", v.start);
    switch (v.causality) {
      case cosim::Causality::parameter:
        sv->SetAttribute("variability", "fixed");
        sv->SetAttribute("initial", "exact");
        real->SetAttribute("start", start.c_str());
        break;
      case cosim::Causality::input:
        sv->SetAttribute("variability", "continuous");
        real->SetAttribute("start", start.c_str());
        break;
      case cosim::Causality::output:
        sv->SetAttribute("variability", "continuous");
        sv->SetAttribute("initial", "calculated");
        outputs.push_back(i + 1);
        break;
    }
  }
  auto* structure = root->InsertNewChildElement("ModelStructure");
  auto* output_list = structure->InsertNewChildElement("Outputs");
  for (auto index : outputs) output_list->InsertNewChildElement("Unknown")->SetAttribute("index", static_cast<unsigned>(index));
  auto* initial_unknowns = structure->InsertNewChildElement("InitialUnknowns");
  for (auto index : outputs) {
    initial_unknowns->InsertNewChildElement("Unknown")->SetAttribute("index", static_cast<unsigned>(index));
  }
  tinyxml2::XMLPrinter printer;
  document.Print(&printer);
  return printer.CStr();
}

}  // namespace coflume::fmu
