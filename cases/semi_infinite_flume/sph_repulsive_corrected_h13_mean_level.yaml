# sph_repulsive_corrected_h13.yaml with the absorber's second-order mean-level compensation
# (docs/wavemaker.md, "Mean-level compensation"): the same paddle, wave, gauges and PI drift loop.
base: sph_repulsive_corrected_h13.yaml
name: semi_infinite_flume_sph_repulsive_corrected_h13_mean_level
description: >
  SPH, depth 0.325 m, vertical wall at 6 m, regular waves T = 1.3 s, H = 0.10 m, d0 = 0.01 m,
  absorbing piston (rational_fit order 1, gauge 0.06 m), critically damped PI drift loop at omega/7.5
  folded into the absorption at T = 1.3 s; repulsive walls with their pressure term, gradient and
  hydrostatic corrections, quadratic kernel at h_coef 1.3, generation ramp over 8 periods; second-order mean-level
  compensation of the absorption gauge at T = 1.3 s.
controller:
  # The incident and reflected waves raise a second-order mean level at the gauge (+5.8 mm here,
  # docs/coupling.md) that the plain absorber answers with a paddle drift; the compensation
  # estimates it from eta_t and eta_m at the design period and takes it off the gauge.
  absorption: {mean_level_period_s: 1.3}
