# sph_repulsive_corrected_ramp.yaml with the seed's quadratic kernel widened to h_coef 1.3 (h = 1.84 d0),
# the gradient correction kept: the base of the sph_repulsive_corrected_h13_* and _cubic_* scenes.
base: sph_repulsive_corrected_ramp.yaml
name: semi_infinite_flume_sph_repulsive_corrected_h13
description: >
  SPH, depth 0.325 m, vertical wall at 6 m, regular waves T = 1.3 s, H = 0.10 m, d0 = 0.01 m,
  absorbing piston (rational_fit order 1, gauge 0.06 m), critically damped PI drift loop at omega/7.5
  folded into the absorption at T = 1.3 s; repulsive walls with their pressure term, gradient and
  hydrostatic corrections, quadratic kernel at h_coef 1.3, generation ramp over 8 periods.
physics:
  # h_coef 1.3: about 42 neighbours instead of 21; the uncorrected kernel at this width decayed half
  # as fast as at 0.92 (docs/wave_decay.md, hcoef13); here with the gradient correction on top
  # (README, session 7: incident height -8..-12 % against -11..-14 % at h_coef 0.92). 2h = 0.037 m:
  # the paddle gauge at 0.06 m stays outside the kernel support.
  kernel: {h_coef: 1.3}
