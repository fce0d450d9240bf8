# Still water with repulsive walls that meet the 2 % hydrostatic target: the walls' pressure term
# (walls.pressure_term: the pressure, hydrostatic gradient and continuity of the fluid the kernel
# misses behind the wall line), the kernel gradient correction and delta-SPH with its hydrostatic
# correction, artificial viscosity 0.1. The same tank as scene.yaml. Measured: largest bulk probe
# error 1.36 % of rho0 g H at 2 s, 1.40 % at 5 s (cases/still_water/README.md).
name: still_water_repulsive_corrected
description: >
  A 1 m long tank filled to 0.2 m, repulsive walls with their pressure term, kernel gradient
  correction and hydrostatic delta-SPH; after 2 s the bulk pressure should equal rho g (H - z)
  within 2 %.
end_time_s: 2.0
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
  viscosity: {name: artificial_viscosity, alpha: 0.1}
  density: {name: delta_sph, delta: 0.1, hydrostatic_correction: true}
  walls: {name: repulsive_walls, pressure_term: true}
probes:
  - {name: eta_mid, kind: surface_elevation, x_m: 0.5}
  - {name: p_bottom, kind: point_pressure, x_m: 0.5, z_m: 0.05}
  - {name: p_mid, kind: point_pressure, x_m: 0.5, z_m: 0.1}
output:
  probe_interval_s: 0.01
  snapshot_interval_s: 0.5
