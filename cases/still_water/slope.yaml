# Still water against a 2:3 slope (the face of the LNEC breakwater, cases/lnec_breakwater): a 1.2 m
# tank whose right end rises at 2:3, filled to 0.2 m, with pressure sensors on the slope line at
# z = 0.05, 0.10, 0.15 and 0.18 m and on the floor. The walls of a slope are laid along its normal,
# and the fluid lattice meets them in steps; README.md gives what each wall model reads here.
name: still_water_slope
description: >
  A tank with a 2:3 slope at its end, filled to 0.2 m, Adami walls with both corrections; pressure on
  the slope line at four depths and on the floor against rho g (H - z).
end_time_s: 3.0
d0_m: 0.01
still_water_level_m: 0.2
domain: {x_min_m: -0.1, x_max_m: 1.3, z_min_m: -0.1, z_max_m: 0.45}
geometry:
  walls:
    - name: tank
      points_m: [[0.0, 0.4], [0.0, 0.0], [0.7, 0.0], [1.2, 0.3333333], [1.2, 0.4]]
  fills:
    - name: water
      polygon_m: [[0.0, 0.0], [0.7, 0.0], [1.2, 0.3333333], [1.2, 0.4], [0.0, 0.4]]
      level_m: 0.2
physics:
  kernel: {name: quadratic, h_coef: 0.92, gradient_correction: true}
  viscosity: {name: artificial_viscosity, alpha: 0.02}
  density: {name: delta_sph, delta: 0.1, hydrostatic_correction: true}
  walls: {name: adami_walls}          # mdbc_walls for the mDBC reading (README.md)
probes:
  - {name: eta_mid, kind: surface_elevation, x_m: 0.4}
  - {name: p_floor, kind: point_pressure, x_m: 0.4, z_m: 0.0}
  - {name: p_s05, kind: point_pressure, x_m: 0.775, z_m: 0.05}
  - {name: p_s10, kind: point_pressure, x_m: 0.85, z_m: 0.10}
  - {name: p_s15, kind: point_pressure, x_m: 0.925, z_m: 0.15}
  - {name: p_s18, kind: point_pressure, x_m: 0.97, z_m: 0.18}
output:
  probe_interval_s: 0.01
  snapshot_interval_s: 1.0
