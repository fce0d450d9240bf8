# Wave decay study, variant hcoef13: quadratic kernel with h_coef 1.3 (h = 1.84 d0) instead of 0.92 (h = 1.30 d0).
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_hcoef13
physics:
  kernel: {name: quadratic, h_coef: 1.3}
