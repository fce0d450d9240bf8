#pragma once
// Separation of incident and reflected regular waves from gauge records (docs/theory.md section 5).
//
// Convention (docs/theory.md): complex amplitudes go with e^{+i omega t}, x runs from the paddle into the
// flume. At a gauge at x the first harmonic is eta(x, t) = Re{Z(x) e^{i omega t}} with
//   Z(x) = A_I e^{-i k x} + A_R e^{+i k x},
// A_I the incident wave (travelling to +x) and A_R the reflected one (to -x), both at x = 0.
// A record's Z is its Fourier coefficient at omega: eta ~ A cos(wt) + B sin(wt) gives Z = A - i B.
//
// Two gauges give A_I and A_R exactly (Goda & Suzuki 1976; singular when the spacing is a multiple of
// L/2, so it is refused outside 0.05 < dl/L < 0.45). Three or more gauges give the least-squares
// solution of the same model (Mansard & Funke 1980; Zelt & Skjelbreia 1992), with the residual as a
// measure of how well the record fits two linear waves.

#include <complex>
#include <span>

namespace coflume::wavemaker {

using Complex = std::complex<double>;

struct SeparatedWaves {
  Complex incident;                 // A_I at x = 0 [m]
  Complex reflected;                // A_R at x = 0 [m]
  double incident_amplitude_m = 0.0;
  double reflected_amplitude_m = 0.0;
  double reflection_coefficient = 0.0;  // |A_R| / |A_I|
  double rms_residual_m = 0.0;      // rms of |Z_p - model(x_p)| over the gauges (0 for two gauges)
};

// The Fourier coefficient Z = A - iB of eta(t) at omega, over the whole periods of omega that fit in
// [t_from_s, t_to_s] (trapezoidal rule on the given, possibly uneven, sample times, each record
// linearly interpolated onto the window ends). Throws std::invalid_argument if the window holds less
// than one period or the samples do not cover it.
Complex harmonic_amplitude(std::span<const double> t_s, std::span<const double> eta_m,
                           double omega_rad_per_s, double t_from_s, double t_to_s);

// Least-squares separation over P >= 2 gauges at positions x_m with first-harmonic amplitudes z.
// Throws std::invalid_argument for fewer than two gauges or a singular layout (all spacings
// multiples of L/2).
SeparatedWaves separate_waves(std::span<const double> x_m, std::span<const Complex> z,
                              double wave_number_per_m);

// Two-gauge method with its validity range enforced: 0.05 < |x2 - x1| / L < 0.45.
SeparatedWaves goda_suzuki(double x1_m, Complex z1, double x2_m, Complex z2,
                           double wave_number_per_m);

}  // namespace coflume::wavemaker
