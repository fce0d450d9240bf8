# Wave decay study, variant mdbc: mDBC walls (free slip, sph/physics/mdbc_walls.hpp) instead of repulsive walls.
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_mdbc
physics:
  walls: {name: mdbc_walls, slip: free_slip}
