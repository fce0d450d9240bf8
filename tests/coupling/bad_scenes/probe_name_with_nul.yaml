# Bad scene: a NUL byte in a probe name (YAML escape \0)
# expect-line: 23
# expect-key: probes[1].name
# expect-text: expected text without control characters; byte 1 is 0x00
# (from tests/coupling/scenes/tiny_tank.yaml)
name: tiny_tank
end_time_s: 0.02
d0_m: 0.02
still_water_level_m: 0.2
domain: {x_min_m: -0.05, x_max_m: 0.45, z_min_m: -0.05, z_max_m: 0.35}
geometry:
  walls:
    - name: tank
      points_m: [[0.0, 0.3], [0.0, 0.0], [0.4, 0.0], [0.4, 0.3]]
  fills:
    - name: water
      polygon_m: [[0.0, 0.0], [0.4, 0.0], [0.4, 0.3], [0.0, 0.3]]
      level_m: 0.2
physics:
  viscosity: {name: artificial_viscosity, alpha: 0.02}
probes:
  - {name: eta_mid, kind: surface_elevation, x_m: 0.2}
  - {name: "p\0bottom", kind: point_pressure, x_m: 0.2, z_m: 0.1}
output:
  probe_interval_s: 0.005
  snapshot_interval_s: 0.01
