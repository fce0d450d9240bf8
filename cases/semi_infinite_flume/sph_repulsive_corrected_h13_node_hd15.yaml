# sph_repulsive_corrected_h13_node.yaml at H/d0 = 15 (d0 = 6.667 mm), the resolution at which the
# incident height met 10 % (sph_repulsive_corrected_h13_hd15.yaml): both criteria judged on one run.
base: sph_repulsive_corrected_h13_node.yaml
name: semi_infinite_flume_sph_repulsive_corrected_h13_node_hd15
description: >
  SPH, depth 0.325 m, vertical wall at 5.865 m (the paddle gauge at a node of the mean level), regular waves T = 1.3 s, H = 0.10 m, d0 = 6.667 mm (H/d0 = 15),
  absorbing piston (rational_fit order 1, gauge 0.06 m), critically damped PI drift loop at omega/7.5
  folded into the absorption at T = 1.3 s; repulsive walls with their pressure term, gradient and
  hydrostatic corrections, quadratic kernel at h_coef 1.3, generation ramp over 8 periods.
# H/d0 = 15, at which sph_repulsive_corrected_h13_hd15.yaml met the incident height (sessions 9-10).
d0_m: 0.0066666667
