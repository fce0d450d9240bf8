#pragma once
// JONSWAP spectrum (Hasselmann et al. 1973) in the form of Goda (1988):
//   S(f) ~ f^-5 exp(-1.25 (f_p/f)^4) gamma^exp(-(f/f_p - 1)^2 / (2 sigma^2)), sigma 0.07 / 0.09
// below / above f_p; gamma = 1 is Pierson-Moskowitz. The component amplitudes a_j = sqrt(2 S(f_j) df)
// at the centres of count equal bins in [f_min, f_max] are scaled so that 4 sqrt(sum a_j^2 / 2) = H_m0.
#include <functional>
#include <vector>

namespace coflume::wavemaker {

double jonswap_shape(double f_hz, double peak_period_s, double gamma);
std::vector<double> jonswap_component_amplitudes_m(double significant_height_m, double peak_period_s, double gamma,
                                                   double min_frequency_hz, double max_frequency_hz, int count);

// The spectrum-weighted bulk reflection of an absorber with |R(f)| against a JONSWAP sea of peak
// period T_p and enhancement gamma, over the band [lo f_p, hi f_p]:
//   K_r = sqrt( int |R(f)|^2 S(f) df / int S(f) df ),
// the ratio of the reflected to the incident H_m0 (m0 = int S df) for a linear absorber. Midpoint
// rule on `bins` equal bins (the default 2000 resolves the peak of gamma <= 10 to 1e-6).
struct SpectralBand {
  double lo_over_fp = 0.5, hi_over_fp = 3.0;
  int bins = 2000;
};
double spectrum_weighted_reflection(const std::function<double(double f_hz)>& reflection_magnitude,
                                    double peak_period_s, double gamma, const SpectralBand& band = {});

}  // namespace coflume::wavemaker
