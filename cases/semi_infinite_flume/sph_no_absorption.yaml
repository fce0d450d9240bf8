# Semi-infinite flume contrast case: sph.yaml with the absorption switched off and 24 s of flow,
# to show the standing wave growing between the paddle and the wall (issue 4).
base: sph.yaml
name: semi_infinite_flume_sph_no_absorption
description: >
  SPH, depth 0.325 m, vertical wall at 6 m, regular waves T = 1.3 s, H = 0.10 m, d0 = 0.01 m,
  piston WITHOUT absorption (the contrast: the standing wave grows), PI drift loop at omega/50.
end_time_s: 24.0
physics:
  # The contrast run in the README and docs/img/semi_infinite_sph.png was made in session 2 with the
  # seed wall terms (walls.strength: seed) and no settling; this scene keeps no settling (the default
  # 0; sph.yaml settles 1 s). With max_particles_in_walls 0 the seed walls stopped the absorbing run
  # at t = 7.82 s (a particle behind the paddle), so up to 5 are tolerated here as in sph.yaml (its
  # monitors, inherited). The walls are now the hardened default.
  settle_s: 0.0
controller:
  absorption: {filter: none}
