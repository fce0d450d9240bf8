# Bad scene: a depth-integrated flux line beyond the domain.
# expect-line: 26
# expect-key: probes[1].x_m
# expect-text: probe outside the domain
# Still water at rest in a closed tank: the hydrostatic test of every wall model.
name: still_water
description: >
  A 1 m long tank filled to 0.2 m; after 2 s the pressure in the bulk must equal rho g (H - z)
  within 2 %, no particle may cross a wall, and the surface must stay put.
end_time_s: 2.0
d0_m: 0.01
still_water_level_m: 0.2
domain: {x_min_m: -0.05, x_max_m: 1.05, z_min_m: -0.05, z_max_m: 0.45}
geometry:
  walls:
    - name: tank
      points_m: [[0.0, 0.4], [0.0, 0.0], [1.0, 0.0], [1.0, 0.4]]
  fills:
    - name: water
      polygon_m: [[0.0, 0.0], [1.0, 0.0], [1.0, 0.4], [0.0, 0.4]]
      level_m: 0.2
physics:
  viscosity: {name: artificial_viscosity, alpha: 0.02}
probes:
  - {name: eta_mid, kind: surface_elevation, x_m: 0.5}
  - {name: q_end, kind: depth_integrated_flux, x_m: 1.5}
output:
  probe_interval_s: 0.01
  snapshot_interval_s: 0.5
