# Wave decay study, variant mdbc: mDBC walls (free slip, sph/physics/mdbc_walls.hpp) instead of repulsive walls.
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_mdbc
physics:
  # continuity_velocity: mirrored: the README's figures were measured with it (the default before
  # 2026-12-25); `wall`, the default now, holds the level under waves (docs/physics.md, "Level under waves").
  walls: {name: mdbc_walls, slip: free_slip, continuity_velocity: mirrored}
