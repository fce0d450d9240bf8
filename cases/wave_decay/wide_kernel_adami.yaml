# Wave decay study, variant wide_kernel_adami: best_hcoef16_alpha001.yaml (Wendland C2, h_coef 1.6,
# alpha 0.01, CFL 0.4) with the floor and walls of adami.yaml, to compare the floors' decay with a
# bulk discretisation that loses less than the base's.
base: best_hcoef16_alpha001.yaml
name: wave_decay_wide_kernel_adami
physics:
  # continuity_velocity: mirrored: the README's figures were measured with it; the default `wall`
  # (docs/physics.md, Adami walls, "Level under waves") has not been run in this scene.
  walls: {name: adami_walls, slip: free_slip, continuity_velocity: mirrored}
