# Wave decay study, variant adami: Adami walls (free slip, sph/physics/adami_walls.hpp) instead of repulsive walls.
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_adami
physics:
  # continuity_velocity: mirrored: README's figures were measured with it (the default before
  # 2026-12-25); `wall`, the default now, holds the level under waves (docs/physics.md, "Level under waves").
  walls: {name: adami_walls, slip: free_slip, continuity_velocity: mirrored}
