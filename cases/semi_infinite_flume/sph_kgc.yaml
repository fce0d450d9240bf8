# sph_wendland.yaml with the seed's kernel (quadratic, h_coef 0.92) and the kernel gradient correction
# instead of the wider Wendland kernel (docs/wave_decay.md: kappa 0.047 vs 0.081 1/m).
base: sph_wendland.yaml
name: semi_infinite_flume_sph_kgc
physics:
  # The seed's kernel with the gradient correction: a quarter of its uncorrected wave decay
  # (docs/wave_decay.md, kgc_cfl04). The paddle gauge stays at sph_wendland.yaml's 0.06 m (outside
  # the Wendland support 2h = 0.045 m; here 2h = 0.026 m).
  kernel: {name: quadratic, h_coef: 0.92, gradient_correction: true}
