#pragma once
// A small reference model as a Component: a damped oscillator driven towards its input,
//   x'' = omega^2 (u - x) - 2 zeta omega x'
// integrated with the classical fourth-order Runge-Kutta method in equal substeps of at most
// `max_substep_s` per communication step. It exists to test the co-simulation machinery end to end
// (the FMU export and import, the master with a real state), not as physics of the flume.
//
// Variables (value reference, causality, unit):
//   u_m           1  input      m      target displacement
//   omega_rad_s   2  parameter  rad/s  natural angular frequency (> 0), start 2 pi
//   zeta_1        3  parameter  1      damping ratio (>= 0), start 0.1
//   max_substep_s 4  parameter  s      largest RK4 substep (> 0), start 1e-3
//   x_m          10  output     m      displacement
//   v_m_s        11  output     m/s    velocity
// A bad parameter throws ComponentError at exit_initialisation naming it.

#include "coupling/cosim/component.hpp"

#include <memory>

namespace coflume::cosim {

class OscillatorComponent final : public Component {
 public:
  OscillatorComponent();
  static ComponentDescription make_description();

 protected:
  void do_setup_experiment(TimePoint, std::optional<TimePoint>) override {}
  void do_enter_initialisation() override {}
  void do_exit_initialisation() override;
  void do_do_step(TimePoint t, Duration h) override;
  void do_terminate() override {}
  void do_get_real(std::span<const ValueReference> references, std::span<double> values) const override;
  void do_set_real(std::span<const ValueReference> references, std::span<const double> values) override;
  std::vector<std::uint8_t> do_get_state() const override;
  void do_set_state(std::span<const std::uint8_t> bytes) override;
  bool saves_state_in_every_state() const override { return true; }  // values_ is the whole state

 private:
  struct Values {
    double u_m = 0.0, omega_rad_s = 0.0, zeta_1 = 0.0, max_substep_s = 0.0, x_m = 0.0, v_m_s = 0.0;
  };
  static double Values::*member(ValueReference reference);
  Values values_;
};

}  // namespace coflume::cosim
