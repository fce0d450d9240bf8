# whole.yaml with Madsen's (1971) second-order paddle term (generation.signal regular_second_order),
# which cancels the spurious free second harmonic of a first-order piston in second-order theory.
base: whole.yaml
name: hybrid_inlet_whole_second_order
controller:
  generation: {signal: regular_second_order, period_s: 1.3, height_m: 0.10, ramp_duration_s: 2.6}
