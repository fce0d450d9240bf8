# sph.yaml with Adami walls (free slip, Adami, Hu & Adams 2012) instead of the repulsive walls, and no
# particle allowed in a wall: the boundary model alone changed in the coarse (H/d0 = 10) flume.
base: sph.yaml
name: semi_infinite_flume_sph_adami
physics:
  # No particle allowed in a wall (the default 0; sph.yaml tolerates 5 with the repulsive walls).
  monitors: {max_particles_in_walls: 0}
  # Measured (README): incident height 0.057-0.062 m against 0.10 m, the paddle's mean up to 1.28
  # strokes: neither target met.
  # continuity_velocity: mirrored: the README's figures were measured with it; the default `wall`
  # (docs/physics.md, Adami walls, "Level under waves") has not been run in this scene.
  walls: {name: adami_walls, continuity_velocity: mirrored}
