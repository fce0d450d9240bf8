# hybrid.yaml with the two-signal inlet (hybrid.inlet.absorber two_signal: elevation and flux 5 d =
# 1.625 m either side of the interface; the near section sits at 3.925 m, between D160 and D200).
base: hybrid.yaml
name: hybrid_inlet_hybrid_two_signal
hybrid:
  inlet:
    absorber: two_signal
