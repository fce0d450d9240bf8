# sph_repulsive_corrected_h13.yaml with the far wall at 5.865 m instead of 6.0 m, so that the paddle
# gauge (0.06 m) sits at a node of the standing wave's second-order mean level.
base: sph_repulsive_corrected_h13.yaml
name: semi_infinite_flume_sph_repulsive_corrected_h13_node
description: >
  SPH, depth 0.325 m, vertical wall at 5.865 m (the paddle gauge at a node of the mean level), regular waves T = 1.3 s, H = 0.10 m, d0 = 0.01 m,
  absorbing piston (rational_fit order 1, gauge 0.06 m), critically damped PI drift loop at omega/7.5
  folded into the absorption at T = 1.3 s; repulsive walls with their pressure term, gradient and
  hydrostatic corrections, quadratic kernel at h_coef 1.3, generation ramp over 8 periods.
geometry:
  # The wall at 5.865 m (docs/coupling.md, "Where the paddle gauge sits"): eta_mean(x) =
  # (A^2 k / 4) coth(2kh) cos(2k(L - x)) + c is +5.9 mm at the gauge with the wall at 6.0 m and
  # 0.0 mm here (c keeps the volume; k = 3.109 1/m). The linear absorber reads that mean level as a
  # slow reflected wave; here there is none to read. Both lists replace the base's whole; the domain
  # (to 6.1 m), the paddle and the lattice origin are the base's.
  walls:
    - name: flume
      points_m: [[-0.25, 0.0], [5.865, 0.0], [5.865, 0.75]]
  fills:
    - name: water
      polygon_m: [[0.0, 0.0], [5.865, 0.0], [5.865, 0.75], [0.0, 0.75]]
      level_m: 0.325
