#pragma once
// Linear (Airy) wave theory for a flume of constant depth, and the piston/flap wavemaker transfer
// functions (Biesel 1951). Conventions (docs/wavemaker.md, docs/theory.md "Conventions"): x runs from
// the paddle into the flume, paddle displacement X > 0 into the water, omega = 2 pi / T, complex
// amplitudes go with exp(+i omega t). Every function throws std::invalid_argument on a non-positive
// depth, frequency or gravity, naming the parameter.

#include <vector>

namespace coflume::wavemaker {

// Standard gravity used by every golden value [m/s^2].
inline constexpr double kStandardGravity_m_per_s2 = 9.81;

// Fenton & McKee (1990) explicit start: L = (g T^2/2pi) tanh[(2pi sqrt(h/g)/T)^(3/2)]^(2/3), as k = 2pi/L.
double fenton_mckee_wave_number_per_m(double omega_rad_per_s, double depth_m,
                                      double gravity_m_per_s2 = kStandardGravity_m_per_s2);

// Dispersion omega^2 = g k tanh(kh) solved by Newton from the Fenton-McKee start
// (docs/theory.md section 1). Relative residual below 1e-14 for k0 h in 1e-4..40.
double wave_number_per_m(double omega_rad_per_s, double depth_m,
                         double gravity_m_per_s2 = kStandardGravity_m_per_s2);

// Inverse: omega for a given k (exact).
double angular_frequency_rad_per_s(double wave_number_per_m, double depth_m,
                                   double gravity_m_per_s2 = kStandardGravity_m_per_s2);

// The n-th evanescent root k_n (n >= 1) of omega^2 = -g k_n tan(k_n h), k_n h in ((n-1/2)pi, n pi).
double evanescent_wave_number_per_m(int n, double omega_rad_per_s, double depth_m,
                                    double gravity_m_per_s2 = kStandardGravity_m_per_s2);
// The first mode_count evanescent roots k_1..k_N.
std::vector<double> evanescent_wave_numbers_per_m(int mode_count, double omega_rad_per_s, double depth_m,
                                                  double gravity_m_per_s2 = kStandardGravity_m_per_s2);

// Group velocity c_g = (omega/k) (1/2)(1 + 2kh/sinh 2kh) [m/s].
double group_velocity_m_per_s(double omega_rad_per_s, double depth_m,
                              double gravity_m_per_s2 = kStandardGravity_m_per_s2);

// Biesel piston transfer function c0 = H/S = 4 sinh^2(kh) / (sinh 2kh + 2kh).
double piston_height_to_stroke(double kh);
// Biesel flap (hinged at the bed): c0 = 4 (sinh kh/kh)(kh sinh kh - cosh kh + 1)/(sinh 2kh + 2kh).
double flap_height_to_stroke(double kh);

// Piston evanescent coefficient c_n = 4 sin^2(k_n h)/(sin 2k_n h + 2 k_n h) for the root k_n h.
double piston_evanescent_coefficient(double kn_h);

// Near field of a piston (docs/theory.md section 1): the coefficients and the evanescent sum
// E(x) = sum_n c_n exp(-k_n x); c_e = E(0). mode_count modes (the golden table uses 400).
struct PistonNearField {
  std::vector<double> wave_numbers_per_m;  // k_1..k_N
  std::vector<double> coefficients;        // c_1..c_N
  double evanescent_sum(double x_m) const; // E(x) [-]
};
PistonNearField piston_near_field(double omega_rad_per_s, double depth_m, int mode_count,
                                  double gravity_m_per_s2 = kStandardGravity_m_per_s2);
// c_e = sum of c_n over mode_count modes.
double piston_evanescent_sum(double omega_rad_per_s, double depth_m, int mode_count,
                             double gravity_m_per_s2 = kStandardGravity_m_per_s2);

// Stokes second-order bound-harmonic amplitude for wave height H:
// (k H^2 / 16) cosh(kh)(2 + cosh 2kh)/sinh^3(kh) [m].
double stokes_second_harmonic_amplitude_m(double wave_number_per_m, double depth_m, double height_m);
// Stokes second-order surface eta = (H/2) cos(theta) + a2 cos(2 theta), theta = k x - omega t [m].
double stokes_second_order_elevation_m(double x_m, double t_s, double omega_rad_per_s,
                                       double wave_number_per_m, double depth_m, double height_m);

// Second-order mean water level of a linear standing wave eta = A cos(kx) cos(omega t) (x from an
// antinode, e.g. a reflecting wall; A = 2a for incident and reflected waves of amplitude a): the
// surface Bernoulli condition averaged over a period, g eta_mean = -<|grad phi|^2>/2 - <eta phi_zt>
// at z = 0, gives (A^2 k / 4) coth(2kh) cos(2kx), up to a constant that keeps the volume (left out) [m].
// What an absorbing paddle's gauge reads as a bias in the semi-infinite flume (docs/coupling.md).
double standing_wave_mean_level_m(double x_from_antinode_m, double wave_number_per_m, double depth_m,
                                  double amplitude_m);

// Everything `flume theory` prints for one regular wave.
struct RegularWaveTheory {
  double period_s, depth_m, height_m, gravity_m_per_s2;
  double omega_rad_per_s, wave_number_per_m, wavelength_m, kh;
  double phase_speed_m_per_s, group_velocity_m_per_s;
  double piston_height_to_stroke;  // c0
  double stroke_m;                 // S = H / c0
  double evanescent_sum;           // c_e (mode_count modes)
  double first_evanescent_wave_number_per_m;
  double ursell_number;            // H L^2 / h^3
};
RegularWaveTheory regular_wave_theory(double period_s, double depth_m, double height_m,
                                      int mode_count = 400,
                                      double gravity_m_per_s2 = kStandardGravity_m_per_s2);

}  // namespace coflume::wavemaker
