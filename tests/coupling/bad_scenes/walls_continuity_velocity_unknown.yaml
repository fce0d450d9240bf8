# Bad scene: an Adami-wall continuity velocity that is not one of the two named ones.
# expect-line: 23
# expect-key: physics.walls.continuity_velocity
# expect-text: expected 'mirrored' or 'wall', got 'ghost'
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
  walls: {name: adami_walls, continuity_velocity: ghost}
  viscosity: {name: artificial_viscosity, alpha: 0.02}
probes:
  - {name: eta_mid, kind: surface_elevation, x_m: 0.5}
  - {name: p_bottom, kind: point_pressure, x_m: 0.5, z_m: 0.05}
output:
  probe_interval_s: 0.01
  snapshot_interval_s: 0.5
