# Wave decay study, variant wendland: Wendland C2 kernel instead of the quadratic (same h = 0.92 sqrt(2) d0).
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_wendland
physics:
  kernel: {name: wendland_c2}
