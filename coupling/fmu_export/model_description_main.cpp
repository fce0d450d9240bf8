// Build-time tool: writes the modelDescription.xml of the model this FMU target exports.
// Usage: <tool> OUTPUT_XML VERSION
#include "coupling/fmu/description_guid.hpp"
#include "coupling/fmu/model_description.hpp"
#include "coupling/fmu_export/exported_model.hpp"

#include <exception>
#include <fstream>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: " << argv[0] << " OUTPUT_XML VERSION\n";
    return 2;
  }
  try {
    const auto& model = coflume::fmu_export::exported_model();
    const auto component = model.make();
    const auto& description = component->description();
    const coflume::fmu::ExportInfo info{model.model_identifier, coflume::fmu::description_guid(description), argv[2],
                                        model.default_experiment};
    std::ofstream out(argv[1], std::ios::binary);
    out << coflume::fmu::write_model_description(description, info);
    if (!out) throw std::runtime_error(std::string("cannot write ") + argv[1]);
  } catch (const std::exception& e) {
    std::cerr << argv[0] << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
