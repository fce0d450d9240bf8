# sph_repulsive_corrected_h13.yaml at H/d0 = 15 (d0 = 0.10/15 m = 6.667 mm, 2.25 times the particles),
# same controller: is the incident height's deficit at H/d0 = 10 the wave's decay along the flume?
base: sph_repulsive_corrected_h13.yaml
name: semi_infinite_flume_sph_repulsive_corrected_h13_hd15
description: >
  SPH, depth 0.325 m, vertical wall at 6 m, regular waves T = 1.3 s, H = 0.10 m, d0 = 6.667 mm (H/d0 = 15),
  absorbing piston (rational_fit order 1, gauge 0.06 m), critically damped PI drift loop at omega/7.5
  folded into the absorption at T = 1.3 s; repulsive walls with their pressure term, gradient and
  hydrostatic corrections, quadratic kernel at h_coef 1.3, generation ramp over 8 periods.
# Whether the incident height's deficit (-8..-12 % at H/d0 = 10, session 7) is the wave's decay over
# the 3 m to the gauges, which a finer lattice reduces (docs/wave_decay.md).
d0_m: 0.0066666667
