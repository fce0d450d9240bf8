# sph_repulsive_corrected_h13_node.yaml with the generation ramp twice as long (20.8 s, 16 periods) and
# the run 14 s longer (50 s): does the paddle's excursion follow how fast the gauge's mean rises?
base: sph_repulsive_corrected_h13_node.yaml
name: semi_infinite_flume_sph_repulsive_corrected_h13_node_ramp
description: >
  SPH, depth 0.325 m, vertical wall at 5.865 m (the paddle gauge at a node of the mean level), regular waves T = 1.3 s, H = 0.10 m, d0 = 0.01 m,
  absorbing piston (rational_fit order 1, gauge 0.06 m), critically damped PI drift loop at omega/7.5
  folded into the absorption at T = 1.3 s; repulsive walls with their pressure term, gradient and
  hydrostatic corrections, quadratic kernel at h_coef 1.3, generation ramp over 16 periods.
# 14 s longer than the base, for the longer ramp. Judge from 23 s, after the ramp:
# semi_infinite_analyse.py --from-s 23.
end_time_s: 50.0
controller:
  # Twice the base's 10.4 s: whether the paddle's excursion when the reflection comes back (-10.2 mm at
  # 15 s in the base's run, 10.2 % of S) follows how fast the gauge's mean rises (a bias ramp through
  # the PI drift loop moves the paddle about G b' / omega_c^2 instead of G b / (e omega_c) for a step;
  # docs/coupling.md).
  generation: {ramp_duration_s: 20.8}
