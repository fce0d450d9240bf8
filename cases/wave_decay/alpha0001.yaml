# Wave decay study, variant alpha0001: artificial viscosity alpha = 0.001 instead of 0.01.
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_alpha0001
physics:
  viscosity: {alpha: 0.001}
