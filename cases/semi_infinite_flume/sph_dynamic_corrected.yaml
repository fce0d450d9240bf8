# sph_kgc.yaml with the physics that meets the still-water 2 % target (docs/physics.md): dynamic boundary
# particles (3 layers) and delta-SPH's hydrostatic correction; the PI drift loop critically damped.
base: sph_kgc.yaml
name: semi_infinite_flume_sph_dynamic_corrected
description: >
  SPH, depth 0.325 m, vertical wall at 6 m, regular waves T = 1.3 s, H = 0.10 m, d0 = 0.01 m,
  absorbing piston (rational_fit order 1, gauge 0.06 m), critically damped PI drift loop at omega/7.5
  folded into the absorption at T = 1.3 s; dynamic boundary, gradient and hydrostatic corrections.
physics:
  # Dynamic boundary particles, 3 layers (the still-water recipe). With dynamic_boundary (3 layers)
  # and no particle tolerated in a wall, a fluid particle squeezed between the floor particles at
  # the paddle toe tripped the in_walls monitor at t = 6.58 s (sph.yaml); 10 are tolerated here
  # (sph_wendland.yaml).
  walls: {name: dynamic_boundary, layers: 3}
  # delta-SPH with its hydrostatic correction (the still-water recipe, docs/physics.md).
  density: {hydrostatic_correction: true}
controller:
  # Critically damped: zeta 1 gives 4.8 % of S in the surrogate (linear.yaml).
  drift: {damping_ratio: 1.0}
