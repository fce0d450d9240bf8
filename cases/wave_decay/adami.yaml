# Wave decay study, variant adami: Adami walls (free slip, sph/physics/adami_walls.hpp) instead of repulsive walls.
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_adami
physics:
  walls: {name: adami_walls, slip: free_slip}
