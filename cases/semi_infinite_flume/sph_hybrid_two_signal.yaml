# sph_hybrid.yaml with the two-signal inlet (hybrid.inlet.absorber two_signal, docs/theory.md section 7):
# elevation and depth-integrated flux 5 d = 1.625 m on both sides of the interface, which moves to 2.3 m
# so that the far section keeps 2 d from the paddle. SPH over the last 3.57 m before the wall; the near
# section at 3.925 m lies between G3 and the wall.
base: sph_hybrid.yaml
name: semi_infinite_flume_sph_hybrid_two_signal
description: >
  Hybrid with the two-signal inlet: linear far field from the paddle to 2.3 m, SPH from there to the
  vertical wall at 5.865 m, depth 0.325 m, regular waves T = 1.3 s, H = 0.10 m, d0 = 0.01 m; the
  acceptance scene's controller and physics.
hybrid:
  interface_x_m: 2.3
  inlet:
    absorber: two_signal
