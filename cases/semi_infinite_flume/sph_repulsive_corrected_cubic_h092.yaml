# sph_repulsive_corrected_h13.yaml with the cubic spline kernel at h_coef 0.92 in place of the quadratic
# at 1.3 (the kernel that brought the LNEC breakwater within 15 %), the gradient correction kept.
base: sph_repulsive_corrected_h13.yaml
name: semi_infinite_flume_sph_repulsive_corrected_cubic_h092
description: >
  SPH, depth 0.325 m, vertical wall at 6 m, regular waves T = 1.3 s, H = 0.10 m, d0 = 0.01 m,
  absorbing piston (rational_fit order 1, gauge 0.06 m), critically damped PI drift loop at omega/7.5
  folded into the absorption at T = 1.3 s; repulsive walls with their pressure term, gradient and
  hydrostatic corrections, cubic spline kernel at h_coef 0.92, generation ramp over 8 periods.
physics:
  # The cubic spline with the gradient correction: the kernel that brought the LNEC breakwater within
  # 15 % from H/d0 = 15 (docs/lnec_breakwater.md, session 7). Measured in session 8
  # (cases/semi_infinite_flume/README.md): no better than the quadratic at h_coef 1.3.
  kernel: {name: cubic_spline, h_coef: 0.92, gradient_correction: true}
