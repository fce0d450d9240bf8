# sph_adami.yaml with the wave-decay study's wide kernel (Wendland C2, h_coef 1.6: h = 2.26 d0) and
# CFL 0.4 (cases/wave_decay/wide_kernel_adami.yaml: 5 % lost over 3 m of flume with these walls,
# against 38 % with sph_adami.yaml's quadratic kernel at h_coef 0.92).
base: sph_adami.yaml
name: semi_infinite_flume_sph_adami_wide_kernel
physics:
  kernel: {name: wendland_c2, h_coef: 1.6}
  time_integrator: {name: predictor_corrector, cfl: 0.4}
