// The piston controller exported as build/coflume_piston_controller.fmu, with the configuration of
// exported_controller_configuration() (coupling/cosim/controller_component.hpp); its Real parameters
// (depth, gauge distance, gravity, ramp, period, height, phase) are FMU parameters.
#include "coupling/cosim/controller_component.hpp"
#include "coupling/fmu_export/exported_model.hpp"

namespace coflume::fmu_export {

const ExportedModel& exported_model() {
  // Default experiment: the 5 s ramp and about 34 periods of 1.6 s; CVODE's relative tolerance; a
  // communication step of T/160 = 0.01 s.
  static const ExportedModel model{
      "coflume_piston_controller",
      [] { return std::make_unique<cosim::ControllerComponent>(cosim::exported_controller_configuration()); },
      {0.0, 60.0, cosim::exported_controller_configuration().solver.relative_tolerance, 0.01}};
  return model;
}

}  // namespace coflume::fmu_export
