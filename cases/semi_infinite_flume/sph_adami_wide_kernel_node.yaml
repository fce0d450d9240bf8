# The scene that met both targets with repulsive walls (sph_repulsive_corrected_h13_node_ramp26_c78:
# far wall at 5.865 m, the paddle gauge at a node of the standing wave's mean level, PI loop at 7.8 s,
# 26 s ramp, 55 s, judged from 28 s) with Adami walls (free slip) and sph_wendland.yaml's wide kernel
# (Wendland C2, h_coef 1.6, no gradient correction): the wall model and kernel with which the wave
# decay study loses 5 % over 3 m (cases/wave_decay/wide_kernel_adami.yaml).
base: sph_repulsive_corrected_h13_node_ramp26_c78.yaml
name: semi_infinite_flume_sph_adami_wide_kernel_node
description: >
  SPH, depth 0.325 m, vertical wall at 5.865 m, regular waves T = 1.3 s, H = 0.10 m, d0 = 0.01 m,
  absorbing piston (rational_fit order 1, gauge 0.06 m), critically damped PI drift loop at 7.8 s;
  Adami walls, Wendland C2 at h_coef 1.6, generation ramp over 20 periods.
physics:
  kernel: {name: wendland_c2, h_coef: 1.6, gradient_correction: false}
  # continuity_velocity: mirrored: the README's figures were measured with it; the default `wall`
  # (docs/physics.md, Adami walls, "Level under waves") has not been run in this scene.
  walls: {name: adami_walls, continuity_velocity: mirrored}
  monitors: {max_particles_in_walls: 0}
