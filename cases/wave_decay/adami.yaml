# Wave decay study, variant adami: Adami walls (free slip, sph/physics/adami_walls.hpp) instead of repulsive walls.
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_adami
physics:
  # continuity_velocity: mirrored: the README's figures were measured with it; the default `wall`
  # (docs/physics.md, Adami walls, "Level under waves") has not been run in this scene.
  walls: {name: adami_walls, slip: free_slip, continuity_velocity: mirrored}
