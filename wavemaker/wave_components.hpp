#pragma once
// A generation signal made of linear components with a raised-cosine ramp:
//   X(t) = r(t) sum_j Re[Xh_j exp(i w_j t)],  eta_target(t) = r(t) sum_j Re[Eh_j exp(i w_j t)],
//   U(t) = r'(t) X0(t) + r(t) X0'(t),  r(t) = (1 - cos(pi t / T_r)) / 2 for t < T_r, then 1.
// Used by the regular, second-order and irregular signals (generation_signal.hpp).

#include "wavemaker/generation_signal.hpp"

#include <complex>
#include <vector>

namespace coflume::wavemaker {

// Linear transfer from paddle displacement to elevation at the gauge, Xh -> Xh T:
// T = i c0 exp(-i k x_g) + E(x_g) (docs/theory.md section 1 near field with exp(+i w t)).
std::complex<double> paddle_to_gauge_transfer(double omega_rad_per_s, const GenerationSite& site,
                                              int evanescent_mode_count);

class ComponentSignal final : public GenerationSignal {
 public:
  struct Component {
    double omega_rad_per_s;
    std::complex<double> paddle;     // Xh [m]
    std::complex<double> elevation;  // Eh [m]
  };
  ComponentSignal(std::vector<Component> components, double ramp_duration_s, double nominal_stroke_m);
  PaddleTarget at(double t_s) const override;
  double nominal_stroke_m() const override { return stroke_m_; }

 private:
  std::vector<Component> components_;
  double ramp_s_;
  double stroke_m_;
};

}  // namespace coflume::wavemaker
