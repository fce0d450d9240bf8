#pragma once
// The absorbing paddle's own reflection R(f) over a spectrum, from what a run records at the paddle:
// the gauge elevation eta_m (x_g in front of the paddle), the paddle displacement X and the target
// displacement X_t of the generation signal. No separation gauges are needed.
//
// Linear theory per frequency (e^{i omega t} convention, docs/wavemaker.md section 2): a wave A_in
// arriving at the paddle (e^{i(omega t + k x)}) comes back from a still paddle whole, and a paddle
// motion X radiates i c0 X e^{-i k x} plus the evanescent E(x) X, so at the gauge
//   eta_m = A_in e^{i k x} + (A_in + i c0 X) e^{-i k x} + E(x) X = 2 A_in cos(k x) + T X,
//   T = i c0 e^{-i k x} + E(x)   (the same transfer the generation signal's eta_target uses).
// Hence A_in = (eta_m - T X) / (2 cos k x), and the wave leaving the paddle beyond the generated one
// i c0 X_t is B = A_in + i c0 (X - X_t). Both are formed on the Fourier transform of the whole record
// (T, c0 and cos k x on 2000 frequencies up to Nyquist, interpolated), transformed back to records
// a(t), b(t), and their densities estimated over Hann-tapered segments overlapping by half (Welch):
// S = 2 <|.|^2> dt / sum w^2, R(f) = sqrt(S_b / S_a). Forming A_in and B before the taper keeps the
// generated wave (much larger than B) from leaking into B through T's change between bins. The whole
// record's transform treats it as periodic: the edges of a record that is not are a small error of a
// long one. Frequencies where |cos k x| < 0.1 (the gauge near a node of the arriving wave) are left
// out of a(t) and b(t) and their bins flagged singular.
// Bulk figure over the bins of [band_lo_hz, band_hi_hz] (both 0: every bin) where S_in is at least
// `bulk_threshold` of its peak in that band (default 5 %): K_r = sqrt(sum S_out / sum S_in), S_out the
// density of B. The band keeps what arrives outside the generated sea (a slow drift of the mean level,
// the seiches) out of a sea's K_r.

#include <cstddef>
#include <span>
#include <vector>

namespace coflume::wavemaker {

struct AbsorberReflectionOptions {
  double depth_m = 0.0;             // still-water depth at the paddle (> 0)
  double gauge_distance_m = 0.0;    // x_g >= 0
  double gravity_m_s2 = 9.81;
  double segment_s = 0.0;           // 0: the largest power of two of samples <= a quarter of the record
  double bulk_threshold = 0.05;     // share of the S_in peak a bin needs for the bulk figure
  double band_lo_hz = 0.0;          // the bulk figure's band; both 0: every bin
  double band_hi_hz = 0.0;
  int evanescent_modes = 400;
};

struct AbsorberReflectionBin {
  double f_hz = 0.0, kh = 0.0;
  double s_incoming_m2_per_hz = 0.0;  // the wave arriving at the paddle
  double s_outgoing_m2_per_hz = 0.0;  // what leaves it besides the generated wave
  double reflection = 0.0;            // sqrt(S_out / S_in)
  bool singular = false;
  bool in_bulk = false;               // counted in the bulk figure
};

struct AbsorberReflection {
  std::vector<AbsorberReflectionBin> bins;  // f_j, j = 1 .. N/2 - 1
  double dt_s = 0.0, df_hz = 0.0;
  std::size_t segment_samples = 0, segments = 0;
  double bulk_reflection = 0.0;             // K_r over the bins above the threshold
  double bulk_lo_hz = 0.0, bulk_hi_hz = 0.0;  // the lowest and highest such bin
};

// eta_m, x and x_target: uniform records with step dt_s, of equal length (>= 64 samples). Throws
// std::invalid_argument naming what is wrong.
AbsorberReflection absorber_reflection(std::span<const double> eta_m, std::span<const double> x,
                                       std::span<const double> x_target, double dt_s,
                                       const AbsorberReflectionOptions& options);

}  // namespace coflume::wavemaker
