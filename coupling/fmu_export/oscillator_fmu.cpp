// The test oscillator (coupling/cosim/oscillator_component.hpp) exported as an FMU.
#include "coupling/cosim/oscillator_component.hpp"
#include "coupling/fmu_export/exported_model.hpp"

namespace coflume::fmu_export {

const ExportedModel& exported_model() {
  // Default experiment: 10 natural periods; fixed-step RK4, so no tolerance.
  static const ExportedModel model{"coflume_test_oscillator",
                                   [] { return std::make_unique<cosim::OscillatorComponent>(); },
                                   {0.0, 10.0, std::nullopt, 0.01}};
  return model;
}

}  // namespace coflume::fmu_export
