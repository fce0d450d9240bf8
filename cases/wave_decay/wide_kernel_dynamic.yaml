# Wave decay study, variant wide_kernel_dynamic: best_hcoef16_alpha001.yaml (Wendland C2, h_coef 1.6,
# alpha 0.01, CFL 0.4) with the floor and walls of dynamic.yaml (5 layers: 2h = 4.5 d0), to compare the floors' decay with a
# bulk discretisation that loses less than the base's.
base: best_hcoef16_alpha001.yaml
name: wave_decay_wide_kernel_dynamic
physics:
  walls: {name: dynamic_boundary, layers: 5}
  # With the wide kernel the dynamic boundary lets the fluid of the paddle's toe corner settle a
  # fraction of d0 under the floor line (6 particles by t = 0.19 s tripped base.yaml's limit of 5):
  # tolerated here, where only the floor's damping of the wave is measured.
  # Measured: fluid went past the moving paddle too (203 particles in walls at t = 4.8 s, the run
  # failed): the dynamic boundary does not hold this kernel (docs/wave_decay.md, "Recommendation").
  monitors: {max_particles_in_walls: 200}
