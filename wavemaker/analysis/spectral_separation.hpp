#pragma once
// Incident and reflected wave spectra from gauge records of an irregular sea: the regular-wave
// separation (wave_separation.hpp: Goda & Suzuki for two gauges, least squares after Mansard & Funke
// for three or more) applied to every frequency bin of the records' Fourier transforms, averaged
// over segments (Welch).
//
// The records are resampled onto one uniform grid (linear interpolation, step dt); the window is cut
// into segments of N samples overlapping by half, each tapered by a Hann window w. Per segment and
// bin f_j = j / (N dt) the gauges' DFT coefficients X_p = sum_n w_n eta_p(t_n) e^{-2 pi i j n / N}
// are separated as regular-wave amplitudes with k_j from the linear dispersion relation (depth,
// gravity), X_p = X_I e^{-i k x_p} + X_R e^{+i k x_p}, and the one-sided densities are
//   S(f_j) = 2 <|X|^2> dt / sum_n w_n^2      [m^2/Hz]
// (<.> the mean over segments), which integrate to the variance of the tapered record. Leakage: the
// Hann window's main lobe spreads a line over +-2 bins; a smooth spectrum is unbiased to second order
// in the bin width.
//
// A bin is singular where the gauges cannot tell the two waves apart: with P gauges the normal
// matrix of the least squares has the relative determinant s = 1 - |sum_p e^{2 i k x_p}|^2 / P^2
// (for two gauges sin^2(k dl)); bins with s below sin^2(0.1 pi) = 0.0955 (two gauges: outside
// 0.05 < dl/L < 0.45 modulo 1/2, the Goda & Suzuki range) are flagged and left out of the bulk
// figures; where s < 1e-10 their densities are NaN.
//
// Bulk figures over the band [f_lo, f_hi] (default [f_p / 2, 3 f_p], f_p the incident peak, the
// band the JONSWAP generator fills by default), unflagged bins only: m_n = sum S f^n df,
// H_m0 = 4 sqrt(m0), T_m01 = m0 / m1, T_p = 1 / f at the largest S, K_r = sqrt(m0_R / m0_I).

#include <cstddef>
#include <span>
#include <vector>

namespace coflume::wavemaker {

struct SpectralSeparationOptions {
  double segment_s = 0.0;      // segment length; 0: the largest power of two of samples <= a quarter of the window
  double band_lo_hz = 0.0;     // bulk band; 0 (both): [f_p / 2, 3 f_p]
  double band_hi_hz = 0.0;
  double depth_m = 0.0;
  double gravity_m_s2 = 9.81;
};

struct SpectralBin {
  double f_hz = 0.0;
  double s_incident_m2_per_hz = 0.0;
  double s_reflected_m2_per_hz = 0.0;
  double reflection = 0.0;     // sqrt(S_R / S_I)
  bool singular = false;
};

struct SpectralWaves {
  double hm0_m = 0.0, tp_s = 0.0, tm01_s = 0.0;
};

struct SpectralSeparation {
  std::vector<SpectralBin> bins;   // f_j for j = 1 .. N/2 - 1 (no mean, no Nyquist bin)
  double dt_s = 0.0, df_hz = 0.0;
  std::size_t segment_samples = 0, segments = 0;
  double band_lo_hz = 0.0, band_hi_hz = 0.0;
  SpectralWaves incident, reflected;
  double bulk_reflection = 0.0;    // K_r
  std::size_t singular_bins_in_band = 0;
};

// Separates the records eta[p] (uniform step dt_s, one per gauge at x_m[p], all the same length).
// Throws std::invalid_argument for fewer than two gauges, records of different lengths, fewer than
// 64 samples, a segment longer than the record, or a band with no usable bin.
SpectralSeparation separate_spectra(std::span<const double> x_m, const std::vector<std::vector<double>>& eta,
                                    double dt_s, const SpectralSeparationOptions& options);

// Welch segments shared by the spectral analyses: the default segment, the largest power of two of
// samples (at least 64) within a quarter of the record, and the Hann taper of n samples.
std::size_t default_segment_samples(std::size_t samples);
std::vector<double> hann_window(std::size_t n);

// The record (t_s, y) resampled at t0 + n dt, n = 0 .. count - 1, by linear interpolation. Throws
// std::invalid_argument when the record does not cover [t0, t0 + (count - 1) dt].
std::vector<double> resample_uniform(std::span<const double> t_s, std::span<const double> y, double t0_s,
                                     double dt_s, std::size_t count);

}  // namespace coflume::wavemaker
