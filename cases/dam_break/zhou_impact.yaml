# Dam break on a wall (Buchner 2002; Colagrossi & Landrini 2003; Marrone et al. 2011): a column
# H = 0.6 m high and 1.2 m wide in a tank 3.22 m long and 1.8 m high; pressure on the far wall. The
# tank's walls here go up to 3.5 m: the free-slip run-up jet passes 1.8 m (at d0 = 6 mm 23 particles
# above it at t = 1.25 s, the highest at 2.2 m), and a
# particle thrown over a wall's top falls onto it from behind its line, where the in_walls monitor
# stops the run (docs/dam_break_wall.md); below the jet's reach the extra height changes nothing. The
# experiment's P1 and P2 (tests/data/dambreak_wall_pressure_buchner2002_P*.csv) sit at z = 0.16 m
# and 0.584 m. Probes: p1 and p2 at those points on the wall line; p1_face_*/p2_face_* over the 9 mm
# below each (a sensor face with its top at the stated height, as the TrixiParticles.jl validation
# reads them; scripts/dam_break_wall_study.py scores the point and the face's mean); wall_z* at six
# more heights for the pressure profile along the wall; dc1_face_* ... dc4_face_* over the four
# sensor lines of De Courcy et al. (2024)'s 2D computation of this case
# (tests/data/dambreak_wall_pressure_decourcy2024_P*.csv), 8.4 mm each, dc4 at Buchner's P1.
# Adami walls (free slip), Wendland C2 with h = 1.41 d0, artificial viscosity 0.02 and delta-SPH
# 0.1 with c0 = 20 sqrt(gH), as in Marrone et al.; to t sqrt(g/H) = 8.
name: dam_break_zhou_impact
description: >
  H = 0.6 m column of width 2H in a 3.22 m long tank (walls 3.5 m high); pressure on the far wall at z = 0.16 m and
  0.584 m (Buchner 2002) and the front position along the floor, to t sqrt(g/H) = 8.
end_time_s: 1.98
d0_m: 0.01
still_water_level_m: 0.6
domain: {x_min_m: -0.1, x_max_m: 3.32, z_min_m: -0.1, z_max_m: 3.6}
geometry:
  walls:
    - name: tank
      points_m: [[0.0, 3.5], [0.0, 0.0], [3.22, 0.0], [3.22, 3.5]]   # the run-up jet passes 1.8 m (see above)
  fills:
    - name: column
      polygon_m: [[0.0, 0.0], [1.2, 0.0], [1.2, 0.6], [0.0, 0.6]]
      level_m: 0.6
physics:
  kernel: {name: wendland_c2, h_coef: 1.0}
  viscosity: {name: artificial_viscosity, alpha: 0.02}
  equation_of_state: {c0_coef: 20}
  density: {name: delta_sph, delta: 0.1}
  time_integrator: {name: symplectic}
  walls: {name: adami_walls, slip: free_slip}
probes:
  - {name: front, kind: front_position, floor_z_m: 0.0, band_m: 0.03}
  - {name: p1, kind: point_pressure, x_m: 3.22, z_m: 0.16}
  - {name: p2, kind: point_pressure, x_m: 3.22, z_m: 0.584}
  - {name: p1_face_0, kind: point_pressure, x_m: 3.22, z_m: 0.151}
  - {name: p1_face_1, kind: point_pressure, x_m: 3.22, z_m: 0.1535}
  - {name: p1_face_2, kind: point_pressure, x_m: 3.22, z_m: 0.156}
  - {name: p1_face_3, kind: point_pressure, x_m: 3.22, z_m: 0.1585}
  - {name: p1_face_4, kind: point_pressure, x_m: 3.22, z_m: 0.16}
  - {name: p2_face_0, kind: point_pressure, x_m: 3.22, z_m: 0.575}
  - {name: p2_face_1, kind: point_pressure, x_m: 3.22, z_m: 0.5775}
  - {name: p2_face_2, kind: point_pressure, x_m: 3.22, z_m: 0.58}
  - {name: p2_face_3, kind: point_pressure, x_m: 3.22, z_m: 0.5825}
  - {name: p2_face_4, kind: point_pressure, x_m: 3.22, z_m: 0.584}
  - {name: wall_z020, kind: point_pressure, x_m: 3.22, z_m: 0.02}
  - {name: wall_z050, kind: point_pressure, x_m: 3.22, z_m: 0.05}
  - {name: wall_z100, kind: point_pressure, x_m: 3.22, z_m: 0.1}
  - {name: wall_z200, kind: point_pressure, x_m: 3.22, z_m: 0.2}
  - {name: wall_z300, kind: point_pressure, x_m: 3.22, z_m: 0.3}
  - {name: wall_z400, kind: point_pressure, x_m: 3.22, z_m: 0.4}
  - {name: dc1_face_0, kind: point_pressure, x_m: 3.22, z_m: 0.0018}
  - {name: dc1_face_1, kind: point_pressure, x_m: 3.22, z_m: 0.0039}
  - {name: dc1_face_2, kind: point_pressure, x_m: 3.22, z_m: 0.006}
  - {name: dc1_face_3, kind: point_pressure, x_m: 3.22, z_m: 0.0081}
  - {name: dc1_face_4, kind: point_pressure, x_m: 3.22, z_m: 0.0102}
  - {name: dc2_face_0, kind: point_pressure, x_m: 3.22, z_m: 0.0258}
  - {name: dc2_face_1, kind: point_pressure, x_m: 3.22, z_m: 0.0279}
  - {name: dc2_face_2, kind: point_pressure, x_m: 3.22, z_m: 0.03}
  - {name: dc2_face_3, kind: point_pressure, x_m: 3.22, z_m: 0.0321}
  - {name: dc2_face_4, kind: point_pressure, x_m: 3.22, z_m: 0.0342}
  - {name: dc3_face_0, kind: point_pressure, x_m: 3.22, z_m: 0.0558}
  - {name: dc3_face_1, kind: point_pressure, x_m: 3.22, z_m: 0.0579}
  - {name: dc3_face_2, kind: point_pressure, x_m: 3.22, z_m: 0.06}
  - {name: dc3_face_3, kind: point_pressure, x_m: 3.22, z_m: 0.0621}
  - {name: dc3_face_4, kind: point_pressure, x_m: 3.22, z_m: 0.0642}
  - {name: dc4_face_0, kind: point_pressure, x_m: 3.22, z_m: 0.1558}
  - {name: dc4_face_1, kind: point_pressure, x_m: 3.22, z_m: 0.1579}
  - {name: dc4_face_2, kind: point_pressure, x_m: 3.22, z_m: 0.16}
  - {name: dc4_face_3, kind: point_pressure, x_m: 3.22, z_m: 0.1621}
  - {name: dc4_face_4, kind: point_pressure, x_m: 3.22, z_m: 0.1642}
output:
  probe_interval_s: 0.001
  snapshot_interval_s: 0.25
