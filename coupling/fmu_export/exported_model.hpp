#pragma once
// The one model an FMU shared library exports. Each FMU target compiles fmi2_export.cpp (the FMI 2.0
// functions), model_description_main.cpp (the build-time generator of modelDescription.xml) and one
// source that defines exported_model() for its Component, so the library and the XML are built from
// the same ComponentDescription.

#include "coupling/cosim/component.hpp"
#include "coupling/fmu/model_description.hpp"

#include <functional>
#include <memory>
#include <string>

namespace coflume::fmu_export {

struct ExportedModel {
  std::string model_identifier;  // = the shared library's base name and <CoSimulation modelIdentifier>
  std::function<std::unique_ptr<cosim::Component>()> make;  // a fresh component in state instantiated
  fmu::DefaultExperiment default_experiment;                // written to modelDescription.xml
};

const ExportedModel& exported_model();

}  // namespace coflume::fmu_export
