# Wave decay study, variant c0x20: speed of sound c0 = 20 sqrt(g h) instead of 10 sqrt(g h).
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_c0x20
physics:
  equation_of_state: {c0_coef: 20}
