# sph_jonswap.yaml's irregular sea (JONSWAP, gamma 3.3, T_p = 1.3 s, k_p h = 1.0, H_m0 = 0.0325 m,
# 200 peak periods after an eight-period ramp) in the physics that propagates best at d0 = 0.01 m:
# sph_adami_wide_kernel_node.yaml (Adami walls, free slip, Wendland C2 at h_coef 1.6, CFL 0.4; the
# wave-decay study's 5 % over 3 m, docs/wave_decay.md). Analyse with
#   scripts/absorber_report.py RUN_DIR --from-s 20
base: sph_adami_wide_kernel_node.yaml
name: semi_infinite_flume_sph_jonswap_adami
description: >
  SPH, depth 0.325 m, vertical wall at 5.865 m, JONSWAP sea (T_p = 1.3 s, H_m0 = 0.0325 m, gamma 3.3),
  absorbing piston (rational_fit order 1, gauge 0.06 m), critically damped PI drift loop at 7.8 s
  folded at T_p; Adami walls, Wendland C2 at h_coef 1.6; 200 peak periods.
end_time_s: 270.4
controller:
  # 200 components over 0.5-3 f_p repeat after 260 s (linear_jonswap.yaml); eight peak periods of ramp.
  generation: {signal: jonswap, significant_height_m: 0.0325, peak_period_s: 1.3, peak_enhancement: 3.3,
               ramp_duration_s: 10.4}
