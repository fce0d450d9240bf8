# Still water with Adami walls (free slip) and both corrections (kernel gradient correction, delta-SPH
# with its hydrostatic correction): the tank of scene.yaml, 5 s. docs/physics.md, "Validation":
# at 5 s the floor sensor (z = 0, the wall's pressure) reads 0.60 % of rho0 g H above rho0 g (H - z),
# z = 0.05 m 0.23 % above, mid depth 0.18 % below (cases/still_water/README.md).
name: still_water_adami_corrected
description: >
  A 1 m long tank filled to 0.2 m, Adami walls, kernel gradient correction and hydrostatic delta-SPH;
  pressure on the floor line, at 0.05 m and at mid depth against rho g (H - z).
end_time_s: 5.0
d0_m: 0.01
still_water_level_m: 0.2
domain: {x_min_m: -0.1, x_max_m: 1.1, z_min_m: -0.1, z_max_m: 0.45}
geometry:
  walls:
    - name: tank
      points_m: [[0.0, 0.4], [0.0, 0.0], [1.0, 0.0], [1.0, 0.4]]
  fills:
    - name: water
      polygon_m: [[0.0, 0.0], [1.0, 0.0], [1.0, 0.4], [0.0, 0.4]]
      level_m: 0.2
physics:
  kernel: {name: quadratic, h_coef: 0.92, gradient_correction: true}
  viscosity: {name: artificial_viscosity, alpha: 0.02}
  density: {name: delta_sph, delta: 0.1, hydrostatic_correction: true}
  walls: {name: adami_walls}
probes:
  - {name: eta_mid, kind: surface_elevation, x_m: 0.5}
  - {name: p_floor, kind: point_pressure, x_m: 0.5, z_m: 0.0}
  - {name: p_bottom, kind: point_pressure, x_m: 0.5, z_m: 0.05}
  - {name: p_mid, kind: point_pressure, x_m: 0.5, z_m: 0.1}
output:
  probe_interval_s: 0.01
  snapshot_interval_s: 1.0
