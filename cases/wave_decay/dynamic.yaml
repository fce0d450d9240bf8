# Wave decay study, variant dynamic: dynamic boundary particles (Crespo et al. 2007, 3 layers) instead of repulsive walls.
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_dynamic
physics:
  walls: {name: dynamic_boundary, layers: 3}
