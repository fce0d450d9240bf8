# Bad scene: a wall point repeated (a zero-length segment), found by scene_build_fuzzer.
# expect-line: 14
# expect-key: geometry.walls[0].points_m[3]
# expect-text: expected a point other than the one before it (points 2 and 3 coincide
# (from tests/coupling/scenes/tiny_tank.yaml)
name: tiny_tank
end_time_s: 0.02
d0_m: 0.02
still_water_level_m: 0.2
domain: {x_min_m: -0.05, x_max_m: 0.45, z_min_m: -0.05, z_max_m: 0.35}
geometry:
  walls:
    - name: tank
      points_m: [[0.0, 0.3], [0.0, 0.0], [0.4, 0.0], [0.4, 0.0], [0.4, 0.3]]
  fills:
    - name: water
      polygon_m: [[0.0, 0.0], [0.4, 0.0], [0.4, 0.3], [0.0, 0.3]]
      level_m: 0.2
physics:
  viscosity: {name: artificial_viscosity, alpha: 0.02}
probes:
  - {name: eta_mid, kind: surface_elevation, x_m: 0.2}
  - {name: p_bottom, kind: point_pressure, x_m: 0.2, z_m: 0.1}
output:
  probe_interval_s: 0.005
  snapshot_interval_s: 0.01
