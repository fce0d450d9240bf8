#pragma once
// Second-order regular-wave generation by a piston (Madsen 1971, "On the generation of long waves",
// J. Geophys. Res. 76(36); the regular-wave, evanescent-free limit of Schaffer 1996, Ocean Eng.
// 23(1):47-88). For a first-order motion X1 = (S/2) sin(omega t) with S = H / c0 the paddle adds
//   X2 = (H^2 / (32 h)) (3 cosh kh / sinh^3 kh - 2 / c0) sin(2 omega t),
// whose linear free wave at 2 omega cancels the spurious free second harmonic that X1 radiates, so
// the far field is the Stokes second-order wave alone (docs/theory.md section 1). Checked against an
// independent mass-flux paddle model in shallow water (tests/wavemaker/second_order_piston_test.cpp;
// docs/wavemaker.md section 1 says what was checked against what).

namespace coflume::wavemaker {

// Amplitude of the sin(2 omega t) term of the paddle motion [m] (may be negative).
double madsen_second_order_paddle_amplitude_m(double kh, double depth_m, double height_m);

// Amplitude of the free second harmonic [m] radiated by an uncorrected first-order piston motion,
// as implied by Madsen's correction: minus the linear (Biesel) response to X2 at 2 omega,
// c0(k2 h) * X2, with k2 the free wave number at 2 omega. Sign: the free wave is
// a2F cos(k2 x - 2 omega t) when the bound wave is a2 cos(2(kx - omega t)).
double madsen_spurious_free_wave_amplitude_m(double omega_rad_per_s, double depth_m, double height_m,
                                             double gravity_m_per_s2);

}  // namespace coflume::wavemaker
